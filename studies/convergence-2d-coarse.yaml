# Does the scheme converge in 2D? The coarse version of convergence-2d (minutes: python -m pytest
# -m slow): the paper's Example 2 and the head-on squares at h = 1.2, 0.6 and 0.3, tau = h/40
# (tau |v| / h = 1/4, the paper's at h = 0.3), with the paper's scheme and the recommended
# combination. The squares are fidelity-2d's head-on squares scaled by 12 in space and 10 in
# speed (saturated 12 x 12 squares at +-10 on [-24, 24]^2, to t = 0.96, before their jets reach the
# walls: the same collision seen with 10, 20 and 40 cells a side), so that both geometries share
# one list of h.
# refinement: L1 and W2 between each resolution and the next finer one, both densities averaged
# onto one grid of 2.4 x 2.4 cells (schemelab.distances.remap: the grids at several h do not cover
# the same box), at t = 0.48 and 0.96; the report's orders are the observed orders of these
# successive distances (d(h) ~ C h^p gives d(h)/d(h/2) = 2^p). grains: the same distances to
# the grains of the coarse micro studies (Example 2: 2 x 209 discs of radius 0.5, tau = 0.015; the
# squares: 2 x 418 discs of radius 0.3 at fidelity-2d-squares-grains' area fraction 0.82, tau =
# 0.0075, tau |v| / r = 0.25; 150 discs of radius 0.5 do not fit the squares). Saturated area,
# cloud velocities and kinetic energy against h beside.
title: "Convergence in 2D, coarse: Example 2 and the head-on squares at h = 1.2, 0.6, 0.3"
base: paper-example2-coarse.yaml
cases:
  geometry:
    - {name: example2, time: {t_end: 1.44, output_every: 0.12}}
    - name: squares
      domain.lower: [-24.0, -24.0]
      domain.upper: [24.0, 24.0]
      time: {t_end: 0.96, output_every: 0.12}
      initial:
        - {shape: box, lower: [-13.2, -6.0], upper: [-1.2, 6.0], density: 1.0, velocity: [10.0, 0.0]}
        - {shape: box, lower: [1.2, -6.0], upper: [13.2, 6.0], density: 1.0, velocity: [-10.0, 0.0]}
  resolution:
    - {name: "1.2", domain.h: 1.2, time.tau: 0.03}
    - {name: "0.6", domain.h: 0.6, time.tau: 0.015}
    - {name: "0.3", domain.h: 0.3, time.tau: 0.0075}
  scheme:
    - {name: paper}
    - {name: recommended, scheme: {preset: recommended}}
  model:
    - {name: macro}
    - &grains
      name: grains-example2
      only: {geometry: example2, resolution: "0.6", scheme: paper}
      model: granular
      scheme: null
      initial: null
      time.tau: 0.015
      granular:
        radius: 0.5
        max_fraction: 0.82
        groups:
          - {shape: box, lower: [0.5, -10.0], upper: [20.5, 10.0], count: 209, velocity: [-10.0, 0.0], seed: 1}
          - {shape: box, lower: [-20.5, -10.0], upper: [-0.5, 10.0], count: 209, velocity: [10.0, 0.0], seed: 2}
    - <<: *grains
      name: grains-squares
      only: {geometry: squares, resolution: "0.6", scheme: paper}
      time.tau: 0.0075
      granular:
        radius: 0.3
        max_fraction: 0.82
        groups:
          - {shape: box, lower: [-13.2, -6.0], upper: [-1.2, 6.0], count: 418, velocity: [10.0, 0.0], seed: 1}
          - {shape: box, lower: [1.2, -6.0], upper: [13.2, 6.0], count: 418, velocity: [-10.0, 0.0], seed: 2}
metrics:
  - {metric: reference-distance, as: refinement, reference: {next: resolution}, coarse_h: 2.4, time: [0.48, 0.96]}
  - {metric: reference-distance, as: grains, reference: {model: [grains-example2, grains-squares]}, coarse_h: 2.4,
     time: [0.48, 0.96]}
  - {metric: saturated-area, times: [0.48, 0.96]}
  - {metric: cloud-velocities, split: 0.0, times: [0.48, 0.96]}
  - kinetic-energy
  - conservation
  - {metric: symmetry, axes: [0, 1]}
  - wall-time
report:
  tables:
    - title: "Successive resolutions (h against h/2) and the grains, on 2.4 x 2.4 cells"
      where: {model: macro}
      columns: [geometry, scheme, resolution, refinement.l1@0.48, refinement.w2@0.48, refinement.l1@0.96,
                refinement.w2@0.96, grains.l1@0.96, grains.w2@0.96, grains.w2_max]
    - title: "Saturated area, cloud velocities and kinetic energy against h"
      where: {model: macro}
      columns: [geometry, scheme, resolution, saturated-area.area@0.96, saturated-area.max,
                cloud-velocities.ux_left@0.96, cloud-velocities.ux_right@0.96, kinetic-energy.final,
                conservation.momentum_drift, symmetry.density, wall-time.total]
  orders:
    - {x: resolution, y: refinement.w2@0.96, group: [geometry, scheme], where: {model: macro},
       title: "Observed orders: W2 between successive resolutions at t = 0.96"}
    - {x: resolution, y: refinement.l1@0.96, group: [geometry, scheme], where: {model: macro},
       title: "Observed orders: L1 between successive resolutions at t = 0.96"}
  plots:
    - {x: resolution, y: grains.w2@0.96, group: [geometry, scheme], where: {model: macro}, logx: true,
       title: "W2 to the grains at t = 0.96 against h", file: grains-w2.png}
