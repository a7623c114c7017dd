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
    macro-micro.l1_max: 129.6933066322567
    macro-micro.w2_max: 1.0210146954527957
    macro-micro.l1@12: 129.6933066322567
    macro-micro.w2@12: 1.0210146954527957
    macro-micro.kinetic_energy_macro@12: 100.83665101824441
    macro-micro.kinetic_energy_micro@12: 97.93931913621923
    macro-micro.saturated_area_macro@12: 92.25
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.013051085242908766
    macro-micro.outputs: 101.0
    macro-micro.l1_floor_max: 122.1219084985903
    macro-micro.w2_floor_max: 0.9454790954037259
    macro-micro.l1_mean_max: 109.81037508063231
    macro-micro.w2_mean_max: 0.9606413077235091
    macro-micro.l1_mean@12: 109.81037508063231
    macro-micro.w2_mean@12: 0.9606413077235091
    macro-micro.l1_seeds_min: 123.42567685389535
    macro-micro.l1_seeds_max: 129.6933066322567
    macro-micro.w2_seeds_min: 0.986002330396352
    macro-micro.w2_seeds_max: 1.0780018133769933
    macro-micro.seeds: 3.0
    conservation.mass_drift: 6.9591623799543625e-15
    conservation.momentum_drift: 0.7247132632480158
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 100.83665101824441
    kinetic-energy.ratio: 0.12838921163508807
  recommended:
    macro-micro.l1_max: 133.7905437745559
    macro-micro.w2_max: 1.0049735679423792
    macro-micro.l1@12: 133.7905437745559
    macro-micro.w2@12: 1.0049735679423792
    macro-micro.kinetic_energy_macro@12: 94.13000690275364
    macro-micro.kinetic_energy_micro@12: 97.93931913621923
    macro-micro.saturated_area_macro@12: 112.5
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.010828022269602083
    macro-micro.outputs: 101.0
    macro-micro.l1_floor_max: 122.1219084985903
    macro-micro.w2_floor_max: 0.9454790954037259
    macro-micro.l1_mean_max: 119.61665313222
    macro-micro.w2_mean_max: 0.9666388605948427
    macro-micro.l1_mean@12: 119.61665313222
    macro-micro.w2_mean@12: 0.9666388605948427
    macro-micro.l1_seeds_min: 130.1850751849713
    macro-micro.l1_seeds_max: 137.7669053960678
    macro-micro.w2_seeds_min: 1.0049735679423792
    macro-micro.w2_seeds_max: 1.0854244494837961
    macro-micro.seeds: 3.0
    conservation.mass_drift: 9.60364408433702e-15
    conservation.momentum_drift: 7.145264793567194e-12
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 94.13000690275364
    kinetic-energy.ratio: 0.11985004713477983
  micro:
    conservation.mass_drift: 1.531015723589955e-15
    conservation.momentum_drift: 2.2453338629398253e-12
    kinetic-energy.initial: 785.3981633974423
    kinetic-energy.final: 97.3676202156806
    kinetic-energy.ratio: 0.12397230443536034
  micro-seed2:
    conservation.mass_drift: 2.087748713986303e-15
    conservation.momentum_drift: 2.302314056829259e-12
    kinetic-energy.initial: 785.3981633974419
    kinetic-energy.final: 96.77409933678423
    kinetic-energy.ratio: 0.12321661018172357
  micro-seed3:
    conservation.mass_drift: 1.8093822187881292e-15
    conservation.momentum_drift: 2.1600504648022235e-12
    kinetic-energy.initial: 785.3981633974428
    kinetic-energy.final: 97.67444496105801
    kinetic-energy.ratio: 0.12436296583447809
