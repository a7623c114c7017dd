# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/paper-examples.yaml -o DIR, and say in the commit what moved and why.
study: paper-examples
columns:
- conservation.mass_drift
- conservation.momentum_drift
- max-density.max
- max-density.final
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
cases:
  example1/neighbour-qp:
    conservation.mass_drift: 5.01059691356714e-15
    conservation.momentum_drift: 0.04566893214223455
    max-density.max: 1.0000000000000315
    max-density.final: 1.0
    kinetic-energy.initial: 785.398163397449
    kinetic-energy.final: 119.99411456968643
    kinetic-energy.ratio: 0.15278125180560637
    kinetic-energy.largest_increase: 0.0
  example1/exact-ot:
    conservation.mass_drift: 6.680795884756187e-15
    conservation.momentum_drift: 60.43985560858226
    max-density.max: 1.0000000000000002
    max-density.final: 1.0
    kinetic-energy.initial: 785.398163397449
    kinetic-energy.final: 197.21588790517362
    kinetic-energy.ratio: 0.2511030673309239
    kinetic-energy.largest_increase: 8.316104091644604
  example2/neighbour-qp:
    conservation.mass_drift: 0.00015411709016490248
    conservation.momentum_drift: 4.937844851525501e-13
    max-density.max: 1.0000000000000007
    max-density.final: 1.0
    kinetic-energy.initial: 19900.000000000007
    kinetic-energy.final: 6455.103680342665
    kinetic-energy.ratio: 0.3243770693639529
    kinetic-energy.largest_increase: 0.0
  example2/exact-ot:
    conservation.mass_drift: 0.005845047463501202
    conservation.momentum_drift: 363.2923032698595
    max-density.max: 1.0000000000000004
    max-density.final: 1.0
    kinetic-energy.initial: 19900.000000000007
    kinetic-energy.final: 18279.053124727026
    kinetic-energy.ratio: 0.9185453831521115
    kinetic-energy.largest_increase: 719.4197690796391
