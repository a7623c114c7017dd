# The paper's two 2D examples (Section 3.2) on coarse grids (h = 1.2), with the default scheme
# and with the exact discrete projection: conservation (the total momentum is exact in the
# scheme, Prop. 2: (0.2·π·5²·10, 0) for Example 1, 0 for Example 2), the largest density, the
# kinetic energy left and the time per step. The paper's resolution (h = 0.3) is paper-example2.yaml, run by python -m pytest -m slow.
title: "The paper's Examples 1 and 2 on coarse grids"
base: paper-example2-coarse.yaml
cases:
  example:
    - {name: example1, initial: [{shape: disc, center: [-31.0, 0.0], radius: 5.0, density: 0.2, velocity: [10.0, 0.0]},
                                 {shape: disc, center: [0.0, 0.0], radius: 25.0, density: 0.2}],
       time: {tau: 0.06, t_end: 12.0, output_every: 0.06}}
    - {name: example2}
  projector:
    - {name: neighbour-qp}
    - {name: exact-ot, scheme.congestion_projection.plugin: exact-ot}
    # the same projection, another optimal plan among equally near cells: how much the results depend on it
    - {name: exact-ot-seed1, scheme.congestion_projection: {plugin: exact-ot, tie_break_seed: 1}}
    - {name: exact-ot-seed2, scheme.congestion_projection: {plugin: exact-ot, tie_break_seed: 2}}
metrics: [conservation, max-density, kinetic-energy, wall-time]
report:
  tables:
    - title: Conservation, congestion and cost
      columns: [example, projector, conservation.mass_drift, conservation.momentum_drift, conservation.mass_removed,
                max-density.max, kinetic-energy.ratio, wall-time.per_step, wall-time.congestion_projection,
                wall-time.velocity_projection]
  snapshots:   # the paper's snapshot times (Section 3.2): Example 1 at 0, 1, 2, 5, 10, 12; Example 2 from 0 and 1 on
    - {times: [0, 1, 2, 5, 10, 12], where: {example: example1}}
    - {times: [0, 0.3, 0.6, 0.9, 1.2, 1.5], where: {example: example2}}
  plots:
    - {x: projector, y: wall-time.per_step, group: example, kind: bar, logy: true, title: "wall time per step (s)",
       file: time-per-step.png}
