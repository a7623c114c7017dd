# Example 1 against the grains, coarse (seconds; in the default tests): the macroscopic scheme on
# h = 1.2 (tau = 0.06, as in paper-examples.yaml) beside 20 + 500 discs of radius 0.5, which
# cover the same area fraction 0.2 = rho_0 as the paper's 500 + 12500 discs of radius 0.1
# (max_fraction 1, see paper-example1-micro.yaml), with tau = 0.15 (tau |v| / r = 3 as in the
# paper's 0.03 x 10 / 0.1). Outputs every 0.3 (5 and 2 steps): the paper's times 1, 2, 5, 10
# are drawn at the nearest outputs 0.9, 2.1, 5.1, 9.9. The clouds' velocities are those of the
# mass left and right of x = -25.5, the large disc's left edge at t = 0.
# The grains are run with three seeds (micro: the groups' seeds 1, 2; micro-seed2: 3, 4; micro-seed3:
# 5, 6): the scores against the first, the largest distance between two seeds (the noise floor)
# and the score against the seeds' mean coarse-grained density.
title: "Example 1, coarse: the macroscopic scheme against 20 + 500 discs"
base: paper-example2-coarse.yaml
cases:
  model:
    - &macro
      name: macro
      time: {tau: 0.06, t_end: 12.0, output_every: 0.3}
      initial:
        - {shape: disc, center: [-31.0, 0.0], radius: 5.0, density: 0.2, velocity: [10.0, 0.0]}
        - {shape: disc, center: [0.0, 0.0], radius: 25.0, density: 0.2}
    - {<<: *macro, name: recommended, scheme: {preset: recommended}}
    - &micro
      name: micro
      model: granular
      scheme: null
      initial: null
      time: {tau: 0.15, t_end: 12.0, output_every: 0.3}
      granular:
        radius: 0.5
        max_fraction: 1.0
        groups:
          - {shape: disc, center: [-31.0, 0.0], radius: 5.0, count: 20, velocity: [10.0, 0.0], seed: 1}
          - {shape: disc, center: [0.0, 0.0], radius: 25.0, count: 500, seed: 2}
    - {<<: *micro, name: micro-seed2, granular.groups.0.seed: 3, granular.groups.1.seed: 4}
    - {<<: *micro, name: micro-seed3, granular.groups.0.seed: 5, granular.groups.1.seed: 6}
metrics:
  - {metric: macro-micro, reference: {model: [micro, micro-seed2, micro-seed3]}, split: -25.5, block: 4, times: [0, 0.9, 2.1, 5.1, 9.9, 12]}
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
                macro-micro.l1_seeds_max,
                macro-micro.l1_floor_max, macro-micro.l1_mean_max, macro-micro.l1_mean@12]
  snapshots:
    - {times: [0, 0.9, 2.1, 5.1, 9.9, 12]}
  figures:
    - {file: macro-micro.png, title: "distances, saturated area, kinetic energy and cloud velocities over time"}
    - {file: macro-micro-snapshots.png, title: "macroscopic density beside the grains"}
