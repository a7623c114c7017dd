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
- macro-micro.outputs
- macro-micro.l1_floor_max
- macro-micro.w2_floor_max
- macro-micro.l1_mean_max
- macro-micro.w2_mean_max
- macro-micro.l1_mean@1.5
- macro-micro.w2_mean@1.5
- macro-micro.l1_seeds_min
- macro-micro.l1_seeds_max
- macro-micro.w2_seeds_min
- macro-micro.w2_seeds_max
- macro-micro.seeds
- conservation.mass_drift
- conservation.momentum_drift
- kinetic-energy.initial
- kinetic-energy.final
- kinetic-energy.ratio
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; the grains are sensitive to how their contacts are solved
      (granular.tolerance 1e-4 r -> 1e-5 r moves W2 by 1.0 %, L1 by 5.5 %, the grains' kinetic energy by 1.0 %,
      their saturated area by 10 %), so 1e-6 relative catches any change of the contact solver or of the scheme;
      checked under -m slow, since a dependency's new release may move the grains by more than round-off
  macro-micro.outputs:
    abs: 0
    rel: 0
    why: 'a count (of output times, collisions or steps): it must not change'
  macro-micro.saturated_area_macro@1.5:
    abs: 23.04
    rel: 0
    why: 'a count of 4 x 4 blocks of h = 1.2 (23.04 each) with density at least 0.9: an arbitrarily small change
      of one block''s density at the threshold flips it'
  macro-micro.saturated_area_micro@1.5:
    abs: 23.04
    rel: 0
    why: as saturated_area_macro
  conservation.momentum_drift:
    abs: 1.0e-09
    rel: 1.0e-06
    why: round-off (below 1e-9) where nothing leaves the domain; the paper's scheme ejects dust through the walls
      in Example 1 (outflow remove) and its momentum goes with it (0.046 at h = 1.2, 0.72 at h = 0.3, of 157), to
      1e-6 relative as the default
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
    macro-micro.outputs: 11.0
    macro-micro.l1_floor_max: 47.895637009823275
    macro-micro.w2_floor_max: 1.719392897022376
    macro-micro.l1_mean_max: 75.65798859893002
    macro-micro.w2_mean_max: 2.3010229541431975
    macro-micro.l1_mean@1.5: 75.65798859893002
    macro-micro.w2_mean@1.5: 2.3010229541431975
    macro-micro.l1_seeds_min: 75.62544296759827
    macro-micro.l1_seeds_max: 82.71478943296432
    macro-micro.w2_seeds_min: 2.2798023424400315
    macro-micro.w2_seeds_max: 2.466758578799206
    macro-micro.seeds: 3.0
    conservation.mass_drift: 0.00015411709016490248
    conservation.momentum_drift: 4.937844851525501e-13
    kinetic-energy.initial: 19900.000000000007
    kinetic-energy.final: 6455.103680342665
    kinetic-energy.ratio: 0.3243770693639529
  recommended:
    macro-micro.l1_max: 82.64530006949542
    macro-micro.w2_max: 2.8494179487809164
    macro-micro.l1@1.5: 82.64530006949542
    macro-micro.w2@1.5: 2.8494179487809164
    macro-micro.kinetic_energy_macro@1.5: 5810.341603712126
    macro-micro.kinetic_energy_micro@1.5: 2878.464378421334
    macro-micro.saturated_area_macro@1.5: 253.44
    macro-micro.saturated_area_micro@1.5: 230.39999999999998
    macro-micro.com_velocity_gap_max: 0.7577332224449305
    macro-micro.outputs: 11.0
    macro-micro.l1_floor_max: 47.895637009823275
    macro-micro.w2_floor_max: 1.719392897022376
    macro-micro.l1_mean_max: 80.39045916061849
    macro-micro.w2_mean_max: 2.698031133596235
    macro-micro.l1_mean@1.5: 80.39045916061849
    macro-micro.w2_mean@1.5: 2.698031133596235
    macro-micro.l1_seeds_min: 81.43016613241488
    macro-micro.l1_seeds_max: 84.96181920315004
    macro-micro.w2_seeds_min: 2.510392626993725
    macro-micro.w2_seeds_max: 2.8494179487809164
    macro-micro.seeds: 3.0
    conservation.mass_drift: 8.526512829121201e-16
    conservation.momentum_drift: 1.9654675544494117e-12
    kinetic-energy.initial: 19900.000000000007
    kinetic-energy.final: 5810.341603712126
    kinetic-energy.ratio: 0.2919769650106595
  micro:
    conservation.mass_drift: 5.679209260885245e-16
    conservation.momentum_drift: 1.9659086032887696e-12
    kinetic-energy.initial: 20018.075140252033
    kinetic-energy.final: 2811.182647688735
    kinetic-energy.ratio: 0.1404322157846262
  micro-seed2:
    conservation.mass_drift: 5.679209260885245e-16
    conservation.momentum_drift: 1.6371005800673225e-12
    kinetic-energy.initial: 20018.07514025203
    kinetic-energy.final: 2757.227150546236
    kinetic-energy.ratio: 0.1377368768589567
  micro-seed3:
    conservation.mass_drift: 7.099011576106555e-16
    conservation.momentum_drift: 1.9684826300773974e-12
    kinetic-energy.initial: 20018.075140252033
    kinetic-energy.final: 3259.9484339493138
    kinetic-energy.ratio: 0.1628502446468622
