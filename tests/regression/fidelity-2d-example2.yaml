# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/fidelity-2d-example2.yaml -o DIR, and say in the commit what moved and why.
study: fidelity-2d-example2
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
- conservation.mass_drift
- conservation.momentum_drift
- dust.max
- dust.walls
- dust.first_t
- striping.max
- kinetic-energy.initial
- kinetic-energy.final
- symmetry.density
- symmetry.momentum
- dust.max_speed
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; the QP and LP back-ends, Step 3's dual Newton, POT's emd
      and the grains' contact solver stop at their tolerances, so a value may move by round-off with another release,
      which 1e-6 relative allows, while a change of any step moves these by 1e-3 or more; checked under -m slow
      (13 min with one job)
  macro-micro.outputs:
    abs: 0
    rel: 0
    why: 'a count (of outputs): it must not change'
  dust.first_t:
    abs: 1.0e-09
    rel: 0
    why: 'an output time (or -1: none), exact'
  macro-micro.saturated_area_macro@1.02:
    abs: 9.0
    rel: 0
    why: 'a count of 5 x 5 blocks (9 each at h = 0.6, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
      small change of one block''s density at the threshold flips it; one block of the coarser grid (four of the
      finer) for every case, as a tolerance is per column'
  macro-micro.saturated_area_micro@1.02:
    abs: 9.0
    rel: 0
    why: 'a count of 5 x 5 blocks (9 each at h = 0.6, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
      small change of one block''s density at the threshold flips it; one block of the coarser grid (four of the
      finer) for every case, as a tolerance is per column'
  conservation.momentum_drift:
    abs: 1.0e-09
    rel: 1.0e-06
    why: round-off where nothing leaves; the dust's momentum through the walls otherwise (Example 2's dust reaches
      them from t = 0.87), to 1e-6 relative
  symmetry.density:
    abs: 1.0e-09
    rel: 1.0e-06
    why: round-off for the symmetric combinations; neighbour-lp's and exact-ot's vertex solutions break the symmetry
      by O(1), deterministically
  symmetry.momentum:
    abs: 1.0e-09
    rel: 1.0e-06
    why: as symmetry.density
  macro-micro.w2@1.02:
    abs: 1.0e-09
    rel: 0.02
    why: 'measured between two machines (an AMD EPYC, an Intel Xeon; the same commit): the grains'' contact solver
      stops at its tolerance after a number of iterations that round-off decides, and in the jam two answers within
      the tolerance part; W2 to the grains moved by up to 0.51 %'
  macro-micro.w2_max:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): W2 to the grains moved by up to 0.51 %'
  macro-micro.l1@1.02:
    abs: 1.0e-09
    rel: 0.1
    why: 'across machines (see macro-micro.w2@1.02): L1 to the grains moved by up to 3.9 % (lp-averaged; the paper''s
      scheme 0.1 %, subcell 3.0 %), against a grain-to-grain noise floor of 28-116'
  macro-micro.l1_max:
    abs: 1.0e-09
    rel: 0.1
    why: 'across machines (see macro-micro.w2@1.02): as macro-micro.l1@1.02'
  macro-micro.kinetic_energy_micro@1.02:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@1.02): the grains'' energy moved by 0.60 %'
  macro-micro.com_velocity_gap_max:
    abs: 0.3
    rel: 0
    why: 'across machines (see macro-micro.w2@1.02): the largest gap between the clouds'' velocities moved by up
      to 0.108 (neighbour-lp; the paper''s scheme 0.067)'
case_tolerance:
  '*/micro/*':
    default:
      abs: 1.0e-09
      rel: 0.05
      why: 'across machines (see macro-micro.w2@1.02): the grains'' columns moved by up to 1.7 % (dust.max_speed;
        symmetry.momentum 1.2 %, kinetic energy 0.58 %)'
    dust.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
