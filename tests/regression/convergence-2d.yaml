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
      by 1e-3 or more; checked under -m slow (hours: the h = 0.075 cases take 20 to 60 min each with one job). Example
      2 only: the head-on squares'' cases are added when the study has completed'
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
    grains.l1@0.96: 61.10662979063996
    grains.w2@0.96: 1.3050760674753483
    grains.w2_max: 1.3050760674753483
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
    grains.l1@0.96: 34.23585698762444
    grains.w2@0.96: 1.0580775207096158
    grains.w2_max: 1.0580775207096158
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
    grains.l1@0.96: 41.016886600426
    grains.w2@0.96: 1.100240238798538
    grains.w2_max: 1.100240238798538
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
    grains.l1@0.96: 26.724303748467705
    grains.w2@0.96: 0.9575835023129539
    grains.w2_max: 0.9575835023129539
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
    grains.l1@0.96: 33.00529645941737
    grains.w2@0.96: 1.0573019563697004
    grains.w2_max: 1.0573019563697004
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
    refinement.l1@0.48: 16.802502445275294
    refinement.w2@0.48: 0.5410180071651851
    refinement.l1@0.96: 29.57515413884093
    refinement.w2@0.96: 1.034725685360301
    grains.l1@0.96: 0.0
    grains.w2@0.96: 3.439877252876564e-08
    grains.w2_max: 3.439877252876564e-08
    saturated-area.area@0.96: 190.70999999999998
    saturated-area.max: 235.62
    cloud-velocities.ux_left@0.96: 3.249365765028282
    cloud-velocities.ux_right@0.96: -3.2167565529013227
    kinetic-energy.final: 3093.25835401745
    conservation.mass_drift: 2.1317434186871627e-15
    conservation.momentum_drift: 1.8020748555526855e-12
    symmetry.density: 1.0697648100161739
    symmetry.momentum: 8.723190947957383
  example2/0.3/recommended/macro:
    refinement.l1@0.48: 0.7521479161068141
    refinement.w2@0.48: 0.11407724683878398
    refinement.l1@0.96: 2.5711978954735892
    refinement.w2@0.96: 0.2526299235542346
    grains.l1@0.96: 24.45950576501181
    grains.w2@0.96: 0.9364438646934888
    grains.w2_max: 0.9364438646934888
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
    grains.l1@0.96: 29.57515413884093
    grains.w2@0.96: 1.0347256853603009
    grains.w2_max: 1.0347256853603009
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
    grains.l1@0.96: 23.660789404997317
    grains.w2@0.96: 0.9107261071983754
    grains.w2_max: 0.9107261071983754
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
    grains.l1@0.96: 27.47174538297302
    grains.w2@0.96: 1.0272439663280213
    grains.w2_max: 1.0272439663280213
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
    grains.l1@0.96: 23.328117598461198
    grains.w2@0.96: 0.8980811751869242
    grains.w2_max: 0.8980811751869242
    saturated-area.area@0.96: 309.943125
    saturated-area.max: 392.92875
    cloud-velocities.ux_left@0.96: 3.491615490073764
    cloud-velocities.ux_right@0.96: -3.4916154889739413
    kinetic-energy.final: 6094.030901124304
    conservation.mass_drift: 3.1263880373444404e-15
    conservation.momentum_drift: 6.920305285698347e-13
    symmetry.density: 0.006345173350178368
    symmetry.momentum: 0.14170067975145884
