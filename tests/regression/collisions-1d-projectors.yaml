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
    exact.l1_density@0.6: 0.17306811445110398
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
    exact.l1_density@0.3: 0.19999999999999715
    exact.l1_momentum@0.3: 0.4000006742699949
    exact.l1_density@0.6: 0.5999999999999979
    exact.l1_momentum@0.6: 0.4000014303083602
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.4000000175847283
    exact.collisions: 2.0
    conservation.mass_drift: 1.942890293094024e-14
    conservation.momentum_drift: 0.4000000175847284
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 9.139650237834137e-07
    kinetic-energy.ratio: 1.523275039639023e-06
    kinetic-energy.largest_increase: 0.0
  exact-ot/two:
    exact.l1_density@0.3: 0.2612925188976909
    exact.l1_momentum@0.3: 0.4556647347636539
    exact.l1_density@0.6: 0.6511936781825111
    exact.l1_momentum@0.6: 0.572149724486936
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.4036303695932104
    exact.collisions: 1.0
    conservation.mass_drift: 0.0005993642250747463
    conservation.momentum_drift: 0.40363036959321047
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.3041422752722948
    kinetic-energy.ratio: 1.0138075842409828
    kinetic-energy.largest_increase: 0.02829461215723658
  entropic-ot-0.3/three:
    exact.l1_density@0.3: 0.40092749436966335
    exact.l1_momentum@0.3: 0.5013048926846206
    exact.l1_density@0.6: 0.48198734672555804
    exact.l1_momentum@0.6: 0.3655332440274965
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.16980378510510907
    exact.collisions: 2.0
    conservation.mass_drift: 0.1909270700164729
    conservation.momentum_drift: 0.16980378510510918
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 0.12292338432836518
    kinetic-energy.ratio: 0.20487230721394198
    kinetic-energy.largest_increase: 0.012122640913004412
  entropic-ot-0.3/two:
    exact.l1_density@0.3: 0.26192641472643635
    exact.l1_momentum@0.3: 0.24968480720567673
    exact.l1_density@0.6: 0.2845243058361907
    exact.l1_momentum@0.6: 0.1477319788594693
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.03682665969222723
    exact.collisions: 1.0
    conservation.mass_drift: 0.11102382094757113
    conservation.momentum_drift: 0.03682665969222726
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.0753545976775126
    kinetic-energy.ratio: 0.25118199225837534
    kinetic-energy.largest_increase: 0.017274793706156977
  entropic-ot-0.1/three:
    exact.l1_density@0.3: 0.19652652729856207
    exact.l1_momentum@0.3: 0.3906956557284609
    exact.l1_density@0.6: 0.5815054416651796
    exact.l1_momentum@0.6: 0.38844983052650917
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.3767477285129366
    exact.collisions: 2.0
    conservation.mass_drift: 0.0036796959342594304
    conservation.momentum_drift: 0.3767477285129367
    kinetic-energy.initial: 0.6
    kinetic-energy.final: 0.0034260796155196178
    kinetic-energy.ratio: 0.005710132692532697
    kinetic-energy.largest_increase: 0.0007241612623377722
  entropic-ot-0.1/two:
    exact.l1_density@0.3: 0.18384550944413275
    exact.l1_momentum@0.3: 0.33067852844656787
    exact.l1_density@0.6: 0.4532955727722572
    exact.l1_momentum@0.6: 0.4109218596518205
    exact.inexact_outputs: 12.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.6
    exact.momentum_error: 0.28877482846820257
    exact.collisions: 1.0
    conservation.mass_drift: 1.390430957296888e-05
    conservation.momentum_drift: 0.28877482846820257
    kinetic-energy.initial: 0.3
    kinetic-energy.final: 0.2002715445097417
    kinetic-energy.ratio: 0.6675718150324723
    kinetic-energy.largest_increase: 0.0028252095050853576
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
    exact.l1_density@0.3: 2.30119057722733e-05
    exact.l1_momentum@0.3: 2.4075667656492917e-05
    exact.l1_density@0.6: 6.876691583618866e-05
    exact.l1_momentum@0.6: 5.0131226867859844e-05
    exact.inexact_outputs: 11.0
    exact.first_inexact_t: 0.1
    exact.last_inexact_t: 0.6
    exact.momentum_error: 9.992007221626409e-16
    exact.collisions: 2.0
    conservation.mass_drift: 2.2204460492503135e-15
    conservation.momentum_drift: 6.106226635438361e-16
    kinetic-energy.initial: 0.6000000000000002
    kinetic-energy.final: 0.1333333335443023
    kinetic-energy.ratio: 0.22222222257383709
    kinetic-energy.largest_increase: 1.433461127575697e-10
