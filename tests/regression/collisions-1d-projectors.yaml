# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/collisions-1d-projectors.yaml -o DIR, and say in the commit what moved and why.
study: collisions-1d-projectors
columns:
- exact.l1_density@0.3
- exact.l1_momentum@0.3
- exact.l1_density@0.6
- exact.l1_momentum@0.6
- exact.inexact_outputs
- exact.first_inexact_t
- exact.last_inexact_t
- exact.momentum_error
- exact.collisions
- conservation.mass_drift
- conservation.momentum_drift
- kinetic-energy.initial
- kinetic-energy.final
- kinetic-energy.ratio
- kinetic-energy.largest_increase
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
  exact.first_inexact_t:
    abs: 1.0e-09
    rel: 0
    why: 'an output time (or -1: none), exact'
  exact.last_inexact_t:
    abs: 1.0e-09
    rel: 0
    why: 'an output time (or -1: none), exact'
  exact.collisions:
    abs: 0
    rel: 0
    why: 'a count (of output times, collisions or steps): it must not change'
case_tolerance:
  entropic-ot-*:
    default:
      abs: 0.0001
      rel: 1.0e-06
      why: entropic-ot's L-BFGS-B stops each step at a marginal error of 1e-8 along a path set by the machine's BLAS
        kernels, and a run's steps carry the difference on; between an AMD EPYC and an Intel Xeon (two sessions)
        the same commit's entropic-ot-0.1 cases differed by up to 2.9e-5 (three blocks, l1_momentum@0.3; 4e-3 relative
        on their final kinetic energy of 0.0034), the entropic-ot-0.3 ones by less than 1e-6 relative
