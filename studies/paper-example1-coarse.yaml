# Example 1 of the paper (Section 3.2): a small disc of density 0.2 thrown at velocity (10, 0)
# into a large disc of density 0.2 at rest, on a coarse grid: h = 1.2 instead of 0.3, tau
# scaled with h (tau |v| / h = 1/2 as in the paper: 0.015 * 10 / 0.3). Snapshots at the
# paper's times t = 0, 1, 2, 5, 10, 12.
domain: {lower: [-40.0, -40.0], upper: [40.0, 40.0], h: 1.2}
time: {tau: 0.06, t_end: 12.0, output_every: 0.06}
initial:
  - {shape: disc, center: [-31.0, 0.0], radius: 5.0, density: 0.2, velocity: [10.0, 0.0]}
  - {shape: disc, center: [0.0, 0.0], radius: 25.0, density: 0.2}
scheme:
  velocity_projection: {plugin: pairwise-qp, c: 0.1}
  transport: {plugin: lagrangian, outflow: remove}
  congestion_projection: {plugin: neighbour-qp}
  reconstruction: {plugin: momentum}
