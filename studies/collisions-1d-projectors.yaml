# The 1D two- and three-block collisions with every congestion projector (and the exact
# Lagrangian model), against the exact sticky-block solution. tau |v|max / h = 1/4 as in the
# issue's prototype: the three blocks (velocities 2, 1, -1, total momentum 0.4) merge into one
# cluster moving at 0.4 / 0.6. Remark 4 in numbers: the discrete projections between cell
# centres (neighbour-lp, exact-ot) move the centre of mass at each collision and lose the
# cluster's momentum; the exact continuous projection (isotonic-1d, lagrangian-1d) keeps it.
# The granular model is the microscopic reference: 100 rods of radius 0.001 fill each block
# (e = 0, max_fraction 1), so its coarse-grained density is the blocks' (three blocks only:
# the two-block case would need its own rods).
title: "1D block collisions with every projector"
base: collisions-1d-three-blocks.yaml
cases:
  projector:
    - {name: neighbour-qp, scheme.congestion_projection.plugin: neighbour-qp}
    - {name: neighbour-lp, scheme.congestion_projection.plugin: neighbour-lp}
    - {name: exact-ot, scheme.congestion_projection.plugin: exact-ot}
    - {name: entropic-ot-0.3, scheme.congestion_projection: {plugin: entropic-ot, epsilon: 0.3}}
    - {name: entropic-ot-0.1, scheme.congestion_projection: {plugin: entropic-ot, epsilon: 0.1}}
    - {name: isotonic-1d, scheme.congestion_projection.plugin: isotonic-1d}
    - {name: lagrangian-1d, model: lagrangian-1d, scheme: null, lagrangian: {elements: 20000}}
    - name: granular
      model: granular
      scheme: null
      initial: null
      granular:
        radius: 0.001
        groups:
          - {shape: box, lower: [-0.7], upper: [-0.5], count: 100, velocity: [2.0]}
          - {shape: box, lower: [-0.3], upper: [-0.1], count: 100, velocity: [1.0]}
          - {shape: box, lower: [0.1], upper: [0.3], count: 100, velocity: [-1.0]}
  blocks:
    - {name: three}
    - name: two
      initial:
        - {shape: box, lower: [-0.5], upper: [-0.1], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.1], upper: [0.3], density: 1.0, velocity: [-1.0]}
exclude: [{projector: granular, blocks: two}]
metrics:
  - {metric: sticky-blocks, as: exact, times: [0.3, 0.6]}
  - conservation
  - kinetic-energy
  - wall-time
report:
  tables:
    - title: Against the sticky-block solution
      columns: [blocks, projector, exact.collisions, exact.l1_density@0.3, exact.l1_density@0.6, exact.l1_momentum@0.6,
                exact.momentum_error, kinetic-energy.final, wall-time.per_step]
  plots:
    - {x: projector, y: exact.momentum_error, group: blocks, kind: bar, logy: true,
       title: "largest momentum error over the run", file: momentum-error.png}
