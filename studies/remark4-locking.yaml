# Remark 4: the JKO scheme for transport at constant velocity U (|U| = 1), with the straight
# cost (an LP: moving mass costs h²/(2τ) and gains h|U|, so nothing moves while τ|U| < h/2)
# and the modified cost (13) (its optimal flux is τUρ/h: the upwind scheme in 1D), over
# τ|U|/h = 0.05 ... 1, in 1D and in 2D along an axis and along (0.6, 0.8), with both
# neighbourhoods (in 1D both are the two adjacent cells). translation.com_speed is the speed
# of the centre of mass over |U| (1 is right, 0 is locked), l1_exact the L1 distance to the
# exactly translated patch at t = 0.4, l1_upwind (1D) the distance to an upwind scheme
# written independently in the metric.
title: "Remark 4: locking of the straight cost, upwind equivalence of the modified cost"
base:
  model: jko-transport
  domain: {lower: [0.0], upper: [2.0], h: 0.05}
  time: {tau: 0.005, t_end: 0.4, output_every: 0.4}
  initial: [{shape: box, lower: [0.2], upper: [0.6], density: 0.8}]
  jko: {velocity: [1.0], congestion: false}
cases:
  geometry:
    - {name: 1d}
    - name: 2d-axis
      domain: {lower: [0.0, 0.0], upper: [2.0, 2.0], h: 0.05}
      initial: [{shape: box, lower: [0.2, 0.2], upper: [0.6, 0.6], density: 0.8}]
      jko.velocity: [1.0, 0.0]
    - name: 2d-oblique
      domain: {lower: [0.0, 0.0], upper: [2.0, 2.0], h: 0.05}
      initial: [{shape: box, lower: [0.2, 0.2], upper: [0.6, 0.6], density: 0.8}]
      jko.velocity: [0.6, 0.8]
  cost:
    - {name: straight-4, jko.cost: straight, jko.neighbourhood: 4}
    - {name: straight-8, jko.cost: straight, jko.neighbourhood: 8}
    - {name: modified-4, jko.cost: modified, jko.neighbourhood: 4}
    - {name: modified-8, jko.cost: modified, jko.neighbourhood: 8}
  nu:   # τ|U|/h
    - {name: "0.05", time.tau: 0.0025}
    - {name: "0.1", time.tau: 0.005}
    - {name: "0.25", time.tau: 0.0125}
    - {name: "0.45", time.tau: 0.0225}
    - {name: "0.55", time.tau: 0.0275}
    - {name: "0.75", time.tau: 0.0375}
    - {name: "1", time.tau: 0.05}
metrics: [translation, wall-time]
report:
  tables:
    - title: Centre-of-mass speed / |U| and distances at t = 0.4
      columns: [geometry, cost, nu, translation.com_speed, translation.l1_exact, translation.l1_upwind]
  plots:
    - {x: nu, y: translation.com_speed, group: [geometry, cost], title: "centre-of-mass speed / |U|",
       file: com-speed.png}
    - {x: nu, y: translation.l1_exact, group: [geometry, cost], logy: true,
       title: "L1 distance to the exact translate at t = 0.4", file: l1-exact.png}
