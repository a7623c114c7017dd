# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/paper-example2-micro-coarse.yaml -o DIR, and say in the commit what moved and why.
study: paper-example2-micro-coarse
columns:
- macro-micro.l1_max
- macro-micro.w2_max
- macro-micro.l1@1.5
- macro-micro.w2@1.5
- macro-micro.kinetic_energy_macro@1.5
- macro-micro.kinetic_energy_micro@1.5
- macro-micro.saturated_area_macro@1.5
- macro-micro.saturated_area_micro@1.5
- macro-micro.com_velocity_gap_max
- conservation.momentum_drift
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; the grains are sensitive to how their contacts are solved
      (granular.tolerance 1e-4 r -> 1e-5 r moves W2 by 1.0 %, L1 by 5.5 %, the grains' kinetic energy by 1.0 %,
      their saturated area by 10 %), so 1e-6 relative catches any change of the contact solver or of the scheme;
      checked under -m slow, since a dependency's new release may move the grains by more than round-off
  macro-micro.saturated_area_macro@1.5:
    abs: 23.04
    rel: 0
    why: 'a count of 4 x 4 blocks (23.04 each) with density at least 0.9: an arbitrarily small change of one block
      density at the threshold flips it'
  macro-micro.saturated_area_micro@1.5:
    abs: 23.04
    rel: 0
    why: as saturated_area_macro
  conservation.momentum_drift:
    abs: 1.0e-09
    rel: 0
    why: 'momentum is conserved to round-off (drifts 5e-13 and 2e-12): the baseline says it stays below 1e-9'
cases:
  macro:
    macro-micro.l1_max: 80.77473205241404
    macro-micro.w2_max: 2.466758578799206
    macro-micro.l1@1.5: 80.77473205241404
    macro-micro.w2@1.5: 2.466758578799206
    macro-micro.kinetic_energy_macro@1.5: 6455.103680342665
    macro-micro.kinetic_energy_micro@1.5: 2878.464378421334
    macro-micro.saturated_area_macro@1.5: 161.28
    macro-micro.saturated_area_micro@1.5: 230.39999999999998
    macro-micro.com_velocity_gap_max: 0.9721715225396175
    conservation.momentum_drift: 4.937844851525501e-13
  micro:
    conservation.momentum_drift: 1.9659086032887696e-12
