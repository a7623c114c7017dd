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
    projector-benchmark.com_shift: 2.737472810716551e-18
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
    projector-benchmark.cost: 36.53353137112173
    projector-benchmark.max_density: 1.0
    projector-benchmark.com_shift: 0.0030777697579284268
    projector-benchmark.disp_median: 1.0000000000000024
    projector-benchmark.disp_p90: 1.0000000000000024
    projector-benchmark.disp_max: 1.4142135623730985
  example2-coarse/entropic-ot-1:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 5748.505562551045
    projector-benchmark.max_density: 1.0000000098268291
    projector-benchmark.com_shift: 4.8090488418202934e-17
    projector-benchmark.disp_median: 1.0000000000000024
    projector-benchmark.disp_p90: 1.4142135623730985
    projector-benchmark.disp_max: 5.656854249492394
  example2-coarse/entropic-ot-0.3:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 773.7836704922081
    projector-benchmark.max_density: 1.0000000065511538
    projector-benchmark.com_shift: 1.3881511820606943e-17
    projector-benchmark.disp_median: 1.0000000000000024
    projector-benchmark.disp_p90: 1.0000000000000024
    projector-benchmark.disp_max: 3.1622776601683866
  example2-coarse/entropic-ot-0.1:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 37.58090306328273
    projector-benchmark.max_density: 1.000000009708119
    projector-benchmark.com_shift: 2.9352649011255846e-11
    projector-benchmark.disp_median: 1.0000000000000024
    projector-benchmark.disp_p90: 1.0000000000000024
    projector-benchmark.disp_max: 2.000000000000005
  example2-paper/neighbour-qp:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 1.4598438145091674
    projector-benchmark.max_density: 1.0000000000000004
    projector-benchmark.com_shift: 2.9068972492125817e-18
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.4142135623730951
    projector-benchmark.disp_max: 1.4142135623730951
  example2-paper/neighbour-lp:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 0.9241377639496782
    projector-benchmark.max_density: 1.0
    projector-benchmark.com_shift: 7.891700392478446e-05
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.0
    projector-benchmark.disp_max: 1.4142135623730951
  example2-paper/exact-ot:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 0.9241377639496423
    projector-benchmark.max_density: 1.0000000000000002
    projector-benchmark.com_shift: 0.0007990054194637104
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
    projector-benchmark.com_shift: 0.0025096176679437485
    projector-benchmark.disp_median: 1.0
    projector-benchmark.disp_p90: 1.0
    projector-benchmark.disp_max: 1.0
  three-blocks-1d/exact-ot:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 3.1375955070787833e-07
    projector-benchmark.max_density: 1.0
    projector-benchmark.com_shift: 0.0025096176679443452
    projector-benchmark.disp_median: 1.0000000000000009
    projector-benchmark.disp_p90: 1.000000000000012
    projector-benchmark.disp_max: 1.000000000000012
  three-blocks-1d/entropic-ot-1:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 0.00029939513186538053
    projector-benchmark.max_density: 1.0000000098549153
    projector-benchmark.com_shift: 3.581162430413131e-05
    projector-benchmark.disp_median: 1.0000000000000009
    projector-benchmark.disp_p90: 1.0000000000000009
    projector-benchmark.disp_max: 5.000000000000015
  three-blocks-1d/entropic-ot-0.3:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 4.006662762002968e-05
    projector-benchmark.max_density: 1.0000000098924178
    projector-benchmark.com_shift: 0.0003895789140099019
    projector-benchmark.disp_median: 1.0000000000000009
    projector-benchmark.disp_p90: 1.0000000000000009
    projector-benchmark.disp_max: 3.0000000000000138
  three-blocks-1d/entropic-ot-0.1:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 3.624846782711181e-07
    projector-benchmark.max_density: 1.0000000098619881
    projector-benchmark.com_shift: 0.0020995389544831147
    projector-benchmark.disp_median: 1.0000000000000009
    projector-benchmark.disp_p90: 1.0000000000000009
    projector-benchmark.disp_max: 2.000000000000013
  three-blocks-1d/isotonic-1d:
    projector-benchmark.densities: 10.0
    projector-benchmark.failed: 0.0
    projector-benchmark.cost: 8.323614434418626e-09
    projector-benchmark.max_density: 1.0000000000000064
    projector-benchmark.com_shift: 4.647934414412269e-15
    projector-benchmark.disp_median: 7.679118882442104e-07
    projector-benchmark.disp_p90: 0.020189906749819988
    projector-benchmark.disp_max: 0.11151772372058333
