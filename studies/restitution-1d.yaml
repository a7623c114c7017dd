# The restitution law v' = V - e (v - V) (paper's conclusion, issue 12) in every model: two
# saturated blocks, unequal (A = [-0.6, -0.1) at +1, B = [0.1, 0.3) at -1: V = 3/7) and identical
# ([-0.5, -0.1) at +1, [0.1, 0.5) at -1: V = 0), e in {0, 0.25, 0.5, 0.75, 1}, h = 0.01,
# tau = 0.0025, to t = 0.5 (outputs every step). Models: the grid scheme with the paper's variants
# (grid) and with the exact 1D projections (grid-exact-1d: isotonic and isotonic-1d, which keep
# momentum to round-off), lagrangian-1d (10^4 elements, exact) and granular rods of radius
# 0.001 filling the blocks (Newton's law per contact). The grid scheme sums each collision's
# impulse over its steps (Step 1's velocity change plus Step 3's displacement / tau) and gives
# e times the sum once, when the cluster receives no more impulse
# (schemelab_plugins/models/_grid_restitution.py). block-velocities: the velocity of each block's
# slice of the mass at t = 0.5 against the law, the kinetic energy, the collision outputs.
title: "The restitution law in every model"
base:
  domain: {lower: [-2.0], upper: [2.0], h: 0.01}
  time: {tau: 0.0025, t_end: 0.5, output_every: 0.0025}
  initial:
    - {shape: box, lower: [-0.6], upper: [-0.1], density: 1.0, velocity: [1.0]}
    - {shape: box, lower: [0.1], upper: [0.3], density: 1.0, velocity: [-1.0]}
  scheme:
    transport: {plugin: lagrangian, outflow: remove}   # the grid transport's geometric tails reach the walls
cases:
  model:
    - {name: grid}
    - name: grid-exact-1d
      scheme.velocity_projection: {plugin: isotonic}
      scheme.congestion_projection: {plugin: isotonic-1d}
    - {name: lagrangian-1d, model: lagrangian-1d, scheme: null, lagrangian: {elements: 10000}}
    - {name: granular, model: granular, scheme: null, initial: null, granular: {radius: 0.001}}
  blocks:
    - name: unequal
      only: {model: [grid, grid-exact-1d, lagrangian-1d]}
    - name: unequal
      only: {model: granular}
      granular.groups:
        - {shape: box, lower: [-0.6], upper: [-0.1], count: 250, velocity: [1.0]}
        - {shape: box, lower: [0.1], upper: [0.3], count: 100, velocity: [-1.0]}
    - name: identical
      only: {model: [grid, grid-exact-1d, lagrangian-1d]}
      initial:
        - {shape: box, lower: [-0.5], upper: [-0.1], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.1], upper: [0.5], density: 1.0, velocity: [-1.0]}
    - name: identical
      only: {model: granular}
      granular.groups:
        - {shape: box, lower: [-0.5], upper: [-0.1], count: 200, velocity: [1.0]}
        - {shape: box, lower: [0.1], upper: [0.5], count: 200, velocity: [-1.0]}
  e:
    - {name: "0", restitution: 0.0}
    - {name: "0.25", restitution: 0.25}
    - {name: "0.5", restitution: 0.5}
    - {name: "0.75", restitution: 0.75}
    - {name: "1", restitution: 1.0}
metrics:
  - {metric: block-velocities, as: law, times: [0.5]}
  - conservation
  - wall-time
report:
  tables:
    - title: Block velocities at t = 0.5 against the rigid law
      columns: [blocks, model, e, law.exact1, law.v1@0.5, law.error1@0.5, law.exact2, law.v2@0.5, law.error2@0.5,
                law.kinetic_energy_0, law.kinetic_energy@0.5, law.collision_steps, conservation.momentum_drift]
  plots:
    - {x: law.e, y: [law.v1@0.5, law.v2@0.5, law.exact1, law.exact2], group: model, where: {blocks: unequal},
       title: "unequal blocks: velocity of A (v1) and B (v2) at t = 0.5 against e (exact: the rigid law)",
       file: unequal.png}
    - {x: law.e, y: [law.error1@0.5, law.error2@0.5], group: model, where: {blocks: identical},
       title: "identical blocks: error of each block's velocity against the rigid law", file: identical.png}
