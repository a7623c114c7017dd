# Example 2 of the paper (two square clouds thrown against each other, Section 3.2)
# on a coarse grid: h = 1.2 instead of 0.3, and tau scaled with h (tau |v| / h = 1/4 as in
# the paper: 0.0075 * 10 / 0.3). Runs in seconds; the paper's resolution is
# paper-example2.yaml.
domain: {lower: [-40.0, -40.0], upper: [40.0, 40.0], h: 1.2}
time: {tau: 0.03, t_end: 1.5, output_every: 0.3}
initial:
  - {shape: box, lower: [0.5, -10.0], upper: [20.5, 10.0], density: 0.5, velocity: [-10.0, 0.0]}
  - {shape: box, lower: [-20.5, -10.0], upper: [-0.5, 10.0], density: 0.5, velocity: [10.0, 0.0]}
scheme:
  velocity_projection: {plugin: pairwise-qp, c: 0.1}
  transport: {plugin: lagrangian, outflow: remove}   # dust ejected at h/tau = 40 reaches the walls at t = 0.87
  congestion_projection: {plugin: neighbour-qp}
  reconstruction: {plugin: momentum}
