# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/convergence-2d.yaml -o DIR, and say in the commit what moved and why.
study: convergence-2d
columns:
- refinement.l1@0.48
- refinement.w2@0.48
- refinement.l1@0.96
- refinement.w2@0.96
- grains.l1@0.96
- grains.w2@0.96
- grains.w2_max
- saturated-area.area@0.96
- saturated-area.max
- cloud-velocities.ux_left@0.96
- cloud-velocities.ux_right@0.96
- kinetic-energy.final
- conservation.mass_drift
- conservation.momentum_drift
- symmetry.density
- symmetry.momentum
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: 'bitwise the same from run to run on one machine; Step 3''s dual Newton stops at 1e-12 and the grains''
      contacts at their tolerance, so a value may move by round-off with another BLAS or back-end release, which
      1e-6 relative allows, while a change of any step moves the distances between resolutions and to the grains
      by 1e-3 or more; checked under -m slow (hours: the h = 0.075 cases take 20 to 60 min each with one job).'
  saturated-area.area@0.96:
    abs: 1.44
    rel: 0
    why: 'a count of cells (h^2 each) with density >= 0.999: an arbitrarily small change of one cell''s density
      at the threshold flips it (1.44: one cell of h = 1.2)'
  saturated-area.max:
    abs: 1.44
    rel: 0
    why: 'a count of cells (h^2 each) with density >= 0.999: an arbitrarily small change of one cell''s density
      at the threshold flips it (1.44: one cell of h = 1.2)'
  conservation.momentum_drift:
    abs: 1.0e-09
    rel: 9.0
    why: 'round-off amplified by the flow: at h = 0.15 and 0.075 the mirror symmetry and, with the paper''s scheme,
      the total momentum (zero by symmetry) grow from 1e-13 tenfold every 0.1 to 0.2 time units, so their size depends
      on the round-off that seeds them (another BLAS, CPU or summation order); the baseline holds their order of
      magnitude, at most ten times the stored value'
  conservation.mass_drift:
    abs: 1.0e-12
    rel: 1.0e-06
    why: round-off where nothing leaves the domain (the squares, before t = 0.96); Example 2's dust reaches the
      walls from t = 0.87 and its loss is the value, to 1e-6 relative as the default
  symmetry.density:
    abs: 1.0e-09
    rel: 9.0
    why: 'round-off amplified by the flow: at h = 0.15 and 0.075 the mirror symmetry and, with the paper''s scheme,
      the total momentum (zero by symmetry) grow from 1e-13 tenfold every 0.1 to 0.2 time units, so their size depends
      on the round-off that seeds them (another BLAS, CPU or summation order); the baseline holds their order of
      magnitude, at most ten times the stored value'
  symmetry.momentum:
    abs: 1.0e-09
    rel: 9.0
    why: 'round-off amplified by the flow: at h = 0.15 and 0.075 the mirror symmetry and, with the paper''s scheme,
      the total momentum (zero by symmetry) grow from 1e-13 tenfold every 0.1 to 0.2 time units, so their size depends
      on the round-off that seeds them (another BLAS, CPU or summation order); the baseline holds their order of
      magnitude, at most ten times the stored value'
  kinetic-energy.final:
    abs: 1.0e-09
    rel: 0.0001
    why: 'at t = 1.44, when the h = 0.075 runs are 8e-3 asymmetric in density (amplified round-off, see symmetry.density):
      the kinetic energy sums that noise over the cells, which 1e-4 relative covers'
