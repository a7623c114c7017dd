# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/example2-h0.075.yaml -o DIR, and say in the commit what moved and why.
study: example2-h0.075
columns:
- conservation.mass_drift
- conservation.momentum_drift
- max-density.max
- kinetic-energy.initial
- kinetic-energy.final
- saturated-area.area@0.96
- saturated-area.area@1.92
- saturated-area.max
- cloud-velocities.ux_left@0.96
- cloud-velocities.ux_right@0.96
- cloud-velocities.ux_left@1.92
- cloud-velocities.ux_right@1.92
- dust.max
- dust.walls
- symmetry.density
- symmetry.momentum
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine, and to t = 0.96 the runs are symmetric to 1e-4 or better;
      Step 3's dual Newton stops at 1e-12, so a value may move by round-off with another BLAS or back-end release,
      which 1e-6 relative allows, while a change of any step moves these by 1e-3 or more; checked under -m slow
      (about 25 min for the paper's scheme and 75 min for the recommended combination, one job, the machine busy)
  conservation.momentum_drift:
    abs: 1.0e-09
    rel: 9.0
    why: 'round-off amplified by the flow: Example 2 is symmetric in x and y and so is every step, but at h = 0.075
      the asymmetry grows from 1e-13 tenfold every 0.1 to 0.2 time units, and with the paper''s scheme a patch of
      holes and internal dust opens at the block''s centre from t = 1.5, where it reaches O(1); its size depends
      on the round-off that seeds it (another BLAS, CPU or summation order), so the baseline holds its order of
      magnitude'
  symmetry.density:
    abs: 1.0e-09
    rel: 9.0
    why: 'round-off amplified by the flow: Example 2 is symmetric in x and y and so is every step, but at h = 0.075
      the asymmetry grows from 1e-13 tenfold every 0.1 to 0.2 time units, and with the paper''s scheme a patch of
      holes and internal dust opens at the block''s centre from t = 1.5, where it reaches O(1); its size depends
      on the round-off that seeds it (another BLAS, CPU or summation order), so the baseline holds its order of
      magnitude'
  symmetry.momentum:
    abs: 1.0e-09
    rel: 9.0
    why: 'round-off amplified by the flow: Example 2 is symmetric in x and y and so is every step, but at h = 0.075
      the asymmetry grows from 1e-13 tenfold every 0.1 to 0.2 time units, and with the paper''s scheme a patch of
      holes and internal dust opens at the block''s centre from t = 1.5, where it reaches O(1); its size depends
      on the round-off that seeds it (another BLAS, CPU or summation order), so the baseline holds its order of
      magnitude'
  kinetic-energy.final:
    abs: 1.0e-09
    rel: 0.001
    why: "at t = 1.92 or 2, inside or after the paper's scheme's central patch of holes (hundreds of cells of h\xB2\
      \ = 0.0056 that round-off decides): 1e-3 relative covers what that patch can move"
  saturated-area.area@1.92:
    abs: 3.0
    rel: 0
    why: "a count of cells (h\xB2 = 0.0056 each) with density at least 0.999 at t = 1.92: the central patch's 474\
      \ cells (2.7) are decided by amplified round-off"
  saturated-area.max:
    abs: 3.0
    rel: 0
    why: "a count of cells (h\xB2 = 0.0056 each) with density at least 0.999 at t = 1.92: the central patch's 474\
      \ cells (2.7) are decided by amplified round-off"
  cloud-velocities.ux_left@1.92:
    abs: 1.0e-09
    rel: 0.001
    why: "at t = 1.92 or 2, inside or after the paper's scheme's central patch of holes (hundreds of cells of h\xB2\
      \ = 0.0056 that round-off decides): 1e-3 relative covers what that patch can move"
  cloud-velocities.ux_right@1.92:
    abs: 1.0e-09
    rel: 0.001
    why: "at t = 1.92 or 2, inside or after the paper's scheme's central patch of holes (hundreds of cells of h\xB2\
      \ = 0.0056 that round-off decides): 1e-3 relative covers what that patch can move"
  dust.max:
    abs: 1.0e-05
    rel: 0
    why: the mass faster than 1.5 U0, inside the central patch at the end (amplified round-off)
  dust.walls:
    abs: 1.0e-09
    rel: 0.001
    why: as dust.max
cases:
  paper:
    conservation.mass_drift: 9.706013770482968e-13
    conservation.momentum_drift: 0.000686017542958861
    max-density.max: 1.0000000000008935
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 6649.596076484256
    saturated-area.area@0.96: 300.369375
    saturated-area.area@1.92: 368.83687499999996
    saturated-area.max: 376.89187499999997
    cloud-velocities.ux_left@0.96: 3.5975769289840667
    cloud-velocities.ux_right@0.96: -3.5975769287698283
    cloud-velocities.ux_left@1.92: 0.903673354786843
    cloud-velocities.ux_right@1.92: -0.9036583359294739
    dust.max: 1.1947785058522808e-06
    dust.walls: 9.705569681273118e-13
    symmetry.density: 0.996811790342805
    symmetry.momentum: 3.6023549234339214
  recommended:
    conservation.mass_drift: 5.9685589803848406e-15
    conservation.momentum_drift: 6.920305285698347e-13
    max-density.max: 1.0000000000009466
    kinetic-energy.initial: 20000.000000000004
    kinetic-energy.final: 6100.547853337872
    saturated-area.area@0.96: 309.943125
    saturated-area.area@1.92: 389.874375
    saturated-area.max: 392.92875
    cloud-velocities.ux_left@0.96: 3.491615490073764
    cloud-velocities.ux_right@0.96: -3.4916154889739413
    cloud-velocities.ux_left@1.92: 0.8894164893372104
    cloud-velocities.ux_right@1.92: -0.8892879233246319
    dust.max: 0.0
    dust.walls: 5.662137425588298e-15
    symmetry.density: 0.9996373429313574
    symmetry.momentum: 4.437727773376511
