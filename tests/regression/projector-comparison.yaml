# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/projector-comparison.yaml -o DIR, and say in the commit what moved and why.
study: projector-comparison
columns:
- projector-benchmark.densities
- projector-benchmark.failed
- projector-benchmark.cost
- projector-benchmark.max_density
- projector-benchmark.com_shift
- projector-benchmark.disp_median
- projector-benchmark.disp_p90
- projector-benchmark.disp_max
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; the QP back-ends, Step 3's dual Newton and the grains'
      contact solver stop at their tolerances, so a value may move by round-off with another BLAS or back-end release,
      which 1e-6 relative allows, while a change of any step moves these by 1e-3 or more; checked under -m slow
  projector-benchmark.densities:
    abs: 0
    rel: 0
    why: 'a count (of problems, failures, steps or outputs): it must not change'
  projector-benchmark.failed:
    abs: 0
    rel: 0
    why: 'a count (of problems, failures, steps or outputs): it must not change'
cases:
  example2-coarse/neighbour-qp:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 56.369248041979255
    projector-benchmark.max_density: 1.0000000000000004
    projector-benchmark.com_shift: 2.7357309875199708e-18
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.4142135623730951
    projector-benchmark.disp_max: 1.4142135623730951
  example2-coarse/neighbour-lp:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 36.53353137112277
    projector-benchmark.max_density: 1.0
    projector-benchmark.com_shift: 0.0012963966123863016
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.4142135623730951
    projector-benchmark.disp_max: 1.4142135623730951
  example2-coarse/exact-ot:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 36.533531371121946
    projector-benchmark.max_density: 1.0
    projector-benchmark.com_shift: 0.0006000666289191434
    projector-benchmark.disp_median: 1.0000000000000024
    projector-benchmark.disp_p90: 1.0000000000000024
    projector-benchmark.disp_max: 1.4142135623730985
  example2-coarse/entropic-ot-1:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 5748.505562552741
    projector-benchmark.max_density: 1.0000000098268294
    projector-benchmark.com_shift: 5.235397089348066e-17
    projector-benchmark.disp_median: 1.0000000000000024
    projector-benchmark.disp_p90: 1.4142135623730985
    projector-benchmark.disp_max: 5.656854249492394
  example2-coarse/entropic-ot-0.3:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 773.7836704922089
    projector-benchmark.max_density: 1.0000000065511538
    projector-benchmark.com_shift: 1.4312245960206244e-17
    projector-benchmark.disp_median: 1.0000000000000024
    projector-benchmark.disp_p90: 1.0000000000000024
    projector-benchmark.disp_max: 3.1622776601683866
  example2-coarse/entropic-ot-0.1:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 37.58090287880526
    projector-benchmark.max_density: 1.000000008730373
    projector-benchmark.com_shift: 1.2206665226584328e-11
    projector-benchmark.disp_median: 1.0000000000000024
    projector-benchmark.disp_p90: 1.0000000000000024
    projector-benchmark.disp_max: 2.000000000000005
  example2-paper/neighbour-qp:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 1.4598438145091674
    projector-benchmark.max_density: 1.0000000000000004
    projector-benchmark.com_shift: 2.9486040644883565e-18
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.4142135623730951
    projector-benchmark.disp_max: 1.4142135623730951
  example2-paper/neighbour-lp:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 0.9241377639496782
    projector-benchmark.max_density: 1.0
    projector-benchmark.com_shift: 7.891700392478445e-05
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.0
    projector-benchmark.disp_max: 1.4142135623730951
  example2-paper/exact-ot:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 0.9241377639496436
    projector-benchmark.max_density: 1.0000000000000009
    projector-benchmark.com_shift: 4.5345641033097555e-05
    projector-benchmark.disp_median: 0.9999999999999906
    projector-benchmark.disp_p90: 1.0000000000000142
    projector-benchmark.disp_max: 1.4142135623731154
  three-blocks-1d/neighbour-qp:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 3.6585161401020827e-07
    projector-benchmark.max_density: 1.0000000000009834
    projector-benchmark.com_shift: 0.00019514760484595482
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.0
    projector-benchmark.disp_max: 1.0
  three-blocks-1d/neighbour-lp:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 3.137595505876745e-07
    projector-benchmark.max_density: 1.0000000000126006
    projector-benchmark.com_shift: 0.002509617667943749
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.0
    projector-benchmark.disp_max: 1.0
  three-blocks-1d/exact-ot:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 3.1375955070789967e-07
    projector-benchmark.max_density: 1.0
    projector-benchmark.com_shift: 0.0025096176679444194
    projector-benchmark.disp_median: 1.0000000000000009
    projector-benchmark.disp_p90: 1.000000000000012
    projector-benchmark.disp_max: 1.000000000000012
  three-blocks-1d/entropic-ot-1:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 0.0002993951318653804
    projector-benchmark.max_density: 1.0000000098549136
    projector-benchmark.com_shift: 3.581162430413818e-05
    projector-benchmark.disp_median: 1.0000000000000009
    projector-benchmark.disp_p90: 1.0000000000000009
    projector-benchmark.disp_max: 5.000000000000015
  three-blocks-1d/entropic-ot-0.3:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 4.0066627620030036e-05
    projector-benchmark.max_density: 1.0000000098924577
    projector-benchmark.com_shift: 0.0003895789140098929
    projector-benchmark.disp_median: 1.0000000000000009
    projector-benchmark.disp_p90: 1.0000000000000009
    projector-benchmark.disp_max: 3.0000000000000138
  three-blocks-1d/entropic-ot-0.1:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 3.6248472621344795e-07
    projector-benchmark.max_density: 1.0000000098614052
    projector-benchmark.com_shift: 0.0020995381476656737
    projector-benchmark.disp_median: 1.0000000000000009
    projector-benchmark.disp_p90: 1.0000000000000009
    projector-benchmark.disp_max: 2.000000000000013
  three-blocks-1d/isotonic-1d:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 8.323614434418626e-09
    projector-benchmark.max_density: 1.0000000000000064
    projector-benchmark.com_shift: 4.647934767514993e-15
    projector-benchmark.disp_median: 7.679118882442104e-07
    projector-benchmark.disp_p90: 0.020189906749819988
    projector-benchmark.disp_max: 0.11151772372058333
