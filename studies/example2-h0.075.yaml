# The paper's Example 2 at four times its resolution: h = 0.075 (1067 x 1067 cells, the grid
# enlarged symmetrically to a whole number of cells), tau = h/40 = 0.001875 (tau |v| / h = 1/4 as in
# the paper), to t = 2 (1067 steps; outputs every 0.24 = 128 steps, 2 itself is not a multiple of
# tau), with the paper's scheme and the recommended combination. What
# it records: that the run completes, its wall time and time per step (wall-time), conservation,
# the mirror symmetries in x and y (symmetry: Example 2 is symmetric in both, its momentum zero),
# the largest density, the kinetic energy, the saturated area and the clouds' velocities at the
# paper's times; the pictures are each case's density.png. The convergence of the scheme from
# h = 1.2 to this resolution is convergence-2d's. Hours on 2 cores (python -m pytest -m slow).
title: "Example 2 at h = 0.075: the paper's scheme and the recommended combination"
base: paper-example2.yaml
cases:
  - {name: paper, domain.h: 0.075, time: {tau: 0.001875, t_end: 2.0, output_every: 0.24}}
  - {name: recommended, domain.h: 0.075, time: {tau: 0.001875, t_end: 2.0, output_every: 0.24},
     scheme: {preset: recommended}}
metrics:
  - conservation
  - max-density
  - kinetic-energy
  - {metric: saturated-area, times: [0.96, 1.92]}
  - {metric: cloud-velocities, split: 0.0, times: [0.96, 1.92]}
  - {metric: dust, times: [0.96, 1.92]}
  - {metric: symmetry, axes: [0, 1]}
  - wall-time
report:
  tables:
    - title: "Example 2 at h = 0.075"
      columns: [name, wall-time.total, wall-time.per_step, conservation.mass_drift, conservation.momentum_drift,
                max-density.max, kinetic-energy.final, saturated-area.area@0.96, saturated-area.area@1.92,
                cloud-velocities.ux_left@0.96, cloud-velocities.ux_right@0.96, dust.walls,
                symmetry.density, symmetry.momentum]
  snapshots:
    - {times: [0, 0.96, 1.92]}
