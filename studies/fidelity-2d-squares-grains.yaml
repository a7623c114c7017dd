# Issue 14's head-on squares (saturated [0.1, 1.1] x [-0.5, 0.5] and its mirror at -+1 on [-2, 2]^2,
# h = 0.1, tau = 0.05, to t = 1) with the Step 3 x Step 4 combinations of fidelity-2d, against the
# granular model: 2 x 1670 discs of radius 0.0125 (e = 0, tau = 0.004; max_fraction 0.82, so that
# the coarse-grained density of the squares is 1 at t = 0), coarse-grained on the same grid. The
# grains squirt a jet along the contact line (its tip at y = +-1.2 by t = 1, the fastest grains near
# 1 there) and spread the pair sideways; the macro-micro metric compares densities (L1, W2 in blocks
# of 2 x 2 cells), kinetic energies and saturated areas over time. About 2 min (--jobs 2).
title: "Head-on squares: Step 3 x Step 4 combinations against the grains"
base:
  domain: {lower: [-2.0, -2.0], upper: [2.0, 2.0], h: 0.1}
  time: {tau: 0.05, t_end: 1.0, output_every: 0.05}
  initial:
    - {shape: box, lower: [-1.1, -0.5], upper: [-0.1, 0.5], density: 1.0, velocity: [1.0, 0.0]}
    - {shape: box, lower: [0.1, -0.5], upper: [1.1, 0.5], density: 1.0, velocity: [-1.0, 0.0]}
  scheme:
    velocity_projection: {plugin: pairwise-qp, c: 0.1}
    transport: {plugin: lagrangian, outflow: remove}
cases:
  model:
    - {name: macro, time.output_every: 0.2}
    - name: micro
      model: granular
      scheme: null
      initial: null
      time: {tau: 0.004, t_end: 1.0, output_every: 0.2}
      granular:
        radius: 0.0125
        max_fraction: 0.82
        groups:
          - {shape: box, lower: [-1.1, -0.5], upper: [-0.1, 0.5], count: 1670, velocity: [1.0, 0.0], seed: 1}
          - {shape: box, lower: [0.1, -0.5], upper: [1.1, 0.5], count: 1670, velocity: [-1.0, 0.0], seed: 2}
  variant:
    - {name: paper}
    - {name: averaged, only: {model: macro}, scheme.reconstruction.plugin: averaged}
    - {name: subcell, only: {model: macro}, scheme.reconstruction.plugin: subcell}
    - {name: 4-neighbours, only: {model: macro}, scheme.congestion_projection: {plugin: neighbour-qp, neighbourhood: 4}}
    - {name: com-averaged, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: averaged}
    - {name: com-subcell, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: subcell}
    - {name: paper+ld, only: {model: macro}, scheme.transport.plugin: limited-downwind}
    - {name: com-averaged+ld, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: averaged, scheme.transport.plugin: limited-downwind}
    - {name: com-subcell+ld, only: {model: macro}, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: subcell, scheme.transport.plugin: limited-downwind}
metrics:
  - {metric: macro-micro, reference: {model: micro}, split: 0.0, block: 2, times: [0.2, 0.6, 1.0]}
  - {metric: dust, times: [1.0]}
  - kinetic-energy
report:
  tables:
    - title: Against the grains (L1, W2 of the 2 x 2 block-averaged densities)
      columns: [model, variant, macro-micro.l1_max, macro-micro.w2_max, macro-micro.l1@1, macro-micro.w2@1,
                macro-micro.kinetic_energy_macro@1, macro-micro.kinetic_energy_micro@1,
                macro-micro.saturated_area_macro@1, macro-micro.saturated_area_micro@1, dust.max_speed, dust.walls]
  figures:
    - {file: macro-micro-snapshots.png, where: {variant: [paper, averaged, subcell]},
       title: "macroscopic density beside the grains"}