cases:
  example2/1.2/paper/macro:
    refinement.l1@0.48: 19.241052183900088
    refinement.w2@0.48: 0.5281150118513339
    refinement.l1@0.96: 32.261391150257104
    refinement.w2@0.96: 0.8284225280211643
    grains.l1@0.96: 60.66432451509693
    grains.w2@0.96: 1.315625826563127
    grains.w2_max: 1.315625826563127
    saturated-area.area@0.96: 234.72
    saturated-area.max: 266.4
    cloud-velocities.ux_left@0.96: 3.6277457436108524
    cloud-velocities.ux_right@0.96: -3.6277457436108445
    kinetic-energy.final: 6557.856244468357
    conservation.mass_drift: 0.0001269141292929987
    conservation.momentum_drift: 4.937844851525501e-13
    symmetry.density: 1.4210854715202004e-14
    symmetry.momentum: 1.3500311979441904e-13
  example2/1.2/recommended/macro:
    refinement.l1@0.48: 7.589191499497626
    refinement.w2@0.48: 0.29193257823962565
    refinement.l1@0.96: 20.672267310955988
    refinement.w2@0.96: 0.5033835056766374
    grains.l1@0.96: 35.07019237896552
    grains.w2@0.96: 1.0712119959522677
    grains.w2_max: 1.0712119959522677
    saturated-area.area@0.96: 275.03999999999996
    saturated-area.max: 332.64
    cloud-velocities.ux_left@0.96: 3.5295777610882864
    cloud-velocities.ux_right@0.96: -3.5295777610882557
    kinetic-energy.final: 5853.660467950788
    conservation.mass_drift: 8.526512829121201e-16
    conservation.momentum_drift: 1.9654675544494117e-12
    symmetry.density: 2.4918400676199326e-12
    symmetry.momentum: 8.482103908136196e-12
  example2/0.6/paper/macro:
    refinement.l1@0.48: 6.460244185900279
    refinement.w2@0.48: 0.29392725205004555
    refinement.l1@0.96: 13.926836776679062
    refinement.w2@0.96: 0.4729930921568265
    grains.l1@0.96: 41.90724676670993
    grains.w2@0.96: 1.1153845596227958
    grains.w2_max: 1.1153845596227958
    saturated-area.area@0.96: 269.28
    saturated-area.max: 321.12
    cloud-velocities.ux_left@0.96: 3.581908366141637
    cloud-velocities.ux_right@0.96: -3.58190836614161
    kinetic-energy.final: 6363.917798404244
    conservation.mass_drift: 5.11590769747272e-15
    conservation.momentum_drift: 1.4735327171592196e-12
    symmetry.density: 5.979661210631093e-13
    symmetry.momentum: 4.983569112937403e-12
  example2/0.6/recommended/macro:
    refinement.l1@0.48: 3.911707943743772
    refinement.w2@0.48: 0.1860173397970678
    refinement.l1@0.96: 10.667757043782817
    refinement.w2@0.96: 0.3933089378904993
    grains.l1@0.96: 27.92876651064423
    grains.w2@0.96: 0.9750530611434856
    grains.w2_max: 0.9750530611434856
    saturated-area.area@0.96: 286.56
    saturated-area.max: 351.36
    cloud-velocities.ux_left@0.96: 3.300096883522466
    cloud-velocities.ux_right@0.96: -3.300096883522471
    kinetic-energy.final: 5900.4546519329315
    conservation.mass_drift: 1.4210854715202003e-15
    conservation.momentum_drift: 8.215787173369548e-13
    symmetry.density: 4.330813485609042e-12
    symmetry.momentum: 1.6671330982376276e-10
  example2/0.3/paper/macro:
    refinement.l1@0.48: 2.7505079005966655
    refinement.w2@0.48: 0.20194710632909643
    refinement.l1@0.96: 6.686407060589836
    refinement.w2@0.96: 0.3268454085334783
    grains.l1@0.96: 33.57100304434803
    grains.w2@0.96: 1.073382600996002
    grains.w2_max: 1.073382600996002
    saturated-area.area@0.96: 282.87
    saturated-area.max: 353.96999999999997
    cloud-velocities.ux_left@0.96: 3.665503172206096
    cloud-velocities.ux_right@0.96: -3.665503172206188
    kinetic-energy.final: 6593.142509391696
    conservation.mass_drift: 7.543183081253342e-06
    conservation.momentum_drift: 1.3936412418655028e-12
    symmetry.density: 2.8222979508996104e-12
    symmetry.momentum: 2.9742430740498094e-11
  example2/0.3/paper/grains-example2:
    refinement.l1@0.48: 16.58503963200647
    refinement.w2@0.48: 0.5404486272983354
    refinement.l1@0.96: 30.570530462403923
    refinement.w2@0.96: 1.0506921485234446
    grains.l1@0.96: 0.0
    grains.w2@0.96: 3.4384329747650056e-08
    grains.w2_max: 3.4384329747650056e-08
    saturated-area.area@0.96: 192.69
    saturated-area.max: 232.38
    cloud-velocities.ux_left@0.96: 3.344952230186893
    cloud-velocities.ux_right@0.96: -3.3158004301927595
    kinetic-energy.final: 3028.044908773788
    conservation.mass_drift: 2.1317434186871627e-15
    conservation.momentum_drift: 1.6389484218222335e-12
    symmetry.density: 1.0659006953983299
    symmetry.momentum: 8.367895255079013
  example2/0.3/recommended/macro:
    refinement.l1@0.48: 0.7521479161068141
    refinement.w2@0.48: 0.11407724683878398
    refinement.l1@0.96: 2.5711978954735892
    refinement.w2@0.96: 0.2526299235542346
    grains.l1@0.96: 25.633822546947407
    grains.w2@0.96: 0.9550720386219982
    grains.w2_max: 0.9550720386219982
    saturated-area.area@0.96: 300.51
    saturated-area.max: 373.05
    cloud-velocities.ux_left@0.96: 3.510060320914047
    cloud-velocities.ux_right@0.96: -3.510060320914059
    kinetic-energy.final: 6049.591289231121
    conservation.mass_drift: 1.4210854715201997e-15
    conservation.momentum_drift: 1.6373782077114302e-12
    symmetry.density: 6.888012382688657e-11
    symmetry.momentum: 8.611500401656258e-10
  example2/0.15/paper/macro:
    refinement.l1@0.48: 0.9403210273428237
    refinement.w2@0.48: 0.10237645787818696
    refinement.l1@0.96: 3.2630579323595557
    refinement.w2@0.96: 0.22211458013548005
    grains.l1@0.96: 30.570530462403923
    grains.w2@0.96: 1.050692148523445
    grains.w2_max: 1.050692148523445
    saturated-area.area@0.96: 294.84
    saturated-area.max: 366.84
    cloud-velocities.ux_left@0.96: 3.561277977739487
    cloud-velocities.ux_right@0.96: -3.561277977739644
    kinetic-energy.final: 6648.024374111819
    conservation.mass_drift: 2.5011104298755533e-14
    conservation.momentum_drift: 7.840056704551406e-08
    symmetry.density: 9.314253071934786e-06
    symmetry.momentum: 0.001912697762957133
  example2/0.15/recommended/macro:
    refinement.l1@0.48: 0.4261239790557842
    refinement.w2@0.48: 0.08714699596306924
    refinement.l1@0.96: 1.470283080185484
    refinement.w2@0.96: 0.20318277477561197
    grains.l1@0.96: 24.863888550584228
    grains.w2@0.96: 0.928910475531013
    grains.w2_max: 0.928910475531013
    saturated-area.area@0.96: 306.0
    saturated-area.max: 385.74
    cloud-velocities.ux_left@0.96: 3.4446906145818743
    cloud-velocities.ux_right@0.96: -3.4446906145817766
    kinetic-energy.final: 6070.747094084551
    conservation.mass_drift: 1.5631940186722208e-15
    conservation.momentum_drift: 1.1537822828675281e-12
    symmetry.density: 5.382283095101137e-06
    symmetry.momentum: 0.1055979229933369
  example2/0.075/paper/macro:
    grains.l1@0.96: 28.363048349026663
    grains.w2@0.96: 1.042431025652641
    grains.w2_max: 1.042431025652641
    saturated-area.area@0.96: 300.369375
    saturated-area.max: 376.89187499999997
    cloud-velocities.ux_left@0.96: 3.5975769289840667
    cloud-velocities.ux_right@0.96: -3.5975769287698283
    kinetic-energy.final: 6719.52807029701
    conservation.mass_drift: 4.7748471843078724e-14
    conservation.momentum_drift: 1.5211368962820514e-05
    symmetry.density: 0.007669202617858195
    symmetry.momentum: 0.100738444746309
  example2/0.075/recommended/macro:
    grains.l1@0.96: 24.445135100042563
    grains.w2@0.96: 0.9169902595452346
    grains.w2_max: 0.9169902595452346
    saturated-area.area@0.96: 309.943125
    saturated-area.max: 392.92875
    cloud-velocities.ux_left@0.96: 3.491615490073764
    cloud-velocities.ux_right@0.96: -3.4916154889739413
    kinetic-energy.final: 6094.030901124304
    conservation.mass_drift: 3.1263880373444404e-15
    conservation.momentum_drift: 6.920305285698347e-13
    symmetry.density: 0.006345173350178368
    symmetry.momentum: 0.14170067975145884
  squares/1.2/paper/macro:
    refinement.l1@0.48: 20.235605065710345
    refinement.w2@0.48: 1.1182025856474822
    refinement.l1@0.96: 31.78868418568701
    refinement.w2@0.96: 1.0814643324524862
    grains.l1@0.96: 139.8911126352532
    grains.w2@0.96: 4.007644652252366
    grains.w2_max: 4.007644652252366
    saturated-area.area@0.96: 161.28
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 2.2393230380781013
    cloud-velocities.ux_right@0.96: -2.239323038078097
    kinetic-energy.final: 7113.347899130085
    conservation.mass_drift: 0.020944955657731593
    conservation.momentum_drift: 1.7102400707820977e-13
    symmetry.density: 9.2148511043888e-15
    symmetry.momentum: 8.870681966755001e-14
  squares/1.2/recommended/macro:
    refinement.l1@0.48: 7.113757090386242
    refinement.w2@0.48: 0.34090106633713285
    refinement.l1@0.96: 18.545119000992887
    refinement.w2@0.96: 0.6162220973206942
    grains.l1@0.96: 167.35873649300527
    grains.w2@0.96: 4.630512779490822
    grains.w2_max: 4.630512779490822
    saturated-area.area@0.96: 218.88
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 1.565817695495568
    cloud-velocities.ux_right@0.96: -1.565817695495571
    kinetic-energy.final: 8945.42407646005
    conservation.mass_drift: 3.9474596431116675e-16
    conservation.momentum_drift: 7.281692927569398e-13
    symmetry.density: 4.784783680378268e-13
    symmetry.momentum: 9.283240842705709e-12
  squares/0.6/paper/macro:
    refinement.l1@0.48: 11.944399053101513
    refinement.w2@0.48: 0.7198064497099714
    refinement.l1@0.96: 12.82296540581683
    refinement.w2@0.96: 0.6791948243430621
    grains.l1@0.96: 154.24156403587278
    grains.w2@0.96: 4.439196598195887
    grains.w2_max: 4.439196598195887
    saturated-area.area@0.96: 207.35999999999999
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 2.155840033336402
    cloud-velocities.ux_right@0.96: -2.1558400333364056
    kinetic-energy.final: 8322.794866991419
    conservation.mass_drift: 0.01092665524800434
    conservation.momentum_drift: 1.6540051831555709e-13
    symmetry.density: 5.1736392947532295e-14
    symmetry.momentum: 4.405364961712621e-13
  squares/0.6/recommended/macro:
    refinement.l1@0.48: 2.896743088145427
    refinement.w2@0.48: 0.2409649654228766
    refinement.l1@0.96: 6.897335222345376
    refinement.w2@0.96: 0.556815564668218
    grains.l1@0.96: 167.45786987766104
    grains.w2@0.96: 4.835927511193227
    grains.w2_max: 4.835927511193227
    saturated-area.area@0.96: 246.23999999999998
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 1.804678482332371
    cloud-velocities.ux_right@0.96: -1.8046784823323723
    kinetic-energy.final: 9891.12108973693
    conservation.mass_drift: 3.9474596431116675e-16
    conservation.momentum_drift: 3.4724857422022853e-13
    symmetry.density: 4.9570347826488614e-12
    symmetry.momentum: 1.137555050156891e-10
  squares/0.3/paper/macro:
    refinement.l1@0.48: 4.5895249306493096
    refinement.w2@0.48: 0.4218967671908166
    refinement.l1@0.96: 7.927025711576916
    refinement.w2@0.96: 0.428011206832927
    grains.l1@0.96: 158.54149793526074
    grains.w2@0.96: 4.645631008926231
    grains.w2_max: 4.645631008926231
    saturated-area.area@0.96: 240.48
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 2.056259653682562
    cloud-velocities.ux_right@0.96: -2.056259653682554
    kinetic-energy.final: 9103.361727536752
    conservation.mass_drift: 0.006495925541854951
    conservation.momentum_drift: 8.903724795716053e-13
    symmetry.density: 2.344241467611141e-11
    symmetry.momentum: 1.0780060732962227e-09
  squares/0.3/paper/grains-squares:
    refinement.l1@0.48: 92.83804307006281
    refinement.w2@0.48: 2.458410175422003
    refinement.l1@0.96: 162.16369305924974
    refinement.w2@0.96: 4.709928670107741
    grains.l1@0.96: 0.0
    grains.w2@0.96: 0.0
    grains.w2_max: 0.0
    saturated-area.area@0.96: 110.16
    saturated-area.max: 222.12
    cloud-velocities.ux_left@0.96: 1.1898640425348868
    cloud-velocities.ux_right@0.96: -1.1774965916834486
    kinetic-energy.final: 1085.5209778520452
    conservation.mass_drift: 9.87154636996851e-16
    conservation.momentum_drift: 1.6370904631912709e-12
    symmetry.density: 1.0816005046103345
    symmetry.momentum: 8.816780834636871
  squares/0.3/recommended/macro:
    refinement.l1@0.48: 1.9813337767126593
    refinement.w2@0.48: 0.1678938265230947
    refinement.l1@0.96: 1.817357402796205
    refinement.w2@0.96: 0.2651592838634316
    grains.l1@0.96: 164.37958787727393
    grains.w2@0.96: 4.743836007560546
    grains.w2_max: 4.743836007560546
    saturated-area.area@0.96: 264.96
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 1.9196987913247614
    cloud-velocities.ux_right@0.96: -1.9196987914896702
    kinetic-energy.final: 9802.98459041626
    conservation.mass_drift: 0.007164942657000061
    conservation.momentum_drift: 6.784773791552941e-10
    symmetry.density: 4.7453648566175843e-08
    symmetry.momentum: 0.0025136857912152755
  squares/0.15/paper/macro:
    refinement.l1@0.48: 4.483826986159911
    refinement.w2@0.48: 0.29865359208120806
    refinement.l1@0.96: 3.795566188206701
    refinement.w2@0.96: 0.31208125415396104
    grains.l1@0.96: 162.16369305924974
    grains.w2@0.96: 4.7099286701077405
    grains.w2_max: 4.7099286701077405
    saturated-area.area@0.96: 254.88
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 2.0479330787195154
    cloud-velocities.ux_right@0.96: -2.0479330787194425
    kinetic-energy.final: 9439.741234848065
    conservation.mass_drift: 0.006908357622137768
    conservation.momentum_drift: 1.644840648113909e-11
    symmetry.density: 2.0924673105326974e-10
    symmetry.momentum: 1.9855845612148926e-07
  squares/0.15/recommended/macro:
    refinement.l1@0.48: 0.5493285332693056
    refinement.w2@0.48: 0.10873434479199681
    refinement.l1@0.96: 0.8741655377019282
    refinement.w2@0.96: 0.200671742663929
    grains.l1@0.96: 163.45676517025035
    grains.w2@0.96: 4.724204963163172
    grains.w2_max: 4.724204963163172
    saturated-area.area@0.96: 275.94
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 1.9551352993696267
    cloud-velocities.ux_right@0.96: -1.9551376979428086
    kinetic-energy.final: 9749.039226553188
    conservation.mass_drift: 0.008215723421631202
    conservation.momentum_drift: 0.0003647584228909074
    symmetry.density: 9.392293952592556e-05
    symmetry.momentum: 0.6288921158047599
  squares/0.075/paper/macro:
    grains.l1@0.96: 163.89343594745444
    grains.w2@0.96: 4.716882568747555
    grains.w2_max: 4.716882568747555
    saturated-area.area@0.96: 268.25624999999997
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 2.0020982491569437
    cloud-velocities.ux_right@0.96: -2.0020982274225707
    kinetic-energy.final: 9525.06598396357
    conservation.mass_drift: 0.007694790947031491
    conservation.momentum_drift: 1.7633423581694285e-05
    symmetry.density: 0.0037172183965273886
    symmetry.momentum: 0.03302001906176244
  squares/0.075/recommended/macro:
    grains.l1@0.96: 162.95277229150452
    grains.w2@0.96: 4.71009275139409
    grains.w2_max: 4.71009275139409
    saturated-area.area@0.96: 280.051875
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 1.9755819983216847
    cloud-velocities.ux_right@0.96: -1.9755797349114044
    kinetic-energy.final: 9677.488478562556
    conservation.mass_drift: 0.00893451276490451
    conservation.momentum_drift: 0.0004793257817660216
    symmetry.density: 0.15333815675582985
    symmetry.momentum: 2.909279657515924
