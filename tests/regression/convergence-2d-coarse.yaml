# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/convergence-2d-coarse.yaml -o DIR, and say in the commit what moved and why.
study: convergence-2d-coarse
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
    why: bitwise the same from run to run on one machine; Step 3's dual Newton stops at 1e-12 and the grains' contacts
      at their tolerance, so a value may move by round-off with another BLAS or back-end release, which 1e-6 relative
      allows, while a change of any step moves the distances between resolutions and to the grains by 1e-3 or more;
      checked under -m slow (about 1.5 min)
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
    abs: 1.0e-08
    rel: 0
    why: 'momentum is conserved to round-off (the largest here 6.8e-10, the recommended combination''s centre-of-mass
      constraints on the squares): it stays below 1e-8'
  conservation.mass_drift:
    abs: 1.0e-12
    rel: 1.0e-06
    why: round-off where nothing leaves the domain (the squares, before t = 0.96); Example 2's dust reaches the
      walls from t = 0.87 and its loss is the value, to 1e-6 relative as the default
  symmetry.density:
    abs: 1.0e-06
    rel: 1.0e-06
    why: the mirror symmetries in x and y of the macroscopic cases hold to round-off amplified by the flow (at most
      5e-8, the squares at h = 0.3 with the recommended combination), which another BLAS may change by orders of
      magnitude below 1e-6, while a step that breaks the symmetry does so at O(1e-3) or more; the grains' O(1) asymmetry
      is their sampling, deterministic
  symmetry.momentum:
    abs: 0.01
    rel: 1.0e-06
    why: "as symmetry.density, in momentum \u03C1v (5 in Example 2's clouds, 10 in the squares'): amplified round-off\
      \ reaches 2.5e-3 (the squares at h = 0.3 with the recommended combination), a broken symmetry O(0.1) or more"
