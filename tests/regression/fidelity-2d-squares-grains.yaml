# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/fidelity-2d-squares-grains.yaml -o DIR, and say in the commit what moved and why.
study: fidelity-2d-squares-grains
columns:
- macro-micro.l1_max
- macro-micro.w2_max
- macro-micro.l1@1
- macro-micro.w2@1
- macro-micro.kinetic_energy_macro@1
- macro-micro.kinetic_energy_micro@1
- macro-micro.saturated_area_macro@1
- macro-micro.saturated_area_micro@1
- macro-micro.com_velocity_gap_max
- macro-micro.outputs
- dust.max
- dust.walls
- kinetic-energy.initial
- kinetic-energy.final
- dust.max_speed
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; the QP back-ends, Step 3's dual Newton and the grains'
      contact solver stop at their tolerances, so a value may move by round-off with another BLAS or back-end release,
      which 1e-6 relative allows, while a change of any step moves these by 1e-3 or more; checked under -m slow
  macro-micro.outputs:
    abs: 0
    rel: 0
    why: 'a count (of problems, failures, steps or outputs): it must not change'
  macro-micro.saturated_area_macro@1:
    abs: 0.04
    rel: 0
    why: 'a count of 2 x 2 blocks of h = 0.1 (0.04 each) with density at least 0.9: an arbitrarily small change
      of one block''s density at the threshold flips it'
  macro-micro.saturated_area_micro@1:
    abs: 0.04
    rel: 0
    why: as saturated_area_macro
cases:
  macro/paper:
    macro-micro.l1_max: 1.1386994613240646
    macro-micro.w2_max: 0.39689110004376504
    macro-micro.l1@1: 1.1386994613240646
    macro-micro.w2@1: 0.39689110004376504
    macro-micro.kinetic_energy_macro@1: 0.4075642015909829
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.2800000000000002
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.4226839312578332
    macro-micro.outputs: 6.0
    dust.max: 0.042980814277691196
    dust.walls: 0.03744453093492417
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.4075642015909829
    dust.max_speed: 4.4361444242133485
  macro/averaged:
    macro-micro.l1_max: 1.266430522643081
    macro-micro.w2_max: 0.45458551054581153
    macro-micro.l1@1: 1.266430522643081
    macro-micro.w2@1: 0.45458551054581153
    macro-micro.kinetic_energy_macro@1: 0.5041801036362226
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.2800000000000002
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.4713421400379625
    macro-micro.outputs: 6.0
    dust.max: 0.02
    dust.walls: 0.0007788542568781809
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.5041801036362226
    dust.max_speed: 1.5006207454906324
  macro/subcell:
    macro-micro.l1_max: 1.109735268300988
    macro-micro.w2_max: 0.3273920691253529
    macro-micro.l1@1: 1.109735268300988
    macro-micro.w2@1: 0.3273920691253529
    macro-micro.kinetic_energy_macro@1: 0.2617123690423732
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.4400000000000004
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.672977600944867
    macro-micro.outputs: 6.0
    dust.max: 0.0
    dust.walls: 4.2354863283300404e-08
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.2617123690423732
    dust.max_speed: 1.0
  macro/4-neighbours:
    macro-micro.l1_max: 1.0948688405124272
    macro-micro.w2_max: 0.3956635656681926
    macro-micro.l1@1: 1.0948688405124272
    macro-micro.w2@1: 0.3956635656681926
    macro-micro.kinetic_energy_macro@1: 0.4216161974137085
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.2800000000000002
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.44927679740249926
    macro-micro.outputs: 6.0
    dust.max: 0.042212219266916304
    dust.walls: 0.03587513660789321
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.4216161974137085
    dust.max_speed: 4.0198109392205446
  macro/com-averaged:
    macro-micro.l1_max: 1.2664305226430774
    macro-micro.w2_max: 0.45458551054581076
    macro-micro.l1@1: 1.2664305226430774
    macro-micro.w2@1: 0.45458551054581076
    macro-micro.kinetic_energy_macro@1: 0.5041801036362268
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.2800000000000002
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.47134214003797026
    macro-micro.outputs: 6.0
    dust.max: 0.02
    dust.walls: 0.0007788542568779588
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.5041801036362268
    dust.max_speed: 1.5006207454906317
  macro/com-subcell:
    macro-micro.l1_max: 1.1097352683009418
    macro-micro.w2_max: 0.3273920691253397
    macro-micro.l1@1: 1.1097352683009418
    macro-micro.w2@1: 0.3273920691253397
    macro-micro.kinetic_energy_macro@1: 0.26171236904232603
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.4400000000000004
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.6729776009448717
    macro-micro.outputs: 6.0
    dust.max: 0.0
    dust.walls: 4.23548631722781e-08
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.26171236904232603
    dust.max_speed: 1.0
  macro/paper+ld:
    macro-micro.l1_max: 1.1902866467709923
    macro-micro.w2_max: 0.4076778687373264
    macro-micro.l1@1: 1.1902866467709923
    macro-micro.w2@1: 0.4076778687373264
    macro-micro.kinetic_energy_macro@1: 0.43556547610332735
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.12
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.41957146726651084
    macro-micro.outputs: 6.0
    dust.max: 0.0447189805240987
    dust.walls: 0.03675896602323059
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.43556547610332735
    dust.max_speed: 4.442159079489063
  macro/com-averaged+ld:
    macro-micro.l1_max: 1.3134567473797998
    macro-micro.w2_max: 0.4772350606697908
    macro-micro.l1@1: 1.3134567473797998
    macro-micro.w2@1: 0.4772350606697908
    macro-micro.kinetic_energy_macro@1: 0.5668535795216162
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.2800000000000002
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.4592951557444438
    macro-micro.outputs: 6.0
    dust.max: 0.038495905282274825
    dust.walls: 3.3306690738754696e-16
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.5668535795216162
    dust.max_speed: 1.6260839900456827
  macro/com-subcell+ld:
    macro-micro.l1_max: 1.185682444567309
    macro-micro.w2_max: 0.3424499126233918
    macro-micro.l1@1: 1.185682444567309
    macro-micro.w2@1: 0.3424499126233918
    macro-micro.kinetic_energy_macro@1: 0.2488005335937449
    macro-micro.kinetic_energy_micro@1: 0.06506345600334759
    macro-micro.saturated_area_macro@1: 1.4400000000000004
    macro-micro.saturated_area_micro@1: 1.3200000000000003
    macro-micro.com_velocity_gap_max: 0.6729796195824426
    macro-micro.outputs: 6.0
    dust.max: 0.0
    dust.walls: 2.220446049250313e-16
    kinetic-energy.initial: 1.0000000000000002
    kinetic-energy.final: 0.2488005335937449
    dust.max_speed: 1.0
  micro/paper:
    dust.max: 0.0
    dust.walls: 0.0
    kinetic-energy.initial: 0.9997065037147392
    kinetic-energy.final: 0.06236451910356996
    dust.max_speed: 1.0
