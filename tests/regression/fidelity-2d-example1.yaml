# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running
# schemelab study studies/fidelity-2d-example1.yaml -o DIR, and say in the commit what moved and why.
study: fidelity-2d-example1
columns:
- macro-micro.l1_max
- macro-micro.w2_max
- macro-micro.l1@12
- macro-micro.w2@12
- macro-micro.kinetic_energy_macro@12
- macro-micro.kinetic_energy_micro@12
- macro-micro.saturated_area_macro@12
- macro-micro.saturated_area_micro@12
- macro-micro.com_velocity_gap_max
- macro-micro.outputs
- conservation.mass_drift
- conservation.momentum_drift
- dust.max
- dust.walls
- dust.first_t
- striping.max
- striping.first_t
- kinetic-energy.initial
- kinetic-energy.final
- dust.max_speed
tolerance:
  default:
    abs: 1.0e-09
    rel: 1.0e-06
    why: bitwise the same from run to run on one machine; the QP and LP back-ends, Step 3's dual Newton, POT's emd
      and the grains' contact solver stop at their tolerances, so a value may move by round-off with another release,
      which 1e-6 relative allows, while a change of any step moves these by 1e-3 or more; checked under -m slow
      (38 min with one job)
  macro-micro.outputs:
    abs: 0
    rel: 0
    why: 'a count (of outputs): it must not change'
  dust.first_t:
    abs: 1.0e-09
    rel: 0
    why: 'an output time (or -1: none), exact'
  conservation.momentum_drift:
    abs: 1.0e-09
    rel: 1.0e-06
    why: 'round-off where nothing leaves; the dust''s momentum through the walls otherwise (Example 1''s dust reaches
      them: 0.72 of 157 at h = 0.3), to 1e-6 relative'
  macro-micro.saturated_area_macro@12:
    abs: 36.0
    rel: 0
    why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
      small change of one block''s density at the threshold flips it; one block of the coarsest grid for every case,
      as a tolerance is per column'
  macro-micro.saturated_area_micro@12:
    abs: 36.0
    rel: 0
    why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
      small change of one block''s density at the threshold flips it; one block of the coarsest grid for every case,
      as a tolerance is per column'
  striping.first_t:
    abs: 1.0e-09
    rel: 0
    why: 'an output time (or -1: none), exact'
  macro-micro.w2@12:
    abs: 1.0e-09
    rel: 0.02
    why: 'measured between two machines (an AMD EPYC, an Intel Xeon; the same commit): the grains'' contact solver
      stops at its tolerance after a number of iterations that round-off decides, and two answers within the tolerance
      part; W2 to the grains moved by up to 0.70 % (LP cases: their own tolerance)'
  macro-micro.w2_max:
    abs: 1.0e-09
    rel: 0.02
    why: 'across machines (see macro-micro.w2@12): as macro-micro.w2@12'
  macro-micro.l1@12:
    abs: 1.0e-09
    rel: 0.05
    why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.65 % (averaged, h = 0.6)'
  macro-micro.l1_max:
    abs: 1.0e-09
    rel: 0.05
    why: 'across machines (see macro-micro.w2@12): as macro-micro.l1@12'
  macro-micro.kinetic_energy_micro@12:
    abs: 1.0e-09
    rel: 0.01
    why: 'across machines (see macro-micro.w2@12): the grains'' energy moved by 0.20 %'
