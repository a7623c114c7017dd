# Issue 14: every congestion projection x reconstruction (Step 3 x Step 4) combination, the
# paper's default (neighbour-qp + momentum) included, scored on collisions with exact answers
# or exact symmetries:
#   1d-two / 1d-two-cfl1: saturated blocks A = [-0.6, -0.2) at +1 and B = [0.1, 0.3) at -1,
#     h = 0.01, tau |v| / h = 1/2 and 1; exact: one sticky block at 1/3 (sticky-blocks).
#   1d-three: blocks at 2, 1, -1 (collisions-1d-three-blocks), tau |v|max / h = 1/2; exact: one
#     cluster at 0.4 / 0.6 after two collisions.
#   2d-squares: saturated squares [0.1, 1.1] x [-0.5, 0.5] and its mirror at -+1 on [-2, 2]^2,
#     h = 0.1, tau = 0.05: mirror symmetric in x and y, total momentum 0; the dust test of the issue.
#   2d-box-disc: a box of density 0.8 around (-1, 0.2) at +1 meets a disc of density 0.6 at
#     (1, 0) moving at -1, h = 0.1, tau = 0.01: an oblique contact (the issue's dust case).
# Step 1 is the paper's (pairwise-qp, c = 0.1) everywhere; Step 2 is Remark 3's (lagrangian) or
# the limited-downwind transport (no geometric tails in front of the mass); the transport removes
# what leaves (mass through the walls is a score, conservation.mass_removed and dust.walls).
# neighbour-qp-4 is neighbour-qp with the 2d face neighbours only (the same as 8 in 1D);
# isotonic-1d is the exact 1D projection (1D only).
title: "Fidelity in 2D: every Step 3 x Step 4 combination against exact answers"
base:
  domain: {lower: [-2.0, -2.0], upper: [2.0, 2.0], h: 0.1}
  time: {tau: 0.05, t_end: 1.0, output_every: 0.05}
  initial:
    - {shape: box, lower: [-1.1, -0.5], upper: [-0.1, 0.5], density: 1.0, velocity: [1.0, 0.0]}
    - {shape: box, lower: [0.1, -0.5], upper: [1.1, 0.5], density: 1.0, velocity: [-1.0, 0.0]}
  scheme:
    velocity_projection: {plugin: pairwise-qp, c: 0.1}
    transport: {plugin: lagrangian, outflow: remove}
cases:
  geometry:
    - name: 1d-two
      domain: {lower: [-1.0], upper: [1.0], h: 0.01}
      time: {tau: 0.005, t_end: 0.6, output_every: 0.005}
      initial:
        - {shape: box, lower: [-0.6], upper: [-0.2], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.1], upper: [0.3], density: 1.0, velocity: [-1.0]}
    - name: 1d-two-cfl1
      domain: {lower: [-1.0], upper: [1.0], h: 0.01}
      time: {tau: 0.01, t_end: 0.6, output_every: 0.01}
      initial:
        - {shape: box, lower: [-0.6], upper: [-0.2], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.1], upper: [0.3], density: 1.0, velocity: [-1.0]}
    - name: 1d-three
      domain: {lower: [-1.0], upper: [1.0], h: 0.01}
      time: {tau: 0.0025, t_end: 0.6, output_every: 0.05}
      initial:
        - {shape: box, lower: [-0.7], upper: [-0.5], density: 1.0, velocity: [2.0]}
        - {shape: box, lower: [-0.3], upper: [-0.1], density: 1.0, velocity: [1.0]}
        - {shape: box, lower: [0.1], upper: [0.3], density: 1.0, velocity: [-1.0]}
    - {name: 2d-squares}
    - name: 2d-box-disc
      time: {tau: 0.01, t_end: 1.0, output_every: 0.05}
      initial:
        - {shape: box, lower: [-1.3, -0.1], upper: [-0.7, 0.5], density: 0.8, velocity: [1.0, 0.0]}
        - {shape: disc, center: [1.0, 0.0], radius: 0.4, density: 0.6, velocity: [-1.0, 0.0]}
  congestion:
    - {name: neighbour-qp, scheme.congestion_projection.plugin: neighbour-qp}
    - {name: neighbour-qp-4, scheme.congestion_projection: {plugin: neighbour-qp, neighbourhood: 4}}
    - {name: neighbour-qp-com, scheme.congestion_projection.plugin: neighbour-qp-com}
    - {name: neighbour-lp, scheme.congestion_projection.plugin: neighbour-lp}
    - {name: exact-ot, scheme.congestion_projection.plugin: exact-ot}
    - {name: isotonic-1d, scheme.congestion_projection.plugin: isotonic-1d}
  reconstruction:
    - {name: momentum, scheme.reconstruction.plugin: momentum}
    - {name: averaged, scheme.reconstruction.plugin: averaged}
    - {name: subcell, scheme.reconstruction.plugin: subcell}
  transport:
    - {name: lagrangian}
    - {name: limited-downwind, scheme.transport.plugin: limited-downwind}
exclude:
  - {geometry: 2d-squares, congestion: isotonic-1d}
  - {geometry: 2d-box-disc, congestion: isotonic-1d}
  - {geometry: 1d-two, congestion: neighbour-qp-4}
  - {geometry: 1d-two-cfl1, congestion: neighbour-qp-4}
  - {geometry: 1d-three, congestion: neighbour-qp-4}
metrics:
  - {metric: sticky-blocks, as: exact, times: [0.6]}
  - conservation
  - kinetic-energy
  - max-density
  - {metric: dust, times: [1.0]}
  - {metric: symmetry, axes: [0, 1]}
  - striping
  - wall-time
report:
  tables:
    - title: 1D collisions against the sticky-block solution
      where: {geometry: [1d-two, 1d-two-cfl1, 1d-three]}
      columns: [geometry, congestion, reconstruction, transport, exact.l1_density@0.6, exact.l1_momentum@0.6, exact.momentum_error,
                conservation.momentum_drift, kinetic-energy.final, max-density.max]
    - title: "2D head-on squares: symmetry, momentum (0), dust and walls"
      where: {geometry: 2d-squares}
      columns: [congestion, reconstruction, transport, symmetry.density, symmetry.momentum, conservation.momentum_drift,
                dust.max, dust.max_speed, dust.walls, kinetic-energy.final, striping.max, max-density.max]
    - title: "2D box meets disc: momentum, dust and walls"
      where: {geometry: 2d-box-disc}
      columns: [congestion, reconstruction, transport, conservation.momentum_drift, dust.max, dust.max_speed, dust.walls,
                kinetic-energy.final, striping.max, max-density.max, wall-time.total]
  plots:
    - {x: congestion, y: dust.walls, group: reconstruction, kind: bar, logy: true,
       where: {geometry: 2d-squares, transport: lagrangian},
       title: "head-on squares: mass through the walls by t = 1", file: squares-walls.png}
    - {x: congestion, y: dust.walls, group: reconstruction, kind: bar, logy: true,
       where: {geometry: 2d-squares, transport: limited-downwind},
       title: "head-on squares, limited-downwind transport: mass through the walls by t = 1",
       file: squares-walls-limited-downwind.png}
    - {x: congestion, y: conservation.momentum_drift, group: reconstruction, kind: bar, logy: true,
       where: {geometry: 1d-two, transport: lagrangian}, title: "1D unequal blocks: largest momentum drift", file: blocks-momentum.png}
  snapshots:
    - {times: [0.0, 0.2, 0.5, 1.0], where: {geometry: [2d-squares, 2d-box-disc]}}
