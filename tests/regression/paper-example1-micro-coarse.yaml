# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/paper-example1-micro-coarse.yaml -o DIR, and say in the commit what moved and why.
study: paper-example1-micro-coarse
columns:
- macro-micro.l1_max
- macro-micro.w2_max
- macro-micro.l1@12
- macro-micro.w2@12
- macro-micro.kinetic_energy_macro@12
- macro-micro.kinetic_energy_micro@12
- macro-micro.saturated_area_macro@12
- macro-micro.saturated_area_micro@12
- macro-micro.com_velocity_gap_max
- macro-micro.outputs
- conservation.mass_drift
- conservation.momentum_drift
- kinetic-energy.initial
- kinetic-energy.final
- kinetic-energy.ratio
- kinetic-energy.largest_increase
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run and from a fresh clone on one machine; the QP back-ends and Step 3's dual
      Newton stop at 1e-10 to 1e-12 and every plan is verified to 1e-9, so a value at round-off may move by up to
      1e-9 with another BLAS or back-end release, and 1e-6 relative leaves room for that while a change of any step
      moves the scheme's errors and energies by 1e-3 or more
  macro-micro.outputs:
    abs: 0
    rel: 0
    why: 'a count (of output times, collisions or steps): it must not change'
  macro-micro.saturated_area_macro@12:
    abs: 23.04
    rel: 0
    why: 'a count of 4 x 4 blocks of h = 1.2 (23.04 each) with density at least 0.9: an arbitrarily small change
      of one block''s density at the threshold flips it'
  macro-micro.saturated_area_micro@12:
    abs: 23.04
    rel: 0
    why: as saturated_area_macro
cases:
  macro:
    macro-micro.l1_max: 179.81048613666226
    macro-micro.w2_max: 3.2409967891748686
    macro-micro.l1@12: 179.81048613666226
    macro-micro.w2@12: 3.2409967891748686
    macro-micro.kinetic_energy_macro@12: 119.99411456968643
    macro-micro.kinetic_energy_micro@12: 88.8787736310065
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03551041726269227
    macro-micro.outputs: 41.0
    conservation.mass_drift: 5.01059691356714e-15
    conservation.momentum_drift: 0.04566893214223455
    kinetic-energy.initial: 785.398163397449
    kinetic-energy.final: 119.99411456968643
    kinetic-energy.ratio: 0.15278125180560637
    kinetic-energy.largest_increase: 0.0
  micro:
    conservation.mass_drift: 4.175497427972618e-16
    conservation.momentum_drift: 5.115973659907648e-13
    kinetic-energy.initial: 785.3981633974486
    kinetic-energy.final: 86.72334659376577
    kinetic-energy.ratio: 0.11041959433495602
    kinetic-energy.largest_increase: 0.0
