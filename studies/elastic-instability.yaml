# The elastic instability of the paper's conclusion: the block 1_(-1,0) at velocity 1 hits the
# block 1_(0,1) at rest with e = 1; then the right block is cut, 1_(0,a) + 1_(a+eps,1+eps), a = 1/2,
# and eps -> 0. Explicit solution (rigid blocks, masses = lengths, pairwise elastic impacts
# v' = V - (v - V), schemelab.exact.binary_collisions):
#   eps = 0 (one right block, equal masses): the left block stops, the right one leaves at 1:
#     (0, 1).
#   eps > 0: L (mass 1, v 1) hits R1 (mass 1/2, at rest): L 1/3, R1 4/3; R1 crosses the gap and
#     hits R2 (mass 1/2): equal masses exchange, R1 0, R2 4/3; L catches R1: L 1/9, R1 4/9; then
#     every pair separates. Final (1/9, 4/9, 4/3) for every eps > 0, with kinetic energy 1/2 as
#     at t = 0: the limit eps -> 0 is not the eps = 0 answer (where R1 and R2 leave together at 1).
# Models, tau = 0.00125, h = 0.005, to t = 1, eps in {0.01, 0.02, 0.05, 0.1}: the grid scheme with
# the exact 1D projections (isotonic, isotonic-1d; the paper's neighbour-qp fails on these
# degenerate 1D projections with every back-end, max iterations), lagrangian-1d (20000 elements)
# and granular rods of radius 0.005 (Newton's law per contact, 100 + 50 + 50 rods). A scheme that
# resolves a collision within a step treats bodies closer than about tau |v| as one.
title: "The elastic instability: a cut block and e = 1"
base:
  domain: {lower: [-1.5], upper: [3.0], h: 0.005}
  time: {tau: 0.00125, t_end: 1.0, output_every: 0.05}
  scheme:
    transport: {plugin: lagrangian, outflow: remove}
    reconstruction: {plugin: momentum}
  restitution: 1.0   # every model's: the one key reaches the grid scheme, the elements and the grains
cases:
  model:
    - name: grid-exact-1d
      scheme.velocity_projection: {plugin: isotonic}
      scheme.congestion_projection: {plugin: isotonic-1d}
    - {name: lagrangian-1d, model: lagrangian-1d, scheme: null, lagrangian: {elements: 20000}}
    - {name: granular, model: granular, scheme: null, granular: {radius: 0.005}}
  eps:
    - name: "single"
      only: {model: [grid-exact-1d, lagrangian-1d]}
      initial:
        - {shape: box, lower: [-1.0], upper: [0.0], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [1.0], density: 1.0}
    - name: "single"
      only: {model: granular}
      granular.groups:
        - {shape: box, lower: [-1.0], upper: [0.0], count: 100, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [1.0], count: 100}
    - name: "0.01"
      only: {model: [grid-exact-1d, lagrangian-1d]}
      initial:
        - {shape: box, lower: [-1.0], upper: [0.0], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [0.5], density: 1.0}
        - {shape: box, lower: [0.51], upper: [1.01], density: 1.0}
    - name: "0.01"
      only: {model: granular}
      granular.groups:
        - {shape: box, lower: [-1.0], upper: [0.0], count: 100, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [0.5], count: 50}
        - {shape: box, lower: [0.51], upper: [1.01], count: 50}
    - name: "0.02"
      only: {model: [grid-exact-1d, lagrangian-1d]}
      initial:
        - {shape: box, lower: [-1.0], upper: [0.0], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [0.5], density: 1.0}
        - {shape: box, lower: [0.52], upper: [1.02], density: 1.0}
    - name: "0.02"
      only: {model: granular}
      granular.groups:
        - {shape: box, lower: [-1.0], upper: [0.0], count: 100, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [0.5], count: 50}
        - {shape: box, lower: [0.52], upper: [1.02], count: 50}
    - name: "0.05"
      only: {model: [grid-exact-1d, lagrangian-1d]}
      initial:
        - {shape: box, lower: [-1.0], upper: [0.0], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [0.5], density: 1.0}
        - {shape: box, lower: [0.55], upper: [1.05], density: 1.0}
    - name: "0.05"
      only: {model: granular}
      granular.groups:
        - {shape: box, lower: [-1.0], upper: [0.0], count: 100, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [0.5], count: 50}
        - {shape: box, lower: [0.55], upper: [1.05], count: 50}
    - name: "0.1"
      only: {model: [grid-exact-1d, lagrangian-1d]}
      initial:
        - {shape: box, lower: [-1.0], upper: [0.0], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [0.5], density: 1.0}
        - {shape: box, lower: [0.6], upper: [1.1], density: 1.0}
    - name: "0.1"
      only: {model: granular}
      granular.groups:
        - {shape: box, lower: [-1.0], upper: [0.0], count: 100, velocity: [1.0]}
        - {shape: box, lower: [0.0], upper: [0.5], count: 50}
        - {shape: box, lower: [0.6], upper: [1.1], count: 50}
metrics:
  - {metric: block-velocities, as: law}
  - conservation
  - wall-time
report:
  tables:
    - title: Final velocity of each block (t = 1) against the explicit solution
      columns: [eps, model, law.exact1, law.v1@1, law.exact2, law.v2@1, law.exact3, law.v3@1,
                law.kinetic_energy_0, law.kinetic_energy@1, conservation.momentum_drift]