case_tolerance:
  '*/macro/neighbour-lp':
    default:
      abs: 0.001
      rel: 0.3
      why: 'measured between two machines (the same commit): an LP''s optimal vertex among equally cheap plans is
        set by round-off, and Example 1''s disc does not give two machines the same last bits; at h = 0.3 the mass
        through the walls moved from 2.4e-4 to 7.3e-5, kinetic energy by 4.3 %, striping by 18 %, W2 to the grains
        by 4.8 %'
    macro-micro.outputs:
      abs: 0
      rel: 0
      why: 'a count (of outputs): it must not change'
    dust.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    striping.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    macro-micro.saturated_area_macro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
    macro-micro.saturated_area_micro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
  '*/macro/lp-averaged':
    default:
      abs: 0.001
      rel: 0.3
      why: 'measured between two machines (the same commit): an LP''s optimal vertex among equally cheap plans is
        set by round-off, and Example 1''s disc does not give two machines the same last bits; at h = 0.3 the mass
        through the walls moved from 2.4e-4 to 7.3e-5, kinetic energy by 4.3 %, striping by 18 %, W2 to the grains
        by 4.8 %'
    macro-micro.outputs:
      abs: 0
      rel: 0
      why: 'a count (of outputs): it must not change'
    dust.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    striping.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    macro-micro.saturated_area_macro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
    macro-micro.saturated_area_micro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
  '*/micro/*':
    default:
      abs: 1.0e-09
      rel: 0.01
      why: 'across machines (see macro-micro.w2@12): the grains'' kinetic energy moved by 0.19 %'
    macro-micro.outputs:
      abs: 0
      rel: 0
      why: 'a count (of outputs): it must not change'
    dust.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    striping.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    macro-micro.saturated_area_macro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
    macro-micro.saturated_area_micro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
  h0.3/macro/*:
    default:
      abs: 1.0e-07
      rel: 0.02
      why: 'measured between two machines (the same commit): over Example 1''s 1600 steps at h = 0.3 the scheme
        carries round-off on to 3.6e-3 relative in the momentum drift (4-neighbours), 7.3e-3 in dust.max (3.9e-6),
        5.5e-4 in the kinetic energy (at h = 0.6 2e-5, at h = 1.2 nothing)'
    striping.max:
      abs: 1.0e-09
      rel: 0.15
      why: 'as the default: striping moved by up to 4.7 %'
    macro-micro.l1@12:
      abs: 1.0e-09
      rel: 0.05
      why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.65 % (averaged, h = 0.6)'
    macro-micro.l1_max:
      abs: 1.0e-09
      rel: 0.05
      why: 'across machines (see macro-micro.w2@12): as macro-micro.l1@12'
    macro-micro.outputs:
      abs: 0
      rel: 0
      why: 'a count (of outputs): it must not change'
    dust.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    striping.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    macro-micro.saturated_area_macro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
    macro-micro.saturated_area_micro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
    macro-micro.w2@12:
      abs: 1.0e-09
      rel: 0.02
      why: 'measured between two machines (an AMD EPYC, an Intel Xeon; the same commit): the grains'' contact solver
        stops at its tolerance after a number of iterations that round-off decides, and two answers within the tolerance
        part; W2 to the grains moved by up to 0.70 % (LP cases: their own tolerance)'
    macro-micro.w2_max:
      abs: 1.0e-09
      rel: 0.02
      why: 'across machines (see macro-micro.w2@12): as macro-micro.w2@12'
    macro-micro.kinetic_energy_micro@12:
      abs: 1.0e-09
      rel: 0.01
      why: 'across machines (see macro-micro.w2@12): the grains'' energy moved by 0.20 %'
  h0.6/macro/*:
    default:
      abs: 1.0e-09
      rel: 0.0001
      why: 'measured between two machines (the same commit): round-off carried on to 2.3e-6 relative in the momentum
        drift and 1.9e-5 in the kinetic energy at h = 0.6'
    macro-micro.w2@12:
      abs: 1.0e-09
      rel: 0.02
      why: 'measured between two machines (an AMD EPYC, an Intel Xeon; the same commit): the grains'' contact solver
        stops at its tolerance after a number of iterations that round-off decides, and two answers within the tolerance
        part; W2 to the grains moved by up to 0.70 % (LP cases: their own tolerance)'
    macro-micro.w2_max:
      abs: 1.0e-09
      rel: 0.02
      why: 'across machines (see macro-micro.w2@12): as macro-micro.w2@12'
    macro-micro.l1@12:
      abs: 1.0e-09
      rel: 0.05
      why: 'across machines (see macro-micro.w2@12): L1 to the grains moved by up to 1.65 % (averaged, h = 0.6)'
    macro-micro.l1_max:
      abs: 1.0e-09
      rel: 0.05
      why: 'across machines (see macro-micro.w2@12): as macro-micro.l1@12'
    macro-micro.kinetic_energy_micro@12:
      abs: 1.0e-09
      rel: 0.01
      why: 'across machines (see macro-micro.w2@12): the grains'' energy moved by 0.20 %'
    macro-micro.outputs:
      abs: 0
      rel: 0
      why: 'a count (of outputs): it must not change'
    dust.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    striping.first_t:
      abs: 1.0e-09
      rel: 0
      why: 'an output time (or -1: none), exact'
    macro-micro.saturated_area_macro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
    macro-micro.saturated_area_micro@12:
      abs: 36.0
      rel: 0
      why: 'a count of 5 x 5 blocks (36 each at h = 1.2, 2.25 at h = 0.3) with density at least 0.9: an arbitrarily
        small change of one block''s density at the threshold flips it; one block of the coarsest grid for every
        case, as a tolerance is per column'
cases:
  h1.2/macro/paper:
    macro-micro.l1_max: 105.56277403172675
    macro-micro.w2_max: 2.7732539136865366
    macro-micro.l1@12: 105.56277403172675
    macro-micro.w2@12: 2.7732539136865366
    macro-micro.kinetic_energy_macro@12: 119.99411456968647
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03180589877895118
    macro-micro.outputs: 101.0
    conservation.mass_drift: 4.871413665968052e-15
    conservation.momentum_drift: 0.045668932142262975
    dust.max: 0.0
    dust.walls: 4.884981308350689e-15
    dust.first_t: -1.0
    striping.max: 0.07894145383138748
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 119.99411456968647
    dust.max_speed: 1.0000000000000022
  h1.2/macro/averaged:
    macro-micro.l1_max: 115.09949930779499
    macro-micro.w2_max: 2.9907863122632303
    macro-micro.l1@12: 113.8021771108655
    macro-micro.w2@12: 2.9907863122632303
    macro-micro.kinetic_energy_macro@12: 114.61956843860473
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03180589877895118
    macro-micro.outputs: 101.0
    conservation.mass_drift: 5.288963408765314e-15
    conservation.momentum_drift: 0.2915181650661225
    dust.max: 0.0
    dust.walls: 4.9960036108132044e-15
    dust.first_t: -1.0
    striping.max: 0.021780193561361672
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 114.61956843860473
    dust.max_speed: 1.0000000000000022
  h1.2/macro/subcell:
    macro-micro.l1_max: 151.1428773706249
    macro-micro.w2_max: 3.671227888619762
    macro-micro.l1@12: 147.09416080310996
    macro-micro.w2@12: 3.671227888619762
    macro-micro.kinetic_energy_macro@12: 143.65922111760057
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03180589877895118
    macro-micro.outputs: 101.0
    conservation.mass_drift: 5.01059691356714e-15
    conservation.momentum_drift: 7.477126654924348
    dust.max: 0.0
    dust.walls: 4.884981308350689e-15
    dust.first_t: -1.0
    striping.max: 0.022169827900912056
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 143.65922111760057
    dust.max_speed: 1.0000000000000022
  h1.2/macro/4-neighbours:
    macro-micro.l1_max: 129.85430581155038
    macro-micro.w2_max: 3.1123307305702848
    macro-micro.l1@12: 129.85430581155038
    macro-micro.w2@12: 3.1123307305702848
    macro-micro.kinetic_energy_macro@12: 120.0272049275441
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03180589877895118
    macro-micro.outputs: 101.0
    conservation.mass_drift: 5.01059691356714e-15
    conservation.momentum_drift: 0.06339116752343443
    dust.max: 0.0
    dust.walls: 4.9960036108132044e-15
    dust.first_t: -1.0
    striping.max: 0.08088283685221256
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 120.0272049275441
    dust.max_speed: 1.0000000000000022
  h1.2/macro/com:
    macro-micro.l1_max: 105.50326469162457
    macro-micro.w2_max: 2.7726385623278715
    macro-micro.l1@12: 105.50326469162457
    macro-micro.w2@12: 2.7726385623278715
    macro-micro.kinetic_energy_macro@12: 119.94919559515836
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03180589877895118
    macro-micro.outputs: 101.0
    conservation.mass_drift: 4.871413665968052e-15
    conservation.momentum_drift: 1.719513445975707e-11
    dust.max: 0.0
    dust.walls: 4.884981308350689e-15
    dust.first_t: -1.0
    striping.max: 0.07892566284871448
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 119.94919559515836
    dust.max_speed: 1.0000000000000022
  h1.2/macro/com-averaged:
    macro-micro.l1_max: 114.84926427082567
    macro-micro.w2_max: 2.987376338819792
    macro-micro.l1@12: 113.75599813366307
    macro-micro.w2@12: 2.987376338819792
    macro-micro.kinetic_energy_macro@12: 114.32274293863018
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03180589877895118
    macro-micro.outputs: 101.0
    conservation.mass_drift: 5.288963408765314e-15
    conservation.momentum_drift: 1.7280402530763015e-11
    dust.max: 0.0
    dust.walls: 5.329070518200751e-15
    dust.first_t: -1.0
    striping.max: 0.021807920557402393
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 114.32274293863018
    dust.max_speed: 1.0000000000000022
  h1.2/macro/com-subcell:
    macro-micro.l1_max: 146.8794973116531
    macro-micro.w2_max: 3.603117008642425
    macro-micro.l1@12: 144.9066052145478
    macro-micro.w2@12: 3.603117008642425
    macro-micro.kinetic_energy_macro@12: 132.45508125998697
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.03180589877895118
    macro-micro.outputs: 101.0
    conservation.mass_drift: 5.01059691356714e-15
    conservation.momentum_drift: 2.2433095816982335e-11
    dust.max: 0.0
    dust.walls: 4.884981308350689e-15
    dust.first_t: -1.0
    striping.max: 0.02232954475952332
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 132.45508125998697
    dust.max_speed: 1.0000000000000022
  h1.2/macro/com-averaged+ld:
    macro-micro.l1_max: 78.09163611655308
    macro-micro.w2_max: 2.2837446417553235
    macro-micro.l1@12: 78.09163611655308
    macro-micro.w2@12: 2.2837446417553235
    macro-micro.kinetic_energy_macro@12: 88.58970772167383
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.008506453473644496
    macro-micro.outputs: 101.0
    conservation.mass_drift: 3.3403979423780934e-15
    conservation.momentum_drift: 4.4622091800933094e-12
    dust.max: 0.0
    dust.walls: 3.3306690738754696e-15
    dust.first_t: -1.0
    striping.max: 0.06097375677605884
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 88.58970772167383
    dust.max_speed: 1.0000000000000004
  h1.2/macro/com-subcell+ld:
    macro-micro.l1_max: 135.68627677325827
    macro-micro.w2_max: 3.3354091345805483
    macro-micro.l1@12: 134.80481158566295
    macro-micro.w2@12: 3.3354091345805483
    macro-micro.kinetic_energy_macro@12: 110.2781032854398
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.008506453473644496
    macro-micro.outputs: 101.0
    conservation.mass_drift: 2.9228481995808317e-15
    conservation.momentum_drift: 2.319076964496448e-10
    dust.max: 0.0
    dust.walls: 2.886579864025407e-15
    dust.first_t: -1.0
    striping.max: 0.018110369350890478
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 110.2781032854398
    dust.max_speed: 1.0000000000000004
  h1.2/macro/neighbour-lp:
    macro-micro.l1_max: 156.82847034099183
    macro-micro.w2_max: 3.488619843493573
    macro-micro.l1@12: 156.82847034099183
    macro-micro.w2@12: 3.488619843493573
    macro-micro.kinetic_energy_macro@12: 172.29650741130138
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.06224213014257124
    macro-micro.outputs: 101.0
    conservation.mass_drift: 5.288963408765314e-15
    conservation.momentum_drift: 26.076793548313272
    dust.max: 5.958866855448937e-05
    dust.walls: 5.329070518200751e-15
    dust.first_t: 11.16
    striping.max: 0.047513768968111436
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 172.29650741130138
    dust.max_speed: 1.8565948426346932
  h1.2/macro/lp-averaged:
    macro-micro.l1_max: 187.4994141354852
    macro-micro.w2_max: 3.994040186534734
    macro-micro.l1@12: 187.4994141354852
    macro-micro.w2@12: 3.994040186534734
    macro-micro.kinetic_energy_macro@12: 204.55105335345982
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.1425698067126731
    macro-micro.outputs: 101.0
    conservation.mass_drift: 5.706513151562576e-15
    conservation.momentum_drift: 59.40528075412125
    dust.max: 0.0
    dust.walls: 5.662137425588298e-15
    dust.first_t: -1.0
    striping.max: 0.028475856183157608
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 204.55105335345982
    dust.max_speed: 1.0000000000000022
  h1.2/macro/exact-ot:
    macro-micro.l1_max: 196.9797943571907
    macro-micro.w2_max: 3.9770601495744544
    macro-micro.l1@12: 196.9797943571907
    macro-micro.w2@12: 3.9770601495744544
    macro-micro.kinetic_energy_macro@12: 214.17618454521642
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.12021588020200086
    macro-micro.outputs: 101.0
    conservation.mass_drift: 6.541612637157099e-15
    conservation.momentum_drift: 56.589966165316326
    dust.max: 0.0
    dust.walls: 6.5503158452884236e-15
    dust.first_t: -1.0
    striping.max: 0.056756367574843855
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 214.17618454521642
    dust.max_speed: 1.3988811633740197
  h1.2/macro/exact-ot-averaged:
    macro-micro.l1_max: 225.8356877480761
    macro-micro.w2_max: 5.429367969931876
    macro-micro.l1@12: 225.8356877480761
    macro-micro.w2@12: 5.429367969931876
    macro-micro.kinetic_energy_macro@12: 13.940751156422236
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.5363046652312703
    macro-micro.outputs: 101.0
    conservation.mass_drift: 9.742827331936105e-15
    conservation.momentum_drift: 121.25204260034958
    dust.max: 0.0
    dust.walls: 9.769962616701378e-15
    dust.first_t: -1.0
    striping.max: 0.0623405642590482
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974488
    kinetic-energy.final: 13.940751156422236
    dust.max_speed: 1.0000000000000022
  h1.2/micro/paper:
    conservation.mass_drift: 1.3918324759908727e-15
    conservation.momentum_drift: 1.4495447171662765e-12
    dust.max: 0.0
    dust.walls: 0.0
    dust.first_t: -1.0
    striping.max: 0.15542674858253736
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974441
    kinetic-energy.final: 96.38432564845695
    dust.max_speed: 1.0000000000000002
  h0.6/macro/paper:
    macro-micro.l1_max: 116.07584299385294
    macro-micro.w2_max: 1.626717960297997
    macro-micro.l1@12: 116.07584299385294
    macro-micro.w2@12: 1.626717960297997
    macro-micro.kinetic_energy_macro@12: 102.47644136801748
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 9.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.019168673115868007
    macro-micro.outputs: 101.0
    conservation.mass_drift: 6.541612637190328e-15
    conservation.momentum_drift: 0.3339182550562798
    dust.max: 0.0
    dust.walls: 6.5503158452884236e-15
    dust.first_t: -1.0
    striping.max: 0.006227031136022589
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 102.47644136801748
    dust.max_speed: 1.0000000000000029
  h0.6/macro/averaged:
    macro-micro.l1_max: 109.97935287056508
    macro-micro.w2_max: 1.5389870852160945
    macro-micro.l1@12: 109.97935287056508
    macro-micro.w2@12: 1.5389870852160945
    macro-micro.kinetic_energy_macro@12: 101.64044190110573
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 45.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.0191670968812776
    macro-micro.outputs: 101.0
    conservation.mass_drift: 6.541612637190328e-15
    conservation.momentum_drift: 1.0983917027367909
    dust.max: 0.0
    dust.walls: 6.5503158452884236e-15
    dust.first_t: -1.0
    striping.max: 0.006629796016939948
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 101.64044190110573
    dust.max_speed: 1.0000000000000029
  h0.6/macro/subcell:
    macro-micro.l1_max: 216.96579201794583
    macro-micro.w2_max: 2.7585786811248516
    macro-micro.l1@12: 216.96579201794583
    macro-micro.w2@12: 2.7585786811248516
    macro-micro.kinetic_energy_macro@12: 161.91201769219987
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 36.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.07577780381892346
    macro-micro.outputs: 101.0
    conservation.mass_drift: 6.9591623799897105e-15
    conservation.momentum_drift: 31.047211081684935
    dust.max: 0.0
    dust.walls: 6.772360450213455e-15
    dust.first_t: -1.0
    striping.max: 0.004099500466740405
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 161.91201769219987
    dust.max_speed: 1.0000000000000029
  h0.6/macro/4-neighbours:
    macro-micro.l1_max: 136.5490955774559
    macro-micro.w2_max: 1.8134394405606027
    macro-micro.l1@12: 136.5490955774559
    macro-micro.w2@12: 1.8134394405606027
    macro-micro.kinetic_energy_macro@12: 112.88486829832112
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 36.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.01916867311586823
    macro-micro.outputs: 101.0
    conservation.mass_drift: 6.541612637190328e-15
    conservation.momentum_drift: 0.6211025494488355
    dust.max: 1.7614958148040673e-05
    dust.walls: 6.5503158452884236e-15
    dust.first_t: 8.16
    striping.max: 0.02618787373724244
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 112.88486829832112
    dust.max_speed: 2.009159712462115
  h0.6/macro/com:
    macro-micro.l1_max: 115.1132119307926
    macro-micro.w2_max: 1.6193918594753376
    macro-micro.l1@12: 115.1132119307926
    macro-micro.w2@12: 1.6193918594753376
    macro-micro.kinetic_energy_macro@12: 101.9289354850682
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 9.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.019168673115868173
    macro-micro.outputs: 101.0
    conservation.mass_drift: 6.541612637190328e-15
    conservation.momentum_drift: 2.0349948710496704e-11
    dust.max: 0.0
    dust.walls: 6.439293542825908e-15
    dust.first_t: -1.0
    striping.max: 0.005050082384728404
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 101.9289354850682
    dust.max_speed: 1.0000000000000029
  h0.6/macro/com-averaged:
    macro-micro.l1_max: 109.01453622712862
    macro-micro.w2_max: 1.5249173274015673
    macro-micro.l1@12: 109.01453622712862
    macro-micro.w2@12: 1.5249173274015673
    macro-micro.kinetic_energy_macro@12: 100.58395356791642
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 36.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.019168673115868173
    macro-micro.outputs: 101.0
    conservation.mass_drift: 6.541612637190328e-15
    conservation.momentum_drift: 2.094680057081021e-11
    dust.max: 0.0
    dust.walls: 6.5503158452884236e-15
    dust.first_t: -1.0
    striping.max: 0.005956005104338745
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 100.58395356791642
    dust.max_speed: 1.0000000000000029
  h0.6/macro/com-subcell:
    macro-micro.l1_max: 192.61842041878958
    macro-micro.w2_max: 2.4379837573792242
    macro-micro.l1@12: 192.61842041878958
    macro-micro.w2@12: 2.4379837573792242
    macro-micro.kinetic_energy_macro@12: 120.80415824817025
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 36.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.019168673115868062
    macro-micro.outputs: 101.0
    conservation.mass_drift: 6.541612637190328e-15
    conservation.momentum_drift: 5.4498160267175263e-11
    dust.max: 0.0
    dust.walls: 6.5503158452884236e-15
    dust.first_t: -1.0
    striping.max: 0.0033978633789395977
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 120.80415824817025
    dust.max_speed: 1.0000000000000029
  h0.6/macro/com-averaged+ld:
    macro-micro.l1_max: 112.35920578516615
    macro-micro.w2_max: 1.452430843945737
    macro-micro.l1@12: 112.35920578516615
    macro-micro.w2@12: 1.452430843945737
    macro-micro.kinetic_energy_macro@12: 91.84301681750728
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 72.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.010904679003408413
    macro-micro.outputs: 101.0
    conservation.mass_drift: 1.5310157235977364e-15
    conservation.momentum_drift: 1.0231912796184518e-12
    dust.max: 0.0
    dust.walls: 1.5543122344752192e-15
    dust.first_t: -1.0
    striping.max: 0.007986383214128595
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 91.84301681750728
    dust.max_speed: 1.0000000000000002
  h0.6/macro/com-subcell+ld:
    macro-micro.l1_max: 186.92711078083033
    macro-micro.w2_max: 2.195028498831575
    macro-micro.l1@12: 186.92711078083033
    macro-micro.w2@12: 2.195028498831575
    macro-micro.kinetic_energy_macro@12: 108.43121044367139
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 45.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.010904679003408413
    macro-micro.outputs: 101.0
    conservation.mass_drift: 1.3918324759979421e-15
    conservation.momentum_drift: 3.576538488909598e-11
    dust.max: 0.0
    dust.walls: 1.4432899320127035e-15
    dust.first_t: -1.0
    striping.max: 0.005891430331510656
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 108.43121044367139
    dust.max_speed: 1.0000000000000002
  h0.6/macro/neighbour-lp:
    macro-micro.l1_max: 290.27600574494795
    macro-micro.w2_max: 4.588309618382894
    macro-micro.l1@12: 290.27600574494795
    macro-micro.w2@12: 4.588309618382894
    macro-micro.kinetic_energy_macro@12: 295.81112117862807
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.3449760596508486
    macro-micro.outputs: 101.0
    conservation.mass_drift: 1.419385038591225e-08
    conservation.momentum_drift: 141.09281287757625
    dust.max: 0.0
    dust.walls: 1.4193850428334542e-08
    dust.first_t: -1.0
    striping.max: 0.030003015419917043
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 295.81112117862807
    dust.max_speed: 1.0000000000000029
  h0.6/macro/lp-averaged:
    macro-micro.l1_max: 376.19751781921445
    macro-micro.w2_max: 7.089765723959206
    macro-micro.l1@12: 376.19751781921445
    macro-micro.w2@12: 7.089765723959206
    macro-micro.kinetic_energy_macro@12: 528.2039085613578
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 9.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.6130228175881134
    macro-micro.outputs: 101.0
    conservation.mass_drift: 2.1920319710359304e-08
    conservation.momentum_drift: 257.327012477893
    dust.max: 0.0
    dust.walls: 2.1920319670520882e-08
    dust.first_t: -1.0
    striping.max: 0.01726686739925463
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 528.2039085613578
    dust.max_speed: 1.0000000000000029
  h0.6/macro/exact-ot:
    macro-micro.l1_max: 345.78585214983946
    macro-micro.w2_max: 7.140829898492758
    macro-micro.l1@12: 345.78585214983946
    macro-micro.w2@12: 7.140829898492758
    macro-micro.kinetic_energy_macro@12: 575.6229063589318
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.5433591143825969
    macro-micro.outputs: 101.0
    conservation.mass_drift: 7.482177197309973e-07
    conservation.momentum_drift: 243.43039449782785
    dust.max: 5.997111025948328e-05
    dust.walls: 7.482177197815076e-07
    dust.first_t: 5.88
    striping.max: 0.035433965210151956
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 575.6229063589318
    dust.max_speed: 1.6711992834611027
  h0.6/macro/exact-ot-averaged:
    macro-micro.l1_max: 269.05482760807416
    macro-micro.w2_max: 6.192334007695126
    macro-micro.l1@12: 269.05482760807416
    macro-micro.w2@12: 6.192334007695126
    macro-micro.kinetic_energy_macro@12: 4.259136028456593
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.3801398198870266
    macro-micro.outputs: 101.0
    conservation.mass_drift: 1.7676272445173866e-14
    conservation.momentum_drift: 139.26469193986517
    dust.max: 0.0
    dust.walls: 1.765254609153999e-14
    dust.first_t: -1.0
    striping.max: 0.03018456493476763
    striping.first_t: 0.24
    kinetic-energy.initial: 785.3981632937264
    kinetic-energy.final: 4.259136028456593
    dust.max_speed: 1.0000000000000029
  h0.6/micro/paper:
    conservation.mass_drift: 1.252649228391784e-15
    conservation.momentum_drift: 1.1369226727991041e-12
    dust.max: 0.0
    dust.walls: 0.0
    dust.first_t: -1.0
    striping.max: 0.3127399407358867
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974456
    kinetic-energy.final: 97.52218516429367
    dust.max_speed: 1.0
  h0.3/macro/paper:
    macro-micro.l1_max: 132.31198093173057
    macro-micro.w2_max: 1.0367542449057328
    macro-micro.l1@12: 132.31198093173057
    macro-micro.w2@12: 1.0367542449057328
    macro-micro.kinetic_energy_macro@12: 100.85359444647017
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 92.25
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.013051085242908766
    macro-micro.outputs: 101.0
    conservation.mass_drift: 7.237528875152536e-15
    conservation.momentum_drift: 0.7255827117106912
    dust.max: 2.077815685523505e-06
    dust.walls: 7.216449660063518e-15
    dust.first_t: 8.04
    striping.max: 0.00688924319000762
    striping.first_t: 1.2
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 100.85359444647017
    dust.max_speed: 2.153564257307179
  h0.3/macro/averaged:
    macro-micro.l1_max: 124.78512237939009
    macro-micro.w2_max: 0.9939351438720577
    macro-micro.l1@12: 124.7100237691156
    macro-micro.w2@12: 0.9939351438720577
    macro-micro.kinetic_energy_macro@12: 99.90542502614983
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 92.25
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.013425567793770243
    macro-micro.outputs: 101.0
    conservation.mass_drift: 7.237528875152536e-15
    conservation.momentum_drift: 1.930592844070233
    dust.max: 0.0
    dust.walls: 7.216449660063518e-15
    dust.first_t: -1.0
    striping.max: 0.01055761167559567
    striping.first_t: 2.4
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 99.90542502614983
    dust.max_speed: 1.0000000000000018
  h0.3/macro/subcell:
    macro-micro.l1_max: 284.88835987104227
    macro-micro.w2_max: 2.7113155952836676
    macro-micro.l1@12: 284.88835987104227
    macro-micro.w2@12: 2.7113155952836676
    macro-micro.kinetic_energy_macro@12: 192.2136270452533
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 76.5
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.14938849687935568
    macro-micro.outputs: 101.0
    conservation.mass_drift: 8.629361351143408e-15
    conservation.momentum_drift: 61.09842335836203
    dust.max: 0.0
    dust.walls: 8.43769498715119e-15
    dust.first_t: -1.0
    striping.max: 0.0012881361287184292
    striping.first_t: 3.5999999999999996
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 192.2136270452533
    dust.max_speed: 1.0000000000000018
  h0.3/macro/4-neighbours:
    macro-micro.l1_max: 130.01049427022375
    macro-micro.w2_max: 1.0552235106502086
    macro-micro.l1@12: 130.01049427022375
    macro-micro.w2@12: 1.0552235106502086
    macro-micro.kinetic_energy_macro@12: 102.48234952423388
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 90.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.013032443193251086
    macro-micro.outputs: 101.0
    conservation.mass_drift: 7.237528875152536e-15
    conservation.momentum_drift: 1.151085823402741
    dust.max: 3.875182524593683e-06
    dust.walls: 7.216449660063518e-15
    dust.first_t: 9.48
    striping.max: 0.011162435412635629
    striping.first_t: 0.48
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 102.48234952423388
    dust.max_speed: 2.005784688169859
  h0.3/macro/com:
    macro-micro.l1_max: 129.79174210424787
    macro-micro.w2_max: 1.0248195936193136
    macro-micro.l1@12: 129.79174210424787
    macro-micro.w2@12: 1.0248195936193136
    macro-micro.kinetic_energy_macro@12: 100.10398418281764
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 90.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.01317062561402721
    macro-micro.outputs: 101.0
    conservation.mass_drift: 7.237528875152536e-15
    conservation.momentum_drift: 1.8759185848417353e-11
    dust.max: 3.012251454765598e-06
    dust.walls: 7.216449660063518e-15
    dust.first_t: 8.4
    striping.max: 0.007198601284240244
    striping.first_t: 1.2
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 100.10398418281764
    dust.max_speed: 2.151232092701565
  h0.3/macro/com-averaged:
    macro-micro.l1_max: 122.08888423331578
    macro-micro.w2_max: 0.9828685883346555
    macro-micro.l1@12: 122.05198561800896
    macro-micro.w2@12: 0.9828685883346555
    macro-micro.kinetic_energy_macro@12: 98.21469757022709
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 92.25
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.013170625614026432
    macro-micro.outputs: 101.0
    conservation.mass_drift: 7.237528875152536e-15
    conservation.momentum_drift: 2.077627287150919e-11
    dust.max: 0.0
    dust.walls: 7.216449660063518e-15
    dust.first_t: -1.0
    striping.max: 0.00958856952943115
    striping.first_t: 2.4
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 98.21469757022709
    dust.max_speed: 1.0000000000000018
  h0.3/macro/com-subcell:
    macro-micro.l1_max: 213.899109889521
    macro-micro.w2_max: 1.8491609972007892
    macro-micro.l1@12: 213.899109889521
    macro-micro.w2@12: 1.8491609972007892
    macro-micro.kinetic_energy_macro@12: 115.60897096659984
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 72.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.013170625614026932
    macro-micro.outputs: 101.0
    conservation.mass_drift: 7.933445113147972e-15
    conservation.momentum_drift: 2.3350769265464056e-11
    dust.max: 0.0
    dust.walls: 7.882583474838611e-15
    dust.first_t: -1.0
    striping.max: 0.0012168219447885576
    striping.first_t: 3.7199999999999998
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 115.60897096659984
    dust.max_speed: 1.0000000000000018
  h0.3/macro/com-averaged+ld:
    macro-micro.l1_max: 139.51853592725476
    macro-micro.w2_max: 1.038681616963525
    macro-micro.l1@12: 139.51853592725476
    macro-micro.w2@12: 1.038681616963525
    macro-micro.kinetic_energy_macro@12: 94.10057420321797
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 112.5
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.010828022269602194
    macro-micro.outputs: 101.0
    conservation.mass_drift: 1.002119382713428e-14
    conservation.momentum_drift: 6.556768507212742e-12
    dust.max: 0.0
    dust.walls: 9.992007221626409e-15
    dust.first_t: -1.0
    striping.max: 0.013788280552914442
    striping.first_t: 0.36
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 94.10057420321797
    dust.max_speed: 1.0000000000000002
  h0.3/macro/com-subcell+ld:
    macro-micro.l1_max: 220.34242534345438
    macro-micro.w2_max: 1.8100633539054607
    macro-micro.l1@12: 220.34242534345438
    macro-micro.w2@12: 1.8100633539054607
    macro-micro.kinetic_energy_macro@12: 110.89020776767576
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 92.25
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.010828022269601806
    macro-micro.outputs: 101.0
    conservation.mass_drift: 2.9228481995808317e-15
    conservation.momentum_drift: 7.79774897276446e-12
    dust.max: 0.0
    dust.walls: 2.886579864025407e-15
    dust.first_t: -1.0
    striping.max: 0.0012867551235700699
    striping.first_t: 0.36
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 110.89020776767576
    dust.max_speed: 1.0000000000000002
  h0.3/macro/neighbour-lp:
    macro-micro.l1_max: 596.7264819533882
    macro-micro.w2_max: 13.784798975780172
    macro-micro.l1@12: 596.7264819533882
    macro-micro.w2@12: 13.784798975780172
    macro-micro.kinetic_energy_macro@12: 1450.0786459401331
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 1.4805345740223665
    macro-micro.outputs: 101.0
    conservation.mass_drift: 7.301092452957235e-05
    conservation.momentum_drift: 605.7562306012657
    dust.max: 0.0
    dust.walls: 7.3010924529604e-05
    dust.first_t: -1.0
    striping.max: 0.018296405747044425
    striping.first_t: 0.48
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 1450.0786459401331
    dust.max_speed: 1.1761187440988925
  h0.3/macro/lp-averaged:
    macro-micro.l1_max: 454.1580720544012
    macro-micro.w2_max: 8.240733950552405
    macro-micro.l1@12: 454.1580720544012
    macro-micro.w2@12: 8.240733950552405
    macro-micro.kinetic_energy_macro@12: 881.9818076787273
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 40.5
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.9471036055972806
    macro-micro.outputs: 101.0
    conservation.mass_drift: 1.85113719306786e-14
    conservation.momentum_drift: 390.7789458724357
    dust.max: 0.0
    dust.walls: 1.8540724511240114e-14
    dust.first_t: -1.0
    striping.max: 0.0051866950275252345
    striping.first_t: 0.6
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 881.9818076787273
    dust.max_speed: 1.0000000000000018
  h0.3/macro/exact-ot:
    macro-micro.l1_max: 541.5275556483564
    macro-micro.w2_max: 13.797108988171653
    macro-micro.l1@12: 540.9738572861834
    macro-micro.w2@12: 13.797108988171653
    macro-micro.kinetic_energy_macro@12: 1274.0402280997896
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 1.4624532149659082
    macro-micro.outputs: 101.0
    conservation.mass_drift: 0.05824833994295168
    conservation.momentum_drift: 601.7702738284714
    dust.max: 1.1744269012817894e-05
    dust.walls: 0.058248339942951644
    dust.first_t: 1.68
    striping.max: 0.022542038456317567
    striping.first_t: 0.48
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 1274.0402280997896
    dust.max_speed: 2.0447556250928667
  h0.3/macro/exact-ot-averaged:
    macro-micro.l1_max: 300.29848099298084
    macro-micro.w2_max: 6.483860653080281
    macro-micro.l1@12: 300.29848099298084
    macro-micro.w2@12: 6.483860653080281
    macro-micro.kinetic_energy_macro@12: 1.0450464520335816
    macro-micro.kinetic_energy_micro@12: 98.61469924017463
    macro-micro.saturated_area_macro@12: 0.0
    macro-micro.saturated_area_micro@12: 0.0
    macro-micro.com_velocity_gap_max: 0.36795841263750556
    macro-micro.outputs: 101.0
    conservation.mass_drift: 2.93676652434074e-14
    conservation.momentum_drift: 150.19356218999584
    dust.max: 0.0
    dust.walls: 2.942091015256665e-14
    dust.first_t: -1.0
    striping.max: 0.025682886724303532
    striping.first_t: 0.48
    kinetic-energy.initial: 785.3981633974479
    kinetic-energy.final: 1.0450464520335816
    dust.max_speed: 1.0000000000000018
  h0.3/micro/paper:
    conservation.mass_drift: 1.531015723589955e-15
    conservation.momentum_drift: 2.216896938455804e-12
    dust.max: 0.0
    dust.walls: 0.0
    dust.first_t: -1.0
    striping.max: 0.6481943922008461
    striping.first_t: 0.0
    kinetic-energy.initial: 785.3981633974423
    kinetic-energy.final: 98.12833619230928
    dust.max_speed: 1.0
