# Step 3 alone, on the over-congested densities that actually occur: 10 transported densities
# ρ̃ captured from Example 2 (2D, coarse and at the paper's h = 0.3) and from the 1D three-block
# collision, each projected by every congestion projector. Same inputs for every projector, so the W2 cost of
# the plans, the largest density after, the centre-of-mass shift (in cells), the mass-weighted
# displacement distribution (median, 90th percentile, largest, in cells) and the wall time
# compare directly. isotonic-1d is the exact continuous projection (1D only); exact-ot the exact
# discrete one between cell centres; entropic-ot tends to exact-ot as epsilon -> 0.
title: "Congestion projectors on the densities of Example 2 and of the 1D collisions"
base:
  job: projector-benchmark
  max_densities: 10
cases:
  source:
    - {name: example2-coarse, source: paper-example2-coarse.yaml, set: [time.t_end=0.9]}
    - {name: example2-paper, source: paper-example2.yaml, set: [time.t_end=1.0]}   # h = 0.3, 267 x 267
    - {name: three-blocks-1d, source: collisions-1d-three-blocks.yaml}
  projector:
    - {name: neighbour-qp, projector: {plugin: neighbour-qp}}
    - {name: neighbour-lp, projector: {plugin: neighbour-lp}}
    - {name: exact-ot, projector: {plugin: exact-ot}}
    - {name: entropic-ot-1, projector: {plugin: entropic-ot, epsilon: 1.0}}
    - {name: entropic-ot-0.3, projector: {plugin: entropic-ot, epsilon: 0.3}}
    - {name: entropic-ot-0.1, projector: {plugin: entropic-ot, epsilon: 0.1}}
    - {name: isotonic-1d, projector: {plugin: isotonic-1d}}
exclude:
  - {source: example2-coarse, projector: isotonic-1d}   # 1D only
  - {source: example2-paper, projector: isotonic-1d}
  - {source: example2-paper, projector: entropic-ot-1}  # the entropic projections at h = 0.3: not run here
  - {source: example2-paper, projector: entropic-ot-0.3}
  - {source: example2-paper, projector: entropic-ot-0.1}
metrics: [projector-benchmark]
report:
  tables:
    - title: Projections of the same densities
      columns: [source, projector, projector-benchmark.densities, projector-benchmark.failed, projector-benchmark.cost,
                projector-benchmark.max_density, projector-benchmark.com_shift, projector-benchmark.disp_median,
                projector-benchmark.disp_p90, projector-benchmark.disp_max, projector-benchmark.time]
  plots:
    - {x: projector, y: projector-benchmark.time, group: source, kind: bar, logy: true,
       title: "mean wall time per projection (s)", file: time.png}
