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
    rel: 0.005
    why: 'round-off (below 1e-9) where nothing leaves the domain; the paper''s scheme ejects dust through the walls
      in Example 1 (outflow remove) and its momentum goes with it (0.046 at h = 1.2, 0.72 at h = 0.3, of 157),
      bitwise the same on one machine; across machines (see macro-micro.w2@12): the paper''s scheme''s momentum drift
      (the dust through the walls: 0.72 of 157) moved by 1.2e-3'
  macro-micro.w2@12:
    abs: 1.0e-09
    rel: 0.03
    why: 'measured between two machines (an AMD EPYC, an Intel Xeon; the same commit): the grains'' contact solver
      stops at its tolerance after a number of iterations that round-off decides, and two answers within the tolerance
      part; and Example 1''s 1600 steps at h = 0.3 carry round-off on; W2 to the grains moved by up to 1.22 % (seeds_min),
      against a grain-to-grain noise floor of 0.92'
  macro-micro.w2_max:
    abs: 1.0e-09
    rel: 0.03
    why: 'across machines (see macro-micro.w2@12): W2 to the grains moved by up to 1.22 % (seeds_min), against a
      grain-to-grain noise floor of 0.92'
  macro-micro.w2_mean@12:
    abs: 1.0e-09
    rel: 0.03
    why: 'across machines (see macro-micro.w2@12): W2 to the grains moved by up to 1.22 % (seeds_min), against a
      grain-to-grain noise floor of 0.92'
  macro-micro.w2_mean_max:
    abs: 1.0e-09
    rel: 0.03
    why: 'across machines (see macro-micro.w2@12): W2 to the grains moved by up to 1.22 % (seeds_min), against a
      grain-to-grain noise floor of 0.92'
  macro-micro.w2_seeds_min:
    abs: 1.0e-09
    rel: 0.03
    why: 'across machines (see macro-micro.w2@12): W2 to the grains moved by up to 1.22 % (seeds_min), against a
      grain-to-grain noise floor of 0.92'
  macro-micro.w2_seeds_max:
    abs: 1.0e-09
    rel: 0.03
    why: 'across machines (see macro-micro.w2@12): W2 to the grains moved by up to 1.22 % (seeds_min), against a
      grain-to-grain noise floor of 0.92'
  macro-micro.w2_floor_max:
    abs: 1.0e-09
    rel: 0.03
    why: 'across machines (see macro-micro.w2@12): W2 to the grains moved by up to 1.22 % (seeds_min), against a
      grain-to-grain noise floor of 0.92'
  macro-micro.l1@12:
    abs: 1.0e-09
    rel: 0.04
    why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.31 %'
  macro-micro.l1_max:
    abs: 1.0e-09
    rel: 0.04
    why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.31 %'
  macro-micro.l1_mean@12:
    abs: 1.0e-09
    rel: 0.04
    why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.31 %'
  macro-micro.l1_mean_max:
    abs: 1.0e-09
    rel: 0.04
    why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.31 %'
  macro-micro.l1_seeds_min:
    abs: 1.0e-09
    rel: 0.04
    why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.31 %'
  macro-micro.l1_seeds_max:
    abs: 1.0e-09
    rel: 0.04
    why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.31 %'
  macro-micro.l1_floor_max:
    abs: 1.0e-09
    rel: 0.04
    why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.31 %'
  macro-micro.kinetic_energy_micro@12:
    abs: 1.0e-09
    rel: 0.01
    why: 'across machines (see macro-micro.w2@12): the grains'' energy moved by 0.20 %'
  macro-micro.kinetic_energy_macro@12:
    abs: 1.0e-09
    rel: 0.001
    why: 'across machines (see macro-micro.w2@12): the scheme''s energy moved by 3.1e-4'
  kinetic-energy.final:
    abs: 1.0e-09
    rel: 0.001
    why: 'across machines (see macro-micro.w2@12): the scheme''s energy moved by 3.1e-4, each sampling''s grains''
      by up to 1.9e-3 (their cases: 1e-2)'
  kinetic-energy.ratio:
    abs: 1.0e-09
    rel: 0.001
    why: 'across machines (see macro-micro.w2@12): the scheme''s energy moved by 3.1e-4, each sampling''s grains''
      by up to 1.9e-3 (their cases: 1e-2)'
