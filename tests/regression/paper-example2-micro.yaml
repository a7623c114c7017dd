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
    macro-micro.l1_max: 46.18752342577921
    macro-micro.w2_max: 0.9897168044649962
    macro-micro.l1@1.02: 46.18752342577921
    macro-micro.w2@1.02: 0.9897168044649962
    macro-micro.kinetic_energy_macro@1.02: 8052.3977440826175
    macro-micro.kinetic_energy_micro@1.02: 5684.402278992934
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 283.5
    macro-micro.com_velocity_gap_max: 0.44865631673249906
    macro-micro.outputs: 35.0
    macro-micro.l1_floor_max: 28.33008473289739
    macro-micro.w2_floor_max: 0.428110593897803
    macro-micro.l1_mean_max: 43.78195112225241
    macro-micro.w2_mean_max: 0.9729565098225107
    macro-micro.l1_mean@1.02: 43.78195112225241
    macro-micro.w2_mean@1.02: 0.9729565098225107
    macro-micro.l1_seeds_min: 44.08931794505943
    macro-micro.l1_seeds_max: 47.62237720349283
    macro-micro.w2_seeds_min: 0.9499726967782561
    macro-micro.w2_seeds_max: 0.9936879659516613
    macro-micro.seeds: 3.0
    conservation.mass_drift: 7.543183042599817e-06
    conservation.momentum_drift: 1.3936412418655028e-12
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 8052.3977440826175
    kinetic-energy.ratio: 0.4026198872041308
  recommended:
    macro-micro.l1_max: 29.430927917833564
    macro-micro.w2_max: 0.8483929903721923
    macro-micro.l1@1.02: 29.430927917833564
    macro-micro.w2@1.02: 0.8483929903721923
    macro-micro.kinetic_energy_macro@1.02: 7671.682408287208
    macro-micro.kinetic_energy_micro@1.02: 5684.402278992934
    macro-micro.saturated_area_macro@1.02: 283.5
    macro-micro.saturated_area_micro@1.02: 283.5
    macro-micro.com_velocity_gap_max: 0.29232739383866546
    macro-micro.outputs: 35.0
    macro-micro.l1_floor_max: 28.33008473289739
    macro-micro.w2_floor_max: 0.428110593897803
    macro-micro.l1_mean_max: 26.66142173586259
    macro-micro.w2_mean_max: 0.8281644038624507
    macro-micro.l1_mean@1.02: 26.66142173586259
    macro-micro.w2_mean@1.02: 0.8281644038624507
    macro-micro.l1_seeds_min: 27.574368856917058
    macro-micro.l1_seeds_max: 31.95545555984677
    macro-micro.w2_seeds_min: 0.804697692637334
    macro-micro.w2_seeds_max: 0.8549621166073088
    macro-micro.seeds: 3.0
    conservation.mass_drift: 9.947598300641398e-16
    conservation.momentum_drift: 1.6373782077114302e-12
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 7671.682408287208
    kinetic-energy.ratio: 0.38358412041436035
  micro:
    conservation.mass_drift: 1.421162279124775e-15
    conservation.momentum_drift: 1.638147276445808e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5617.322697017254
    kinetic-energy.ratio: 0.28088131525728893
  micro-seed2:
    conservation.mass_drift: 1.1369298232998203e-15
    conservation.momentum_drift: 1.6371224373021358e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5815.748548693118
    kinetic-energy.ratio: 0.2908031440725284
  micro-seed3:
    conservation.mass_drift: 1.421162279124775e-15
    conservation.momentum_drift: 1.3098528387495193e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5567.816872797605
    kinetic-energy.ratio: 0.27840589026041374
