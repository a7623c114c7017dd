# Three saturated blocks in 1D (velocities 2, 1, -1; total momentum 0.4), tau |v|max / h = 1/4:
# the prototype of the Remark 4 measurement (issue 3). Exact solution: two collisions, then one
# cluster at velocity 0.4 / 0.6. Used by collisions-1d-projectors and projector-comparison.
domain: {lower: [-1.0], upper: [1.0], h: 0.01}
time: {tau: 0.00125, t_end: 0.6, output_every: 0.05}
initial:
  - {shape: box, lower: [-0.7], upper: [-0.5], density: 1.0, velocity: [2.0]}
  - {shape: box, lower: [-0.3], upper: [-0.1], density: 1.0, velocity: [1.0]}
  - {shape: box, lower: [0.1], upper: [0.3], density: 1.0, velocity: [-1.0]}
scheme:
  velocity_projection: {plugin: isotonic, c: 0.1}
  transport: {plugin: lagrangian, outflow: remove}   # dust (< 1e-12 of the mass) reaches the walls
  congestion_projection: {plugin: isotonic-1d}
