# The paper's Example 1 (Section 3.2, Figures 3 and 4): the macroscopic scheme at the paper's
# resolution (h = 0.3, tau = 0.015) beside the granular model (500 discs of radius 0.1 in the
# small disc at velocity (10, 0), 12500 at rest in the large one, e = 0, tau = 0.03), to t = 12.
# max_fraction = 1: the paper's counts cover an area fraction 500 pi 0.1^2 / (pi 5^2) = 0.2 = rho_0
# (and 12500 pi 0.1^2 / (pi 25^2) = 0.2), so the coarse-grained density is the area fraction itself
# (the grains jam near 0.84-0.91 where the macroscopic density saturates at 1). Outputs every
# 0.12 (8 and 4 steps); the paper's times 1, 2, 5, 10, 12 are drawn at the nearest outputs
# 0.96, 2.04, 5.04, 9.96, 12. Cloud velocities: the mass left and right of x = -25.5, the large
# disc's left edge at t = 0. The grains are run with three seeds (micro: the groups' seeds 1, 2;
# micro-seed2: 3, 4; micro-seed3: 5, 6): the scores against the first, the largest distance between
# two seeds (the noise floor) and the score against the seeds' mean coarse-grained density. The
# recommended combination (scheme: {preset: recommended}) is scored beside the paper's.
# About an hour: python -m pytest -m slow.
title: "Example 1: the macroscopic scheme against 500 + 12500 rigid discs"
base: paper-example2.yaml
cases:
  model:
    - &macro
      name: macro
      time: {tau: 0.015, t_end: 12.0, output_every: 0.12}
      initial:
        - {shape: disc, center: [-31.0, 0.0], radius: 5.0, density: 0.2, velocity: [10.0, 0.0]}
        - {shape: disc, center: [0.0, 0.0], radius: 25.0, density: 0.2}
    - {<<: *macro, name: recommended, scheme: {preset: recommended}}
    - &micro
      name: micro
      model: granular
      scheme: null
      initial: null
      time: {tau: 0.03, t_end: 12.0, output_every: 0.12}
      granular:
        radius: 0.1
        max_fraction: 1.0
        groups:
          - {shape: disc, center: [-31.0, 0.0], radius: 5.0, count: 500, velocity: [10.0, 0.0], seed: 1}
          - {shape: disc, center: [0.0, 0.0], radius: 25.0, count: 12500, seed: 2}
    - {<<: *micro, name: micro-seed2, granular.groups.0.seed: 3, granular.groups.1.seed: 4}
    - {<<: *micro, name: micro-seed3, granular.groups.0.seed: 5, granular.groups.1.seed: 6}
metrics:
  - {metric: macro-micro, reference: {model: [micro, micro-seed2, micro-seed3]}, split: -25.5, block: 5, times: [0, 0.96, 2.04, 5.04, 9.96, 12]}
  - conservation
  - kinetic-energy
  - wall-time
report:
  tables:
    - title: Macroscopic scheme against the grains
      columns: [model, macro-micro.l1_max, macro-micro.w2_max, macro-micro.l1@12, macro-micro.w2@12,
                macro-micro.kinetic_energy_macro@12, macro-micro.kinetic_energy_micro@12,
                macro-micro.saturated_area_macro@12, macro-micro.saturated_area_micro@12,
                macro-micro.com_velocity_gap_max, conservation.momentum_drift, wall-time.per_step]
    - title: "The noise floor: the grains sampled with three seeds"
      where: {model: [macro, recommended]}
      columns: [model, macro-micro.w2_max, macro-micro.w2_seeds_min, macro-micro.w2_seeds_max, macro-micro.w2_floor_max,
                macro-micro.w2_mean_max, macro-micro.w2_mean@12, macro-micro.l1_max, macro-micro.l1_seeds_min,
                macro-micro.l1_seeds_max, macro-micro.l1_floor_max, macro-micro.l1_mean_max, macro-micro.l1_mean@12]
  snapshots:
    - {times: [0, 0.96, 2.04, 5.04, 9.96, 12]}
  figures:
    - {file: macro-micro.png, title: "distances, saturated area, kinetic energy and cloud velocities over time"}
    - {file: macro-micro-snapshots.png, title: "macroscopic density beside the grains"}
