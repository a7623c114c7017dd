# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/fidelity-2d.yaml -o DIR, and say in the commit what moved and why.
study: fidelity-2d
columns:
- exact.l1_density@0.6
- exact.l1_momentum@0.6
- exact.inexact_outputs
- exact.momentum_error
- conservation.momentum_drift
- kinetic-energy.final
- max-density.max
- dust.max
- striping.max
- symmetry.density
- symmetry.momentum
- dust.walls
- dust.max_speed
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run and from a fresh clone on one machine; the QP back-ends and Step 3's dual
      Newton stop at 1e-10 to 1e-12 and every plan is verified to 1e-9, so a value at round-off may move by up to
      1e-9 with another BLAS or back-end release, and 1e-6 relative leaves room for that while a change of any step
      moves the scheme's errors and energies by 1e-3 or more
  exact.inexact_outputs:
    abs: 0
    rel: 0
    why: 'a count (of output times, collisions or steps): it must not change'
cases:
  1d-two/neighbour-qp/momentum/lagrangian:
    exact.l1_density@0.6: 0.09785578006403987
    exact.l1_momentum@0.6: 0.057191242725392825
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.003776259817938471
    conservation.momentum_drift: 0.0037762598179384432
    kinetic-energy.final: 0.03807786785285768
    max-density.max: 1.000000000000778
    striping.max: 0.011578232619593676
  1d-two/neighbour-qp/momentum/limited-downwind:
    exact.l1_density@0.6: 0.08910800448218127
    exact.l1_momentum@0.6: 0.04810942281408207
    exact.inexact_outputs: 89.0
    exact.momentum_error: 0.0002754385231332479
    conservation.momentum_drift: 0.00027543852313322015
    kinetic-energy.final: 0.03401570133435826
    max-density.max: 1.0000000000001776
    striping.max: 0.0042470794292142015
  1d-two/neighbour-qp/averaged/lagrangian:
    exact.l1_density@0.6: 0.03597687171803813
    exact.l1_momentum@0.6: 0.015036113477167328
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.004456185268726598
    conservation.momentum_drift: 0.00445618526872657
    kinetic-energy.final: 0.03477809167919117
    max-density.max: 1.0000000000007665
    striping.max: 0.005166033903757731
  1d-two/neighbour-qp/averaged/limited-downwind:
    exact.l1_density@0.6: 0.060237538264754954
    exact.l1_momentum@0.6: 0.02182016090797467
    exact.inexact_outputs: 89.0
    exact.momentum_error: 0.0005351950428376384
    conservation.momentum_drift: 0.0005351950428376107
    kinetic-energy.final: 0.03355023910744981
    max-density.max: 1.0000000000008749
    striping.max: 0.0020035580588634574
  1d-two/neighbour-qp/subcell/lagrangian:
    exact.l1_density@0.6: 0.026603066461497363
    exact.l1_momentum@0.6: 0.019491719483424336
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.005194836674583342
    conservation.momentum_drift: 0.005194836674583314
    kinetic-energy.final: 0.03520703111188784
    max-density.max: 1.000000000000476
    striping.max: 0.005166033903757731
  1d-two/neighbour-qp/subcell/limited-downwind:
    exact.l1_density@0.6: 0.004839027932276123
    exact.l1_momentum@0.6: 0.012040389023666337
    exact.inexact_outputs: 89.0
    exact.momentum_error: 0.0031358469991074334
    conservation.momentum_drift: 0.0031358469991074056
    kinetic-energy.final: 0.0344797923921482
    max-density.max: 1.0000000000000657
    striping.max: 9.769962616701378e-16
  1d-two/neighbour-qp-com/momentum/lagrangian:
    exact.l1_density@0.6: 0.09988013792469158
    exact.l1_momentum@0.6: 0.06086811821309828
    exact.inexact_outputs: 119.0
    exact.momentum_error: 5.1764148523147924e-14
    conservation.momentum_drift: 5.179190409876355e-14
    kinetic-energy.final: 0.036813609322836206
    max-density.max: 1.0000000000007017
    striping.max: 0.011492556968863914
  1d-two/neighbour-qp-com/momentum/limited-downwind:
    exact.l1_density@0.6: 0.08924771359629101
    exact.l1_momentum@0.6: 0.048197265598192096
    exact.inexact_outputs: 89.0
    exact.momentum_error: 9.64548292625711e-08
    conservation.momentum_drift: 9.645482929032667e-08
    kinetic-energy.final: 0.03392277909441158
    max-density.max: 1.0000000000003595
    striping.max: 0.004244055100887343
  1d-two/neighbour-qp-com/averaged/lagrangian:
    exact.l1_density@0.6: 0.03541879119641566
    exact.l1_momentum@0.6: 0.011916667265322851
    exact.inexact_outputs: 119.0
    exact.momentum_error: 3.111400026512001e-14
    conservation.momentum_drift: 3.114175584073564e-14
    kinetic-energy.final: 0.03334817894316681
    max-density.max: 1.0000000000008398
    striping.max: 0.005166033903757731
  1d-two/neighbour-qp-com/averaged/limited-downwind:
    exact.l1_density@0.6: 0.060482992450518774
    exact.l1_momentum@0.6: 0.022291048599009794
    exact.inexact_outputs: 89.0
    exact.momentum_error: 1.2129186544029835e-14
    conservation.momentum_drift: 1.2156942119645464e-14
    kinetic-energy.final: 0.03339409376503876
    max-density.max: 1.0000000000000666
    striping.max: 0.0019410537575069524
  1d-two/neighbour-qp-com/subcell/lagrangian:
    exact.l1_density@0.6: 0.025824616049893726
    exact.l1_momentum@0.6: 0.018708604388450515
    exact.inexact_outputs: 119.0
    exact.momentum_error: 4.440892098500626e-16
    conservation.momentum_drift: 4.718447854656915e-16
    kinetic-energy.final: 0.03348097715239969
    max-density.max: 1.0000000000009628
    striping.max: 0.005166033903757731
  1d-two/neighbour-qp-com/subcell/limited-downwind:
    exact.l1_density@0.6: 0.00038305688111594654
    exact.l1_momentum@0.6: 0.010142499005425925
    exact.inexact_outputs: 89.0
    exact.momentum_error: 2.498001805406602e-16
    conservation.momentum_drift: 2.7755575615628914e-16
    kinetic-energy.final: 0.03342603453806764
    max-density.max: 1.000000000000616
    striping.max: 6.9759013380614e-16
  1d-two/neighbour-lp/momentum/lagrangian:
    exact.l1_density@0.6: 0.593676982629634
    exact.l1_momentum@0.6: 0.558020223220059
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.39811173415623036
    conservation.momentum_drift: 0.3981117341562303
    kinetic-energy.final: 0.2981130126032272
    max-density.max: 1.000000000014241
    striping.max: 0.005166033903757731
  1d-two/neighbour-lp/momentum/limited-downwind:
    exact.l1_density@0.6: 0.6000000000138723
    exact.l1_momentum@0.6: 0.6000000000217104
    exact.inexact_outputs: 90.0
    exact.momentum_error: 0.4000000000294117
    conservation.momentum_drift: 0.40000000002941166
    kinetic-energy.final: 0.3000000000217942
    max-density.max: 1.0000000000998024
    striping.max: 1.4648462448497448e-11
  1d-two/neighbour-lp/averaged/lagrangian:
    exact.l1_density@0.6: 0.5960078705530394
    exact.l1_momentum@0.6: 0.5598178031897534
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.3998578713365172
    conservation.momentum_drift: 0.3998578713365171
    kinetic-energy.final: 0.29987952851079747
    max-density.max: 1.00000000000108
    striping.max: 0.005166033903757731
  1d-two/neighbour-lp/averaged/limited-downwind:
    exact.l1_density@0.6: 0.6000000000035364
    exact.l1_momentum@0.6: 0.6000000000246283
    exact.inexact_outputs: 90.0
    exact.momentum_error: 0.4000000000246283
    conservation.momentum_drift: 0.40000000002462827
    kinetic-energy.final: 0.3000000000246284
    max-density.max: 1.0000000000995062
    striping.max: 1.809397261650266e-11
  1d-two/neighbour-lp/subcell/lagrangian:
    exact.l1_density@0.6: 0.7173680907383022
    exact.l1_momentum@0.6: 0.6853599909189374
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.5247915958698196
    conservation.momentum_drift: 0.5247915958698195
    kinetic-energy.final: 0.446395274801569
    max-density.max: 1.0000000000198992
    striping.max: 0.005166033903757731
  1d-two/neighbour-lp/subcell/limited-downwind:
    exact.l1_density@0.6: 0.6000245921076791
    exact.l1_momentum@0.6: 0.6113450619604468
    exact.inexact_outputs: 90.0
    exact.momentum_error: 0.41201250247270915
    conservation.momentum_drift: 0.4120125024727091
    kinetic-energy.final: 0.31168504504513816
    max-density.max: 1.0
    striping.max: 0.0015874404123046083
  1d-two/exact-ot/momentum/lagrangian:
    exact.l1_density@0.6: 0.5864033483780193
    exact.l1_momentum@0.6: 0.5534809840415705
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.3941178276548044
    conservation.momentum_drift: 0.39411782765480435
    kinetic-energy.final: 0.2940749478688843
    max-density.max: 1.0000000000000002
    striping.max: 0.006695636575052308
  1d-two/exact-ot/momentum/limited-downwind:
    exact.l1_density@0.6: 0.6000000000085453
    exact.l1_momentum@0.6: 0.6000000000078795
    exact.inexact_outputs: 90.0
    exact.momentum_error: 0.40000000000864055
    conservation.momentum_drift: 0.4000000000086405
    kinetic-energy.final: 0.30000000000796373
    max-density.max: 1.0000000000988845
    striping.max: 1.2275106856899734e-11
  1d-two/exact-ot/averaged/lagrangian:
    exact.l1_density@0.6: 0.59322027723984
    exact.l1_momentum@0.6: 0.5543691652976024
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.39622636908629816
    conservation.momentum_drift: 0.3962263690862981
    kinetic-energy.final: 0.2945332342482562
    max-density.max: 1.0000000000000002
    striping.max: 0.005166033903757731
  1d-two/exact-ot/averaged/limited-downwind:
    exact.l1_density@0.6: 0.6000000000116201
    exact.l1_momentum@0.6: 0.6000000000020708
    exact.inexact_outputs: 90.0
    exact.momentum_error: 0.40000000000360525
    conservation.momentum_drift: 0.4000000000036052
    kinetic-energy.final: 0.30000000000207144
    max-density.max: 1.0000000000999687
    striping.max: 6.379578347074736e-12
  1d-two/exact-ot/subcell/lagrangian:
    exact.l1_density@0.6: 0.7164577536856476
    exact.l1_momentum@0.6: 0.6761017422254793
    exact.inexact_outputs: 119.0
    exact.momentum_error: 0.5188857325439759
    conservation.momentum_drift: 0.5188857325439757
    kinetic-energy.final: 0.43444844142801314
    max-density.max: 1.0000000000000002
    striping.max: 0.005166033903757731
  1d-two/exact-ot/subcell/limited-downwind:
    exact.l1_density@0.6: 0.6001328661522858
    exact.l1_momentum@0.6: 0.6106488990191818
    exact.inexact_outputs: 90.0
    exact.momentum_error: 0.411589868462505
    conservation.momentum_drift: 0.41158986846250495
    kinetic-energy.final: 0.3109125157873622
    max-density.max: 1.0000000000000455
    striping.max: 0.0014209323596249656
  1d-two/isotonic-1d/momentum/lagrangian:
    exact.l1_density@0.6: 0.035524072470145
    exact.l1_momentum@0.6: 0.011960254734102853
    exact.inexact_outputs: 119.0
    exact.momentum_error: 1.4449552665496412e-13
    conservation.momentum_drift: 1.4452328223057975e-13
    kinetic-energy.final: 0.033347961022130154
    max-density.max: 1.000000000000012
    striping.max: 0.005166033903757731
  1d-two/isotonic-1d/momentum/limited-downwind:
    exact.l1_density@0.6: 0.015501202469020866
    exact.l1_momentum@0.6: 0.005373420706097205
    exact.inexact_outputs: 90.0
    exact.momentum_error: 2.5590640717609858e-14
    conservation.momentum_drift: 2.556288514199423e-14
    kinetic-energy.final: 0.03333588613419923
    max-density.max: 1.000000000086589
    striping.max: 0.0005414855670398085
  1d-two/isotonic-1d/averaged/lagrangian:
    exact.l1_density@0.6: 0.03585696442392525
    exact.l1_momentum@0.6: 0.012084899540831712
    exact.inexact_outputs: 119.0
    exact.momentum_error: 8.235079285157099e-14
    conservation.momentum_drift: 8.232303727595536e-14
    kinetic-energy.final: 0.03334751107809748
    max-density.max: 1.000000000000012
    striping.max: 0.005166033903757731
  1d-two/isotonic-1d/averaged/limited-downwind:
    exact.l1_density@0.6: 0.00548778176869606
    exact.l1_momentum@0.6: 0.0022344861779744997
    exact.inexact_outputs: 90.0
    exact.momentum_error: 1.31117339208231e-13
    conservation.momentum_drift: 1.3108958363261536e-13
    kinetic-energy.final: 0.033333853225416564
    max-density.max: 1.0000000000933191
    striping.max: 0.0005169734353417943
  1d-two/isotonic-1d/subcell/lagrangian:
    exact.l1_density@0.6: 0.036005579921405156
    exact.l1_momentum@0.6: 0.012141517314510263
    exact.inexact_outputs: 119.0
    exact.momentum_error: 1.346700528870315e-13
    conservation.momentum_drift: 1.3469780846264712e-13
    kinetic-energy.final: 0.033347294122365895
    max-density.max: 1.000000000000012
    striping.max: 0.005166033903757731
  1d-two/isotonic-1d/subcell/limited-downwind:
    exact.l1_density@0.6: 0.010878428582387837
    exact.l1_momentum@0.6: 0.004151329487376892
    exact.inexact_outputs: 90.0
    exact.momentum_error: 9.892087149410145e-14
    conservation.momentum_drift: 9.889311591848582e-14
    kinetic-energy.final: 0.03333441568235546
    max-density.max: 1.0000000000930709
    striping.max: 0.0006658543887258265
  1d-two-cfl1/neighbour-qp/momentum/lagrangian:
    exact.l1_density@0.6: 0.31115160249404816
    exact.l1_momentum@0.6: 0.2002740678993143
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999994442
    conservation.momentum_drift: 0.19999999999994444
    kinetic-energy.final: 0.00022062465787748471
    max-density.max: 1.0000000000002152
    striping.max: 0.02084064113207139
  1d-two-cfl1/neighbour-qp/momentum/limited-downwind:
    exact.l1_density@0.6: 0.31121365730697226
    exact.l1_momentum@0.6: 0.20027101626548416
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999994442
    conservation.momentum_drift: 0.19999999999994444
    kinetic-energy.final: 0.00022209761427777506
    max-density.max: 1.0000000000007718
    striping.max: 0.031771658874632076
  1d-two-cfl1/neighbour-qp/averaged/lagrangian:
    exact.l1_density@0.6: 0.3000000000000879
    exact.l1_momentum@0.6: 0.19999999999997364
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.1999999999999445
    conservation.momentum_drift: 0.19999999999994453
    kinetic-energy.final: 1.1203623309792572e-06
    max-density.max: 1.0000000000035034
    striping.max: 1.8373635946034029e-13
  1d-two-cfl1/neighbour-qp/averaged/limited-downwind:
    exact.l1_density@0.6: 0.300000000000137
    exact.l1_momentum@0.6: 0.19999999999997364
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.1999999999999445
    conservation.momentum_drift: 0.19999999999994453
    kinetic-energy.final: 1.120362330977029e-06
    max-density.max: 1.000000000005391
    striping.max: 2.843484706952874e-13
  1d-two-cfl1/neighbour-qp/subcell/lagrangian:
    exact.l1_density@0.6: 0.3031100918750367
    exact.l1_momentum@0.6: 0.1999379927109882
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999994442
    conservation.momentum_drift: 0.19999999999994444
    kinetic-energy.final: 1.542802164181951e-05
    max-density.max: 1.0000000000000528
    striping.max: 0.008067806756558764
  1d-two-cfl1/neighbour-qp/subcell/limited-downwind:
    exact.l1_density@0.6: 0.3031362054962659
    exact.l1_momentum@0.6: 0.19995670615258962
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999994442
    conservation.momentum_drift: 0.19999999999994444
    kinetic-energy.final: 1.3874054123395967e-05
    max-density.max: 1.000000000000053
    striping.max: 0.008203239422014664
  1d-two-cfl1/neighbour-qp-com/momentum/lagrangian:
    exact.l1_density@0.6: 0.10212350762744996
    exact.l1_momentum@0.6: 0.05025211353599485
    exact.inexact_outputs: 45.0
    exact.momentum_error: 2.4424906541753444e-15
    conservation.momentum_drift: 2.4147350785597155e-15
    kinetic-energy.final: 0.036596635450483764
    max-density.max: 1.0000000000005067
    striping.max: 0.01672561529111866
  1d-two-cfl1/neighbour-qp-com/momentum/limited-downwind:
    exact.l1_density@0.6: 0.075196202637153
    exact.l1_momentum@0.6: 0.047405136942668194
    exact.inexact_outputs: 45.0
    exact.momentum_error: 1.04638520070921e-14
    conservation.momentum_drift: 1.049160758270773e-14
    kinetic-energy.final: 0.03660683190813233
    max-density.max: 1.0000000000005007
    striping.max: 0.015269948986541779
  1d-two-cfl1/neighbour-qp-com/averaged/lagrangian:
    exact.l1_density@0.6: 0.046691600277222085
    exact.l1_momentum@0.6: 0.01593474695472373
    exact.inexact_outputs: 45.0
    exact.momentum_error: 7.854827899222983e-15
    conservation.momentum_drift: 7.882583474838611e-15
    kinetic-energy.final: 0.03333567393970669
    max-density.max: 1.0000000000000278
    striping.max: 0.0004978146749910761
  1d-two-cfl1/neighbour-qp-com/averaged/limited-downwind:
    exact.l1_density@0.6: 0.00484974202531688
    exact.l1_momentum@0.6: 0.0019437696754439693
    exact.inexact_outputs: 45.0
    exact.momentum_error: 1.6653345369377348e-16
    conservation.momentum_drift: 1.942890293094024e-16
    kinetic-energy.final: 0.033333682764148005
    max-density.max: 1.0000000000000038
    striping.max: 0.00041910296399424454
  1d-two-cfl1/neighbour-qp-com/subcell/lagrangian:
    exact.l1_density@0.6: 0.02660464118386696
    exact.l1_momentum@0.6: 0.01834173088904772
    exact.inexact_outputs: 45.0
    exact.momentum_error: 2.498001805406602e-16
    conservation.momentum_drift: 2.7755575615628914e-16
    kinetic-energy.final: 0.033449458496360225
    max-density.max: 1.000000000000439
    striping.max: 8.53021357253662e-16
  1d-two-cfl1/neighbour-qp-com/subcell/limited-downwind:
    exact.l1_density@0.6: 0.00022744190302586447
    exact.l1_momentum@0.6: 0.009980781923276085
    exact.inexact_outputs: 45.0
    exact.momentum_error: 1.6653345369377348e-16
    conservation.momentum_drift: 1.942890293094024e-16
    kinetic-energy.final: 0.0334228052479427
    max-density.max: 1.0000000000003622
    striping.max: 7.864079757761525e-16
  1d-two-cfl1/neighbour-lp/momentum/lagrangian:
    exact.l1_density@0.6: 0.30000000000368
    exact.l1_momentum@0.6: 0.19999999999999993
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.20000000000000004
    conservation.momentum_drift: 0.20000000000000007
    kinetic-energy.final: 1.7534906956119483e-06
    max-density.max: 1.000000000092006
    striping.max: 6.133737961988573e-12
  1d-two-cfl1/neighbour-lp/momentum/limited-downwind:
    exact.l1_density@0.6: 0.3
    exact.l1_momentum@0.6: 0.2
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999999998
    conservation.momentum_drift: 0.2
    kinetic-energy.final: 1.7534909199560662e-06
    max-density.max: 1.0000000000986542
    striping.max: 6.576946394905766e-12
  1d-two-cfl1/neighbour-lp/averaged/lagrangian:
    exact.l1_density@0.6: 0.30000000000000016
    exact.l1_momentum@0.6: 0.2
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999999998
    conservation.momentum_drift: 0.2
    kinetic-energy.final: 1.1203623309812091e-06
    max-density.max: 1.0000000000000033
    striping.max: 2.1094237467877973e-16
  1d-two-cfl1/neighbour-lp/averaged/limited-downwind:
    exact.l1_density@0.6: 0.30000000000000027
    exact.l1_momentum@0.6: 0.2
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999999998
    conservation.momentum_drift: 0.2
    kinetic-energy.final: 1.1203623309812045e-06
    max-density.max: 1.0000000000000078
    striping.max: 2.9420910152566647e-16
  1d-two-cfl1/neighbour-lp/subcell/lagrangian:
    exact.l1_density@0.6: 0.3000000000000001
    exact.l1_momentum@0.6: 0.2
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999999998
    conservation.momentum_drift: 0.2
    kinetic-energy.final: 2.7852999283951625e-06
    max-density.max: 1.000000000000002
    striping.max: 1.8133642735544223e-16
  1d-two-cfl1/neighbour-lp/subcell/limited-downwind:
    exact.l1_density@0.6: 0.30000000000000027
    exact.l1_momentum@0.6: 0.2
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.19999999999999998
    conservation.momentum_drift: 0.2
    kinetic-energy.final: 2.7852999283951485e-06
    max-density.max: 1.0000000000000093
    striping.max: 4.958996176659033e-16
  1d-two-cfl1/exact-ot/momentum/lagrangian:
    exact.l1_density@0.6: 0.3000000000036785
    exact.l1_momentum@0.6: 0.2
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.20000000000000032
    conservation.momentum_drift: 0.20000000000000034
    kinetic-energy.final: 1.7534906956531666e-06
    max-density.max: 1.000000000092007
    striping.max: 6.13398221105399e-12
  1d-two-cfl1/exact-ot/momentum/limited-downwind:
    exact.l1_density@0.6: 0.30000000000000493
    exact.l1_momentum@0.6: 0.20000000000000046
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.20000000000000004
    conservation.momentum_drift: 0.20000000000000007
    kinetic-energy.final: 1.7534909199564385e-06
    max-density.max: 1.0000000000986549
    striping.max: 6.5770685194384745e-12
  1d-two-cfl1/exact-ot/averaged/lagrangian:
    exact.l1_density@0.6: 0.3000000000000002
    exact.l1_momentum@0.6: 0.20000000000000037
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.20000000000000004
    conservation.momentum_drift: 0.20000000000000007
    kinetic-energy.final: 1.1203623309812826e-06
    max-density.max: 1.0000000000000078
    striping.max: 3.1271281860275245e-16
  1d-two-cfl1/exact-ot/averaged/limited-downwind:
    exact.l1_density@0.6: 0.3000000000000004
    exact.l1_momentum@0.6: 0.20000000000000037
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.20000000000000004
    conservation.momentum_drift: 0.20000000000000007
    kinetic-energy.final: 1.1203623309812765e-06
    max-density.max: 1.0000000000000102
    striping.max: 3.552713678800501e-16
  1d-two-cfl1/exact-ot/subcell/lagrangian:
    exact.l1_density@0.6: 0.3000000000000012
    exact.l1_momentum@0.6: 0.20000000000000037
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.2
    conservation.momentum_drift: 0.20000000000000004
    kinetic-energy.final: 2.7852999283951608e-06
    max-density.max: 1.0000000000000295
    striping.max: 1.9669451252942355e-15
  1d-two-cfl1/exact-ot/subcell/limited-downwind:
    exact.l1_density@0.6: 0.30000000000000265
    exact.l1_momentum@0.6: 0.20000000000000037
    exact.inexact_outputs: 45.0
    exact.momentum_error: 0.2
    conservation.momentum_drift: 0.20000000000000004
    kinetic-energy.final: 2.785299928395058e-06
    max-density.max: 1.0000000000000664
    striping.max: 4.418687638008123e-15
  1d-two-cfl1/isotonic-1d/momentum/lagrangian:
    exact.l1_density@0.6: 0.05589725870274414
    exact.l1_momentum@0.6: 0.020728840040067295
    exact.inexact_outputs: 44.0
    exact.momentum_error: 2.9726221484338566e-14
    conservation.momentum_drift: 2.969846590872294e-14
    kinetic-energy.final: 0.033349053439307344
    max-density.max: 1.0000000000000064
    striping.max: 0.0008986947915843387
  1d-two-cfl1/isotonic-1d/momentum/limited-downwind:
    exact.l1_density@0.6: 0.014046532388168956
    exact.l1_momentum@0.6: 0.0083111566262638
    exact.inexact_outputs: 44.0
    exact.momentum_error: 5.076494780098528e-14
    conservation.momentum_drift: 5.0737192225369654e-14
    kinetic-energy.final: 0.03334918550577764
    max-density.max: 1.000000000036459
    striping.max: 0.0010312844337027395
  1d-two-cfl1/isotonic-1d/averaged/lagrangian:
    exact.l1_density@0.6: 0.05022231081847578
    exact.l1_momentum@0.6: 0.01675933565947901
    exact.inexact_outputs: 44.0
    exact.momentum_error: 3.647082635893639e-14
    conservation.momentum_drift: 3.6443070783320763e-14
    kinetic-energy.final: 0.033333338258385824
    max-density.max: 1.0000000000942983
    striping.max: 7.436818313063161e-06
  1d-two-cfl1/isotonic-1d/averaged/limited-downwind:
    exact.l1_density@0.6: 0.0002506446345497447
    exact.l1_momentum@0.6: 0.00014575112085407402
    exact.inexact_outputs: 43.0
    exact.momentum_error: 5.90361093344427e-14
    conservation.momentum_drift: 5.900835375882707e-14
    kinetic-energy.final: 0.033333338323249896
    max-density.max: 1.0000000000695113
    striping.max: 2.128659465163348e-05
  1d-two-cfl1/isotonic-1d/subcell/lagrangian:
    exact.l1_density@0.6: 0.03428220302330733
    exact.l1_momentum@0.6: 0.011478985925369063
    exact.inexact_outputs: 44.0
    exact.momentum_error: 4.3548498140921765e-14
    conservation.momentum_drift: 4.3576253716537394e-14
    kinetic-energy.final: 0.033342070232933514
    max-density.max: 1.000000000000012
    striping.max: 8.32652043015747e-06
  1d-two-cfl1/isotonic-1d/subcell/limited-downwind:
    exact.l1_density@0.6: 6.955552736081175e-05
    exact.l1_momentum@0.6: 2.3185175868541493e-05
    exact.inexact_outputs: 44.0
    exact.momentum_error: 1.1121659149182506e-13
    conservation.momentum_drift: 1.1118883591620943e-13
    kinetic-energy.final: 0.033333333333370366
    max-density.max: 1.000000000097169
    striping.max: 0.0001750033279312835
  1d-three/neighbour-qp/momentum/lagrangian:
    exact.l1_density@0.6: 0.1210238390279918
    exact.l1_momentum@0.6: 0.10663763449100051
    exact.inexact_outputs: 12.0
    exact.momentum_error: 0.013346434380836658
    conservation.momentum_drift: 0.01334643438083677
    kinetic-energy.final: 0.12839365616790438
    max-density.max: 1.0000000000008458
    striping.max: 0.002560041397200575
  1d-three/neighbour-qp/momentum/limited-downwind:
    exact.l1_density@0.6: 0.0818651041280691
    exact.l1_momentum@0.6: 0.05954818700036116
    exact.inexact_outputs: 10.0
    exact.momentum_error: 0.009079607908302756
    conservation.momentum_drift: 0.009079607908302867
    kinetic-energy.final: 0.12815295313518124
    max-density.max: 1.0000000000004436
    striping.max: 0.0010776451262642535
  1d-three/neighbour-qp/averaged/lagrangian:
    exact.l1_density@0.6: 0.05701256324432878
    exact.l1_momentum@0.6: 0.053476129455485466
    exact.inexact_outputs: 12.0
    exact.momentum_error: 0.016217069062577805
    conservation.momentum_drift: 0.016217069062577916
    kinetic-energy.final: 0.12277391996578828
    max-density.max: 1.0000000000008797
    striping.max: 7.181103159465962e-05
  1d-three/neighbour-qp/averaged/limited-downwind:
    exact.l1_density@0.6: 0.033874970191240694
    exact.l1_momentum@0.6: 0.026506003500632258
    exact.inexact_outputs: 10.0
    exact.momentum_error: 0.005130645714814197
    conservation.momentum_drift: 0.005130645714814308
    kinetic-energy.final: 0.12994821222479888
    max-density.max: 1.0000000000921836
    striping.max: 0.000982156911725581
  1d-three/neighbour-qp/subcell/lagrangian:
    exact.l1_density@0.6: 0.0429732795807627
    exact.l1_momentum@0.6: 0.04461498233989838
    exact.inexact_outputs: 12.0
    exact.momentum_error: 0.015032789235175259
    conservation.momentum_drift: 0.01503278923517537
    kinetic-energy.final: 0.12370777432927256
    max-density.max: 1.000000000000691
    striping.max: 4.140160139933444e-05
  1d-three/neighbour-qp/subcell/limited-downwind:
    exact.l1_density@0.6: 0.008553519156308942
    exact.l1_momentum@0.6: 0.017218289451948105
    exact.inexact_outputs: 10.0
    exact.momentum_error: 0.0063498352463334795
    conservation.momentum_drift: 0.0063498352463335905
    kinetic-energy.final: 0.12922755492892227
    max-density.max: 1.000000000000904
    striping.max: 8.449361719857588e-05
  1d-three/neighbour-qp-com/momentum/lagrangian:
    exact.l1_density@0.6: 0.12286058385699326
    exact.l1_momentum@0.6: 0.11011556898575547
    exact.inexact_outputs: 12.0
    exact.momentum_error: 0.016505071983323516
    conservation.momentum_drift: 0.016505071983323627
    kinetic-energy.final: 0.12637247132588428
    max-density.max: 1.0000000000008304
    striping.max: 0.002580338920856982
  1d-three/neighbour-qp-com/momentum/limited-downwind:
    exact.l1_density@0.6: 0.08135993892565917
    exact.l1_momentum@0.6: 0.05878226457540395
    exact.inexact_outputs: 10.0
    exact.momentum_error: 0.004934880698785726
    conservation.momentum_drift: 0.004934880698785837
    kinetic-energy.final: 0.13085771925213957
    max-density.max: 1.000000000026587
    striping.max: 0.001520708240364017
  1d-three/neighbour-qp-com/averaged/lagrangian:
    exact.l1_density@0.6: 0.05408683013549757
    exact.l1_momentum@0.6: 0.03621239548618072
    exact.inexact_outputs: 12.0
    exact.momentum_error: 2.8199664825478976e-14
    conservation.momentum_drift: 2.8310687127941492e-14
    kinetic-energy.final: 0.13336773608071373
    max-density.max: 1.0000000000007123
    striping.max: 0.0002237542718970753
  1d-three/neighbour-qp-com/averaged/limited-downwind:
    exact.l1_density@0.6: 0.031372778297625505
    exact.l1_momentum@0.6: 0.022487908901170847
    exact.inexact_outputs: 10.0
    exact.momentum_error: 7.654987754790454e-14
    conservation.momentum_drift: 7.666089985036706e-14
    kinetic-energy.final: 0.1333467725217923
    max-density.max: 1.0000000000829585
    striping.max: 0.0009508377770694298
  1d-three/neighbour-qp-com/subcell/lagrangian:
    exact.l1_density@0.6: 0.04039667143950996
    exact.l1_momentum@0.6: 0.03646366955477175
    exact.inexact_outputs: 12.0
    exact.momentum_error: 3.1086244689504383e-15
    conservation.momentum_drift: 3.219646771412954e-15
    kinetic-energy.final: 0.1335426428274128
    max-density.max: 1.0000000000009326
    striping.max: 0.0002237593925487502
  1d-three/neighbour-qp-com/subcell/limited-downwind:
    exact.l1_density@0.6: 0.0005980836982333895
    exact.l1_momentum@0.6: 0.01003480445030313
    exact.inexact_outputs: 10.0
    exact.momentum_error: 8.326672684688674e-16
    conservation.momentum_drift: 7.216449660063518e-16
    kinetic-energy.final: 0.1334264353167604
    max-density.max: 1.0000000000009368
    striping.max: 0.00010162601626030147
  1d-three/neighbour-lp/momentum/lagrangian:
    exact.l1_density@0.6: 0.600000000001041
    exact.l1_momentum@0.6: 0.4002018961162003
    exact.inexact_outputs: 12.0
    exact.momentum_error: 0.4000001518826949
    conservation.momentum_drift: 0.400000151882695
    kinetic-energy.final: 1.4245900348721904e-06
    max-density.max: 1.0000000000585723
    striping.max: 4.140160139932889e-05
  1d-three/neighbour-lp/momentum/limited-downwind:
    exact.l1_density@0.6: 0.6
    exact.l1_momentum@0.6: 0.4001634290602487
    exact.inexact_outputs: 9.0
    exact.momentum_error: 0.40000000000241687
    conservation.momentum_drift: 0.400000000002417
    kinetic-energy.final: 1.5841326315152142e-06
    max-density.max: 1.0000000000997005
    striping.max: 3.1509702254813496e-12
  1d-three/neighbour-lp/averaged/lagrangian:
    exact.l1_density@0.6: 0.15584445870579752
    exact.l1_momentum@0.6: 0.15923173676560307
    exact.inexact_outputs: 12.0
    exact.momentum_error: 0.09893511834142649
    conservation.momentum_drift: 0.0989351183414266
    kinetic-energy.final: 0.07969108158976627
    max-density.max: 1.0000000000000013
    striping.max: 0.00682656196759794
  1d-three/neighbour-lp/averaged/limited-downwind:
    exact.l1_density@0.6: 0.6000000000000004
    exact.l1_momentum@0.6: 0.4006736380458771
    exact.inexact_outputs: 9.0
    exact.momentum_error: 0.3999999999999998
    conservation.momentum_drift: 0.3999999999999999
    kinetic-energy.final: 1.0445237184778876e-05
    max-density.max: 1.0000000000002096
    striping.max: 4.085620730620576e-15
  1d-three/neighbour-lp/subcell/lagrangian:
    exact.l1_density@0.6: 1.0474159021971066
    exact.l1_momentum@0.6: 0.6776434119865763
    exact.inexact_outputs: 12.0
    exact.momentum_error: 1.581195654849196
    conservation.momentum_drift: 1.5811956548491963
    kinetic-energy.final: 0.1096997230920835
    max-density.max: 1.0
    striping.max: 0.00020445396339885402
  1d-three/neighbour-lp/subcell/limited-downwind:
    exact.l1_density@0.6: 1.083672955563681
    exact.l1_momentum@0.6: 1.144607209655609
    exact.inexact_outputs: 9.0
    exact.momentum_error: 1.4120725416947564
    conservation.momentum_drift: 1.4120725416947564
    kinetic-energy.final: 0.5798680801969184
    max-density.max: 1.0000000000134444
    striping.max: 0.0017486695432458038
  1d-three/exact-ot/momentum/lagrangian:
    exact.l1_density@0.6: 0.5999999999999992
    exact.l1_momentum@0.6: 0.4002018965600358
    exact.inexact_outputs: 12.0
    exact.momentum_error: 0.4000001518834384
    conservation.momentum_drift: 0.4000001518834385
    kinetic-energy.final: 1.4245916960398163e-06
    max-density.max: 1.0000000000000087
    striping.max: 4.140160139932889e-05
  1d-three/exact-ot/momentum/limited-downwind:
    exact.l1_density@0.6: 0.6000000000000021
    exact.l1_momentum@0.6: 0.4001634290613997
    exact.inexact_outputs: 9.0
    exact.momentum_error: 0.4000000000024652
    conservation.momentum_drift: 0.40000000000246533
    kinetic-energy.final: 1.5841326452635756e-06
    max-density.max: 1.0000000000996079
    striping.max: 3.1952163137560775e-12
  1d-three/exact-ot/averaged/lagrangian:
    exact.l1_density@0.6: 0.3881834041692544
    exact.l1_momentum@0.6: 0.33136906793197085
    exact.inexact_outputs: 12.0
    exact.momentum_error: 0.2809454060972291
    conservation.momentum_drift: 0.28094540609722923
    kinetic-energy.final: 0.013236894275305104
    max-density.max: 1.0000000000948883
    striping.max: 0.005735122798368436
  1d-three/exact-ot/averaged/limited-downwind:
    exact.l1_density@0.6: 0.6000000000000075
    exact.l1_momentum@0.6: 0.40067363804587713
    exact.inexact_outputs: 9.0
    exact.momentum_error: 0.3999999999999996
    conservation.momentum_drift: 0.3999999999999997
    kinetic-energy.final: 1.0445237184779774e-05
    max-density.max: 1.0000000000003584
    striping.max: 3.533654850211103e-14
  1d-three/exact-ot/subcell/lagrangian:
    exact.l1_density@0.6: 0.9302955461748593
    exact.l1_momentum@0.6: 0.8131855230081549
    exact.inexact_outputs: 12.0
    exact.momentum_error: 1.622334612091053
    conservation.momentum_drift: 1.622334612091053
    kinetic-energy.final: 0.26467801964842913
    max-density.max: 1.0000000000000004
    striping.max: 4.140160139932889e-05
  1d-three/exact-ot/subcell/limited-downwind:
    exact.l1_density@0.6: 1.1092228979921204
    exact.l1_momentum@0.6: 0.9294483682611334
    exact.inexact_outputs: 9.0
    exact.momentum_error: 1.4077306555396443
    conservation.momentum_drift: 1.4077306555396443
    kinetic-energy.final: 0.27809965730303754
    max-density.max: 1.0000000000000002
    striping.max: 0.0017439689857439776
  1d-three/isotonic-1d/momentum/lagrangian:
    exact.l1_density@0.6: 0.05380354559455766
    exact.l1_momentum@0.6: 0.036013898135579814
    exact.inexact_outputs: 12.0
    exact.momentum_error: 2.7122748491592574e-13
    conservation.momentum_drift: 2.7111646261346323e-13
    kinetic-energy.final: 0.13336833303347276
    max-density.max: 1.000000000000012
    striping.max: 0.00017088017664837658
  1d-three/isotonic-1d/momentum/limited-downwind:
    exact.l1_density@0.6: 0.010989911781750706
    exact.l1_momentum@0.6: 0.008095065530421684
    exact.inexact_outputs: 10.0
    exact.momentum_error: 5.467848396278896e-14
    conservation.momentum_drift: 5.4567461660326444e-14
    kinetic-energy.final: 0.13333509864014662
    max-density.max: 1.000000000089109
    striping.max: 0.00021156495942531995
  1d-three/isotonic-1d/averaged/lagrangian:
    exact.l1_density@0.6: 0.05397393788486985
    exact.l1_momentum@0.6: 0.036137333027054054
    exact.inexact_outputs: 12.0
    exact.momentum_error: 1.5143442055887135e-13
    conservation.momentum_drift: 1.5154544286133387e-13
    kinetic-energy.final: 0.13336788702555707
    max-density.max: 1.000000000000012
    striping.max: 0.00017080269222938076
  1d-three/isotonic-1d/averaged/limited-downwind:
    exact.l1_density@0.6: 0.014332732046545239
    exact.l1_momentum@0.6: 0.010227179502644098
    exact.inexact_outputs: 10.0
    exact.momentum_error: 9.453549054683208e-14
    conservation.momentum_drift: 9.46465128492946e-14
    kinetic-energy.final: 0.1333353729543631
    max-density.max: 1.0000000000968
    striping.max: 0.00021778544267559246
  1d-three/isotonic-1d/subcell/lagrangian:
    exact.l1_density@0.6: 0.05428034622015938
    exact.l1_momentum@0.6: 0.03635891515451101
    exact.inexact_outputs: 12.0
    exact.momentum_error: 2.057243264630415e-13
    conservation.momentum_drift: 2.05613304160579e-13
    kinetic-energy.final: 0.13336715450933231
    max-density.max: 1.000000000000012
    striping.max: 0.00017109891202578
  1d-three/isotonic-1d/subcell/limited-downwind:
    exact.l1_density@0.6: 0.018179037775318558
    exact.l1_momentum@0.6: 0.013121656506745877
    exact.inexact_outputs: 10.0
    exact.momentum_error: 1.7685852782278744e-13
    conservation.momentum_drift: 1.7674750552032492e-13
    kinetic-energy.final: 0.13333677982459644
    max-density.max: 1.0000000000953282
    striping.max: 0.0003205435983195374
  2d-squares/neighbour-qp/momentum/lagrangian:
    conservation.momentum_drift: 1.2080640584336956e-15
    kinetic-energy.final: 0.4075642015909829
    max-density.max: 1.0000000000000513
    dust.max: 0.042980814277691196
    striping.max: 0.0606597306185723
    symmetry.density: 1.6614487563515468e-13
    symmetry.momentum: 3.3228975127030935e-13
    dust.walls: 0.03744453093492417
    dust.max_speed: 4.4361444242133485
  2d-squares/neighbour-qp/momentum/limited-downwind:
    conservation.momentum_drift: 1.4210854715202006e-16
    kinetic-energy.final: 0.43556547610332735
    max-density.max: 1.000000000000005
    dust.max: 0.0447189805240987
    striping.max: 0.0517476025393211
    symmetry.density: 1.1879386363489175e-14
    symmetry.momentum: 1.1546319456101628e-14
    dust.walls: 0.03675896602323059
    dust.max_speed: 4.442159079489063
  2d-squares/neighbour-qp/averaged/lagrangian:
    conservation.momentum_drift: 1.42130318000428e-15
    kinetic-energy.final: 0.5041801036362226
    max-density.max: 1.0000000000000513
    dust.max: 0.02
    striping.max: 0.00010751164974626266
    symmetry.density: 7.810418978237976e-14
    symmetry.momentum: 1.0469403122215226e-13
    dust.walls: 0.0007788542568781809
    dust.max_speed: 1.5059528258662616
  2d-squares/neighbour-qp/averaged/limited-downwind:
    conservation.momentum_drift: 1.4368604704124725e-16
    kinetic-energy.final: 0.5668535795215769
    max-density.max: 1.000000000000005
    dust.max: 0.0511499670014058
    striping.max: 0.0018767473863863396
    symmetry.density: 7.549516567451064e-15
    symmetry.momentum: 1.0186296250935811e-14
    dust.walls: 2.220446049250313e-16
    dust.max_speed: 1.62685968396272
  2d-squares/neighbour-qp/subcell/lagrangian:
    conservation.momentum_drift: 2.486900133113051e-15
    kinetic-energy.final: 0.2617123690423732
    max-density.max: 1.000000000000065
    dust.max: 0.0
    striping.max: 1.011389788853844e-15
    symmetry.density: 5.473399511402022e-14
    symmetry.momentum: 3.064215547965432e-14
    dust.walls: 4.2354863283300404e-08
    dust.max_speed: 1.0
  2d-squares/neighbour-qp/subcell/limited-downwind:
    conservation.momentum_drift: 2.9843626120080712e-15
    kinetic-energy.final: 0.24880053359377005
    max-density.max: 1.0000000000000784
    dust.max: 0.0
    striping.max: 2.6781354911520337e-15
    symmetry.density: 2.708944180085382e-14
    symmetry.momentum: 1.5126788710517758e-14
    dust.walls: 2.220446049250313e-16
    dust.max_speed: 1.0
  2d-squares/neighbour-qp-4/momentum/lagrangian:
    conservation.momentum_drift: 1.4210854715202006e-16
    kinetic-energy.final: 0.4216161974137085
    max-density.max: 1.0000000000000526
    dust.max: 0.04274190904297725
    striping.max: 0.06200298973370605
    symmetry.density: 2.1094237467877974e-15
    symmetry.momentum: 1.3877787807814457e-15
    dust.walls: 0.03587513660789321
    dust.max_speed: 4.0198109392205446
  2d-squares/neighbour-qp-4/momentum/limited-downwind:
    conservation.momentum_drift: 3.0178734876121465e-14
    kinetic-energy.final: 0.45384653450969914
    max-density.max: 1.000000000000206
    dust.max: 0.04452373348245693
    striping.max: 0.059277541308046515
    symmetry.density: 1.012264144034658e-11
    symmetry.momentum: 1.7107083111200794e-11
    dust.walls: 0.03631506282091668
    dust.max_speed: 4.023372897910761
  2d-squares/neighbour-qp-4/averaged/lagrangian:
    conservation.momentum_drift: 1.4326340277758927e-16
    kinetic-energy.final: 0.5014362847468616
    max-density.max: 1.000000000000157
    dust.max: 0.0
    striping.max: 0.0002936007801033032
    symmetry.density: 1.2212453270876722e-15
    symmetry.momentum: 1.7763568394002505e-15
    dust.walls: 0.0003092136410304258
    dust.max_speed: 1.3821904012781718
  2d-squares/neighbour-qp-4/averaged/limited-downwind:
    conservation.momentum_drift: 8.258474994333678e-15
    kinetic-energy.final: 0.5537130004897765
    max-density.max: 1.000000000000206
    dust.max: 0.0
    striping.max: 0.0016441856968768336
    symmetry.density: 4.439781875476001e-13
    symmetry.momentum: 5.830891325331322e-13
    dust.walls: 0.0
    dust.max_speed: 1.4406507899409553
  2d-squares/neighbour-qp-4/subcell/lagrangian:
    conservation.momentum_drift: 7.464775631013966e-16
    kinetic-energy.final: 0.29850913216093644
    max-density.max: 1.0000000000000764
    dust.max: 0.017311584230312326
    striping.max: 4.4061716081289506e-15
    symmetry.density: 2.7755575615628914e-15
    symmetry.momentum: 1.887379141862766e-15
    dust.walls: 0.0006950728661351269
    dust.max_speed: 1.5263810026661064
  2d-squares/neighbour-qp-4/subcell/limited-downwind:
    conservation.momentum_drift: 7.51316690473746e-15
    kinetic-energy.final: 0.30738307728311565
    max-density.max: 1.000000000000207
    dust.max: 0.017421215683798997
    striping.max: 3.649858193455202e-15
    symmetry.density: 1.003530591958679e-12
    symmetry.momentum: 1.2172485241990216e-12
    dust.walls: 0.0
    dust.max_speed: 1.5350185900555318
  2d-squares/neighbour-qp-com/momentum/lagrangian:
    conservation.momentum_drift: 1.4210854715202006e-16
    kinetic-energy.final: 0.4075642015909754
    max-density.max: 1.0000000000001639
    dust.max: 0.04298081427769163
    striping.max: 0.0606597306185777
    symmetry.density: 1.5543122344752192e-15
    symmetry.momentum: 1.3322676295501878e-15
    dust.walls: 0.037444530934925835
    dust.max_speed: 4.436144424213335
  2d-squares/neighbour-qp-com/momentum/limited-downwind:
    conservation.momentum_drift: 2.8511999961288563e-16
    kinetic-energy.final: 0.4355654761033514
    max-density.max: 1.0000000000000266
    dust.max: 0.044718980524098985
    striping.max: 0.05174760253932705
    symmetry.density: 8.104572568612411e-12
    symmetry.momentum: 2.946282107174625e-12
    dust.walls: 0.03675896602323214
    dust.max_speed: 4.442159079489063
  2d-squares/neighbour-qp-com/averaged/lagrangian:
    conservation.momentum_drift: 3.001838044018761e-16
    kinetic-energy.final: 0.5041801036362268
    max-density.max: 1.0000000000001021
    dust.max: 0.02
    striping.max: 0.00010751164974377504
    symmetry.density: 3.2951419370874646e-13
    symmetry.momentum: 2.5868196473766147e-13
    dust.walls: 0.0007788542568779588
    dust.max_speed: 1.5059528258662702
  2d-squares/neighbour-qp-com/averaged/limited-downwind:
    conservation.momentum_drift: 2.842455947803902e-16
    kinetic-energy.final: 0.5668535795216162
    max-density.max: 1.0000000000001241
    dust.max: 0.051149967001404506
    striping.max: 0.0018767473863787309
    symmetry.density: 6.602496327445806e-13
    symmetry.momentum: 2.1593837828959295e-12
    dust.walls: 3.3306690738754696e-16
    dust.max_speed: 1.626859683962599
  2d-squares/neighbour-qp-com/subcell/lagrangian:
    conservation.momentum_drift: 1.3821155233422542e-15
    kinetic-energy.final: 0.26171236904232603
    max-density.max: 1.000000000000882
    dust.max: 0.0
    striping.max: 1.711892553728163e-14
    symmetry.density: 5.316858064929875e-13
    symmetry.momentum: 3.4006131244268545e-13
    dust.walls: 4.23548631722781e-08
    dust.max_speed: 1.0
  2d-squares/neighbour-qp-com/subcell/limited-downwind:
    conservation.momentum_drift: 1.350066901694023e-15
    kinetic-energy.final: 0.2488005335937449
    max-density.max: 1.0000000000008598
    dust.max: 0.0
    striping.max: 1.70086249507483e-14
    symmetry.density: 7.815970093361102e-14
    symmetry.momentum: 5.562217353372034e-14
    dust.walls: 2.220446049250313e-16
    dust.max_speed: 1.0
  2d-squares/neighbour-lp/momentum/lagrangian:
    conservation.momentum_drift: 0.07293686126187188
    kinetic-energy.final: 1.5052573324196212
    max-density.max: 1.0
    dust.max: 0.46185203717991286
    striping.max: 0.13962577807050347
    symmetry.density: 0.9745003155709087
    symmetry.momentum: 2.50135
    dust.walls: 0.1425560656073933
    dust.max_speed: 4.031392754559255
  2d-squares/neighbour-lp/momentum/limited-downwind:
    conservation.momentum_drift: 0.3551093577703638
    kinetic-energy.final: 1.6627543975798917
    max-density.max: 1.0
    dust.max: 0.5313329123899414
    striping.max: 0.15278325200038534
    symmetry.density: 1.0
    symmetry.momentum: 2.2357286364075106
    dust.walls: 0.15201588807953004
    dust.max_speed: 4.053833942249983
  2d-squares/neighbour-lp/averaged/lagrangian:
    conservation.momentum_drift: 0.33915728295739644
    kinetic-energy.final: 0.8949428046562249
    max-density.max: 1.0
    dust.max: 0.22448468473712238
    striping.max: 0.0808762425947881
    symmetry.density: 0.9999999925494194
    symmetry.momentum: 2.0213230780578177
    dust.walls: 0.08333052231100924
    dust.max_speed: 2.4191572364470098
  2d-squares/neighbour-lp/averaged/limited-downwind:
    conservation.momentum_drift: 0.41906023986381064
    kinetic-energy.final: 1.2094679220870321
    max-density.max: 1.0
    dust.max: 0.3412187123698546
    striping.max: 0.09331320781446484
    symmetry.density: 1.0
    symmetry.momentum: 2.2241639182144812
    dust.walls: 0.09125977366313764
    dust.max_speed: 2.30017045874846
  2d-squares/neighbour-lp/subcell/lagrangian:
    conservation.momentum_drift: 0.48932450827936286
    kinetic-energy.final: 0.6732085486289796
    max-density.max: 1.0
    dust.max: 0.08878283514492755
    striping.max: 0.032426385437982874
    symmetry.density: 0.9999930319898888
    symmetry.momentum: 2.1680166666666665
    dust.walls: 0.021743025371931846
    dust.max_speed: 2.2864364328899924
  2d-squares/neighbour-lp/subcell/limited-downwind:
    conservation.momentum_drift: 0.5253048433474544
    kinetic-energy.final: 0.6923749141167124
    max-density.max: 1.0
    dust.max: 0.1075
    striping.max: 0.0286492071958053
    symmetry.density: 1.0
    symmetry.momentum: 1.780558094109101
    dust.walls: 0.013073522110244706
    dust.max_speed: 2.210180565167657
  2d-squares/exact-ot/momentum/lagrangian:
    conservation.momentum_drift: 0.2640261561571763
    kinetic-energy.final: 1.4121252216479814
    max-density.max: 1.0000000000000007
    dust.max: 0.42402394445345276
    striping.max: 0.11651174631261585
    symmetry.density: 0.99951171875
    symmetry.momentum: 2.5013500000000017
    dust.walls: 0.09821878313060639
    dust.max_speed: 4.053074309531898
  2d-squares/exact-ot/momentum/limited-downwind:
    conservation.momentum_drift: 0.20209384824700105
    kinetic-energy.final: 1.7299311288753323
    max-density.max: 1.0000000000000004
    dust.max: 0.442058776857076
    striping.max: 0.15568918505969637
    symmetry.density: 1.0000000000000002
    symmetry.momentum: 2.664333320878421
    dust.walls: 0.11035206653682195
    dust.max_speed: 4.046794980918021
  2d-squares/exact-ot/averaged/lagrangian:
    conservation.momentum_drift: 0.2292855864497457
    kinetic-energy.final: 0.7981352470945784
    max-density.max: 1.0
    dust.max: 0.20691973946823003
    striping.max: 0.06548037180018715
    symmetry.density: 0.9909079302511201
    symmetry.momentum: 2.2285962694642985
    dust.walls: 0.06692850378018533
    dust.max_speed: 2.961903676607335
  2d-squares/exact-ot/averaged/limited-downwind:
    conservation.momentum_drift: 0.6260294669590023
    kinetic-energy.final: 1.302779848156052
    max-density.max: 1.0000000000000004
    dust.max: 0.3417799524890858
    striping.max: 0.06812500778307831
    symmetry.density: 1.0000000000000002
    symmetry.momentum: 2.676513194667252
    dust.walls: 0.08161030407078051
    dust.max_speed: 2.9619036766073346
  2d-squares/exact-ot/subcell/lagrangian:
    conservation.momentum_drift: 0.5594658120346757
    kinetic-energy.final: 0.9116352516788778
    max-density.max: 1.0000000000000004
    dust.max: 0.13428957836586375
    striping.max: 0.04827082966102321
    symmetry.density: 0.9997261782588069
    symmetry.momentum: 2.1411349462365608
    dust.walls: 0.03529698714833862
    dust.max_speed: 2.487200669663029
  2d-squares/exact-ot/subcell/limited-downwind:
    conservation.momentum_drift: 1.0512393175890957
    kinetic-energy.final: 1.1088440307787633
    max-density.max: 1.0000000000000002
    dust.max: 0.1547794748791793
    striping.max: 0.08388924482085594
    symmetry.density: 1.0000000000000002
    symmetry.momentum: 2.6021152457873526
    dust.walls: 0.05535307785699117
    dust.max_speed: 3.5632805535012544
  2d-box-disc/neighbour-qp/momentum/lagrangian:
    conservation.momentum_drift: 0.00019010965711374102
    kinetic-energy.final: 0.17246740652398404
    max-density.max: 1.0000000000000688
    dust.max: 0.0
    striping.max: 0.12949139204856283
    symmetry.density: 0.9981441588774121
    symmetry.momentum: 1.3441180344189767
    dust.walls: 2.812955113284943e-08
    dust.max_speed: 1.4860760718133093
  2d-box-disc/neighbour-qp/momentum/limited-downwind:
    conservation.momentum_drift: 0.004100429633988069
    kinetic-energy.final: 0.2226725350598125
    max-density.max: 1.0000000000000882
    dust.max: 0.07967814003996364
    striping.max: 0.09656589012726319
    symmetry.density: 1.0
    symmetry.momentum: 1.7309068878059557
    dust.walls: 0.0007938120695057949
    dust.max_speed: 14.209267826272551
  2d-box-disc/neighbour-qp/averaged/lagrangian:
    conservation.momentum_drift: 0.0004972007112304595
    kinetic-energy.final: 0.16176937387162393
    max-density.max: 1.0000000000000688
    dust.max: 0.0
    striping.max: 0.04469145143701456
    symmetry.density: 0.9999999016630411
    symmetry.momentum: 1.3860644761029195
    dust.walls: 2.808567722833999e-08
    dust.max_speed: 1.0
  2d-box-disc/neighbour-qp/averaged/limited-downwind:
    conservation.momentum_drift: 0.0026429499421889943
    kinetic-energy.final: 0.15722391076587577
    max-density.max: 1.0000000000001077
    dust.max: 0.0
    striping.max: 0.02758911145106321
    symmetry.density: 1.0000000000000007
    symmetry.momentum: 1.6848125444723114
    dust.walls: 5.551115123125783e-16
    dust.max_speed: 1.149851587820887
  2d-box-disc/neighbour-qp/subcell/lagrangian:
    conservation.momentum_drift: 0.002035754160047185
    kinetic-energy.final: 0.1539353053756257
    max-density.max: 1.0000000000000688
    dust.max: 0.0
    striping.max: 0.04469145143701456
    symmetry.density: 0.9999975008774616
    symmetry.momentum: 1.4456729014245742
    dust.walls: 2.808561150313693e-08
    dust.max_speed: 1.0
  2d-box-disc/neighbour-qp/subcell/limited-downwind:
    conservation.momentum_drift: 0.019511819503656623
    kinetic-energy.final: 0.12977399678293042
    max-density.max: 1.0000000000001203
    dust.max: 0.0
    striping.max: 0.02758911145106321
    symmetry.density: 1.0000000000000013
    symmetry.momentum: 1.7465745687194514
    dust.walls: 5.551115123125783e-16
    dust.max_speed: 1.0
  2d-box-disc/neighbour-qp-4/momentum/lagrangian:
    conservation.momentum_drift: 0.00030640561456892797
    kinetic-energy.final: 0.16547649538562578
    max-density.max: 1.000000000000082
    dust.max: 0.006827064262864769
    striping.max: 0.09282075565100818
    symmetry.density: 0.9904797168920889
    symmetry.momentum: 1.2703047276233488
    dust.walls: 2.8090445303163847e-08
    dust.max_speed: 2.2140981534214443
  2d-box-disc/neighbour-qp-4/momentum/limited-downwind:
    conservation.momentum_drift: 0.0014352961555001394
    kinetic-energy.final: 0.2563617395603131
    max-density.max: 1.000000000000105
    dust.max: 0.08245899992588401
    striping.max: 0.13405583484855343
    symmetry.density: 1.0
    symmetry.momentum: 1.7435559685432516
    dust.walls: 3.253965343141818e-05
    dust.max_speed: 9.27043220525305
  2d-box-disc/neighbour-qp-4/averaged/lagrangian:
    conservation.momentum_drift: 0.0004104324573209297
    kinetic-energy.final: 0.16774127543878928
    max-density.max: 1.000000000000082
    dust.max: 0.0
    striping.max: 0.04485765137525991
    symmetry.density: 0.9999999995190197
    symmetry.momentum: 1.258616656142001
    dust.walls: 2.8089100378991816e-08
    dust.max_speed: 1.0
  2d-box-disc/neighbour-qp-4/averaged/limited-downwind:
    conservation.momentum_drift: 0.0036054397969383077
    kinetic-energy.final: 0.19219531700297093
    max-density.max: 1.0000000000001101
    dust.max: 0.0
    striping.max: 0.02758911145106321
    symmetry.density: 1.0000000000000047
    symmetry.momentum: 1.642793223440413
    dust.walls: 5.551115123125783e-16
    dust.max_speed: 1.1638168935972282
  2d-box-disc/neighbour-qp-4/subcell/lagrangian:
    conservation.momentum_drift: 0.0016732620999237542
    kinetic-energy.final: 0.14932197857536605
    max-density.max: 1.000000000000082
    dust.max: 0.0
    striping.max: 0.04485765137525991
    symmetry.density: 0.9999999970166248
    symmetry.momentum: 1.5239556578651283
    dust.walls: 2.8089956805033012e-08
    dust.max_speed: 1.0
  2d-box-disc/neighbour-qp-4/subcell/limited-downwind:
    conservation.momentum_drift: 0.016923456434964738
    kinetic-energy.final: 0.12032705675282915
    max-density.max: 1.0000000000001332
    dust.max: 0.0
    striping.max: 0.02758911145106321
    symmetry.density: 1.0000000000000007
    symmetry.momentum: 1.720684482466662
    dust.walls: 5.551115123125783e-16
    dust.max_speed: 1.0
  2d-box-disc/neighbour-qp-com/momentum/lagrangian:
    conservation.momentum_drift: 8.989235489989309e-09
    kinetic-energy.final: 0.17225747048106801
    max-density.max: 1.0000000000000786
    dust.max: 0.0
    striping.max: 0.12894969158674474
    symmetry.density: 0.9981338675299073
    symmetry.momentum: 1.3442093089176521
    dust.walls: 2.812956378939191e-08
    dust.max_speed: 1.4863348555252252
  2d-box-disc/neighbour-qp-com/momentum/limited-downwind:
    conservation.momentum_drift: 0.0036116873479113986
    kinetic-energy.final: 0.22683243086126098
    max-density.max: 1.0000000000001006
    dust.max: 0.07174779155033038
    striping.max: 0.09277755442587013
    symmetry.density: 1.0
    symmetry.momentum: 1.7286899812761893
    dust.walls: 0.0007810222822877133
    dust.max_speed: 16.303798917054433
  2d-box-disc/neighbour-qp-com/averaged/lagrangian:
    conservation.momentum_drift: 8.961578838428383e-09
    kinetic-energy.final: 0.16180358597867533
    max-density.max: 1.0000000000000786
    dust.max: 0.0
    striping.max: 0.04469145143701509
    symmetry.density: 0.999999810344704
    symmetry.momentum: 1.386419787734014
    dust.walls: 2.808567045597954e-08
    dust.max_speed: 1.0
  2d-box-disc/neighbour-qp-com/averaged/limited-downwind:
    conservation.momentum_drift: 8.97008514947953e-16
    kinetic-energy.final: 0.15709419545504671
    max-density.max: 1.0000000000001006
    dust.max: 0.0
    striping.max: 0.02758911145106321
    symmetry.density: 1.0000000000000007
    symmetry.momentum: 1.6867812092892205
    dust.walls: 1.5543122344752192e-15
    dust.max_speed: 1.1514010160621289
  2d-box-disc/neighbour-qp-com/subcell/lagrangian:
    conservation.momentum_drift: 8.961537449622e-09
    kinetic-energy.final: 0.15384165424453047
    max-density.max: 1.0000000000000786
    dust.max: 0.0
    striping.max: 0.04469145143701509
    symmetry.density: 0.9999971868751587
    symmetry.momentum: 1.4411569551272618
    dust.walls: 2.8085613612560678e-08
    dust.max_speed: 1.0
  2d-box-disc/neighbour-qp-com/subcell/limited-downwind:
    conservation.momentum_drift: 4.575691855180953e-15
    kinetic-energy.final: 0.128492164231693
    max-density.max: 1.0000000000001006
    dust.max: 0.0
    striping.max: 0.02758911145106321
    symmetry.density: 1.0
    symmetry.momentum: 1.7224497121428142
    dust.walls: 5.551115123125783e-16
    dust.max_speed: 1.0
  2d-box-disc/neighbour-lp/momentum/lagrangian:
    conservation.momentum_drift: 0.16534030508999925
    kinetic-energy.final: 0.3978920905764246
    max-density.max: 1.0
    dust.max: 0.1858606169975034
    striping.max: 0.2178606180739486
    symmetry.density: 0.9888987986184808
    symmetry.momentum: 2.174981632904373
    dust.walls: 6.007532937779558e-08
    dust.max_speed: 6.320870914570938
  2d-box-disc/neighbour-lp/momentum/limited-downwind:
    conservation.momentum_drift: 0.22749608676762248
    kinetic-energy.final: 0.5547346924406846
    max-density.max: 1.0
    dust.max: 0.3039346318617671
    striping.max: 0.2510909803607227
    symmetry.density: 1.0
    symmetry.momentum: 3.8595298014789874
    dust.walls: 2.1094237467877974e-15
    dust.max_speed: 9.164533902122294
  2d-box-disc/neighbour-lp/averaged/lagrangian:
    conservation.momentum_drift: 0.12808473685142177
    kinetic-energy.final: 0.15781178705024893
    max-density.max: 1.0
    dust.max: 0.0
    striping.max: 0.06291374495191365
    symmetry.density: 0.9999990110338468
    symmetry.momentum: 1.707558137552907
    dust.walls: 2.809105681400581e-08
    dust.max_speed: 1.1885368838605956
  2d-box-disc/neighbour-lp/averaged/limited-downwind:
    conservation.momentum_drift: 0.1152052183145204
    kinetic-energy.final: 0.19806053759496656
    max-density.max: 1.0
    dust.max: 0.022453834103492127
    striping.max: 0.17019820795360252
    symmetry.density: 1.0
    symmetry.momentum: 2.823212362315145
    dust.walls: 3.3306690738754696e-16
    dust.max_speed: 1.824493208039552
  2d-box-disc/neighbour-lp/subcell/lagrangian:
    conservation.momentum_drift: 0.3634880981889112
    kinetic-energy.final: 0.2097056431539027
    max-density.max: 1.0
    dust.max: 0.0
    striping.max: 0.04960549665367701
    symmetry.density: 0.9999999923694911
    symmetry.momentum: 1.4928263291078934
    dust.walls: 2.8091356463200157e-08
    dust.max_speed: 1.2154001763013114
  2d-box-disc/neighbour-lp/subcell/limited-downwind:
    conservation.momentum_drift: 0.590755712018173
    kinetic-energy.final: 0.36517001736038684
    max-density.max: 1.0
    dust.max: 0.09757844863709628
    striping.max: 0.1139134887580102
    symmetry.density: 1.0
    symmetry.momentum: 2.5726981241686353
    dust.walls: 7.771561172376096e-16
    dust.max_speed: 1.942318469197422
  2d-box-disc/exact-ot/momentum/lagrangian:
    conservation.momentum_drift: 0.6453927439383813
    kinetic-energy.final: 1.1056503233229644
    max-density.max: 1.0000000000000002
    dust.max: 0.331757094661712
    striping.max: 0.12688971610870933
    symmetry.density: 1.0
    symmetry.momentum: 3.5286993849041535
    dust.walls: 0.00010450216599189321
    dust.max_speed: 6.715554254371251
  2d-box-disc/exact-ot/momentum/limited-downwind:
    conservation.momentum_drift: 0.508031913860679
    kinetic-energy.final: 1.8056793646938039
    max-density.max: 1.0
    dust.max: 0.47802286912078584
    striping.max: 0.3611003089209121
    symmetry.density: 1.0
    symmetry.momentum: 5.63654837049348
    dust.walls: 0.01379347562049249
    dust.max_speed: 10.449374990464834
  2d-box-disc/exact-ot/averaged/lagrangian:
    conservation.momentum_drift: 0.14145923662782167
    kinetic-energy.final: 0.1826200411266109
    max-density.max: 1.0000000000000002
    dust.max: 0.016960855677726948
    striping.max: 0.04735065044892961
    symmetry.density: 0.9999991255433691
    symmetry.momentum: 2.0667309870905197
    dust.walls: 2.8091821757669777e-08
    dust.max_speed: 1.5317793929505876
  2d-box-disc/exact-ot/averaged/limited-downwind:
    conservation.momentum_drift: 0.2449179113661592
    kinetic-energy.final: 0.22189685335689713
    max-density.max: 1.0000000000000002
    dust.max: 0.07956157401037109
    striping.max: 0.1643843830104448
    symmetry.density: 1.0000000000000002
    symmetry.momentum: 2.6744627485975005
    dust.walls: 2.6645352591003757e-15
    dust.max_speed: 2.5411958087913944
  2d-box-disc/exact-ot/subcell/lagrangian:
    conservation.momentum_drift: 0.2700026559602409
    kinetic-energy.final: 0.23201169775519706
    max-density.max: 1.0000000000000002
    dust.max: 0.0
    striping.max: 0.05584118772427503
    symmetry.density: 0.9736339366172438
    symmetry.momentum: 1.8047612121485623
    dust.walls: 2.8091876158597984e-08
    dust.max_speed: 1.3935853960457167
  2d-box-disc/exact-ot/subcell/limited-downwind:
    conservation.momentum_drift: 0.3924712807462899
    kinetic-energy.final: 0.2910016815341584
    max-density.max: 1.0000000000000002
    dust.max: 0.06634208886773987
    striping.max: 0.09701196377210486
    symmetry.density: 1.0000000000000002
    symmetry.momentum: 2.3994062990521345
    dust.walls: 2.6645352591003757e-15
    dust.max_speed: 1.8504357691146067
