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
- macro-micro.l1_floor_max
- macro-micro.w2_floor_max
- macro-micro.l1_mean_max
- macro-micro.w2_mean_max
- macro-micro.l1_mean@12
- macro-micro.w2_mean@12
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
  macro-micro.saturated_area_macro@12:
    abs: 23.04
    rel: 0
    why: 'a count of 4 x 4 blocks of h = 1.2 (23.04 each) with density at least 0.9: an arbitrarily small change
      of one block''s density at the threshold flips it'
  macro-micro.saturated_area_micro@12:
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
    macro-micro.l1_max: 179.73738265532677
    macro-micro.w2_max: 3.238700820512754
    macro-micro.l1@12: 179.73738265532677
    macro-micro.w2@12: 3.238700820512754
    macro-micro.kinetic_energy_macro@12: 119.99411456968643
    macro-micro.kinetic_energy_micro@12: 89.28439060105264
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03551041726269227
    macro-micro.outputs: 41.0
    macro-micro.l1_floor_max: 125.63286518726291
    macro-micro.w2_floor_max: 2.7792400925664538
    macro-micro.l1_mean_max: 155.66198651815927
    macro-micro.w2_mean_max: 3.0219492251823823
    macro-micro.l1_mean@12: 155.66198651815927
    macro-micro.w2_mean@12: 3.0219492251823823
    macro-micro.l1_seeds_min: 172.2599453682467
    macro-micro.l1_seeds_max: 179.73738265532677
    macro-micro.w2_seeds_min: 3.019504040693637
    macro-micro.w2_seeds_max: 3.285605121665476
    macro-micro.seeds: 3.0
    conservation.mass_drift: 5.01059691356714e-15
    conservation.momentum_drift: 0.04566893214223455
    kinetic-energy.initial: 785.398163397449
    kinetic-energy.final: 119.99411456968643
    kinetic-energy.ratio: 0.15278125180560637
  recommended:
    macro-micro.l1_max: 166.89324234567448
    macro-micro.w2_max: 2.7202798568805178
    macro-micro.l1@12: 158.8946560719537
    macro-micro.w2@12: 2.7202798568805178
    macro-micro.kinetic_energy_macro@12: 88.58970772173475
    macro-micro.kinetic_energy_micro@12: 89.28439060105264
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03624928232510377
    macro-micro.outputs: 41.0
    macro-micro.l1_floor_max: 125.63286518726291
    macro-micro.w2_floor_max: 2.7792400925664538
    macro-micro.l1_mean_max: 134.5470336710596
    macro-micro.w2_mean_max: 2.470491540867468
    macro-micro.l1_mean@12: 127.92310459225644
    macro-micro.w2_mean@12: 2.470491540867468
    macro-micro.l1_seeds_min: 141.58687477022457
    macro-micro.l1_seeds_max: 166.89324234567448
    macro-micro.w2_seeds_min: 2.653261027103681
    macro-micro.w2_seeds_max: 2.7668897736857865
    macro-micro.seeds: 3.0
    conservation.mass_drift: 3.062031447179919e-15
    conservation.momentum_drift: 4.462208502131777e-12
    kinetic-energy.initial: 785.398163397449
    kinetic-energy.final: 88.58970772173475
    kinetic-energy.ratio: 0.11279591912784258
  micro:
    conservation.mass_drift: 4.175497427972618e-16
    conservation.momentum_drift: 5.115973659907648e-13
    kinetic-energy.initial: 785.3981633974486
    kinetic-energy.final: 86.9442779737488
    kinetic-energy.ratio: 0.11070089290462332
  micro-seed2:
    conservation.mass_drift: 4.17549742797262e-16
    conservation.momentum_drift: 3.6967802582429363e-13
    kinetic-energy.initial: 785.3981633974482
    kinetic-energy.final: 92.16503615932479
    kinetic-energy.ratio: 0.1173481686799985
  micro-seed3:
    conservation.mass_drift: 4.17549742797262e-16
    conservation.momentum_drift: 2.845379676084989e-13
    kinetic-energy.initial: 785.3981633974471
    kinetic-energy.final: 90.47063389773047
    kinetic-energy.ratio: 0.11519078871584809
