# Issue 14: is the jet of the head-on squares dust or the model's? The squares of fidelity-2d
# ([0.1, 1.1] x [-0.5, 0.5] and its mirror at -+1 on [-2, 2]^2, to t = 1, tau = h/2) at
# h = 0.1, 0.05, 0.025, beside the exact impulse at impact: u+ - u- = -grad p with -lap p = 2 delta_Gamma
# on the two squares at contact, p = 0 on their boundary (impact-pressure, solved with scipy.sparse).
# Near the ends of the contact line p grows like r ln r, so the fastest sideways velocity it gives,
# impact-pressure.jet_exact, grows like (2/pi) ln(1/h): 0.44 per halving of h. dust.max_speed is the
# scheme's fastest cell over the run. Variants: the paper's scheme, neighbour-qp-com + averaged and
# neighbour-qp-com + subcell, both with the limited-downwind transport (no geometric tails, so what
# reaches the walls, dust.walls, is mass that flew there). About 2 min (--jobs 2).
title: "Head-on squares under refinement: the scheme's jet against the exact impulse's"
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
  resolution:
    - {name: h0.1}
    - {name: h0.05, domain.h: 0.05, time: {tau: 0.025, t_end: 1.0, output_every: 0.025}}
    - {name: h0.025, domain.h: 0.025, time: {tau: 0.0125, t_end: 1.0, output_every: 0.0125}}
  variant:
    - {name: paper}
    - {name: com-averaged+ld, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: averaged, scheme.transport.plugin: limited-downwind}
    - {name: com-subcell+ld, scheme.congestion_projection.plugin: neighbour-qp-com,
       scheme.reconstruction.plugin: subcell, scheme.transport.plugin: limited-downwind}
metrics:
  - impact-pressure
  - {metric: dust, times: [1.0]}
  - conservation
report:
  tables:
    - title: The scheme's fastest cell against the exact impulse's jet
      columns: [resolution, variant, impact-pressure.jet_exact, dust.max_speed, dust.walls, impact-pressure.peak_ratio,
                impact-pressure.total_ratio, conservation.momentum_drift]
  plots:
    - {x: resolution, y: dust.max_speed, group: variant, kind: bar, title: "fastest cell (U0) by resolution",
       file: max-speed.png}
