# Figure 1: two saturated blocks colliding head-on at speeds +1 and -1 (contact at t = 0.1 on
# x = 0), in 1D (top of the figure: the pressure is a hat on the merged block) and in 2D (two
# 0.5 x 0.5 squares, bottom: the pressure solves -Δp = 2 δ_Γ on the two squares with p = 0 on
# their outer boundary). Issue 14's variants beside the paper's: the 2d face neighbours only
# (neighbour-qp-4), the centre of mass kept (neighbour-qp-com), and two other Step 4s (averaged,
# subcell: its impulse is not where the pressure pushes, README *Fidelity in 2D*), each with Remark
# 3's transport and with limited-downwind.
# impact-pressure compares the scheme's impulse Σπ/τ with that Poisson
# problem, solved independently with scipy.sparse on the same cells: ratio of the peaks and of
# the totals, relative L2 distance, and the fraction of the discrete impulse outside the blocks.
title: "Figure 1: the pressure at impact against the Poisson problem"
base:
  domain: {lower: [-1.0], upper: [1.0], h: 0.02}
  time: {tau: 0.01, t_end: 0.2, output_every: 0.01}
  initial:
    - {shape: box, lower: [-0.6], upper: [-0.1], density: 1.0, velocity: [1.0]}
    - {shape: box, lower: [0.1], upper: [0.6], density: 1.0, velocity: [-1.0]}
  scheme:
    velocity_projection: {plugin: pairwise-qp, c: 0.1}
    transport: {plugin: lagrangian, outflow: remove}
cases:
  geometry:
    - {name: 1d}
    - name: 2d
      domain: {lower: [-1.0, -1.0], upper: [1.0, 1.0], h: 0.02}
      initial:
        - {shape: box, lower: [-0.6, -0.25], upper: [-0.1, 0.25], density: 1.0, velocity: [1.0, 0.0]}
        - {shape: box, lower: [0.1, -0.25], upper: [0.6, 0.25], density: 1.0, velocity: [-1.0, 0.0]}
  projector:
    - {name: neighbour-qp, scheme.congestion_projection.plugin: neighbour-qp}
    - {name: exact-ot, scheme.congestion_projection.plugin: exact-ot}
    - {name: isotonic-1d, scheme.congestion_projection.plugin: isotonic-1d}
    - {name: neighbour-qp-4, scheme.congestion_projection: {plugin: neighbour-qp, neighbourhood: 4}}
    - {name: neighbour-qp-com, scheme.congestion_projection.plugin: neighbour-qp-com}
    - {name: neighbour-qp+averaged, scheme.reconstruction.plugin: averaged}
    - {name: neighbour-qp+subcell, scheme.reconstruction.plugin: subcell}
  transport:
    - {name: lagrangian}
    - {name: limited-downwind, scheme.transport.plugin: limited-downwind}
exclude: [{geometry: 2d, projector: isotonic-1d}, {geometry: 1d, projector: neighbour-qp-4}]
metrics: [impact-pressure, conservation, kinetic-energy]
report:
  tables:
    - title: Impulse pressure against the Poisson solution
      columns: [geometry, projector, transport, impact-pressure.peak_ratio, impact-pressure.total_ratio,
                impact-pressure.l2_relative, impact-pressure.outside_fraction, impact-pressure.collision_steps,
                kinetic-energy.final]
  plots:
    - {x: projector, y: [impact-pressure.peak_ratio, impact-pressure.total_ratio], group: transport, kind: bar,
       title: "discrete / exact impulse pressure", file: pressure-ratios.png}