cases:
  neighbour-qp/three:
    exact.l1_density@0.3: 0.09819568346487127
    exact.l1_momentum@0.3: 0.12925868595474113
    exact.l1_density@0.6: 0.17147046650062805
    exact.l1_momentum@0.6: 0.16100040764465223
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.020535196029422498
    exact.collisions: 2.0
    conservation.mass_drift: 0.018230331661290476
    conservation.momentum_drift: 0.02053519602942261
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 0.131889517917009
    kinetic-energy.ratio: 0.21981586319501503
    kinetic-energy.largest_increase: 0.0
  neighbour-qp/two:
    exact.l1_density@0.3: 0.11429762881061929
    exact.l1_momentum@0.3: 0.1161483531801317
    exact.l1_density@0.6: 0.17306734858259565
    exact.l1_momentum@0.6: 0.1342759945046133
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.0027327735276607146
    exact.collisions: 1.0
    conservation.mass_drift: 3.622953792599878e-05
    conservation.momentum_drift: 0.0027327735276607423
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.05473312273334828
    kinetic-energy.ratio: 0.18244374244449427
    kinetic-energy.largest_increase: 0.0006577797420130871
  neighbour-lp/three:
    exact.l1_density@0.3: 0.20000000000059778
    exact.l1_momentum@0.3: 0.4000006741881936
    exact.l1_density@0.6: 0.6000000000000351
    exact.l1_momentum@0.6: 0.40000143008430755
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.40000001758549514
    exact.collisions: 2.0
    conservation.mass_drift: 7.031412489292658e-15
    conservation.momentum_drift: 0.40000001758549525
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 9.139647658797703e-07
    kinetic-energy.ratio: 1.523274609799617e-06
    kinetic-energy.largest_increase: 0.0
  neighbour-lp/two:
    exact.l1_density@0.3: 0.26109199657001897
    exact.l1_momentum@0.3: 0.4467083712604453
    exact.l1_density@0.6: 0.6510695990190272
    exact.l1_momentum@0.6: 0.5636193121485664
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.3946982853682912
    exact.collisions: 1.0
    conservation.mass_drift: 7.224762602990135e-08
    conservation.momentum_drift: 0.39469828536829127
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.2946816352549703
    kinetic-energy.ratio: 0.9822721175165677
    kinetic-energy.largest_increase: 0.02816864997378618
  exact-ot/three:
    exact.l1_density@0.3: 0.19999999999999868
    exact.l1_momentum@0.3: 0.4000006742700007
    exact.l1_density@0.6: 0.5999999999999972
    exact.l1_momentum@0.6: 0.40000143030836116
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.4000000175847239
    exact.collisions: 2.0
    conservation.mass_drift: 2.0539125955565396e-14
    conservation.momentum_drift: 0.40000001758472403
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 9.13965023783392e-07
    kinetic-energy.ratio: 1.5232750396389867e-06
    kinetic-energy.largest_increase: 0.0
  exact-ot/two:
    exact.l1_density@0.3: 0.2614757024100483
    exact.l1_momentum@0.3: 0.4842250399323547
    exact.l1_density@0.6: 0.6303858182446083
    exact.l1_momentum@0.6: 0.5490470443271795
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.43214951990665196
    exact.collisions: 1.0
    conservation.mass_drift: 0.035674197931941376
    conservation.momentum_drift: 0.432149519906652
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.2917986434745548
    kinetic-energy.ratio: 0.9726621449151828
    kinetic-energy.largest_increase: 0.028294612157236415
  entropic-ot-0.3/three:
    exact.l1_density@0.3: 0.4009274943454825
    exact.l1_momentum@0.3: 0.501304892430592
    exact.l1_density@0.6: 0.48198734670626153
    exact.l1_momentum@0.6: 0.3655332439438141
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.1698037851803418
    exact.collisions: 2.0
    conservation.mass_drift: 0.19092706994406777
    conservation.momentum_drift: 0.16980378518034192
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 0.12292338432875959
    kinetic-energy.ratio: 0.20487230721459931
    kinetic-energy.largest_increase: 0.012122640910678939
  entropic-ot-0.3/two:
    exact.l1_density@0.3: 0.26192641079801143
    exact.l1_momentum@0.3: 0.24968480366204168
    exact.l1_density@0.6: 0.28452430118898436
    exact.l1_momentum@0.6: 0.14773197247391767
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.036826657189661965
    exact.collisions: 1.0
    conservation.mass_drift: 0.11102382075014165
    conservation.momentum_drift: 0.03682665718966199
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.0753545970901974
    kinetic-energy.ratio: 0.251181990300658
    kinetic-energy.largest_increase: 0.017274793651800735
  entropic-ot-0.1/three:
    exact.l1_density@0.3: 0.19652344103054287
    exact.l1_momentum@0.3: 0.3906665170533306
    exact.l1_density@0.6: 0.581507655167969
    exact.l1_momentum@0.6: 0.38843958155166475
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.37674260396338727
    exact.collisions: 2.0
    conservation.mass_drift: 0.0036799230395175484
    conservation.momentum_drift: 0.3767426039633874
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 0.0034402649266901076
    kinetic-energy.ratio: 0.005733774877816847
    kinetic-energy.largest_increase: 0.0007224881258219105
  entropic-ot-0.1/two:
    exact.l1_density@0.3: 0.18384549722428806
    exact.l1_momentum@0.3: 0.3306785710895615
    exact.l1_density@0.6: 0.45329449110791137
    exact.l1_momentum@0.6: 0.4109211022720928
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.28877486204725644
    exact.collisions: 1.0
    conservation.mass_drift: 1.390427958288439e-05
    conservation.momentum_drift: 0.28877486204725644
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.20027099100389542
    kinetic-energy.ratio: 0.6675699700129848
    kinetic-energy.largest_increase: 0.002825104172365367
  isotonic-1d/three:
    exact.l1_density@0.3: 0.025870082006671832
    exact.l1_momentum@0.3: 0.017990591387705215
    exact.l1_density@0.6: 0.05567717682959553
    exact.l1_momentum@0.6: 0.037339008027559815
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 6.705747068735946e-13
    exact.collisions: 2.0
    conservation.mass_drift: 2.979098449410837e-14
    conservation.momentum_drift: 6.70463684571132e-13
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 0.1333755583997158
    kinetic-energy.ratio: 0.22229259733285966
    kinetic-energy.largest_increase: 0.0
  isotonic-1d/two:
    exact.l1_density@0.3: 0.014844773643190414
    exact.l1_momentum@0.3: 0.005680982627840182
    exact.l1_density@0.6: 0.034722436994351236
    exact.l1_momentum@0.6: 0.011890495990772411
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 6.373512828616867e-13
    exact.collisions: 1.0
    conservation.mass_drift: 4.9960036108132044e-15
    conservation.momentum_drift: 6.373235272860711e-13
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.033349884672314055
    kinetic-energy.ratio: 0.11116628224104685
    kinetic-energy.largest_increase: 0.0
  lagrangian-1d/three:
    exact.l1_density@0.3: 3.037171625308588e-10
    exact.l1_momentum@0.3: 5.637872524388854e-10
    exact.l1_density@0.6: 9.889254160011518e-10
    exact.l1_momentum@0.6: 1.0103500269753596e-09
    exact.inexact_outputs: 2.0
    exact.first_inexact_t: 0.1
    exact.last_inexact_t: 0.15
    exact.momentum_error: 5.21345966397746e-10
    exact.collisions: 2.0
    conservation.mass_drift: 2.472096601498682e-13
    conservation.momentum_drift: 5.213458553754435e-10
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 0.13333333368070707
    kinetic-energy.ratio: 0.22222222280117845
    kinetic-energy.largest_increase: 1.3431256107310219e-11
  lagrangian-1d/two:
    exact.l1_density@0.3: 1.3995731684701695e-10
    exact.l1_momentum@0.3: 2.1261472221700828e-10
    exact.l1_density@0.6: 6.592612322720015e-10
    exact.l1_momentum@0.6: 4.1268903960833826e-10
    exact.inexact_outputs: 1.0
    exact.first_inexact_t: 0.1
    exact.last_inexact_t: 0.1
    exact.momentum_error: 2.76944578381233e-10
    exact.collisions: 1.0
    conservation.mass_drift: 5.643633708511213e-14
    conservation.momentum_drift: 2.769446061368086e-10
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.033333333425451236
    kinetic-energy.ratio: 0.11111111141817079
    kinetic-energy.largest_increase: 2.112099384277144e-11
  granular/three:
    exact.l1_density@0.3: 2.3011906792002046e-05
    exact.l1_momentum@0.3: 2.4075668524990102e-05
    exact.l1_density@0.6: 6.876691910424559e-05
    exact.l1_momentum@0.6: 5.013122923101396e-05
    exact.inexact_outputs: 11.0
    exact.first_inexact_t: 0.1
    exact.last_inexact_t: 0.6
    exact.momentum_error: 9.992007221626409e-16
    exact.collisions: 2.0
    conservation.mass_drift: 2.2204460492503135e-15
    conservation.momentum_drift: 6.106226635438361e-16
    kinetic-energy.initial: 0.6000000000000002
    kinetic-energy.final: 0.13333333354430235
    kinetic-energy.ratio: 0.22222222257383717
    kinetic-energy.largest_increase: 1.433461127575697e-10