case_tolerance:
  micro*:
    default:
      abs: 1.0e-09
      rel: 0.01
      why: 'across machines (see macro-micro.w2@12): each sampling''s kinetic energy moved by up to 0.19 %'
cases:
  macro:
    macro-micro.l1_max: 132.31198093173057
    macro-micro.w2_max: 1.0367542449057328
    macro-micro.l1@12: 132.31198093173057
    macro-micro.w2@12: 1.0367542449057328
    macro-micro.kinetic_energy_macro@12: 100.85359444647017
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 92.25
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.013051085242908766
    macro-micro.outputs: 101.0
    macro-micro.l1_floor_max: 116.50662840279819
    macro-micro.w2_floor_max: 0.9290856065132972
    macro-micro.l1_mean_max: 108.05453533520806
    macro-micro.w2_mean_max: 0.9511019910288777
    macro-micro.l1_mean@12: 108.05453533520806
    macro-micro.w2_mean@12: 0.9511019910288777
    macro-micro.l1_seeds_min: 119.4528809409862
    macro-micro.l1_seeds_max: 132.31198093173057
    macro-micro.w2_seeds_min: 0.9728641109790582
    macro-micro.w2_seeds_max: 1.0584066031457764
    macro-micro.seeds: 3.0
    conservation.mass_drift: 7.237528875152536e-15
    conservation.momentum_drift: 0.7255827117106912
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 100.85359444647017
    kinetic-energy.ratio: 0.1284107846779285
  recommended:
    macro-micro.l1_max: 139.51853592725476
    macro-micro.w2_max: 1.038681616963525
    macro-micro.l1@12: 139.51853592725476
    macro-micro.w2@12: 1.038681616963525
    macro-micro.kinetic_energy_macro@12: 94.10057420321797
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 112.5
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.010828022269602194
    macro-micro.outputs: 101.0
    macro-micro.l1_floor_max: 116.50662840279819
    macro-micro.w2_floor_max: 0.9290856065132972
    macro-micro.l1_mean_max: 121.22754690992397
    macro-micro.w2_mean_max: 0.9717312022805906
    macro-micro.l1_mean@12: 121.22754690992397
    macro-micro.w2_mean@12: 0.9717312022805906
    macro-micro.l1_seeds_min: 129.4289464585435
    macro-micro.l1_seeds_max: 139.51853592725476
    macro-micro.w2_seeds_min: 1.0183550385565217
    macro-micro.w2_seeds_max: 1.070272906745768
    macro-micro.seeds: 3.0
    conservation.mass_drift: 1.002119382713428e-14
    conservation.momentum_drift: 6.556768507212742e-12
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 94.10057420321797
    kinetic-energy.ratio: 0.11981257225782271
  micro:
    conservation.mass_drift: 1.531015723589955e-15
    conservation.momentum_drift: 2.216896938455804e-12
    kinetic-energy.initial: 785.3981633974423
    kinetic-energy.final: 98.12833619230928
    kinetic-energy.ratio: 0.1249408780991158
  micro-seed2:
    conservation.mass_drift: 2.087748713986303e-15
    conservation.momentum_drift: 2.3022209825346396e-12
    kinetic-energy.initial: 785.3981633974419
    kinetic-energy.final: 96.22093482318544
    kinetic-energy.ratio: 0.1225122992482654
  micro-seed3:
    conservation.mass_drift: 1.8093822187881292e-15
    conservation.momentum_drift: 2.1600555337177593e-12
    kinetic-energy.initial: 785.3981633974428
    kinetic-energy.final: 98.24583900245213
    kinetic-energy.ratio: 0.1250904873236071
