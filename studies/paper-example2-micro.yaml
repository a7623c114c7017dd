# The paper's Example 2 (Section 3.2, Figures 5 and 6): the macroscopic scheme at the paper's
# resolution (h = 0.3, tau = 0.0075) beside the granular model it was built from (2 x 5220 rigid
# discs of radius 0.1, e = 0, tau = 0.003), to t = 1.02, outputs every 0.03 (4 and 10 steps: the
# first time step multiple of both; t = 1 itself is not a step of either, 0.99 is drawn).
# max_fraction = 0.82: 5220 discs of area pi 0.1^2 cover 0.41 of each 20 x 20 square, so the
# coarse-grained density is 0.41 / 0.82 = 0.5 = rho_0 at t = 0, as in the macroscopic case
# (the paper's counts give an area fraction of 0.82 rho; a fraction of 1 cannot be reached by
# discs, whose densest packing covers 0.9069). The macro-micro metric writes the L1 and W2
# distances, saturated areas, kinetic energies and the centre-of-mass velocity of each side
# over time (cases/<macro>/macro-micro.csv and .png). The grains are run with three seeds (micro: the
# groups' seeds 1, 2; micro-seed2: 3, 4; micro-seed3: 5, 6): the scores against the first, the largest
# distance between two seeds (the noise floor) and the score against the seeds' mean coarse-grained
# density. The recommended combination (scheme: {preset: recommended}) is scored beside the paper's.
# Tens of minutes: python -m pytest -m slow.
title: "Example 2: the macroscopic scheme against 2 x 5220 rigid discs"
base: paper-example2.yaml
cases:
  model:
    - {name: macro, time: {tau: 0.0075, t_end: 1.02, output_every: 0.03}}
    - {name: recommended, scheme: {preset: recommended}, time: {tau: 0.0075, t_end: 1.02, output_every: 0.03}}
    - &micro
      name: micro
      model: granular
      scheme: null
      initial: null
      time: {tau: 0.003, t_end: 1.02, output_every: 0.03}
      granular:
        radius: 0.1
        max_fraction: 0.82
        groups:
          - {shape: box, lower: [0.5, -10.0], upper: [20.5, 10.0], count: 5220, velocity: [-10.0, 0.0], seed: 1}
          - {shape: box, lower: [-20.5, -10.0], upper: [-0.5, 10.0], count: 5220, velocity: [10.0, 0.0], seed: 2}
    - {<<: *micro, name: micro-seed2, granular.groups.0.seed: 3, granular.groups.1.seed: 4}
    - {<<: *micro, name: micro-seed3, granular.groups.0.seed: 5, granular.groups.1.seed: 6}
metrics:
  - {metric: macro-micro, reference: {model: [micro, micro-seed2, micro-seed3]}, split: 0.0, block: 5, times: [0, 0.51, 0.99]}
  - conservation
  - kinetic-energy
  - wall-time
report:
  tables:
    - title: Macroscopic scheme against the grains
      columns: [model, macro-micro.l1_max, macro-micro.w2_max, macro-micro.l1@1.02, macro-micro.w2@1.02,
                macro-micro.kinetic_energy_macro@1.02, macro-micro.kinetic_energy_micro@1.02,
                macro-micro.saturated_area_macro@1.02, macro-micro.saturated_area_micro@1.02,
                macro-micro.com_velocity_gap_max, conservation.momentum_drift, wall-time.per_step]
    - title: "The noise floor: the grains sampled with three seeds"
      where: {model: [macro, recommended]}
      columns: [model, macro-micro.w2_max, macro-micro.w2_seeds_min, macro-micro.w2_seeds_max, macro-micro.w2_floor_max,
                macro-micro.w2_mean_max, macro-micro.w2_mean@1.02, macro-micro.l1_max, macro-micro.l1_seeds_min,
                macro-micro.l1_seeds_max, macro-micro.l1_floor_max, macro-micro.l1_mean_max, macro-micro.l1_mean@1.02]
  snapshots:
    - {times: [0, 0.99]}
  figures:
    - {file: macro-micro.png, title: "distances, saturated area, kinetic energy and cloud velocities over time"}
    - {file: macro-micro-snapshots.png, title: "macroscopic density beside the grains"}
