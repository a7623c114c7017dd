# The restitution law in 2D (issue 12): two identical 0.5 x 0.5 squares of density 1 thrown
# head-on at +1 and -1 (contact at t = 0.1 on x = 0), e in {0, 0.5, 1}, h = 0.04, tau = 0.01
# (tau |v| / h = 1/4), to t = 0.6, the paper's variants. The 1D law for two identical bodies:
# they leave at -e and +e, with kinetic energy e^2 times the initial 0.25. cloud-velocities:
# the centre-of-mass velocity of the mass on each side of x = 0 and the restitution its
# separation implies; mass squirts out sideways at the contact (2D), so the law cannot hold
# exactly: the table says by how much it misses. The 1D law is not the model's in 2D: at impact
# the model's law u+ = u- - (1 + e) grad p, -lap p = 2 delta_Gamma on the two squares (p = 0 on
# their boundary), takes from each square only the fraction
#   int_Gamma p / (|A| w / 2) = (16 H / (pi^3 L)) sum_{n odd} tanh(n pi L / (2 H)) / n^3 = 0.2704
# of its momentum (squares: L = 2H; the sine series of the impact-pressure tests; it tends to 1
# for thin blocks, the 1D law), so right after the impact each square's centre of mass still
# moves inwards at 1 - 0.2704 (1 + e): 0.730 (e = 0), 0.594 (0.5), 0.459 (1); the rest of the
# momentum leaves in the sideways flow over the following steps. The scheme gives that law at e = 0
# (one step after the contact: 0.690 at this h, 0.720 at h = 0.02; tests/test_collisions.py).
title: "The restitution law in 2D: head-on squares"
base:
  domain: {lower: [-1.6, -1.2], upper: [1.6, 1.2], h: 0.04}
  time: {tau: 0.01, t_end: 0.6, output_every: 0.1}
  initial:
    - {shape: box, lower: [-0.6, -0.25], upper: [-0.1, 0.25], density: 1.0, velocity: [1.0, 0.0]}
    - {shape: box, lower: [0.1, -0.25], upper: [0.6, 0.25], density: 1.0, velocity: [-1.0, 0.0]}
  scheme:
    transport: {plugin: lagrangian, outflow: remove}
sweep:
  product: {restitution: [0.0, 0.5, 1.0]}
metrics:
  - {metric: cloud-velocities, as: clouds}
  - conservation
  - kinetic-energy
  - max-density
report:
  tables:
    - title: Separation of the squares against the 1D law (-e, +e; energy e^2 x 0.25)
      columns: [restitution, clouds.ux_left@0.6, clouds.ux_right@0.6, clouds.e_effective@0.6,
                kinetic-energy.initial, kinetic-energy.final, conservation.momentum_drift, max-density.max]
  snapshots:
    - {times: [0, 0.1, 0.2, 0.3, 0.6]}
