# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/elastic-instability.yaml -o DIR, and say in the commit what moved and why.
study: elastic-instability
columns:
- law.e
- law.kinetic_energy_0
- law.kinetic_energy@1
- law.v1@1
- law.error1@1
- law.v2@1
- law.error2@1
- law.exact1
- law.exact2
- law.collision_steps
- conservation.mass_drift
- conservation.momentum_drift
- law.v3@1
- law.error3@1
- law.exact3
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run and from a fresh clone on one machine; the QP back-ends and Step 3's dual
      Newton stop at 1e-10 to 1e-12 and every plan is verified to 1e-9, so a value at round-off may move by up to
      1e-9 with another BLAS or back-end release, and 1e-6 relative leaves room for that while a change of any step
      moves the scheme's errors and energies by 1e-3 or more
  law.collision_steps:
    abs: 0
    rel: 0
    why: 'a count (of output times, collisions or steps): it must not change'
cases:
  grid-exact-1d/single:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.49791232443826844
    law.v1@1: 0.0024947192623392418
    law.error1@1: 0.0024947192623392418
    law.v2@1: 0.9975052807276128
    law.error2@1: -0.0024947192723872025
    law.exact1: 0.0
    law.exact2: 1.0
    law.collision_steps: 18.0
    conservation.mass_drift: 2.786659791809143e-14
    conservation.momentum_drift: 1.8245405186689823e-11
  grid-exact-1d/0.01:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.4917633784084188
    law.v1@1: 0.11511858383680555
    law.error1@1: 0.004007472725694447
    law.v2@1: 0.4537553846536292
    law.error2@1: 0.009310940209184826
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 20.0
    conservation.mass_drift: 3.623767952376511e-13
    conservation.momentum_drift: 3.394862169159296e-11
    law.v3@1: 1.316007447653201
    law.error3@1: -0.017325885680132158
    law.exact3: 1.3333333333333333
  grid-exact-1d/0.02:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.48987728687410664
    law.v1@1: 0.11502981261967024
    law.error1@1: 0.003918701508559136
    law.v2@1: 0.4588726068679899
    law.error2@1: 0.014428162423545554
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 20.0
    conservation.mass_drift: 1.9562129693895258e-13
    conservation.momentum_drift: 2.39384068123627e-11
    law.v3@1: 1.311067767843861
    law.error3@1: -0.02226556548947234
    law.exact3: 1.3333333333333333
  grid-exact-1d/0.05:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.475326218502269
    law.v1@1: 0.14880979328248362
    law.error1@1: 0.03769868217137251
    law.v2@1: 0.40168747493711654
    law.error2@1: -0.042756969507327824
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 18.0
    conservation.mass_drift: 8.604228440844963e-13
    conservation.momentum_drift: 1.8700818671391062e-11
    law.v3@1: 1.3006929385007655
    law.error3@1: -0.032640394832567754
    law.exact3: 1.3333333333333333
  grid-exact-1d/0.1:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.45931548408556244
    law.v1@1: 0.2163189086743126
    law.error1@1: 0.1052077975632015
    law.v2@1: 0.2776999893390893
    law.error2@1: -0.16674445510535507
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 20.0
    conservation.mass_drift: 1.0698109065288008e-12
    conservation.momentum_drift: 1.7428725129775557e-11
    law.v3@1: 1.2896621933307302
    law.error3@1: -0.04367114000260308
    law.exact3: 1.3333333333333333
  lagrangian-1d/single:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.5000000005006858
    law.v1@1: 1.2413649397302893e-09
    law.error1@1: 1.2413649397302893e-09
    law.v2@1: 1.0000000005007408
    law.error2@1: 5.007407821722154e-10
    law.exact1: 0.0
    law.exact2: 1.0
    law.collision_steps: 1.0
    conservation.mass_drift: 1.0202949596305189e-13
    conservation.momentum_drift: 1.7439236721372708e-09
  lagrangian-1d/0.01:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.5000000002993927
    law.v1@1: 0.11111111264149542
    law.error1@1: 1.5303843192704392e-09
    law.v2@1: 0.44444444383483644
    law.error2@1: -6.096079196993287e-10
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 1.0
    conservation.mass_drift: 1.0202949596305189e-13
    conservation.momentum_drift: 1.424010021011668e-09
    law.v3@1: 1.3333333337307371
    law.error3@1: 3.9740388757536493e-10
    law.exact3: 1.3333333333333333
  lagrangian-1d/0.02:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.5000000002208601
    law.v1@1: 0.1111111133885228
    law.error1@1: 2.2774116897883445e-09
    law.v2@1: 0.44444444260395816
    law.error2@1: -1.8404862078824635e-09
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 2.0
    conservation.mass_drift: 1.0202949596305189e-13
    conservation.momentum_drift: 1.6396228819104408e-09
    law.v3@1: 1.3333333338987252
    law.error3@1: 5.653919554760023e-10
    law.exact3: 1.3333333333333333
  lagrangian-1d/0.05:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.4999999989818633
    law.v1@1: 0.11111111634149456
    law.error1@1: 5.230383459675636e-09
    law.v2@1: 0.4444444365385598
    law.error2@1: -7.905884558123688e-09
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 3.0
    conservation.mass_drift: 1.0202949596305189e-13
    conservation.momentum_drift: 1.3954375432945199e-09
    law.v3@1: 1.3333333335698678
    law.error3@1: 2.365345697086241e-10
    law.exact3: 1.3333333333333333
  lagrangian-1d/0.1:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.4999999981189603
    law.v1@1: 0.11111112025559852
    law.error1@1: 9.144487417289682e-09
    law.v2@1: 0.44444442910054344
    law.error2@1: -1.5343900927611287e-08
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 3.0
    conservation.mass_drift: 1.0202949596305189e-13
    conservation.momentum_drift: 1.8568484527747842e-09
    law.v3@1: 1.333333334102502
    law.error3@1: 7.691687287092464e-10
    law.exact3: 1.3333333333333333
  granular/single:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.5000001175332752
    law.v1@1: -1.1637570295214086e-07
    law.error1@1: -1.1637570295214086e-07
    law.v2@1: 1.0000001163757017
    law.error2@1: 1.1637570174194423e-07
    law.exact1: 0.0
    law.exact2: 1.0
    law.collision_steps: 1.0
    conservation.mass_drift: 6.994405055138505e-15
    conservation.momentum_drift: 1.9539925233402755e-14
  granular/0.01:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.5000071642664121
    law.v1@1: 0.11109034014689771
    law.error1@1: -2.0770964213392973e-05
    law.v2@1: 0.44448562555977256
    law.error2@1: 4.1181115328192686e-05
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 1.0
    conservation.mass_drift: 5.329070518200765e-15
    conservation.momentum_drift: 2.1871393585115584e-14
    law.v3@1: 1.333333694146429
    law.error3@1: 3.6081309584545807e-07
    law.exact3: 1.3333333333333333
  granular/0.02:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.5000102570315202
    law.v1@1: 0.11108082822530495
    law.error1@1: -3.0282885806157123e-05
    law.v2@1: 0.4445046494029555
    law.error2@1: 6.020495851111196e-05
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 2.0
    conservation.mass_drift: 5.1070259132757335e-15
    conservation.momentum_drift: 2.1760371282653068e-14
    law.v3@1: 1.333333694146433
    law.error3@1: 3.6081309984226095e-07
    law.exact3: 1.3333333333333333
  granular/0.05:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.5000100987593759
    law.v1@1: 0.1110813029484104
    law.error1@1: -2.9808162700706298e-05
    law.v2@1: 0.4445036999567442
    law.error2@1: 5.925551229984949e-05
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 2.0
    conservation.mass_drift: 5.107025913275734e-15
    conservation.momentum_drift: 2.1871393585115584e-14
    law.v3@1: 1.3333336941464313
    law.error3@1: 3.608130980659041e-07
    law.exact3: 1.3333333333333333
  granular/0.1:
    law.e: 1.0
    law.kinetic_energy_0: 0.5
    law.kinetic_energy@1: 0.499949341780961
    law.v1@1: 0.11126417207615011
    law.error1@1: 0.00015306096503900357
    law.v2@1: 0.4441379617013169
    law.error2@1: -0.0003064827431274453
    law.exact1: 0.1111111111111111
    law.exact2: 0.44444444444444436
    law.collision_steps: 2.0
    conservation.mass_drift: 4.440892098500641e-15
    conservation.momentum_drift: 2.2426505097428162e-14
    law.v3@1: 1.3333336941463791
    law.error3@1: 3.6081304588542196e-07
    law.exact3: 1.3333333333333333
