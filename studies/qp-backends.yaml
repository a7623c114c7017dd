# Every installed QP back-end on the scheme's own problems: the Step 1 (velocity) and Step 3
# (congestion) QPs of the coarse Example 2, captured once per case from the same run (so every
# back-end solves the same 20 problems), each solved again with the back-end alone (no
# fallback) and compared with a high-accuracy Clarabel solve: shifted geometric mean of the
# solve times (shift 1 ms, as in qpbenchmark) and its ratio to piqp, failures, iterations,
# worst objective gap and worst constraint violation.
title: "QP back-ends on the scheme's own problems (coarse Example 2)"
base:
  job: qp-benchmark
  source: paper-example2-coarse.yaml
  set: [time.t_end=0.9]
  max_problems: 20
  reference: clarabel
sweep:
  product:
    backend: [piqp, clarabel, osqp, proxqp, scs, highs, cvxpy]
metrics: [qp-benchmark]
report:
  tables:
    - title: Shifted geometric means over the captured problems
      columns: [backend, qp-benchmark.sgm_time, qp-benchmark.failed, qp-benchmark.mean_iterations,
                qp-benchmark.max_gap, qp-benchmark.max_violation]
      ratio: {column: qp-benchmark.sgm_time, to: {backend: piqp}}
  plots:
    - {x: backend, y: qp-benchmark.sgm_time, kind: bar, logy: true, title: "shifted geometric mean solve time (s)",
       file: sgm-time.png}
