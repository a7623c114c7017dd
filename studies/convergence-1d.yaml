# Refinement in h and tau together (tau |v| / h = 1/2) of the two-block collision of Figure 2,
# against the exact sticky-block solution at t = 0.3 (after the contact at t = 0.1), with
# observed orders between successive grids. Grid schemes: numerical diffusion of the projected
# Lagrangian transport and the residual velocities of Step 1's pooled zone make them first
# order at best; the averaged reconstruction and the exact projections are compared with them.
title: "Convergence in h and tau against the sticky-block solution (1D)"
base: quickstart-collision-1d.yaml
cases:
  - {name: neighbour-qp}
  - {name: neighbour-qp+averaged, scheme.reconstruction.plugin: averaged}
  - {name: isotonic-1d, scheme.velocity_projection: {plugin: isotonic, c: 0.1},
     scheme.congestion_projection.plugin: isotonic-1d}
sweep:
  zip:
    domain.h: [0.02, 0.01, 0.005, 0.0025]
    time.tau: [0.01, 0.005, 0.0025, 0.00125]
metrics:
  - {metric: sticky-blocks, as: exact, times: [0.3]}
  - conservation
  - wall-time
report:
  tables:
    - title: Errors at t = 0.3
      columns: [name, domain.h, time.tau, exact.l1_density@0.3, exact.l1_momentum@0.3, exact.momentum_error,
                wall-time.total]
  orders:
    - {x: domain.h, y: exact.l1_density@0.3, group: name, title: "Observed orders, L1 density error"}
    - {x: domain.h, y: exact.l1_momentum@0.3, group: name, title: "Observed orders, L1 momentum error"}
  plots:
    - {x: domain.h, y: exact.l1_density@0.3, group: name, logx: true, logy: true,
       title: "L1 density error at t = 0.3", file: l1-density.png}
