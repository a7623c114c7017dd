# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/paper-example1-micro.yaml -o DIR, and say in the commit what moved and why.
study: paper-example1-micro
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
      checked under -m slow (tens of minutes), since a dependency's new release may move the grains by more than
      round-off
  macro-micro.outputs:
    abs: 0
    rel: 0
    why: 'a count (of output times, collisions or steps): it must not change'
  macro-micro.saturated_area_macro@12:
    abs: 2.25
    rel: 0
    why: 'a count of 5 x 5 blocks of h = 0.3 (2.25 each) with density at least 0.9: an arbitrarily small change
      of one block''s density at the threshold flips it'
  macro-micro.saturated_area_micro@12:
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
    macro-micro.l1_max: 130.740291928416
    macro-micro.w2_max: 1.0333586601420808
    macro-micro.l1@12: 130.740291928416
    macro-micro.w2@12: 1.0333586601420808
    macro-micro.kinetic_energy_macro@12: 100.83665101824441
    macro-micro.kinetic_energy_micro@12: 98.80776772077022
    macro-micro.saturated_area_macro@12: 92.25
    macro-micro.saturated_area_micro@12: 2.25
    macro-micro.com_velocity_gap_max: 0.013051085242908878
    macro-micro.outputs: 101.0
    macro-micro.l1_floor_max: 116.43693411617019
    macro-micro.w2_floor_max: 0.9216401810028708
    macro-micro.l1_mean_max: 108.6651704355493
    macro-micro.w2_mean_max: 0.9546847870571481
    macro-micro.l1_mean@12: 108.6651704355493
    macro-micro.w2_mean@12: 0.9546847870571481
    macro-micro.l1_seeds_min: 121.04037211607175
    macro-micro.l1_seeds_max: 130.740291928416
    macro-micro.w2_seeds_min: 0.9816425893863079
    macro-micro.w2_seeds_max: 1.060745301955672
    macro-micro.seeds: 3.0
    conservation.mass_drift: 6.9591623799543625e-15
    conservation.momentum_drift: 0.7247132632480158
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 100.83665101824441
    kinetic-energy.ratio: 0.12838921163508807
  recommended:
    macro-micro.l1_max: 139.10833292712988
    macro-micro.w2_max: 1.0314809997583263
    macro-micro.l1@12: 139.10833292712988
    macro-micro.w2@12: 1.0314809997583263
    macro-micro.kinetic_energy_macro@12: 94.13000690275364
    macro-micro.kinetic_energy_micro@12: 98.80776772077022
    macro-micro.saturated_area_macro@12: 112.5
    macro-micro.saturated_area_micro@12: 2.25
    macro-micro.com_velocity_gap_max: 0.010828022269602083
    macro-micro.outputs: 101.0
    macro-micro.l1_floor_max: 116.43693411617019
    macro-micro.w2_floor_max: 0.9216401810028708
    macro-micro.l1_mean_max: 121.65317019025625
    macro-micro.w2_mean_max: 0.9764649668569051
    macro-micro.l1_mean@12: 121.65317019025625
    macro-micro.w2_mean@12: 0.9764649668569051
    macro-micro.l1_seeds_min: 129.5576142550432
    macro-micro.l1_seeds_max: 139.10833292712988
    macro-micro.w2_seeds_min: 1.030956362108154
    macro-micro.w2_seeds_max: 1.0713852787894156
    macro-micro.seeds: 3.0
    conservation.mass_drift: 9.60364408433702e-15
    conservation.momentum_drift: 7.145264793567194e-12
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 94.13000690275364
    kinetic-energy.ratio: 0.11985004713477983
  micro:
    conservation.mass_drift: 1.531015723589955e-15
    conservation.momentum_drift: 2.188501687967046e-12
    kinetic-energy.initial: 785.3981633974423
    kinetic-energy.final: 98.31677424732305
    kinetic-energy.ratio: 0.12518080488249234
  micro-seed2:
    conservation.mass_drift: 2.087748713986303e-15
    conservation.momentum_drift: 2.3022127667078186e-12
    kinetic-energy.initial: 785.3981633974419
    kinetic-energy.final: 96.33445472814036
    kinetic-energy.ratio: 0.12265683728036858
  micro-seed3:
    conservation.mass_drift: 1.8093822187881292e-15
    conservation.momentum_drift: 2.1316762298248693e-12
    kinetic-energy.initial: 785.3981633974428
    kinetic-energy.final: 98.37187109238462
    kinetic-energy.ratio: 0.1252509563644148
