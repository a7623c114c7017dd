# Quick start: two identical saturated blocks colliding head-on in 1D (Figure 1 top /
# Figure 2 of the paper, Proposition 3). tau |v| / h = 1, so the blocks translate exactly
# until they touch at t = 0.1; the exact solution afterwards is one block at rest on
# [-0.4, 0.4]. Compare density.png and diagnostics.csv with that.
domain: {lower: [-1.0], upper: [1.0], h: 0.01}
time: {tau: 0.01, t_end: 0.3, output_every: 0.05}
initial:
  - {shape: box, lower: [-0.5], upper: [-0.1], density: 1.0, velocity: [1.0]}
  - {shape: box, lower: [0.1], upper: [0.5], density: 1.0, velocity: [-1.0]}
scheme:
  velocity_projection: {plugin: pairwise-qp, c: 0.1, backend: piqp}
  transport: {plugin: lagrangian}
  congestion_projection: {plugin: neighbour-qp}
  reconstruction: {plugin: momentum}
