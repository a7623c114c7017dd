# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/paper-example2-micro.yaml -o DIR, and say in the commit what moved and why.
study: paper-example2-micro
columns:
- macro-micro.l1_max
- macro-micro.w2_max
- macro-micro.l1@1.02
- macro-micro.w2@1.02
- macro-micro.kinetic_energy_macro@1.02
- macro-micro.kinetic_energy_micro@1.02
- macro-micro.saturated_area_macro@1.02
- macro-micro.saturated_area_micro@1.02
- macro-micro.com_velocity_gap_max
- macro-micro.outputs
- macro-micro.l1_floor_max
- macro-micro.w2_floor_max
- macro-micro.l1_mean_max
- macro-micro.w2_mean_max
- macro-micro.l1_mean@1.02
- macro-micro.w2_mean@1.02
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
      checked under -m slow (tens of minutes), since a dependency's new release may move the grains by more than
      round-off
  macro-micro.outputs:
    abs: 0
    rel: 0
    why: 'a count (of output times, collisions or steps): it must not change'
  macro-micro.saturated_area_macro@1.02:
    abs: 2.25
    rel: 0
    why: 'a count of 5 x 5 blocks of h = 0.3 (2.25 each) with density at least 0.9: an arbitrarily small change
      of one block''s density at the threshold flips it'
  macro-micro.saturated_area_micro@1.02:
    abs: 2.25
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
    macro-micro.l1_max: 46.81332801939394
    macro-micro.w2_max: 1.0057864609244953
    macro-micro.l1@1.02: 46.81332801939394
    macro-micro.w2@1.02: 1.0057864609244953
    macro-micro.kinetic_energy_macro@1.02: 8052.3977440826175
    macro-micro.kinetic_energy_micro@1.02: 5638.426978870609
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 281.25
    macro-micro.com_velocity_gap_max: 0.48644202307288253
    macro-micro.outputs: 35.0
    macro-micro.l1_floor_max: 28.33008473289739
    macro-micro.w2_floor_max: 0.4776896180227866
    macro-micro.l1_mean_max: 44.31955756657079
    macro-micro.w2_mean_max: 0.9810380857954907
    macro-micro.l1_mean@1.02: 44.31955756657079
    macro-micro.w2_mean@1.02: 0.9810380857954907
    macro-micro.l1_seeds_min: 44.40833754908578
    macro-micro.l1_seeds_max: 48.78683636541956
    macro-micro.w2_seeds_min: 0.9318091091312423
    macro-micro.w2_seeds_max: 1.0233625666200619
    macro-micro.seeds: 3.0
    conservation.mass_drift: 7.543183042599817e-06
    conservation.momentum_drift: 1.3936412418655028e-12
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 8052.3977440826175
    kinetic-energy.ratio: 0.4026198872041308
  recommended:
    macro-micro.l1_max: 30.447007889798897
    macro-micro.w2_max: 0.8689476296356844
    macro-micro.l1@1.02: 30.447007889798897
    macro-micro.w2@1.02: 0.8689476296356844
    macro-micro.kinetic_energy_macro@1.02: 7671.682408287208
    macro-micro.kinetic_energy_micro@1.02: 5638.426978870609
    macro-micro.saturated_area_macro@1.02: 283.5
    macro-micro.saturated_area_micro@1.02: 281.25
    macro-micro.com_velocity_gap_max: 0.31588039700450476
    macro-micro.outputs: 35.0
    macro-micro.l1_floor_max: 28.33008473289739
    macro-micro.w2_floor_max: 0.4776896180227866
    macro-micro.l1_mean_max: 27.680495549591445
    macro-micro.w2_mean_max: 0.8394463802966935
    macro-micro.l1_mean@1.02: 27.680495549591445
    macro-micro.w2_mean@1.02: 0.8394463802966935
    macro-micro.l1_seeds_min: 28.620686767620384
    macro-micro.l1_seeds_max: 32.86401895870273
    macro-micro.w2_seeds_min: 0.790251134644384
    macro-micro.w2_seeds_max: 0.8849304725190132
    macro-micro.seeds: 3.0
    conservation.mass_drift: 9.947598300641398e-16
    conservation.momentum_drift: 1.6373782077114302e-12
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 7671.682408287208
    kinetic-energy.ratio: 0.38358412041436035
  micro:
    conservation.mass_drift: 1.421162279124775e-15
    conservation.momentum_drift: 1.6389484218222335e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5570.403270879836
    kinetic-energy.ratio: 0.27853521715407814
  micro-seed2:
    conservation.mass_drift: 1.1369298232998203e-15
    conservation.momentum_drift: 1.638656460927471e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5904.023379834137
    kinetic-energy.ratio: 0.2952171241858963
  micro-seed3:
    conservation.mass_drift: 1.421162279124775e-15
    conservation.momentum_drift: 1.3119940788401974e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5504.515977316044
    kinetic-energy.ratio: 0.2752406744202651
