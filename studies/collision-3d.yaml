# A 3D example: two balls of density 0.8 and radius 0.6 thrown against each other at +-1 in
# [-2, 2]^3 (h = 0.1, 40^3 cells, tau = h/4: tau |v| / h = 1/4 as in the paper's Example 2), with the
# recommended combination (scheme: {preset: recommended}), head-on and off-centre (the right ball
# shifted by 0.4 in y: the contact is oblique and the pair spins). The balls' cells are averaged
# from the exact cross-sections of the ball (schemelab.initial.ball_cells). Conservation checked:
# mass and momentum (zero for both) to round-off, the angular momentum of the off-centre pair is
# not a constraint of the scheme and is reported as is (cloud velocities of each side). The density
# pictures are the z-averages (a projection along z) at the outputs. About a minute a case.
title: "3D: two balls colliding head-on and off-centre (recommended combination)"
base:
  domain: {lower: [-2.0, -2.0, -2.0], upper: [2.0, 2.0, 2.0], h: 0.1}
  time: {tau: 0.025, t_end: 0.6, output_every: 0.1}
  initial:
    - {shape: disc, center: [-0.7, 0.0, 0.0], radius: 0.6, density: 0.8, velocity: [1.0, 0.0, 0.0]}
    - {shape: disc, center: [0.7, 0.0, 0.0], radius: 0.6, density: 0.8, velocity: [-1.0, 0.0, 0.0]}
  scheme: {preset: recommended}
cases:
  - {name: head-on}
  - {name: off-centre, initial.1.center: [0.7, 0.4, 0.0]}
metrics:
  - conservation
  - max-density
  - kinetic-energy
  - {metric: saturated-area, times: [0.3, 0.6]}
  - {metric: cloud-velocities, split: 0.0, times: [0.3, 0.6]}
  - wall-time
report:
  tables:
    - title: "Conservation, congestion and the collision"
      columns: [name, conservation.mass_drift, conservation.momentum_drift, max-density.max, kinetic-energy.initial,
                kinetic-energy.final, saturated-area.area@0.6, cloud-velocities.ux_left@0.6,
                cloud-velocities.ux_right@0.6, cloud-velocities.uy_left@0.6, cloud-velocities.uy_right@0.6,
                wall-time.per_step]
  snapshots:
    - {times: [0, 0.2, 0.4, 0.6]}
