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
    conservation.mass_drift: 4.871413665968052e-15
    conservation.momentum_drift: 0.045668932142262975
    max-density.max: 1.0000000000000315
    max-density.final: 1.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 119.99411456968647
    kinetic-energy.ratio: 0.15278125180560645
    kinetic-energy.largest_increase: 0.0
  example1/exact-ot:
    conservation.mass_drift: 6.541612637157099e-15
    conservation.momentum_drift: 56.589966165316326
    max-density.max: 1.0000000000000002
    max-density.final: 1.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 214.17618454521642
    kinetic-energy.ratio: 0.27269758770346536
    kinetic-energy.largest_increase: 5.553709935892016
  example1/exact-ot-seed1:
    conservation.mass_drift: 7.555339902720291e-11
    conservation.momentum_drift: 62.93159946518968
    max-density.max: 1.0000000000000002
    max-density.final: 1.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 185.79635144305834
    kinetic-energy.ratio: 0.23656326192481375
    kinetic-energy.largest_increase: 17.64923007319925
  example1/exact-ot-seed2:
    conservation.mass_drift: 6.541612637157099e-15
    conservation.momentum_drift: 56.17459760749089
    max-density.max: 1.0000000000000002
    max-density.final: 1.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 178.20950737364387
    kinetic-energy.ratio: 0.2269033920358958
    kinetic-energy.largest_increase: 11.337799014953191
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
    conservation.mass_drift: 0.02851846844905196
    conservation.momentum_drift: 696.4569457135299
    max-density.max: 1.0000000000000002
    max-density.final: 1.0
    kinetic-energy.initial: 19900.000000000007
    kinetic-energy.final: 38894.03187385352
    kinetic-energy.ratio: 1.9544739635102264
    kinetic-energy.largest_increase: 2050.3508072288423
  example2/exact-ot-seed1:
    conservation.mass_drift: 0.023929367384033635
    conservation.momentum_drift: 1438.6249666289752
    max-density.max: 1.0
    max-density.final: 1.0
    kinetic-energy.initial: 19900.000000000007
    kinetic-energy.final: 31354.418268036996
    kinetic-energy.ratio: 1.575598907941557
    kinetic-energy.largest_increase: 1210.1365398955822
  example2/exact-ot-seed2:
    conservation.mass_drift: 0.0019361437108844368
    conservation.momentum_drift: 519.8212783608773
    max-density.max: 1.0000000000000002
    max-density.final: 1.0
    kinetic-energy.initial: 19900.000000000007
    kinetic-energy.final: 26168.7905222685
    kinetic-energy.ratio: 1.3150145991089695
    kinetic-energy.largest_increase: 1397.988406506247
