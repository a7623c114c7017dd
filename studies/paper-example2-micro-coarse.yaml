# Example 2 against the grains, coarse (seconds; in the default tests): the macroscopic scheme of
# paper-example2-coarse.yaml (h = 1.2, tau = 0.03) beside 2 x 209 discs of radius 0.5, so that
# they cover the same area fraction as the paper's 5220 discs of radius 0.1 (0.41 = 0.82 rho_0:
# max_fraction 0.82, see paper-example2-micro.yaml), with tau = 0.015 (tau |v| / r = 0.3 as in the
# paper's 0.003 x 10 / 0.1). Outputs every 0.15 (5 and 10 steps).
# The grains are run with three seeds (micro: the groups' seeds 1, 2; micro-seed2: 3, 4; micro-seed3:
# 5, 6): the scores against the first, the largest distance between two seeds (the noise floor)
# and the score against the seeds' mean coarse-grained density.
title: "Example 2, coarse: the macroscopic scheme against 2 x 209 discs"
base: paper-example2-coarse.yaml
cases:
  model:
    - {name: macro, time: {tau: 0.03, t_end: 1.5, output_every: 0.15}}
    - {name: recommended, scheme: {preset: recommended}, time: {tau: 0.03, t_end: 1.5, output_every: 0.15}}
    - &micro
      name: micro
      model: granular
      scheme: null
      initial: null
      time: {tau: 0.015, t_end: 1.5, output_every: 0.15}
      granular:
        radius: 0.5
        max_fraction: 0.82
        groups:
          - {shape: box, lower: [0.5, -10.0], upper: [20.5, 10.0], count: 209, velocity: [-10.0, 0.0], seed: 1}
          - {shape: box, lower: [-20.5, -10.0], upper: [-0.5, 10.0], count: 209, velocity: [10.0, 0.0], seed: 2}
    - {<<: *micro, name: micro-seed2, granular.groups.0.seed: 3, granular.groups.1.seed: 4}
    - {<<: *micro, name: micro-seed3, granular.groups.0.seed: 5, granular.groups.1.seed: 6}
metrics:
  - {metric: macro-micro, reference: {model: [micro, micro-seed2, micro-seed3]}, split: 0.0, block: 4, times: [0, 0.6, 0.9, 1.5]}
  - conservation
  - kinetic-energy
  - wall-time
report:
  tables:
    - title: Macroscopic scheme against the grains
      columns: [model, macro-micro.l1_max, macro-micro.w2_max, macro-micro.l1@1.5, macro-micro.w2@1.5,
                macro-micro.kinetic_energy_macro@1.5, macro-micro.kinetic_energy_micro@1.5,
                macro-micro.saturated_area_macro@1.5, macro-micro.saturated_area_micro@1.5,
                macro-micro.com_velocity_gap_max, conservation.momentum_drift, wall-time.per_step]
    - title: "The noise floor: the grains sampled with three seeds"
      where: {model: [macro, recommended]}
      columns: [model, macro-micro.w2_max, macro-micro.w2_seeds_min, macro-micro.w2_seeds_max, macro-micro.w2_floor_max,
                macro-micro.w2_mean_max, macro-micro.w2_mean@1.5, macro-micro.l1_max, macro-micro.l1_seeds_min,
                macro-micro.l1_seeds_max,
                macro-micro.l1_floor_max, macro-micro.l1_mean_max, macro-micro.l1_mean@1.5]
  snapshots:
    - {times: [0, 0.6, 0.9, 1.5]}
  figures:
    - {file: macro-micro.png, title: "distances, saturated area, kinetic energy and cloud velocities over time"}
    - {file: macro-micro-snapshots.png, title: "macroscopic density beside the grains"}
