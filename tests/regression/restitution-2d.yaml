# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/restitution-2d.yaml -o DIR, and say in the commit what moved and why.
study: restitution-2d
columns:
- clouds.ux_left@0.6
- clouds.uy_left@0.6
- clouds.ux_right@0.6
- clouds.uy_right@0.6
- clouds.e_effective@0.6
- conservation.mass_drift
- conservation.momentum_drift
- kinetic-energy.initial
- kinetic-energy.final
- kinetic-energy.ratio
- kinetic-energy.largest_increase
- max-density.max
- max-density.final
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run and from a fresh clone on one machine; the QP back-ends and Step 3's dual
      Newton stop at 1e-10 to 1e-12 and every plan is verified to 1e-9, so a value at round-off may move by up to
      1e-9 with another BLAS or back-end release, and 1e-6 relative leaves room for that while a change of any step
      moves the scheme's errors and energies by 1e-3 or more
cases:
  '0.0':
    clouds.ux_left@0.6: 0.14019626808121488
    clouds.uy_left@0.6: -2.8576832900781468e-18
    clouds.ux_right@0.6: -0.140196268081214
    clouds.uy_right@0.6: -3.27051682749067e-16
    clouds.e_effective@0.6: -0.14019626808121444
    conservation.mass_drift: 0.005428294692977564
    conservation.momentum_drift: 8.092248993252246e-17
    kinetic-energy.initial: 0.25000000000000006
    kinetic-energy.final: 0.13760498231047535
    kinetic-energy.ratio: 0.5504199292419013
    kinetic-energy.largest_increase: 0.0
    max-density.max: 1.0000000000000762
    max-density.final: 1.0
  '0.5':
    clouds.ux_left@0.6: 0.12038691517100378
    clouds.uy_left@0.6: 7.230910212994984e-17
    clouds.ux_right@0.6: -0.12038691517100265
    clouds.uy_right@0.6: -2.69350798856282e-16
    clouds.e_effective@0.6: -0.12038691517100322
    conservation.mass_drift: 0.007527210297833431
    conservation.momentum_drift: 6.463102582280628e-17
    kinetic-energy.initial: 0.25000000000000006
    kinetic-energy.final: 0.17123923813641118
    kinetic-energy.ratio: 0.6849569525456446
    kinetic-energy.largest_increase: 0.03676282226229857
    max-density.max: 1.0000000000000762
    max-density.final: 1.0
  '1.0':
    clouds.ux_left@0.6: 0.12038691517100378
    clouds.uy_left@0.6: 7.230910212994984e-17
    clouds.ux_right@0.6: -0.12038691517100265
    clouds.uy_right@0.6: -2.69350798856282e-16
    clouds.e_effective@0.6: -0.12038691517100322
    conservation.mass_drift: 0.007527210297833431
    conservation.momentum_drift: 6.463102582280628e-17
    kinetic-energy.initial: 0.25000000000000006
    kinetic-energy.final: 0.17123923813641118
    kinetic-energy.ratio: 0.6849569525456446
    kinetic-energy.largest_increase: 0.03676282226229857
    max-density.max: 1.0000000000000762
    max-density.final: 1.0
