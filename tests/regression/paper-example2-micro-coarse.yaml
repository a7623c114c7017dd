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
    macro-micro.l1_max: 80.05064144409448
    macro-micro.w2_max: 2.4594943228003725
    macro-micro.l1@1.5: 80.05064144409448
    macro-micro.w2@1.5: 2.4594943228003725
    macro-micro.kinetic_energy_macro@1.5: 6455.103680342665
    macro-micro.kinetic_energy_micro@1.5: 2902.7390800354824
    macro-micro.saturated_area_macro@1.5: 161.28
    macro-micro.saturated_area_micro@1.5: 230.39999999999998
    macro-micro.com_velocity_gap_max: 0.985957672304498
    macro-micro.outputs: 11.0
    macro-micro.l1_floor_max: 47.895637009823275
    macro-micro.w2_floor_max: 1.719965224156464
    macro-micro.l1_mean_max: 75.8737186294257
    macro-micro.w2_mean_max: 2.300564630092751
    macro-micro.l1_mean@1.5: 75.8737186294257
    macro-micro.w2_mean@1.5: 2.300564630092751
    macro-micro.l1_seeds_min: 76.29145244902614
    macro-micro.l1_seeds_max: 83.33053949048218
    macro-micro.w2_seeds_min: 2.287829502609315
    macro-micro.w2_seeds_max: 2.4594943228003725
    macro-micro.seeds: 3.0
    conservation.mass_drift: 0.00015411709016490248
    conservation.momentum_drift: 4.937844851525501e-13
    kinetic-energy.initial: 19900.000000000007
    kinetic-energy.final: 6455.103680342665
    kinetic-energy.ratio: 0.3243770693639529
  recommended:
    macro-micro.l1_max: 82.01229963741511
    macro-micro.w2_max: 2.8431315630203677
    macro-micro.l1@1.5: 82.01229963741511
    macro-micro.w2@1.5: 2.8431315630203677
    macro-micro.kinetic_energy_macro@1.5: 5810.341603712126
    macro-micro.kinetic_energy_micro@1.5: 2902.7390800354824
    macro-micro.saturated_area_macro@1.5: 253.44
    macro-micro.saturated_area_micro@1.5: 230.39999999999998
    macro-micro.com_velocity_gap_max: 0.7593625038696779
    macro-micro.outputs: 11.0
    macro-micro.l1_floor_max: 47.895637009823275
    macro-micro.w2_floor_max: 1.719965224156464
    macro-micro.l1_mean_max: 80.77450006917705
    macro-micro.w2_mean_max: 2.700422833188476
    macro-micro.l1_mean@1.5: 80.77450006917705
    macro-micro.w2_mean@1.5: 2.700422833188476
    macro-micro.l1_seeds_min: 82.01229963741511
    macro-micro.l1_seeds_max: 86.29058395624727
    macro-micro.w2_seeds_min: 2.5213529426178054
    macro-micro.w2_seeds_max: 2.8431315630203677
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
    kinetic-energy.final: 2835.6909596933106
    kinetic-energy.ratio: 0.14165652490690014
  micro-seed2:
    conservation.mass_drift: 5.679209260885245e-16
    conservation.momentum_drift: 1.6371005800673225e-12
    kinetic-energy.initial: 20018.07514025203
    kinetic-energy.final: 2768.0029364938105
    kinetic-energy.ratio: 0.1382751796614028
  micro-seed3:
    conservation.mass_drift: 7.099011576106555e-16
    conservation.momentum_drift: 1.9684826300773974e-12
    kinetic-energy.initial: 20018.075140252033
    kinetic-energy.final: 3258.17680742433
    kinetic-energy.ratio: 0.16276174330432194
