# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/convergence-1d.yaml -o DIR, and say in the commit what moved and why.
study: convergence-1d
columns:
- exact.l1_density@0.3
- exact.l1_momentum@0.3
- exact.inexact_outputs
- exact.first_inexact_t
- exact.last_inexact_t
- exact.momentum_error
- exact.collisions
- conservation.mass_drift
- conservation.momentum_drift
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
  neighbour-qp-0.02-0.01:
    exact.l1_density@0.3: 2.753362059628728e-06
    exact.l1_momentum@0.3: 0.0016136734996599976
    exact.inexact_outputs: 6.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.3
    exact.momentum_error: 1.3981871216373066e-17
    exact.collisions: 1.0
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 1.3981871216373066e-17
  neighbour-qp-0.01-0.005:
    exact.l1_density@0.3: 7.386360644651147e-10
    exact.l1_momentum@0.3: 0.0004326726482364513
    exact.inexact_outputs: 5.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.25
    exact.momentum_error: 8.881784197001253e-18
    exact.collisions: 1.0
    conservation.mass_drift: 6.938893903907228e-16
    conservation.momentum_drift: 8.881784197001253e-18
  neighbour-qp-0.005-0.0025:
    exact.l1_density@0.3: 1.7785772854495007e-15
    exact.l1_momentum@0.3: 0.00011759968655737987
    exact.inexact_outputs: 4.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.2
    exact.momentum_error: 2.220446049250313e-18
    exact.collisions: 1.0
    conservation.mass_drift: 1.8041124150158794e-15
    conservation.momentum_drift: 2.220446049250313e-18
  neighbour-qp-0.0025-0.00125:
    exact.l1_density@0.3: 4.737223765455697e-11
    exact.l1_momentum@0.3: 5.484987373902797e-05
    exact.inexact_outputs: 3.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.15
    exact.momentum_error: 7.105427357601002e-17
    exact.collisions: 1.0
    conservation.mass_drift: 3.608224830031759e-15
    conservation.momentum_drift: 7.105427357601002e-17
  neighbour-qp+averaged-0.02-0.01:
    exact.l1_density@0.3: 2.753362059628728e-06
    exact.l1_momentum@0.3: 0.011210863797017799
    exact.inexact_outputs: 6.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.3
    exact.momentum_error: 4.163336342344337e-17
    exact.collisions: 1.0
    conservation.mass_drift: 0.0
    conservation.momentum_drift: 4.163336342344337e-17
  neighbour-qp+averaged-0.01-0.005:
    exact.l1_density@0.3: 7.386361799283093e-10
    exact.l1_momentum@0.3: 0.00354300028558758
    exact.inexact_outputs: 5.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.25
    exact.momentum_error: 6.237545202569805e-16
    exact.collisions: 1.0
    conservation.mass_drift: 6.938893903907228e-16
    conservation.momentum_drift: 6.237545202569805e-16
  neighbour-qp+averaged-0.005-0.0025:
    exact.l1_density@0.3: 6.242576310919358e-14
    exact.l1_momentum@0.3: 0.001246169274194427
    exact.inexact_outputs: 4.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.2
    exact.momentum_error: 7.105427357601002e-17
    exact.collisions: 1.0
    conservation.mass_drift: 1.8041124150158794e-15
    conservation.momentum_drift: 7.105427357601002e-17
  neighbour-qp+averaged-0.0025-0.00125:
    exact.l1_density@0.3: 9.308637327385612e-14
    exact.l1_momentum@0.3: 0.00047018317991177894
    exact.inexact_outputs: 3.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.15
    exact.momentum_error: 2.0135954535704936e-15
    exact.collisions: 1.0
    conservation.mass_drift: 2.3592239273284576e-15
    conservation.momentum_drift: 2.0135954535704936e-15
  isotonic-1d-0.02-0.01:
    exact.l1_density@0.3: 2.7533620616470308e-06
    exact.l1_momentum@0.3: 0.0059686313179888005
    exact.inexact_outputs: 6.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.3
    exact.momentum_error: 3.046202179390889e-14
    exact.collisions: 1.0
    conservation.mass_drift: 1.1102230246251565e-15
    conservation.momentum_drift: 3.046202179390889e-14
  isotonic-1d-0.01-0.005:
    exact.l1_density@0.3: 7.386352740209141e-10
    exact.l1_momentum@0.3: 0.0015954328550843258
    exact.inexact_outputs: 5.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.25
    exact.momentum_error: 1.2386138772621512e-13
    exact.collisions: 1.0
    conservation.mass_drift: 2.0816681711721685e-15
    conservation.momentum_drift: 1.2386138772621512e-13
  isotonic-1d-0.005-0.0025:
    exact.l1_density@0.3: 7.468176890103482e-12
    exact.l1_momentum@0.3: 0.0005022107656130107
    exact.inexact_outputs: 4.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.2
    exact.momentum_error: 3.8631825277808676e-13
    exact.collisions: 1.0
    conservation.mass_drift: 5.2735593669694936e-15
    conservation.momentum_drift: 3.8631825277808676e-13
  isotonic-1d-0.0025-0.00125:
    exact.l1_density@0.3: 2.9290421407682764e-11
    exact.l1_momentum@0.3: 0.00012605935971068418
    exact.inexact_outputs: 3.0
    exact.first_inexact_t: 0.05
    exact.last_inexact_t: 0.15
    exact.momentum_error: 2.5678022555486457e-12
    exact.collisions: 1.0
    conservation.mass_drift: 2.3453461395206432e-14
    conservation.momentum_drift: 2.5678022555486457e-12
