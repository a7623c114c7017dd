# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/remark4-locking.yaml -o DIR, and say in the commit what moved and why.
study: remark4-locking
columns:
- translation.com_speed
- translation.l1_exact
- translation.l1_upwind
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run and from a fresh clone on one machine; the QP back-ends and Step 3's dual
      Newton stop at 1e-10 to 1e-12 and every plan is verified to 1e-9, so a value at round-off may move by up to
      1e-9 with another BLAS or back-end release, and 1e-6 relative leaves room for that while a change of any step
      moves the scheme's errors and energies by 1e-3 or more
  translation.l1_exact:
    abs: 1.0e-07
    rel: 1.0e-06
    why: 'as the default, but where the exact translation is reached the error is the JKO QP back-end''s (piqp)
      stopping tolerance, not round-off: 2d-axis/modified-4/1 measured 5.36e-7 on an AMD EPYC and 5.47e-7 on an
      Intel Xeon (the same commit), so 1e-7 absolute'
cases:
  1d/straight-4/0.05:
    translation.com_speed: 0.0
    translation.l1_exact: 0.6400000000000001
    translation.l1_upwind: 0.5529290287422318
  1d/straight-4/0.1:
    translation.com_speed: 0.0
    translation.l1_exact: 0.6400000000000001
    translation.l1_upwind: 0.5552588250466927
  1d/straight-4/0.25:
    translation.com_speed: 0.0
    translation.l1_exact: 0.6400000000000001
    translation.l1_upwind: 0.5627004115623347
  1d/straight-4/0.45:
    translation.com_speed: 0.0
    translation.l1_exact: 0.6399999999999999
    translation.l1_upwind: 0.5775282851917873
  1d/straight-4/0.55:
    translation.com_speed: 1.8181818181818183
    translation.l1_exact: 0.5400000000000003
    translation.l1_upwind: 0.5166626728305674
  1d/straight-4/0.75:
    translation.com_speed: 1.3333333333333335
    translation.l1_exact: 0.2200000000000002
    translation.l1_upwind: 0.21998924255371102
  1d/straight-4/1:
    translation.com_speed: 1.0000000000000002
    translation.l1_exact: 0.0
    translation.l1_upwind: 0.0
  1d/straight-8/0.05:
    translation.com_speed: 0.0
    translation.l1_exact: 0.6400000000000001
    translation.l1_upwind: 0.5529290287422318
  1d/straight-8/0.1:
    translation.com_speed: 0.0
    translation.l1_exact: 0.6400000000000001
    translation.l1_upwind: 0.5552588250466927
  1d/straight-8/0.25:
    translation.com_speed: 0.0
    translation.l1_exact: 0.6400000000000001
    translation.l1_upwind: 0.5627004115623347
  1d/straight-8/0.45:
    translation.com_speed: 0.0
    translation.l1_exact: 0.6399999999999999
    translation.l1_upwind: 0.5775282851917873
  1d/straight-8/0.55:
    translation.com_speed: 1.8181818181818183
    translation.l1_exact: 0.5400000000000003
    translation.l1_upwind: 0.5166626728305674
  1d/straight-8/0.75:
    translation.com_speed: 1.3333333333333335
    translation.l1_exact: 0.2200000000000002
    translation.l1_upwind: 0.21998924255371102
  1d/straight-8/1:
    translation.com_speed: 1.0000000000000002
    translation.l1_exact: 0.0
    translation.l1_upwind: 0.0
  1d/modified-4/0.05:
    translation.com_speed: 0.9999999999501727
    translation.l1_exact: 0.17376577670495696
    translation.l1_upwind: 7.325895572866967e-12
  1d/modified-4/0.1:
    translation.com_speed: 0.9999999999974647
    translation.l1_exact: 0.16921565256138585
    translation.l1_upwind: 4.766766454878189e-12
  1d/modified-4/0.25:
    translation.com_speed: 0.9999999999997878
    translation.l1_exact: 0.15453451369719012
    translation.l1_upwind: 4.52783428728165e-12
  1d/modified-4/0.45:
    translation.com_speed: 0.9999999999960136
    translation.l1_exact: 0.124942330291349
    translation.l1_upwind: 1.3373531955909755e-12
  1d/modified-4/0.55:
    translation.com_speed: 0.9999999999969058
    translation.l1_exact: 0.10211402631561875
    translation.l1_upwind: 1.2373026702716142e-12
  1d/modified-4/0.75:
    translation.com_speed: 0.9999999999899578
    translation.l1_exact: 0.07112533569578741
    translation.l1_upwind: 3.5827815425870455e-12
  1d/modified-4/1:
    translation.com_speed: 0.9999982912966006
    translation.l1_exact: 1.09346962945614e-06
    translation.l1_upwind: 1.09346962945614e-06
  1d/modified-8/0.05:
    translation.com_speed: 0.9999999999501727
    translation.l1_exact: 0.17376577670495696
    translation.l1_upwind: 7.325895572866967e-12
  1d/modified-8/0.1:
    translation.com_speed: 0.9999999999974647
    translation.l1_exact: 0.16921565256138585
    translation.l1_upwind: 4.766766454878189e-12
  1d/modified-8/0.25:
    translation.com_speed: 0.9999999999997878
    translation.l1_exact: 0.15453451369719012
    translation.l1_upwind: 4.52783428728165e-12
  1d/modified-8/0.45:
    translation.com_speed: 0.9999999999960136
    translation.l1_exact: 0.124942330291349
    translation.l1_upwind: 1.3373531955909755e-12
  1d/modified-8/0.55:
    translation.com_speed: 0.9999999999969058
    translation.l1_exact: 0.10211402631561875
    translation.l1_upwind: 1.2373026702716142e-12
  1d/modified-8/0.75:
    translation.com_speed: 0.9999999999899578
    translation.l1_exact: 0.07112533569578741
    translation.l1_upwind: 3.5827815425870455e-12
  1d/modified-8/1:
    translation.com_speed: 0.9999982912966006
    translation.l1_exact: 1.09346962945614e-06
    translation.l1_upwind: 1.09346962945614e-06
  2d-axis/straight-4/0.05:
    translation.com_speed: 0.0
    translation.l1_exact: 0.25600000000000006
  2d-axis/straight-4/0.1:
    translation.com_speed: 0.0
    translation.l1_exact: 0.25600000000000006
  2d-axis/straight-4/0.25:
    translation.com_speed: 0.0
    translation.l1_exact: 0.25600000000000006
  2d-axis/straight-4/0.45:
    translation.com_speed: 0.0
    translation.l1_exact: 0.25599999999999995
  2d-axis/straight-4/0.55:
    translation.com_speed: 1.8181818181818177
    translation.l1_exact: 0.21600000000000014
  2d-axis/straight-4/0.75:
    translation.com_speed: 1.3333333333333324
    translation.l1_exact: 0.08800000000000009
  2d-axis/straight-4/1:
    translation.com_speed: 0.9999999999999996
    translation.l1_exact: 0.0
  2d-axis/straight-8/0.05:
    translation.com_speed: 0.0
    translation.l1_exact: 0.25600000000000006
  2d-axis/straight-8/0.1:
    translation.com_speed: 0.0
    translation.l1_exact: 0.25600000000000006
  2d-axis/straight-8/0.25:
    translation.com_speed: 0.0
    translation.l1_exact: 0.25600000000000006
  2d-axis/straight-8/0.45:
    translation.com_speed: 0.0
    translation.l1_exact: 0.25599999999999995
  2d-axis/straight-8/0.55:
    translation.com_speed: 1.8181818181818177
    translation.l1_exact: 0.21600000000000014
  2d-axis/straight-8/0.75:
    translation.com_speed: 1.3333333333333324
    translation.l1_exact: 0.08800000000000009
  2d-axis/straight-8/1:
    translation.com_speed: 0.9999999999999996
    translation.l1_exact: 0.0
  2d-axis/modified-4/0.05:
    translation.com_speed: 0.9999999999522947
    translation.l1_exact: 0.06950640093175219
  2d-axis/modified-4/0.1:
    translation.com_speed: 0.999999999992968
    translation.l1_exact: 0.06768634585578528
  2d-axis/modified-4/0.25:
    translation.com_speed: 0.9999999999998711
    translation.l1_exact: 0.06181392720013161
  2d-axis/modified-4/0.45:
    translation.com_speed: 0.9999999999997582
    translation.l1_exact: 0.049977117909609896
  2d-axis/modified-4/0.55:
    translation.com_speed: 0.9999999999997606
    translation.l1_exact: 0.04084587388095545
  2d-axis/modified-4/0.75:
    translation.com_speed: 0.9999999999994215
    translation.l1_exact: 0.028450498824327836
  2d-axis/modified-4/1:
    translation.com_speed: 0.9999986741623715
    translation.l1_exact: 5.359958164558638e-07
  2d-axis/modified-8/0.05:
    translation.com_speed: 1.996166512956461
    translation.l1_exact: 0.2197491336124264
  2d-axis/modified-8/0.1:
    translation.com_speed: 1.9962435291920293
    translation.l1_exact: 0.2217725268291439
  2d-axis/modified-8/0.25:
    translation.com_speed: 1.9963857202442714
    translation.l1_exact: 0.22903072789553006
  2d-axis/modified-8/0.45:
    translation.com_speed: 1.9964698975645636
    translation.l1_exact: 0.24334109811388116
  2d-axis/modified-8/0.55:
    translation.com_speed: 1.816331491473152
    translation.l1_exact: 0.22465152185908988
  2d-axis/modified-8/0.75:
    translation.com_speed: 1.3333333333280744
    translation.l1_exact: 0.124994291470372
  2d-axis/modified-8/1:
    translation.com_speed: 0.9999999999959789
    translation.l1_exact: 0.05027327474011543
  2d-oblique/straight-4/0.05:
    translation.com_speed: 0.0
    translation.l1_exact: 0.2355200000000001
  2d-oblique/straight-4/0.1:
    translation.com_speed: 0.0
    translation.l1_exact: 0.2355200000000001
  2d-oblique/straight-4/0.25:
    translation.com_speed: 0.0
    translation.l1_exact: 0.2355200000000001
  2d-oblique/straight-4/0.45:
    translation.com_speed: 0.0
    translation.l1_exact: 0.23690880000000006
  2d-oblique/straight-4/0.55:
    translation.com_speed: 0.0
    translation.l1_exact: 0.23892
  2d-oblique/straight-4/0.75:
    translation.com_speed: 1.0666666666666667
    translation.l1_exact: 0.21208000000000002
  2d-oblique/straight-4/1:
    translation.com_speed: 0.7999999999999999
    translation.l1_exact: 0.17408
  2d-oblique/straight-8/0.05:
    translation.com_speed: 0.0
    translation.l1_exact: 0.2355200000000001
  2d-oblique/straight-8/0.1:
    translation.com_speed: 0.0
    translation.l1_exact: 0.2355200000000001
  2d-oblique/straight-8/0.25:
    translation.com_speed: 0.0
    translation.l1_exact: 0.2355200000000001
  2d-oblique/straight-8/0.45:
    translation.com_speed: 0.0
    translation.l1_exact: 0.23690880000000006
  2d-oblique/straight-8/0.55:
    translation.com_speed: 0.0
    translation.l1_exact: 0.23892
  2d-oblique/straight-8/0.75:
    translation.com_speed: 1.0666666666666667
    translation.l1_exact: 0.21208000000000002
  2d-oblique/straight-8/1:
    translation.com_speed: 1.3999999999999997
    translation.l1_exact: 0.13312000000000007
  2d-oblique/modified-4/0.05:
    translation.com_speed: 0.9999999999998906
    translation.l1_exact: 0.0862788462808185
  2d-oblique/modified-4/0.1:
    translation.com_speed: 1.0000000000000149
    translation.l1_exact: 0.08459477806320428
  2d-oblique/modified-4/0.25:
    translation.com_speed: 1.000000000000666
    translation.l1_exact: 0.0791003546809452
  2d-oblique/modified-4/0.45:
    translation.com_speed: 0.9999999999972071
    translation.l1_exact: 0.07194059439406336
  2d-oblique/modified-4/0.55:
    translation.com_speed: 0.9999999999963439
    translation.l1_exact: 0.07125042298832347
  2d-oblique/modified-4/0.75:
    translation.com_speed: 0.953333333318256
    translation.l1_exact: 0.06256359422617128
  2d-oblique/modified-4/1:
    translation.com_speed: 0.7199999999954357
    translation.l1_exact: 0.09838306304074342
  2d-oblique/modified-8/0.05:
    translation.com_speed: 1.9999988869790057
    translation.l1_exact: 0.2108340347766735
  2d-oblique/modified-8/0.1:
    translation.com_speed: 1.9999996978596724
    translation.l1_exact: 0.21295420562299086
  2d-oblique/modified-8/0.25:
    translation.com_speed: 1.9999999904280503
    translation.l1_exact: 0.22037484109410418
  2d-oblique/modified-8/0.45:
    translation.com_speed: 1.9999999904284527
    translation.l1_exact: 0.23557826218317823
  2d-oblique/modified-8/0.55:
    translation.com_speed: 1.7200000003688978
    translation.l1_exact: 0.20113486474022133
  2d-oblique/modified-8/0.75:
    translation.com_speed: 1.3359999999947219
    translation.l1_exact: 0.11411646176331319
  2d-oblique/modified-8/1:
    translation.com_speed: 1.0559999999686387
    translation.l1_exact: 0.04342407353217023
