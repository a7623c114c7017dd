# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/paper-fig2-collision-1d.yaml -o DIR, and say in the commit what moved and why.
study: paper-fig2-collision-1d
columns:
- exact.inexact_outputs
- exact.l1_density@0.15
- exact.l1_density@0.3
- exact.l1_momentum@0.3
- exact.momentum_error
- kinetic-energy.final
- conservation.mass_drift
- conservation.momentum_drift
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: 'Step 3''s plans are verified to 1e-9 (CongestionProjection.CAPACITY_TOL, MARGINAL_TOL), so a value at
      round-off (the exact variants: 1e-17 to 1e-11) may move up to 1e-9 with no change of the scheme; the scheme''s
      errors (1e-3) come out bitwise the same from run to run and from a fresh clone, and 1e-6 relative leaves room
      for another BLAS or back-end version while a change of any step moves them by 1e-2 or more'
  exact.inexact_outputs:
    abs: 0
    rel: 0
    why: 'a count of output times (Proposition 3: at most 3 around the contact for an exact variant)'
cases:
  neighbour-qp:
    exact.inexact_outputs: 19.0
    exact.l1_density@0.15: 0.001792752477505033
    exact.l1_density@0.3: 0.009235968594454476
    exact.l1_momentum@0.3: 0.010029001416862441
    exact.momentum_error: 2.2204460492503132e-17
    kinetic-energy.final: 0.00014832997729773034
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 2.2204460492503132e-17
  neighbour-qp+averaged:
    exact.inexact_outputs: 0.0
    exact.l1_density@0.15: 1.8762769116165145e-16
    exact.l1_density@0.3: 1.2956302697375577e-15
    exact.l1_momentum@0.3: 0.00048403502194642955
    exact.momentum_error: 1.3322676295501895e-17
    kinetic-energy.final: 2.928623780865367e-06
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 1.3322676295501895e-17
  neighbour-qp+subcell:
    exact.inexact_outputs: 19.0
    exact.l1_density@0.15: 0.000703870309973089
    exact.l1_density@0.3: 0.0028931144714840324
    exact.l1_momentum@0.3: 0.003029802220726489
    exact.momentum_error: 3.691491556878646e-17
    kinetic-energy.final: 2.7631464696475758e-05
    conservation.mass_drift: 5.551115123125783e-16
    conservation.momentum_drift: 3.691491556878646e-17
  neighbour-qp-com+subcell:
    exact.inexact_outputs: 19.0
    exact.l1_density@0.15: 0.0007604947364231728
    exact.l1_density@0.3: 0.003274126156709055
    exact.l1_momentum@0.3: 0.003448688257843595
    exact.momentum_error: 1.4516166046973923e-16
    kinetic-energy.final: 2.9098340957502898e-05
    conservation.mass_drift: 9.71445146547012e-16
    conservation.momentum_drift: 1.4516166046973923e-16
  neighbour-qp-com+averaged:
    exact.inexact_outputs: 0.0
    exact.l1_density@0.15: 1.875591864033979e-14
    exact.l1_density@0.3: 1.1306048279804985e-13
    exact.l1_momentum@0.3: 0.0004840350220051591
    exact.momentum_error: 8.594973564153106e-17
    kinetic-energy.final: 2.9286237808669955e-06
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 8.594973564153106e-17
  neighbour-lp:
    exact.inexact_outputs: 0.0
    exact.l1_density@0.15: 8.881784197001253e-18
    exact.l1_density@0.3: 1.2212453270876722e-17
    exact.l1_momentum@0.3: 0.0007610548578711878
    exact.momentum_error: 2.437813562387569e-17
    kinetic-energy.final: 5.329589631524695e-06
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 2.437813562387569e-17
  exact-ot:
    exact.inexact_outputs: 0.0
    exact.l1_density@0.15: 1.5432100042289677e-16
    exact.l1_density@0.3: 2.9420910152566647e-16
    exact.l1_momentum@0.3: 0.0007610548578732279
    exact.momentum_error: 4.2309325632665805e-16
    kinetic-energy.final: 5.329589631533449e-06
    conservation.mass_drift: 4.163336342344337e-16
    conservation.momentum_drift: 4.2309325632665805e-16
  isotonic-1d:
    exact.inexact_outputs: 19.0
    exact.l1_density@0.15: 0.0009371371570524756
    exact.l1_density@0.3: 0.0045381443698569906
    exact.l1_momentum@0.3: 0.005486974814861136
    exact.momentum_error: 5.488165477629536e-14
    kinetic-energy.final: 2.3647466907158826e-05
    conservation.mass_drift: 1.8041124150158794e-15
    conservation.momentum_drift: 5.488165477629536e-14
  all-isotonic:
    exact.inexact_outputs: 19.0
    exact.l1_density@0.15: 0.0009371371570524756
    exact.l1_density@0.3: 0.0045381443698569906
    exact.l1_momentum@0.3: 0.005486974814861136
    exact.momentum_error: 5.488165477629536e-14
    kinetic-energy.final: 2.3647466907158826e-05
    conservation.mass_drift: 1.8041124150158794e-15
    conservation.momentum_drift: 5.488165477629536e-14
  lagrangian-1d:
    exact.inexact_outputs: 1.0
    exact.l1_density@0.15: 4.291084154672831e-12
    exact.l1_density@0.3: 1.4451989605035464e-11
    exact.l1_momentum@0.3: 2.915031238614901e-11
    exact.momentum_error: 2.916228503124887e-11
    kinetic-energy.final: 5.445099928139114e-22
    conservation.mass_drift: 6.078471059822732e-14
    conservation.momentum_drift: 2.916228503124887e-11