cases:
  h0.6/macro/paper:
    macro-micro.l1_max: 57.39933950440277
    macro-micro.w2_max: 1.381324810335533
    macro-micro.l1@1.02: 57.39933950440277
    macro-micro.w2@1.02: 1.381324810335533
    macro-micro.kinetic_energy_macro@1.02: 7764.122311529444
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 252.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.40677979038970546
    macro-micro.outputs: 35.0
    conservation.mass_drift: 2.4158453015843404e-15
    conservation.momentum_drift: 1.4735327171592196e-12
    dust.max: 0.0
    dust.walls: 2.4424906541753444e-15
    dust.first_t: -1.0
    striping.max: 0.002616852145957946
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 7764.122311529444
    symmetry.density: 7.016609515630989e-13
    symmetry.momentum: 6.199485369506874e-12
    dust.max_speed: 1.0388118915405364
  h0.6/macro/averaged:
    macro-micro.l1_max: 57.412456395501984
    macro-micro.w2_max: 1.389760077582775
    macro-micro.l1@1.02: 57.412456395501984
    macro-micro.w2@1.02: 1.389760077582775
    macro-micro.kinetic_energy_macro@1.02: 7834.977320201509
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 261.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.344576645695458
    macro-micro.outputs: 35.0
    conservation.mass_drift: 2.4158453015843404e-15
    conservation.momentum_drift: 1.3097176975181509e-12
    dust.max: 0.0
    dust.walls: 2.4424906541753444e-15
    dust.first_t: -1.0
    striping.max: 0.0006729984622239159
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 7834.977320201509
    symmetry.density: 5.873079800267078e-14
    symmetry.momentum: 7.441269822550112e-13
    dust.max_speed: 1.0016463390929697
  h0.6/macro/subcell:
    macro-micro.l1_max: 49.496313485143546
    macro-micro.w2_max: 1.054192332009636
    macro-micro.l1@1.02: 49.496313485143546
    macro-micro.w2@1.02: 1.054192332009636
    macro-micro.kinetic_energy_macro@1.02: 7584.893293635958
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 2.145003663282291
    macro-micro.outputs: 35.0
    conservation.mass_drift: 2.8421709430404005e-15
    conservation.momentum_drift: 1.0313670574434392e-11
    dust.max: 0.0
    dust.walls: 2.6645352591003757e-15
    dust.first_t: -1.0
    striping.max: 1.549402066109436e-15
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 7584.893293635958
    symmetry.density: 7.72715225139109e-14
    symmetry.momentum: 4.802824804528427e-13
    dust.max_speed: 1.0000000000000013
  h0.6/macro/4-neighbours:
    macro-micro.l1_max: 57.89297646053169
    macro-micro.w2_max: 1.364803206334727
    macro-micro.l1@1.02: 57.89297646053169
    macro-micro.w2@1.02: 1.364803206334727
    macro-micro.kinetic_energy_macro@1.02: 8168.999298663344
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 252.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.3715740353661885
    macro-micro.outputs: 35.0
    conservation.mass_drift: 1.9895196601282803e-15
    conservation.momentum_drift: 1.1433343671829712e-11
    dust.max: 0.0
    dust.walls: 1.9984014443252818e-15
    dust.first_t: -1.0
    striping.max: 0.0252080446438623
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 8168.999298663344
    symmetry.density: 1.952948913697128e-11
    symmetry.momentum: 1.7824941522803783e-10
    dust.max_speed: 1.3525886625616446
  h0.6/macro/com:
    macro-micro.l1_max: 57.39933950440428
    macro-micro.w2_max: 1.3813248103354963
    macro-micro.l1@1.02: 57.39933950440428
    macro-micro.w2@1.02: 1.3813248103354963
    macro-micro.kinetic_energy_macro@1.02: 7764.122311528694
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 252.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.40677979038899137
    macro-micro.outputs: 35.0
    conservation.mass_drift: 2.4158453015843404e-15
    conservation.momentum_drift: 3.314865420027731e-13
    dust.max: 2.5173007739280726e-20
    dust.walls: 2.4424906541753444e-15
    dust.first_t: -1.0
    striping.max: 0.0026168521459577986
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 7764.122311528694
    symmetry.density: 7.65831842386433e-13
    symmetry.momentum: 1.4609757847949822e-11
    dust.max_speed: 5.353950222817529
  h0.6/macro/com-averaged:
    macro-micro.l1_max: 57.41245639550149
    macro-micro.w2_max: 1.389760077582757
    macro-micro.l1@1.02: 57.41245639550149
    macro-micro.w2@1.02: 1.389760077582757
    macro-micro.kinetic_energy_macro@1.02: 7834.977320201443
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 261.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.34457664569602553
    macro-micro.outputs: 35.0
    conservation.mass_drift: 2.4158453015843404e-15
    conservation.momentum_drift: 1.1654975575809938e-11
    dust.max: 0.0
    dust.walls: 2.4424906541753444e-15
    dust.first_t: -1.0
    striping.max: 0.0006729984622316159
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 7834.977320201443
    symmetry.density: 6.182832024137497e-13
    symmetry.momentum: 5.255407220516872e-11
    dust.max_speed: 1.0016463390929604
  h0.6/macro/com-subcell:
    macro-micro.l1_max: 49.49631348514474
    macro-micro.w2_max: 1.054192332009653
    macro-micro.l1@1.02: 49.49631348514474
    macro-micro.w2@1.02: 1.054192332009653
    macro-micro.kinetic_energy_macro@1.02: 7584.8932936357405
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 2.1450036632822784
    macro-micro.outputs: 35.0
    conservation.mass_drift: 2.7000623958883803e-15
    conservation.momentum_drift: 2.2921287976648747e-12
    dust.max: 0.0
    dust.walls: 2.4424906541753444e-15
    dust.first_t: -1.0
    striping.max: 5.328302027683017e-16
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 7584.8932936357405
    symmetry.density: 4.1611158962950867e-13
    symmetry.momentum: 3.575806317712704e-12
    dust.max_speed: 1.0000000000000013
  h0.6/macro/com-averaged+ld:
    macro-micro.l1_max: 29.58978825396148
    macro-micro.w2_max: 1.1953329769813996
    macro-micro.l1@1.02: 29.58978825396148
    macro-micro.w2@1.02: 1.1953329769813996
    macro-micro.kinetic_energy_macro@1.02: 7610.195139978718
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.2836925149397205
    macro-micro.outputs: 35.0
    conservation.mass_drift: 8.526512829121201e-16
    conservation.momentum_drift: 8.215787173369548e-13
    dust.max: 0.0
    dust.walls: 8.881784197001252e-16
    dust.first_t: -1.0
    striping.max: 0.00048087488690489187
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 7610.195139978718
    symmetry.density: 1.872058064122939e-12
    symmetry.momentum: 3.047384566912115e-11
    dust.max_speed: 1.056886108486135
  h0.6/macro/com-subcell+ld:
    macro-micro.l1_max: 24.66369956724992
    macro-micro.w2_max: 0.8572576351747827
    macro-micro.l1@1.02: 24.66369956724992
    macro-micro.w2@1.02: 0.8572576351747827
    macro-micro.kinetic_energy_macro@1.02: 7231.232078891208
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 1.9873686276331521
    macro-micro.outputs: 35.0
    conservation.mass_drift: 4.2632564145606005e-16
    conservation.momentum_drift: 3.1107905558633844e-12
    dust.max: 0.0
    dust.walls: 4.440892098500626e-16
    dust.first_t: -1.0
    striping.max: 4.7773595517053284e-12
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 7231.232078891208
    symmetry.density: 1.2182477249211843e-12
    symmetry.momentum: 6.607159264149232e-12
    dust.max_speed: 1.0000000000000004
  h0.6/macro/neighbour-lp:
    macro-micro.l1_max: 67.39354600371381
    macro-micro.w2_max: 1.4389160413447637
    macro-micro.l1@1.02: 67.39354600371381
    macro-micro.w2@1.02: 1.4389160413447637
    macro-micro.kinetic_energy_macro@1.02: 10125.22687405385
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 225.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.34473489794721335
    macro-micro.outputs: 35.0
    conservation.mass_drift: 8.242295734817162e-15
    conservation.momentum_drift: 93.35892076687799
    dust.max: 0.010820835872298802
    dust.walls: 8.215650382226158e-15
    dust.first_t: 0.21
    striping.max: 0.025762718204937703
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 10125.22687405385
    symmetry.density: 0.9284895060893362
    symmetry.momentum: 16.14147262850623
    dust.max_speed: 4.105983970030597
  h0.6/macro/lp-averaged:
    macro-micro.l1_max: 75.56519943888648
    macro-micro.w2_max: 1.7350489802258429
    macro-micro.l1@1.02: 75.56519943888648
    macro-micro.w2@1.02: 1.7350489802258429
    macro-micro.kinetic_energy_macro@1.02: 5162.596489945211
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 261.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 1.8223745966326774
    macro-micro.outputs: 35.0
    conservation.mass_drift: 8.5265128291212e-15
    conservation.momentum_drift: 327.69677413714277
    dust.max: 0.0
    dust.walls: 8.548717289613705e-15
    dust.first_t: -1.0
    striping.max: 0.01961138329185448
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 5162.596489945211
    symmetry.density: 0.9999599787701137
    symmetry.momentum: 15.791994914992761
    dust.max_speed: 1.1146380787062928
  h0.6/macro/exact-ot:
    macro-micro.l1_max: 69.55155961307739
    macro-micro.w2_max: 1.535982060764563
    macro-micro.l1@1.02: 69.55155961307739
    macro-micro.w2@1.02: 1.535982060764563
    macro-micro.kinetic_energy_macro@1.02: 10953.913409516039
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 216.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.9784086617057954
    macro-micro.outputs: 35.0
    conservation.mass_drift: 5.078964559274368e-05
    conservation.momentum_drift: 144.60374378929632
    dust.max: 0.027239166683379844
    dust.walls: 5.078964559279697e-05
    dust.first_t: 0.18
    striping.max: 0.032301901235509446
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 10953.913409516039
    symmetry.density: 0.9993633095224472
    symmetry.momentum: 21.713377791785543
    dust.max_speed: 4.01585180919756
  h0.6/macro/exact-ot-averaged:
    macro-micro.l1_max: 64.84249445680554
    macro-micro.w2_max: 1.7536460940046272
    macro-micro.l1@1.02: 64.84249445680554
    macro-micro.w2@1.02: 1.7536460940046272
    macro-micro.kinetic_energy_macro@1.02: 4435.711817261929
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 270.0
    macro-micro.saturated_area_micro@1.02: 279.0
    macro-micro.com_velocity_gap_max: 0.9667946783190176
    macro-micro.outputs: 35.0
    conservation.mass_drift: 1.1084466677857562e-14
    conservation.momentum_drift: 60.37415594882591
    dust.max: 0.0
    dust.walls: 1.1102230246251565e-14
    dust.first_t: -1.0
    striping.max: 0.016935210705325103
    kinetic-energy.initial: 20000.0
    kinetic-energy.final: 4435.711817261929
    symmetry.density: 0.9907920210169174
    symmetry.momentum: 16.351185248964818
    dust.max_speed: 1.138693494148073
  h0.6/micro/paper:
    conservation.mass_drift: 9.948135953873443e-16
    conservation.momentum_drift: 1.311771507827241e-12
    dust.max: 0.0
    dust.walls: 4.440892098500626e-16
    dust.first_t: -1.0
    striping.max: 0.12572281925443368
    kinetic-energy.initial: 19998.919087486276
    kinetic-energy.final: 5546.676384883053
    symmetry.density: 0.819230555767478
    symmetry.momentum: 5.711025927727108
    dust.max_speed: 1.0046754717728101
  h0.3/macro/paper:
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
    conservation.mass_drift: 7.543183042599817e-06
    conservation.momentum_drift: 1.3936412418655028e-12
    dust.max: 1.6756375955214677e-05
    dust.walls: 7.5431830426353486e-06
    dust.first_t: 0.09
    striping.max: 0.010422782897949236
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 8052.3977440826175
    symmetry.density: 6.685763054292693e-13
    symmetry.momentum: 1.674660410344586e-11
    dust.max_speed: 5.656854249492381
  h0.3/macro/averaged:
    macro-micro.l1_max: 45.63608842224457
    macro-micro.w2_max: 0.9655505051602897
    macro-micro.l1@1.02: 45.63608842224457
    macro-micro.w2@1.02: 0.9655505051602897
    macro-micro.kinetic_energy_macro@1.02: 7861.615290005304
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 0.3946723255556406
    macro-micro.outputs: 35.0
    conservation.mass_drift: 3.552713678800499e-15
    conservation.momentum_drift: 1.310032033427597e-12
    dust.max: 0.0
    dust.walls: 3.552713678800501e-15
    dust.first_t: -1.0
    striping.max: 0.010422782897949236
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 7861.615290005304
    symmetry.density: 1.4921397450962104e-13
    symmetry.momentum: 2.787103881018993e-12
    dust.max_speed: 1.122725895538525
  h0.3/macro/subcell:
    macro-micro.l1_max: 39.83243388750026
    macro-micro.w2_max: 0.661798517905645
    macro-micro.l1@1.02: 39.246024291891445
    macro-micro.w2@1.02: 0.661798517905645
    macro-micro.kinetic_energy_macro@1.02: 6968.338656965171
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 299.25
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 1.594133255884775
    macro-micro.outputs: 35.0
    conservation.mass_drift: 5.400124791776758e-15
    conservation.momentum_drift: 3.929052291693644e-12
    dust.max: 0.0
    dust.walls: 5.440092820663267e-15
    dust.first_t: -1.0
    striping.max: 0.010422782897949236
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 6968.338656965171
    symmetry.density: 1.965094753586527e-14
    symmetry.momentum: 1.199040866595169e-13
    dust.max_speed: 1.0000000000000018
  h0.3/macro/4-neighbours:
    macro-micro.l1_max: 47.72653493907485
    macro-micro.w2_max: 1.0258514837531172
    macro-micro.l1@1.02: 47.72653493907485
    macro-micro.w2@1.02: 1.0258514837531172
    macro-micro.kinetic_energy_macro@1.02: 8268.355904942397
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 0.4389890281469415
    macro-micro.outputs: 35.0
    conservation.mass_drift: 9.67292409029596e-06
    conservation.momentum_drift: 1.0363616863148659e-11
    dust.max: 4.714053432705577e-05
    dust.walls: 9.672924090264878e-06
    dust.first_t: 0.09
    striping.max: 0.012872983376693658
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 8268.355904942397
    symmetry.density: 6.480238567974084e-11
    symmetry.momentum: 4.2450043480357635e-10
    dust.max_speed: 4.0
  h0.3/macro/com:
    macro-micro.l1_max: 46.767395808465565
    macro-micro.w2_max: 1.010494430267031
    macro-micro.l1@1.02: 46.767395808465565
    macro-micro.w2@1.02: 1.010494430267031
    macro-micro.kinetic_energy_macro@1.02: 8052.397744083339
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 0.4197846307928397
    macro-micro.outputs: 35.0
    conservation.mass_drift: 7.543183042599817e-06
    conservation.momentum_drift: 1.309832232911934e-12
    dust.max: 1.6756375955230452e-05
    dust.walls: 7.5431830426353486e-06
    dust.first_t: 0.09
    striping.max: 0.010422782897949236
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 8052.397744083339
    symmetry.density: 1.2267742377503055e-11
    symmetry.momentum: 2.474003224506305e-10
    dust.max_speed: 5.65685424949238
  h0.3/macro/com-averaged:
    macro-micro.l1_max: 45.63608842225181
    macro-micro.w2_max: 0.9655505051603092
    macro-micro.l1@1.02: 45.63608842225181
    macro-micro.w2@1.02: 0.9655505051603092
    macro-micro.kinetic_energy_macro@1.02: 7861.615290005688
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 279.0
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 0.39467232555556153
    macro-micro.outputs: 35.0
    conservation.mass_drift: 3.694822225952519e-15
    conservation.momentum_drift: 1.4737011264162933e-12
    dust.max: 0.0
    dust.walls: 3.6637359812630166e-15
    dust.first_t: -1.0
    striping.max: 0.010422782897949236
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 7861.615290005688
    symmetry.density: 1.1586287484988134e-12
    symmetry.momentum: 2.1512569503556733e-11
    dust.max_speed: 1.1227258955385255
  h0.3/macro/com-subcell:
    macro-micro.l1_max: 39.83243388750018
    macro-micro.w2_max: 0.6617985179056545
    macro-micro.l1@1.02: 39.24602429189321
    macro-micro.w2@1.02: 0.6617985179056545
    macro-micro.kinetic_energy_macro@1.02: 6968.3386569648665
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 299.25
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 1.594133255884775
    macro-micro.outputs: 35.0
    conservation.mass_drift: 5.400124791776758e-15
    conservation.momentum_drift: 6.876139767200726e-12
    dust.max: 0.0
    dust.walls: 5.440092820663267e-15
    dust.first_t: -1.0
    striping.max: 0.010422782897949236
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 6968.3386569648665
    symmetry.density: 1.549316230864406e-12
    symmetry.momentum: 6.744826919202751e-12
    dust.max_speed: 1.0000000000000018
  h0.3/macro/com-averaged+ld:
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
    conservation.mass_drift: 9.947598300641398e-16
    conservation.momentum_drift: 1.6373782077114302e-12
    dust.max: 0.0
    dust.walls: 8.881784197001252e-16
    dust.first_t: -1.0
    striping.max: 0.006250000000000033
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 7671.682408287208
    symmetry.density: 3.809730309001225e-12
    symmetry.momentum: 4.131623376757432e-10
    dust.max_speed: 1.130296172240622
  h0.3/macro/com-subcell+ld:
    macro-micro.l1_max: 26.542903997031463
    macro-micro.w2_max: 0.589905395227546
    macro-micro.l1@1.02: 26.542903997031463
    macro-micro.w2@1.02: 0.589905395227546
    macro-micro.kinetic_energy_macro@1.02: 6746.177929977488
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 301.5
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 1.4911912210430138
    macro-micro.outputs: 35.0
    conservation.mass_drift: 1.7053025658242394e-15
    conservation.momentum_drift: 1.22791862264264e-11
    dust.max: 0.0
    dust.walls: 1.3322676295501878e-15
    dust.first_t: -1.0
    striping.max: 0.006250000000000033
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 6746.177929977488
    symmetry.density: 3.079758670310184e-13
    symmetry.momentum: 2.4584778657299466e-12
    dust.max_speed: 1.0000000000000004
  h0.3/macro/neighbour-lp:
    macro-micro.l1_max: 166.2177199951278
    macro-micro.w2_max: 2.3328117866741445
    macro-micro.l1@1.02: 166.2177199951278
    macro-micro.w2@1.02: 2.3328117866741445
    macro-micro.kinetic_energy_macro@1.02: 23061.82832713083
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 191.25
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 1.7945722738984897
    macro-micro.outputs: 35.0
    conservation.mass_drift: 0.00021076993953542442
    conservation.momentum_drift: 264.8487095714374
    dust.max: 0.08647846297019403
    dust.walls: 0.00021076993953539347
    dust.first_t: 0.09
    striping.max: 0.03577264050623968
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 23061.82832713083
    symmetry.density: 1.0
    symmetry.momentum: 48.22960793337914
    dust.max_speed: 5.08292620478682
  h0.3/macro/lp-averaged:
    macro-micro.l1_max: 82.91772050334895
    macro-micro.w2_max: 1.1915170650638764
    macro-micro.l1@1.02: 82.91772050334895
    macro-micro.w2@1.02: 1.1915170650638764
    macro-micro.kinetic_energy_macro@1.02: 4119.977371709116
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 294.75
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 1.7550313104323094
    macro-micro.outputs: 35.0
    conservation.mass_drift: 9.379164112033317e-15
    conservation.momentum_drift: 220.9503291573619
    dust.max: 0.0
    dust.walls: 9.325873406851315e-15
    dust.first_t: -1.0
    striping.max: 0.018470769547206112
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 4119.977371709116
    symmetry.density: 0.9999999951230923
    symmetry.momentum: 17.40888205672294
    dust.max_speed: 1.275267555846103
  h0.3/macro/exact-ot:
    macro-micro.l1_max: 385.0876314644063
    macro-micro.w2_max: 4.068323668044654
    macro-micro.l1@1.02: 385.0876314644063
    macro-micro.w2@1.02: 4.068323668044654
    macro-micro.kinetic_energy_macro@1.02: 31616.88568189865
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 94.5
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 5.121214633099802
    macro-micro.outputs: 35.0
    conservation.mass_drift: 0.0003643439209496078
    conservation.momentum_drift: 665.6229977986478
    dust.max: 0.18296467147273635
    dust.walls: 0.0003643439209496391
    dust.first_t: 0.09
    striping.max: 0.049708460397042846
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 31616.88568189865
    symmetry.density: 1.0000000000000002
    symmetry.momentum: 54.88980877748838
    dust.max_speed: 5.544627909117661
  h0.3/macro/exact-ot-averaged:
    macro-micro.l1_max: 77.0978347565523
    macro-micro.w2_max: 1.301332036661074
    macro-micro.l1@1.02: 77.0978347565523
    macro-micro.w2@1.02: 1.301332036661074
    macro-micro.kinetic_energy_macro@1.02: 3399.0087208178084
    macro-micro.kinetic_energy_micro@1.02: 5672.120250451061
    macro-micro.saturated_area_macro@1.02: 306.0
    macro-micro.saturated_area_micro@1.02: 285.75
    macro-micro.com_velocity_gap_max: 1.556990860452062
    macro-micro.outputs: 35.0
    conservation.mass_drift: 1.1510792319313616e-14
    conservation.momentum_drift: 79.53080321079665
    dust.max: 0.0
    dust.walls: 1.1546319456101628e-14
    dust.first_t: -1.0
    striping.max: 0.019928916444911793
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 3399.0087208178084
    symmetry.density: 0.9999947047165595
    symmetry.momentum: 19.274104829106875
    dust.max_speed: 1.3810614627716915
  h0.3/micro/paper:
    conservation.mass_drift: 1.421162279124775e-15
    conservation.momentum_drift: 1.6386564609274715e-12
    dust.max: 0.0
    dust.walls: 1.4432899320127035e-15
    dust.first_t: -1.0
    striping.max: 0.25895196962259115
    kinetic-energy.initial: 19998.919087486305
    kinetic-energy.final: 5601.146587770832
    symmetry.density: 1.043067917869529
    symmetry.momentum: 11.518219464374535
    dust.max_speed: 1.0658893639770497
