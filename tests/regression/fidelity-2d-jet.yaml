# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/fidelity-2d-jet.yaml -o DIR, and say in the commit what moved and why.
study: fidelity-2d-jet
columns:
- impact-pressure.peak_ratio
- impact-pressure.total_ratio
- impact-pressure.l2_relative
- impact-pressure.jet_exact
- impact-pressure.collision_steps
- dust.max
- dust.walls
- dust.max_speed
- dust.first_t
- conservation.momentum_drift
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; the QP back-ends, Step 3's dual Newton and the grains'
      contact solver stop at their tolerances, so a value may move by round-off with another BLAS or back-end release,
      which 1e-6 relative allows, while a change of any step moves these by 1e-3 or more; checked under -m slow
  impact-pressure.collision_steps:
    abs: 0
    rel: 0
    why: 'a count (of problems, failures, steps or outputs): it must not change'
  dust.first_t:
    abs: 1.0e-09
    rel: 0
    why: 'an output time (or -1: none), exact'
  conservation.momentum_drift:
    abs: 1.0e-09
    rel: 1.0e-06
    why: round-off where nothing leaves; the dust's momentum through the walls otherwise
cases:
  h0.1/paper:
    impact-pressure.peak_ratio: 1.0107281386482716
    impact-pressure.total_ratio: 1.2564080036230574
    impact-pressure.l2_relative: 0.29201735502451925
    impact-pressure.jet_exact: 1.7044363587319824
    impact-pressure.collision_steps: 18.0
    dust.max: 0.042980814277691196
    dust.walls: 0.03744453093492417
    dust.max_speed: 4.4361444242133485
    dust.first_t: 0.15000000000000002
    conservation.momentum_drift: 1.2080640584336956e-15
  h0.1/com-averaged+ld:
    impact-pressure.peak_ratio: 1.0631208210787475
    impact-pressure.total_ratio: 1.8186614880974943
    impact-pressure.l2_relative: 0.5474649680170952
    impact-pressure.jet_exact: 1.7044363587319824
    impact-pressure.collision_steps: 18.0
    dust.max: 0.051149967001404506
    dust.walls: 3.3306690738754696e-16
    dust.max_speed: 1.626859683962599
    dust.first_t: 0.25
    conservation.momentum_drift: 2.842455947803902e-16
  h0.1/com-subcell+ld:
    impact-pressure.peak_ratio: 6.418034079169864
    impact-pressure.total_ratio: 9.712771509119545
    impact-pressure.l2_relative: 7.022002602268046
    impact-pressure.jet_exact: 1.7044363587319824
    impact-pressure.collision_steps: 18.0
    dust.max: 0.0
    dust.walls: 2.220446049250313e-16
    dust.max_speed: 1.0
    dust.first_t: -1.0
    conservation.momentum_drift: 1.350066901694023e-15
  h0.05/paper:
    impact-pressure.peak_ratio: 1.0374573390712571
    impact-pressure.total_ratio: 1.4971733812503305
    impact-pressure.l2_relative: 0.38990872150385975
    impact-pressure.jet_exact: 2.1446387973651615
    impact-pressure.collision_steps: 37.0
    dust.max: 0.03401321884543347
    dust.walls: 0.015457682099963677
    dust.max_speed: 4.435410031896168
    dust.first_t: 0.1
    conservation.momentum_drift: 1.6418642382982445e-16
  h0.05/com-averaged+ld:
    impact-pressure.peak_ratio: 1.0355968969352465
    impact-pressure.total_ratio: 1.8544723214373584
    impact-pressure.l2_relative: 0.5654124600932691
    impact-pressure.jet_exact: 2.1446387973651615
    impact-pressure.collision_steps: 36.0
    dust.max: 0.08628128000012872
    dust.walls: 0.021972319101097648
    dust.max_speed: 2.0585827155594116
    dust.first_t: 0.125
    conservation.momentum_drift: 1.348778877609494e-15
  h0.05/com-subcell+ld:
    impact-pressure.peak_ratio: 10.394470528936022
    impact-pressure.total_ratio: 16.41771360104414
    impact-pressure.l2_relative: 12.332917219870097
    impact-pressure.jet_exact: 2.1446387973651615
    impact-pressure.collision_steps: 36.0
    dust.max: 0.0
    dust.walls: 5.551115123125783e-16
    dust.max_speed: 1.114870365950237
    dust.first_t: -1.0
    conservation.momentum_drift: 3.907993660572616e-15
  h0.025/paper:
    impact-pressure.peak_ratio: 1.046515947579154
    impact-pressure.total_ratio: 1.6453214735073396
    impact-pressure.l2_relative: 0.46665692805902226
    impact-pressure.jet_exact: 2.5856431872681984
    impact-pressure.collision_steps: 73.0
    dust.max: 0.06760946200449036
    dust.walls: 0.009330503255619571
    dust.max_speed: 4.427794823347264
    dust.first_t: 0.1
    conservation.momentum_drift: 1.4986501076136513e-16
  h0.025/com-averaged+ld:
    impact-pressure.peak_ratio: 1.0422834106848036
    impact-pressure.total_ratio: 1.8522401138074511
    impact-pressure.l2_relative: 0.5645191905059551
    impact-pressure.jet_exact: 2.5856431872681984
    impact-pressure.collision_steps: 72.0
    dust.max: 0.09067776046345302
    dust.walls: 0.029552909050144516
    dust.max_speed: 2.3592947505855144
    dust.first_t: 0.1125
    conservation.momentum_drift: 6.408970637435032e-16
  h0.025/com-subcell+ld:
    impact-pressure.peak_ratio: 15.726355605675534
    impact-pressure.total_ratio: 25.463560858349297
    impact-pressure.l2_relative: 19.57874782815214
    impact-pressure.jet_exact: 2.5856431872681984
    impact-pressure.collision_steps: 72.0
    dust.max: 0.00017532068456068667
    dust.walls: 8.881784197001252e-16
    dust.max_speed: 1.5231154348078864
    dust.first_t: 0.2625
    conservation.momentum_drift: 1.1404247649624811e-14
