# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/paper-fig1-collision-2d.yaml -o DIR, and say in the commit what moved and why.
study: paper-fig1-collision-2d
columns:
- impact-pressure.peak_ratio
- impact-pressure.total_ratio
- impact-pressure.l2_relative
- impact-pressure.outside_fraction
- impact-pressure.peak_exact
- impact-pressure.collision_steps
- conservation.mass_drift
- conservation.momentum_drift
- kinetic-energy.initial
- kinetic-energy.final
- kinetic-energy.ratio
- kinetic-energy.largest_increase
- impact-pressure.jet_exact
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run and from a fresh clone on one machine; the QP back-ends and Step 3's dual
      Newton stop at 1e-10 to 1e-12 and every plan is verified to 1e-9, so a value at round-off may move by up to
      1e-9 with another BLAS or back-end release, and 1e-6 relative leaves room for that while a change of any step
      moves the scheme's errors and energies by 1e-3 or more
  impact-pressure.collision_steps:
    abs: 0
    rel: 0
    why: 'a count (of output times, collisions or steps): it must not change'
cases:
  1d/neighbour-qp/lagrangian:
    impact-pressure.peak_ratio: 0.9632990230888293
    impact-pressure.total_ratio: 0.9636469980422897
    impact-pressure.l2_relative: 0.03257346136726347
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 6.661338147750939e-18
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.0002472815306032463
    kinetic-energy.ratio: 0.0004945630612064926
    kinetic-energy.largest_increase: 0.0
  1d/neighbour-qp/limited-downwind:
    impact-pressure.peak_ratio: 0.9668106242476762
    impact-pressure.total_ratio: 0.9679210125102427
    impact-pressure.l2_relative: 0.02877756453284718
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 1.5265566588595903e-18
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.0005348498408546999
    kinetic-energy.ratio: 0.0010696996817093998
    kinetic-energy.largest_increase: 0.0
  1d/exact-ot/lagrangian:
    impact-pressure.peak_ratio: 3.183673517146984
    impact-pressure.total_ratio: 3.8544000240586866
    impact-pressure.l2_relative: 2.6825030183643785
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 4.440892098500626e-16
    conservation.momentum_drift: 4.219888327661181e-16
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.0002472815306032615
    kinetic-energy.ratio: 0.000494563061206523
    kinetic-energy.largest_increase: 0.0
  1d/exact-ot/limited-downwind:
    impact-pressure.peak_ratio: 2.4081632818863867
    impact-pressure.total_ratio: 3.014400014610921
    impact-pressure.l2_relative: 1.9593099830367005
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 9.0
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 1.532631804860637e-16
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.00011173639199491755
    kinetic-energy.ratio: 0.0002234727839898351
    kinetic-energy.largest_increase: 0.0
  1d/isotonic-1d/lagrangian:
    impact-pressure.peak_ratio: 0.9833570084742477
    impact-pressure.total_ratio: 0.9944003152130846
    impact-pressure.l2_relative: 0.009962508870313908
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 6.661338147750939e-16
    conservation.momentum_drift: 3.808786619430293e-14
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.0006358406549136848
    kinetic-energy.ratio: 0.0012716813098273697
    kinetic-energy.largest_increase: 0.0
  1d/isotonic-1d/limited-downwind:
    impact-pressure.peak_ratio: 0.9795642857143221
    impact-pressure.total_ratio: 0.997099023756456
    impact-pressure.l2_relative: 0.007823040428094775
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 2.0
    conservation.mass_drift: 6.661338147750939e-16
    conservation.momentum_drift: 4.016009746976579e-14
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.00024135966488620882
    kinetic-energy.ratio: 0.00048271932977241765
    kinetic-energy.largest_increase: 0.0
  1d/neighbour-qp-com/lagrangian:
    impact-pressure.peak_ratio: 0.963299023089301
    impact-pressure.total_ratio: 0.9636469980416686
    impact-pressure.l2_relative: 0.03257346136767003
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 2.5826563110342703e-16
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.0002472815306043986
    kinetic-energy.ratio: 0.0004945630612087972
    kinetic-energy.largest_increase: 0.0
  1d/neighbour-qp-com/limited-downwind:
    impact-pressure.peak_ratio: 0.9668106242478397
    impact-pressure.total_ratio: 0.9679210125105839
    impact-pressure.l2_relative: 0.028777564532554582
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 8.697816772373913e-16
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.0005348498409392888
    kinetic-energy.ratio: 0.0010696996818785776
    kinetic-energy.largest_increase: 0.0
  1d/neighbour-qp+averaged/lagrangian:
    impact-pressure.peak_ratio: 0.9771156488866596
    impact-pressure.total_ratio: 0.9948020644773259
    impact-pressure.l2_relative: 0.011715960441970225
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 5.551115123125783e-18
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.001159798174570052
    kinetic-energy.ratio: 0.002319596349140104
    kinetic-energy.largest_increase: 0.0
  1d/neighbour-qp+averaged/limited-downwind:
    impact-pressure.peak_ratio: 0.9739220006842112
    impact-pressure.total_ratio: 0.9903548481533232
    impact-pressure.l2_relative: 0.01424383053798379
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 4.163336342344337e-18
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.000464524611626241
    kinetic-energy.ratio: 0.000929049223252482
    kinetic-energy.largest_increase: 0.0
  1d/neighbour-qp+subcell/lagrangian:
    impact-pressure.peak_ratio: 3.290985567699854
    impact-pressure.total_ratio: 3.279123425548012
    impact-pressure.l2_relative: 2.301004847063225
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 2.220446049250313e-16
    conservation.momentum_drift: 1.4155343563970747e-16
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.010124967987851657
    kinetic-energy.ratio: 0.020249935975703313
    kinetic-energy.largest_increase: 0.0
  1d/neighbour-qp+subcell/limited-downwind:
    impact-pressure.peak_ratio: 3.2377107954235558
    impact-pressure.total_ratio: 3.21693593611962
    impact-pressure.l2_relative: 2.2489867467406244
    impact-pressure.outside_fraction: 0.0
    impact-pressure.peak_exact: 0.490000000000002
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 1.6653345369377347e-17
    kinetic-energy.initial: 0.5
    kinetic-energy.final: 0.009269693200882426
    kinetic-energy.ratio: 0.018539386401764852
    kinetic-energy.largest_increase: 0.0
  2d/neighbour-qp/lagrangian:
    impact-pressure.peak_ratio: 0.7141754139434028
    impact-pressure.total_ratio: 0.905134082778275
    impact-pressure.l2_relative: 0.21208465494952788
    impact-pressure.outside_fraction: 0.02542135300741962
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 3.3306690738754696e-16
    conservation.momentum_drift: 2.287296553450328e-17
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.16592168103884983
    kinetic-energy.ratio: 0.6636867241553993
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp/limited-downwind:
    impact-pressure.peak_ratio: 0.6981131389106331
    impact-pressure.total_ratio: 0.9642857498206969
    impact-pressure.l2_relative: 0.20528968583172816
    impact-pressure.outside_fraction: 0.03227294074272386
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 2.2828949976603425e-17
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.16766067252128314
    kinetic-energy.ratio: 0.6706426900851326
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/exact-ot/lagrangian:
    impact-pressure.peak_ratio: 17.52460414481337
    impact-pressure.total_ratio: 21.224738660238796
    impact-pressure.l2_relative: 18.965957998522104
    impact-pressure.outside_fraction: 0.04753827511711503
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 3.3306690738754696e-16
    conservation.momentum_drift: 0.004229539637161794
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.5450836812588866
    kinetic-energy.ratio: 2.1803347250355465
    kinetic-energy.largest_increase: 0.1022479233229252
    impact-pressure.jet_exact: 2.2617028647537
  2d/exact-ot/limited-downwind:
    impact-pressure.peak_ratio: 16.809313963611388
    impact-pressure.total_ratio: 24.89459147723845
    impact-pressure.l2_relative: 19.914457838844204
    impact-pressure.outside_fraction: 0.041563367773950005
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 9.992007221626409e-16
    conservation.momentum_drift: 0.008112559210896606
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.56050017207028
    kinetic-energy.ratio: 2.24200068828112
    kinetic-energy.largest_increase: 0.10763906193866651
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp-4/lagrangian:
    impact-pressure.peak_ratio: 1.4272068539114058
    impact-pressure.total_ratio: 1.8418807602014302
    impact-pressure.l2_relative: 0.7174087786421189
    impact-pressure.outside_fraction: 0.02794370446218662
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 2.2914314707516466e-17
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.1676047745646081
    kinetic-energy.ratio: 0.6704190982584324
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp-4/limited-downwind:
    impact-pressure.peak_ratio: 1.4084663990071695
    impact-pressure.total_ratio: 1.959234167410855
    impact-pressure.l2_relative: 0.7780165415994058
    impact-pressure.outside_fraction: 0.034211523971757175
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 2.2738061423126007e-17
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.1693675311425242
    kinetic-energy.ratio: 0.6774701245700968
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp-com/lagrangian:
    impact-pressure.peak_ratio: 0.714175413943403
    impact-pressure.total_ratio: 0.9051340827782733
    impact-pressure.l2_relative: 0.21208465494952883
    impact-pressure.outside_fraction: 0.025421353007418608
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 3.3306690738754696e-16
    conservation.momentum_drift: 1.136885377379119e-16
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.16592168103884983
    kinetic-energy.ratio: 0.6636867241553993
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp-com/limited-downwind:
    impact-pressure.peak_ratio: 0.6981131389106253
    impact-pressure.total_ratio: 0.9642857498206696
    impact-pressure.l2_relative: 0.20528968583173432
    impact-pressure.outside_fraction: 0.03227294074272147
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 3.5221209937610763e-16
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.1676606725212849
    kinetic-energy.ratio: 0.6706426900851395
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp+averaged/lagrangian:
    impact-pressure.peak_ratio: 0.7215973884485444
    impact-pressure.total_ratio: 1.0194606904877606
    impact-pressure.l2_relative: 0.2040207927111919
    impact-pressure.outside_fraction: 0.044224340769377334
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 1.1102230246251565e-16
    conservation.momentum_drift: 2.2806650926133944e-17
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.1694707137957692
    kinetic-energy.ratio: 0.6778828551830768
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp+averaged/limited-downwind:
    impact-pressure.peak_ratio: 0.7281868435459634
    impact-pressure.total_ratio: 1.0838329547108128
    impact-pressure.l2_relative: 0.20615696396868524
    impact-pressure.outside_fraction: 0.05015843636755855
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 4.569106098585471e-17
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.17123434900395743
    kinetic-energy.ratio: 0.6849373960158297
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp+subcell/lagrangian:
    impact-pressure.peak_ratio: 3.9512637776456305
    impact-pressure.total_ratio: 5.296078709002674
    impact-pressure.l2_relative: 3.790466668674299
    impact-pressure.outside_fraction: 0.04800084689127898
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 11.0
    conservation.mass_drift: 3.3306690738754696e-16
    conservation.momentum_drift: 9.095413822547624e-17
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.17769214908806302
    kinetic-energy.ratio: 0.7107685963522521
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
  2d/neighbour-qp+subcell/limited-downwind:
    impact-pressure.peak_ratio: 3.9901101174836273
    impact-pressure.total_ratio: 5.601768383078213
    impact-pressure.l2_relative: 3.92236972379294
    impact-pressure.outside_fraction: 0.05139183879636246
    impact-pressure.peak_exact: 0.16776412895340365
    impact-pressure.collision_steps: 10.0
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 9.153117091426732e-17
    kinetic-energy.initial: 0.25
    kinetic-energy.final: 0.1788328121796608
    kinetic-energy.ratio: 0.7153312487186432
    kinetic-energy.largest_increase: 0.0
    impact-pressure.jet_exact: 2.2617028647537