cases:
  example2/1.2/paper/macro:
    refinement.l1@0.48: 19.241052183900088
    refinement.w2@0.48: 0.5281150118513339
    refinement.l1@0.96: 32.261391150257104
    refinement.w2@0.96: 0.8284225280211643
    grains.l1@0.96: 86.5686103499166
    grains.w2@0.96: 1.5016330574859775
    grains.w2_max: 1.5016330574859775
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
    grains.l1@0.96: 62.913375092443886
    grains.w2@0.96: 1.3278733545676662
    grains.w2_max: 1.3278733545676662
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
    refinement.l1@0.48: 6.460244185900278
    refinement.w2@0.48: 0.2939272520500446
    refinement.l1@0.96: 13.92683677667906
    refinement.w2@0.96: 0.4729930921568265
    grains.l1@0.96: 76.15815848443349
    grains.w2@0.96: 1.3759462695958764
    grains.w2_max: 1.3759462695958764
    saturated-area.area@0.96: 269.28
    saturated-area.max: 321.12
    cloud-velocities.ux_left@0.96: 3.581908366141637
    cloud-velocities.ux_right@0.96: -3.58190836614161
    kinetic-energy.final: 6363.917798404244
    conservation.mass_drift: 5.11590769747272e-15
    conservation.momentum_drift: 1.4735327171592196e-12
    symmetry.density: 5.979661210631093e-13
    symmetry.momentum: 4.983569112937403e-12
  example2/0.6/paper/grains-example2:
    refinement.l1@0.48: 66.31326745423249
    refinement.w2@0.48: 1.0929981758366039
    refinement.l1@0.96: 68.11245228851992
    refinement.w2@0.96: 1.3565401766210103
    grains.l1@0.96: 0.0
    grains.w2@0.96: 3.296242685230003e-08
    grains.w2_max: 3.296242685230003e-08
    saturated-area.area@0.96: 185.4
    saturated-area.max: 194.76
    cloud-velocities.ux_left@0.96: 2.9534404181411062
    cloud-velocities.ux_right@0.96: -3.062511514481381
    kinetic-energy.final: 2922.662446700834
    conservation.mass_drift: 5.679209260885244e-16
    conservation.momentum_drift: 1.6646836628752353e-12
    symmetry.density: 1.2475910641166084
    symmetry.momentum: 16.992971667698363
  example2/0.6/recommended/macro:
    refinement.l1@0.48: 3.911707943743771
    refinement.w2@0.48: 0.18601733979707077
    refinement.l1@0.96: 10.667757043782817
    refinement.w2@0.96: 0.3933089378904992
    grains.l1@0.96: 62.17621002151553
    grains.w2@0.96: 1.2550981662455536
    grains.w2_max: 1.2550981662455536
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
    grains.l1@0.96: 68.11245228851992
    grains.w2@0.96: 1.35654017662101
    grains.w2_max: 1.35654017662101
    saturated-area.area@0.96: 282.87
    saturated-area.max: 353.96999999999997
    cloud-velocities.ux_left@0.96: 3.665503172206096
    cloud-velocities.ux_right@0.96: -3.665503172206188
    kinetic-energy.final: 6593.142509391696
    conservation.mass_drift: 7.543183081253342e-06
    conservation.momentum_drift: 1.3936412418655028e-12
    symmetry.density: 2.8222979508996104e-12
    symmetry.momentum: 2.9742430740498094e-11
  example2/0.3/recommended/macro:
    grains.l1@0.96: 60.13824066669417
    grains.w2@0.96: 1.2489479382124808
    grains.w2_max: 1.2489479382124808
    saturated-area.area@0.96: 300.51
    saturated-area.max: 373.05
    cloud-velocities.ux_left@0.96: 3.510060320914047
    cloud-velocities.ux_right@0.96: -3.510060320914059
    kinetic-energy.final: 6049.591289231121
    conservation.mass_drift: 1.4210854715201997e-15
    conservation.momentum_drift: 1.6373782077114302e-12
    symmetry.density: 6.888012382688657e-11
    symmetry.momentum: 8.611500401656258e-10
  squares/1.2/paper/macro:
    refinement.l1@0.48: 20.235605065710345
    refinement.w2@0.48: 1.1182025856474822
    refinement.l1@0.96: 31.78868418568701
    refinement.w2@0.96: 1.0814643324524862
    grains.l1@0.96: 206.23152193080693
    grains.w2@0.96: 5.241152294943606
    grains.w2_max: 5.241152294943606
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
    grains.l1@0.96: 242.39163949028438
    grains.w2@0.96: 5.872037593900226
    grains.w2_max: 5.872037593900226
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
    grains.l1@0.96: 224.614885552774
    grains.w2@0.96: 5.679210772924017
    grains.w2_max: 5.679210772924017
    saturated-area.area@0.96: 207.35999999999999
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 2.155840033336402
    cloud-velocities.ux_right@0.96: -2.1558400333364056
    kinetic-energy.final: 8322.794866991419
    conservation.mass_drift: 0.01092665524800434
    conservation.momentum_drift: 1.6540051831555709e-13
    symmetry.density: 5.1736392947532295e-14
    symmetry.momentum: 4.405364961712621e-13
  squares/0.6/paper/grains-squares:
    refinement.l1@0.48: 126.42315986802377
    refinement.w2@0.48: 2.9134226801732663
    refinement.l1@0.96: 233.24981280998261
    refinement.w2@0.96: 5.879938469330601
    grains.l1@0.96: 0.0
    grains.w2@0.96: 0.0
    grains.w2_max: 0.0
    saturated-area.area@0.96: 155.88
    saturated-area.max: 237.95999999999998
    cloud-velocities.ux_left@0.96: 0.23919795654217313
    cloud-velocities.ux_right@0.96: -0.2351150393302398
    kinetic-energy.final: 192.6484361934881
    conservation.mass_drift: 3.943895320059197e-16
    conservation.momentum_drift: 3.2741809263825415e-13
    symmetry.density: 1.0744140272576337
    symmetry.momentum: 8.717348824852449
  squares/0.6/recommended/macro:
    refinement.l1@0.48: 2.896743088145427
    refinement.w2@0.48: 0.2409649654228766
    refinement.l1@0.96: 6.897335222345376
    refinement.w2@0.96: 0.556815564668218
    grains.l1@0.96: 242.47970250448765
    grains.w2@0.96: 6.076712672624464
    grains.w2_max: 6.076712672624464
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
    grains.l1@0.96: 233.24981280998261
    grains.w2@0.96: 5.879938469330604
    grains.w2_max: 5.879938469330604
    saturated-area.area@0.96: 240.48
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 2.056259653682562
    cloud-velocities.ux_right@0.96: -2.056259653682554
    kinetic-energy.final: 9103.361727536752
    conservation.mass_drift: 0.006495925541854951
    conservation.momentum_drift: 8.903724795716053e-13
    symmetry.density: 2.344241467611141e-11
    symmetry.momentum: 1.0780060732962227e-09
  squares/0.3/recommended/macro:
    grains.l1@0.96: 239.40142050410057
    grains.w2@0.96: 5.981460551623556
    grains.w2_max: 5.981460551623556
    saturated-area.area@0.96: 264.96
    saturated-area.max: 288.0
    cloud-velocities.ux_left@0.96: 1.9196987913247614
    cloud-velocities.ux_right@0.96: -1.9196987914896702
    kinetic-energy.final: 9802.98459041626
    conservation.mass_drift: 0.007164942657000061
    conservation.momentum_drift: 6.784773791552941e-10
    symmetry.density: 4.7453648566175843e-08
    symmetry.momentum: 0.0025136857912152755
