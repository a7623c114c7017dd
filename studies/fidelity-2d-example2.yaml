# Issue 14, the paper's Example 2 (two square clouds of density 0.5 thrown against each other at
# +-10) at h = 0.6 and 0.3 (tau |v| / h = 1/4 as in the paper), to t = 1.02, with the Step 3 x
# Step 4 combinations of fidelity-2d (Step 3 also neighbour-lp and exact-ot, whose vertex solutions
# break the symmetry: symmetry.density), against the granular model (2 x 5220
# discs of radius 0.1, e = 0, tau = 0.003; paper-example2-micro) coarse-grained on the same grid,
# in blocks of 5 cells, outputs every 0.03 (the distances over time are in each case's
# macro-micro.csv and .png; the table gives the largest and the last). Example 2 ejects dust at h/tau = 40 with the paper's
# Step 4 (the transport removes what leaves: dust.walls). Tens of minutes (the grains about 5 min
# per resolution): python -m pytest -m slow.
title: "Example 2: Step 3 x Step 4 combinations against the grains, h = 0.6 and 0.3"
base: paper-example2.yaml
cases:
  resolution:
    - {name: h0.6, domain.h: 0.6, time.tau: 0.015}
    - {name: h0.3, domain.h: 0.3, time.tau: 0.0075}
  model:
    - {name: macro, time.t_end: 1.02, time.output_every: 0.03}
    - name: micro
      model: granular
      scheme: null
      initial: null
      time: {tau: 0.003, t_end: 1.02, output_every: 0.03}
      granular:
        radius: 0.1
        max_fraction: 0.82
        groups:
          - {shape: box, lower: [0.5, -10.0], upper: [20.5, 10.0], count: 5220, velocity: [-10.0, 0.0], seed: 1}
          - {shape: box, lower: [-20.5, -10.0], upper: [-0.5, 10.0], count: 5220, velocity: [10.0, 0.0], seed: 2}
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
  - {metric: macro-micro, reference: {model: micro}, split: 0.0, block: 5, times: [0, 0.51, 0.99]}
  - conservation
  - {metric: dust, times: [0.99]}
  - striping
  - kinetic-energy
  - {metric: symmetry, axes: [0, 1]}
  - wall-time
report:
  tables:
    - title: Against the grains (L1, W2 of the block-averaged densities) and the scheme's own scores
      columns: [resolution, model, variant, macro-micro.l1_max, macro-micro.w2_max, macro-micro.l1@1.02,
                macro-micro.w2@1.02, macro-micro.kinetic_energy_macro@1.02, macro-micro.kinetic_energy_micro@1.02,
                macro-micro.saturated_area_macro@1.02, macro-micro.saturated_area_micro@1.02, macro-micro.com_velocity_gap_max,
                conservation.momentum_drift, symmetry.density, dust.max, dust.max_speed, dust.walls, striping.max,
                wall-time.total]
  plots:
    - {x: variant, y: macro-micro.w2@1.02, group: resolution, kind: bar, where: {model: macro},
       title: "W2 to the grains at t = 1.02", file: w2.png}
    - {x: variant, y: dust.walls, group: resolution, kind: bar, logy: true, where: {model: macro},
       title: "mass through the walls by t = 1.02", file: walls.png}
  snapshots:
    - {times: [0.51, 0.99], where: {resolution: h0.3}}
