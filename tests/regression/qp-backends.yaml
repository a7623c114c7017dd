# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/qp-backends.yaml -o DIR, and say in the commit what moved and why.
study: qp-backends
columns:
- qp-benchmark.problems
- qp-benchmark.failed
- qp-benchmark.mean_iterations
- qp-benchmark.max_gap
- qp-benchmark.max_violation
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; the QP back-ends, Step 3's dual Newton and the grains'
      contact solver stop at their tolerances, so a value may move by round-off with another BLAS or back-end release,
      which 1e-6 relative allows, while a change of any step moves these by 1e-3 or more; checked under -m slow
  qp-benchmark.problems:
    abs: 0
    rel: 0
    why: 'a count (of problems, failures, steps or outputs): it must not change'
  qp-benchmark.failed:
    abs: 0
    rel: 0
    why: 'a count (of problems, failures, steps or outputs): it must not change'
  qp-benchmark.max_gap:
    abs: 1.0e-07
    rel: 0.5
    why: 'a back-end''s worst objective gap against Clarabel at high accuracy: round-off to the back-end''s tolerance
      (1e-8 to 1e-5), which another release moves by a factor; the baseline holds its order of magnitude'
  qp-benchmark.max_violation:
    abs: 1.0e-07
    rel: 0.5
    why: as max_gap
  qp-benchmark.mean_iterations:
    abs: 0.5
    rel: 0.05
    why: 'iterations of the back-end''s own algorithm: the same on one machine, a few per cent with another release'
cases:
  piqp:
    qp-benchmark.problems: 20.0
    qp-benchmark.failed: 0.0
    qp-benchmark.mean_iterations: 17.55
    qp-benchmark.max_gap: 9.626325144611336e-11
    qp-benchmark.max_violation: 0.0
  clarabel:
    qp-benchmark.problems: 20.0
    qp-benchmark.failed: 0.0
    qp-benchmark.max_gap: 0.0
    qp-benchmark.max_violation: 0.0
  osqp:
    qp-benchmark.problems: 20.0
    qp-benchmark.failed: 0.0
    qp-benchmark.mean_iterations: 467.5
    qp-benchmark.max_gap: 4.210978648225263e-12
    qp-benchmark.max_violation: 4.2700885562505986e-17
  proxqp:
    qp-benchmark.problems: 20.0
    qp-benchmark.failed: 0.0
    qp-benchmark.mean_iterations: 20.25
    qp-benchmark.max_gap: 2.6348605644244135e-06
    qp-benchmark.max_violation: 8.213756386875256e-13
  scs:
    qp-benchmark.problems: 20.0
    qp-benchmark.failed: 0.0
    qp-benchmark.max_gap: 1.3199354750907076e-11
    qp-benchmark.max_violation: 1.5289842743839007e-13
  highs:
    qp-benchmark.problems: 20.0
    qp-benchmark.failed: 0.0
    qp-benchmark.max_gap: 4.210978648225263e-12
    qp-benchmark.max_violation: 6.995614051049833e-17
  cvxpy:
    qp-benchmark.problems: 20.0
    qp-benchmark.failed: 0.0
    qp-benchmark.mean_iterations: 20.55
    qp-benchmark.max_gap: 4.2065089881544214e-11
    qp-benchmark.max_violation: 0.0
