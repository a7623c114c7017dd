# Figure 2 / Proposition 3: two identical saturated blocks collide head-on in 1D (contact at
# t = 0.1). Each variant is compared with the exact sticky-block solution at every step:
# inexact_outputs counts the steps where the density is not exact (Proposition 3: at most 3,
# around the contact), l1_density/l1_momentum give the errors at t = 0.05, 0.15 and 0.3.
title: "Figure 2: two saturated blocks, the collision window of Proposition 3"
base: quickstart-collision-1d.yaml
cases:
  - {name: neighbour-qp}
  - {name: neighbour-qp+averaged, scheme.reconstruction.plugin: averaged}
  - {name: neighbour-qp+subcell, scheme.reconstruction.plugin: subcell}
  - {name: neighbour-qp-com+subcell, scheme.congestion_projection.plugin: neighbour-qp-com,
     scheme.reconstruction.plugin: subcell}
  - {name: neighbour-qp-com+averaged, scheme.congestion_projection.plugin: neighbour-qp-com,
     scheme.reconstruction.plugin: averaged}
  - {name: neighbour-lp, scheme.congestion_projection.plugin: neighbour-lp}
  - {name: exact-ot, scheme.congestion_projection.plugin: exact-ot}
  - {name: isotonic-1d, scheme.congestion_projection.plugin: isotonic-1d}
  - {name: all-isotonic, scheme.velocity_projection: {plugin: isotonic, c: 0.1},
     scheme.congestion_projection.plugin: isotonic-1d}
  - {name: lagrangian-1d, model: lagrangian-1d, scheme: null, lagrangian: {elements: 10000}}
sweep:
  product:
    time.output_every: [0.01]
metrics:
  - {metric: sticky-blocks, as: exact, times: [0.05, 0.15, 0.3]}
  - conservation
  - kinetic-energy
report:
  tables:
    - title: Distance to the sticky-block solution
      columns: [name, exact.inexact_outputs, exact.first_inexact_t, exact.last_inexact_t, exact.l1_density@0.15,
                exact.l1_density@0.3, exact.l1_momentum@0.3, exact.momentum_error, kinetic-energy.final]
  plots:
    - {x: name, y: [exact.l1_density@0.15, exact.l1_density@0.3], kind: bar, logy: true,
       title: "L1 density error after the collision", file: l1-density.png}
