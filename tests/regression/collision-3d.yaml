# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/collision-3d.yaml -o DIR, and say in the commit what moved and why.
study: collision-3d
columns:
- conservation.mass_drift
- conservation.momentum_drift
- max-density.max
- kinetic-energy.initial
- kinetic-energy.final
- saturated-area.area@0.3
- saturated-area.area@0.6
- cloud-velocities.ux_left@0.6
- cloud-velocities.ux_right@0.6
- cloud-velocities.uy_left@0.6
- cloud-velocities.uy_right@0.6
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; Step 1's QP back-end and Step 3's dual Newton stop at
      1e-10 to 1e-12, so a value may move by round-off with another BLAS or back-end release, which 1e-6 relative
      allows, while a change of any step moves the kinetic energy and the cloud velocities by 1e-3 or more
  saturated-area.area@0.3:
    abs: 0.001
    rel: 0
    why: 'a count of cells (1e-3 each, h = 0.1 in 3D) with density >= 0.999: an arbitrarily small change of one
      cell''s density at the threshold flips it'
  saturated-area.area@0.6:
    abs: 0.001
    rel: 0
    why: 'a count of cells (1e-3 each, h = 0.1 in 3D) with density >= 0.999: an arbitrarily small change of one
      cell''s density at the threshold flips it'
  conservation.momentum_drift:
    abs: 1.0e-12
    rel: 0
    why: 'momentum (zero) is conserved to round-off: below 1e-12'
  conservation.mass_drift:
    abs: 1.0e-12
    rel: 0
    why: 'mass is conserved to round-off: nothing leaves the domain'
  cloud-velocities.uy_left@0.6:
    abs: 1.0e-09
    rel: 1.0e-06
    why: zero to round-off head-on (the mirror symmetry; 2e-13 measured), 0.083 off-centre
  cloud-velocities.uy_right@0.6:
    abs: 1.0e-09
    rel: 1.0e-06
    why: as uy_left
cases:
  head-on:
    conservation.mass_drift: 1.5338323116625753e-16
    conservation.momentum_drift: 3.5550569922542464e-16
    max-density.max: 1.0000000000000393
    kinetic-energy.initial: 0.7238229473870885
    kinetic-energy.final: 0.4462099487557415
    saturated-area.area@0.3: 0.3520000000000001
    saturated-area.area@0.6: 1.0640000000000003
    cloud-velocities.ux_left@0.6: 0.40201269165578774
    cloud-velocities.ux_right@0.6: -0.40201269165578607
    cloud-velocities.uy_left@0.6: -9.257016252875677e-14
    cloud-velocities.uy_right@0.6: 9.241279546967034e-14
  off-centre:
    conservation.mass_drift: 3.06766462332515e-16
    conservation.momentum_drift: 3.2797713915905823e-16
    max-density.max: 1.000000000000221
    kinetic-energy.initial: 0.7238229473870885
    kinetic-energy.final: 0.5031994632401674
    saturated-area.area@0.3: 0.19600000000000004
    saturated-area.area@0.6: 0.9320000000000003
    cloud-velocities.ux_left@0.6: 0.3260736248253981
    cloud-velocities.ux_right@0.6: -0.3260736248253801
    cloud-velocities.uy_left@0.6: 0.08305102965319414
    cloud-velocities.uy_right@0.6: -0.08305102965318953
