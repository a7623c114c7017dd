# Example 2 of the paper at its resolution (Section 3.2): two square clouds of density 0.5
# thrown against each other at velocities ±10 on Ω = [-40, 40]², h = 0.3, τ = 0.0075
# (τ|v|/h = 1/4). 80/0.3 is not a whole number of cells: the grid is enlarged symmetrically
# to 267 x 267 cells. Snapshots every 0.25 (the paper shows t = 0 and t = 1 on).
domain: {lower: [-40.0, -40.0], upper: [40.0, 40.0], h: 0.3}
time: {tau: 0.0075, t_end: 2.0, output_every: 0.25}
initial:
  - {shape: box, lower: [0.5, -10.0], upper: [20.5, 10.0], density: 0.5, velocity: [-10.0, 0.0]}
  - {shape: box, lower: [-20.5, -10.0], upper: [-0.5, 10.0], density: 0.5, velocity: [10.0, 0.0]}
scheme:
  velocity_projection: {plugin: pairwise-qp, c: 0.1}
  transport: {plugin: lagrangian, outflow: remove}   # dust ejected at h/tau = 40 (see README)
  congestion_projection: {plugin: neighbour-qp}
  reconstruction: {plugin: momentum}
