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
    abs: 9.0
    rel: 0
    why: as saturated_area_macro; across machines (see macro-micro.w2@1.02) the grains' mean over the seeds moved
      by 4.5 (two blocks), so four
  conservation.momentum_drift:
    abs: 1.0e-09
    rel: 1.0e-06
    why: round-off (below 1e-9) where nothing leaves the domain; the paper's scheme ejects dust through the walls
      in Example 1 (outflow remove) and its momentum goes with it (0.046 at h = 1.2, 0.72 at h = 0.3, of 157), to
      1e-6 relative as the default
  macro-micro.w2@1.02:
    abs: 1.0e-09
    rel: 0.02
    why: 'measured between two machines (an AMD EPYC, an Intel Xeon; the same commit): the grains'' contact solver
      stops at its tolerance after a number of iterations that round-off decides, and in the jam two answers within
      the tolerance part; W2 to the grains moved by up to 0.48 %, against a grain-to-grain noise floor of 0.48'
  macro-micro.w2_max:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): W2 to the grains moved by up to 0.48 %, against a grain-to-grain
      noise floor of 0.48'
  macro-micro.w2_mean@1.02:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): W2 to the grains moved by up to 0.48 %, against a grain-to-grain
      noise floor of 0.48'
  macro-micro.w2_mean_max:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): W2 to the grains moved by up to 0.48 %, against a grain-to-grain
      noise floor of 0.48'
  macro-micro.w2_seeds_min:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): W2 to the grains moved by up to 0.48 %, against a grain-to-grain
      noise floor of 0.48'
  macro-micro.w2_seeds_max:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): W2 to the grains moved by up to 0.48 %, against a grain-to-grain
      noise floor of 0.48'
  macro-micro.w2_floor_max:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): W2 to the grains moved by up to 0.48 %, against a grain-to-grain
      noise floor of 0.48'
  macro-micro.l1@1.02:
    abs: 1.0e-09
    rel: 0.08
    why: 'across machines (see macro-micro.w2@1.02): L1 to the grains moved by up to 2.65 % (the recommended preset;
      the paper''s scheme 0.10 %)'
  macro-micro.l1_max:
    abs: 1.0e-09
    rel: 0.08
    why: 'across machines (see macro-micro.w2@1.02): L1 to the grains moved by up to 2.65 % (the recommended preset;
      the paper''s scheme 0.10 %)'
  macro-micro.l1_mean@1.02:
    abs: 1.0e-09
    rel: 0.08
    why: 'across machines (see macro-micro.w2@1.02): L1 to the grains moved by up to 2.65 % (the recommended preset;
      the paper''s scheme 0.10 %)'
  macro-micro.l1_mean_max:
    abs: 1.0e-09
    rel: 0.08
    why: 'across machines (see macro-micro.w2@1.02): L1 to the grains moved by up to 2.65 % (the recommended preset;
      the paper''s scheme 0.10 %)'
  macro-micro.l1_seeds_min:
    abs: 1.0e-09
    rel: 0.08
    why: 'across machines (see macro-micro.w2@1.02): L1 to the grains moved by up to 2.65 % (the recommended preset;
      the paper''s scheme 0.10 %)'
  macro-micro.l1_seeds_max:
    abs: 1.0e-09
    rel: 0.08
    why: 'across machines (see macro-micro.w2@1.02): L1 to the grains moved by up to 2.65 % (the recommended preset;
      the paper''s scheme 0.10 %)'
  macro-micro.l1_floor_max:
    abs: 1.0e-09
    rel: 0.08
    why: 'across machines (see macro-micro.w2@1.02): L1 to the grains moved by up to 2.65 % (the recommended preset;
      the paper''s scheme 0.10 %)'
  macro-micro.kinetic_energy_micro@1.02:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): the grains'' energy moved by 0.60 %'
  macro-micro.com_velocity_gap_max:
    abs: 0.2
    rel: 0
    why: 'across machines (see macro-micro.w2@1.02): the largest gap between the clouds'' velocities moved by up
      to 0.067'
case_tolerance:
  micro*:
    default:
      abs: 1.0e-09
      rel: 0.04
      why: 'across machines (see macro-micro.w2@1.02): each sampling''s kinetic energy moved by up to 1.16 % (seed
        2)'
cases:
  macro:
    macro-micro.l1_max: 46.767395808464315
    macro-micro.w2_max: 1.0104944302668755
    macro-micro.l1@1.02: 46.767395808464315
    macro-micro.w2@1.02: 1.0104944302668755
    macro-micro.kinetic_energy_macro@1.02: 8052.3977440826175
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 0.4197846307915345
    macro-micro.outputs: 35.0
    macro-micro.l1_floor_max: 28.33008473289739
    macro-micro.w2_floor_max: 0.476106836376389
    macro-micro.l1_mean_max: 44.47917904361276
    macro-micro.w2_mean_max: 0.9821141072767664
    macro-micro.l1_mean@1.02: 44.47917904361276
    macro-micro.w2_mean@1.02: 0.9821141072767664
    macro-micro.l1_seeds_min: 44.3847759197868
    macro-micro.l1_seeds_max: 49.08454778319107
    macro-micro.w2_seeds_min: 0.9339704959222515
    macro-micro.w2_seeds_max: 1.021255716584179
    macro-micro.seeds: 3.0
    conservation.mass_drift: 7.543183042599817e-06
    conservation.momentum_drift: 1.3936412418655028e-12
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 8052.3977440826175
    kinetic-energy.ratio: 0.4026198872041308
  recommended:
    macro-micro.l1_max: 29.640616926788056
    macro-micro.w2_max: 0.8731464864560443
    macro-micro.l1@1.02: 29.640616926788056
    macro-micro.w2@1.02: 0.8731464864560443
    macro-micro.kinetic_energy_macro@1.02: 7671.682408287208
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 283.5
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 0.28118737647510006
    macro-micro.outputs: 35.0
    macro-micro.l1_floor_max: 28.33008473289739
    macro-micro.w2_floor_max: 0.476106836376389
    macro-micro.l1_mean_max: 27.66359609099527
    macro-micro.w2_mean_max: 0.8401838475566397
    macro-micro.l1_mean@1.02: 27.66359609099527
    macro-micro.w2_mean@1.02: 0.8401838475566397
    macro-micro.l1_seeds_min: 28.440084226903853
    macro-micro.l1_seeds_max: 33.307337772825434
    macro-micro.w2_seeds_min: 0.7918275483485542
    macro-micro.w2_seeds_max: 0.8836382294958987
    macro-micro.seeds: 3.0
    conservation.mass_drift: 9.947598300641398e-16
    conservation.momentum_drift: 1.6373782077114302e-12
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 7671.682408287208
    kinetic-energy.ratio: 0.38358412041436035
  micro:
    conservation.mass_drift: 1.421162279124775e-15
    conservation.momentum_drift: 1.6386564609274715e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5601.146587770832
    kinetic-energy.ratio: 0.28007246608020797
  micro-seed2:
    conservation.mass_drift: 1.1369298232998203e-15
    conservation.momentum_drift: 1.6395366773390079e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5835.789933851961
    kinetic-energy.ratio: 0.2918052674908577
  micro-seed3:
    conservation.mass_drift: 1.421162279124775e-15
    conservation.momentum_drift: 1.3096967648747098e-12
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5526.797101728911
    kinetic-energy.ratio: 0.27635479085402825
