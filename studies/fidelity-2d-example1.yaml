# Issue 14, the paper's Example 1 (a disc of density 0.2 thrown at (10, 0) into a disc of density
# 0.2 at rest) at h = 1.2, 0.6 and 0.3 (tau |v| / h = 1/2 as in the paper), to t = 12, with the Step 3
# x Step 4 combinations of fidelity-2d (Step 3 also neighbour-lp and exact-ot), against the granular model (500 +
# 12500 discs of radius 0.1, e = 0, tau = 0.03; paper-example1-micro) coarse-grained on the same
# grid, in blocks of 5 cells (the distances over time in each case's macro-micro.csv; snapshots at
# the outputs nearest the paper's times 0.96, 2.04, 5.04, 9.96, 12). striping: the saturated
# crescent's alternating rows (issue 14). Every combination runs at the paper's h = 0.3 too since
# Step 1 poses its QP on working sets of pairs (before, the paper's scheme reached t = 8.8 in 25 min,
# then its Step 1 QP took 90-106 s per step on the 117 000 pairs of the connected support).
# 38 min with one job (the grains about 3 min per resolution): python -m pytest -m slow.
title: "Example 1: Step 3 x Step 4 combinations against the grains, h = 1.2, 0.6 and 0.3"
base: paper-example1-coarse.yaml
cases:
  resolution:
    - {name: h1.2, domain.h: 1.2, time.tau: 0.06}
    - {name: h0.6, domain.h: 0.6, time.tau: 0.03}
    - {name: h0.3, domain.h: 0.3, time.tau: 0.015}
  model:
    - {name: macro, time.output_every: 0.12}
    - name: micro
      model: granular
      scheme: null
      initial: null
      time: {tau: 0.03, t_end: 12.0, output_every: 0.12}
      granular:
        radius: 0.1
        max_fraction: 1.0
        groups:
          - {shape: disc, center: [-31.0, 0.0], radius: 5.0, count: 500, velocity: [10.0, 0.0], seed: 1}
          - {shape: disc, center: [0.0, 0.0], radius: 25.0, count: 12500, seed: 2}
  variant:
    - {name: paper}
    - {name: averaged, only: {model: macro}, scheme.reconstruction.plugin: averaged}
    - {name: subcell, only: {model: macro}, scheme.reconstruction.plugin: subcell}
    - {name: 4-neighbours, only: {model: macro}, scheme.congestion_projection: {plugin: neighbour-qp, neighbourhood: 4}}
    - {name: com, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com}
    - {name: com-averaged, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: averaged}
    - {name: com-subcell, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: subcell}
    - {name: com-averaged+ld, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: averaged, scheme.transport.plugin: limited-downwind}
    - {name: com-subcell+ld, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: subcell, scheme.transport.plugin: limited-downwind}
    - {name: neighbour-lp, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-lp}
    - {name: lp-averaged, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-lp,
       scheme.reconstruction.plugin: averaged}
    - {name: exact-ot, only: {model: macro}, scheme.congestion_projection.plugin: exact-ot}
    - {name: exact-ot-averaged, only: {model: macro}, scheme.congestion_projection.plugin: exact-ot,
       scheme.reconstruction.plugin: averaged}
metrics:
  - {metric: macro-micro, reference: {model: micro}, split: -25.5, block: 5, times: [0, 0.96, 2.04, 5.04, 9.96, 12]}
  - conservation
  - {metric: dust, times: [12]}
  - {metric: striping, times: [5.04, 9.96, 12]}
  - kinetic-energy
  - wall-time
report:
  tables:
    - title: Against the grains (L1, W2 of the block-averaged densities) and the scheme's own scores
      columns: [resolution, model, variant, macro-micro.l1_max, macro-micro.w2_max, macro-micro.l1@12, macro-micro.w2@12,
                macro-micro.saturated_area_macro@12, macro-micro.saturated_area_micro@12, macro-micro.com_velocity_gap_max,
                conservation.momentum_drift,
                dust.max, dust.max_speed, dust.walls, striping.max, striping.striping@9.96, wall-time.total]
  plots:
    - {x: variant, y: macro-micro.w2@12, group: resolution, kind: bar, where: {model: macro},
       title: "W2 to the grains at t = 12", file: w2.png}
    - {x: variant, y: striping.max, group: resolution, kind: bar, where: {model: macro},
       title: "striping (mass in one-cell oscillations), largest over the run", file: striping.png}
  snapshots:
    - {times: [2.04, 5.04, 12], where: {resolution: h0.6}}
