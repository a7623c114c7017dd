"""The restitution law v' = V − e (v − V) for two blocks (issue 12), in the grid scheme and the rods.

Unequal blocks A = [−0.6, −0.1) at +1 and B = [0.1, 0.3) at −1 (V = 3/7), h = 0.01, τ = 0.0025.
"""

import numpy as np
import pytest
from schemelab_plugins.metrics.block_velocities import slice_velocities
from schemelab_plugins.models.granular.model import MISS
from schemelab_plugins.velocity.isotonic import IsotonicVelocityProjection

from schemelab import run
from schemelab.exact import binary_collisions, rigid_collision
from schemelab.grid import velocity_of
from schemelab.steps import StepContext

BLOCKS = [(-0.6, -0.1, 1.0), (0.1, 0.3, -1.0)]
MASSES = [0.5, 0.2]


EXACT_1D = {"velocity_projection": {"plugin": "isotonic"}, "congestion_projection": {"plugin": "isotonic-1d"}}
# the projections of any dimension with the centre of mass kept: neighbour-qp's Step 3 would add its
# centre-of-mass shift (× (1 + e)) to the momentum, 6.6e-3 here
ANY_DIMENSION = {"velocity_projection": {"plugin": "pairwise-qp"},
                 "congestion_projection": {"plugin": "neighbour-qp-com"}}


def grid_config(e, projections=EXACT_1D):
    """The grid scheme with projections that keep momentum to round-off (the exact 1D ones by default),
    so that the law's momentum balance can be checked to 1e-12."""
    return {"domain": {"lower": [-2.0], "upper": [2.0], "h": 0.01},
            "time": {"tau": 0.0025, "t_end": 0.5, "output_every": 0.05},
            "initial": [{"shape": "box", "lower": [lo], "upper": [hi], "density": 1.0, "velocity": [v]}
                        for lo, hi, v in BLOCKS],
            "scheme": {**projections, "transport": {"plugin": "lagrangian", "outflow": "remove"},
                       "reconstruction": {"plugin": "momentum"}},
            "restitution": e}


@pytest.mark.parametrize("projections", [EXACT_1D, ANY_DIMENSION], ids=["exact-1d", "pairwise-qp+neighbour-qp-com"])
@pytest.mark.parametrize("e", [0.5, 1.0])
def test_grid_scheme_gives_the_restitution_law(e, projections):
    """The whole impulse of the collision (Steps 1 and 3 over its steps) is scaled by 1 + e once.
    Tolerance: 10 % of each block's velocity jump (1 + e)|v − V| (measured 4.4 % to 5 % with the exact
    1D projections, 2.7 % to 5.2 % with pairwise-qp and neighbour-qp-com): the grid transport mixes the
    two blocks' mass in the cells at their interface, which leave with the mass-averaged impulse, and
    the last 1 % of the impulse (QUIET) arrives after the release."""
    result = run(grid_config(e, projections), progress=False)
    d = result.diagnostics
    assert np.abs(d["momentum_x"] - d["momentum_x"][0]).max() <= 1e-12
    assert d["max_density"].max() <= 1 + 1e-9
    assert d["restitution_released"].sum() >= 1
    measured = slice_velocities(result.grid.h, result.density[-1], result.momentum[-1][:, 0], MASSES)
    exact = rigid_collision(MASSES[0], 1.0, MASSES[1], -1.0, e)
    V = 3 / 7
    for block, (v, law, before) in enumerate(zip(measured, exact, (1.0, -1.0))):
        assert abs(v - law) <= 0.1 * (1 + e) * abs(before - V), block
    if e == 1.0:  # measured 0.873 of the initial energy; never more than it (the cap)
        assert 0.85 * d["kinetic_energy"][0] <= d["kinetic_energy"][-1] <= d["kinetic_energy"][0]
    # the blocks separate: Step 1 on the last state changes no velocity (no crossing on the next step)
    rho, momentum = result.density[-1].ravel(), result.momentum[-1].reshape(-1, 1)
    velocity = velocity_of(rho, momentum)
    step1 = IsotonicVelocityProjection(IsotonicVelocityProjection.Options(), result.grid)
    after = step1.project(rho, velocity, StepContext(step=0, t=0.5, tau=0.0025)).velocity
    assert np.sum(rho * np.abs(after - velocity)[:, 0]) <= 1e-9 * np.sum(rho * np.abs(velocity)[:, 0])


@pytest.mark.parametrize("e", [0.25, 1.0])
def test_rods_give_the_restitution_law(e):
    """Granular rods filling the blocks, Newton's law per contact: the impact contact leaves at −e times
    its approach speed and the touching rods inside each block keep their gaps, so each block moves
    rigidly. Each contact's relative velocity is right to (MISS r + m/2)/τ (m = tolerance·r, MISS the
    accepted miss of a touching contact), and along a train of n rods those errors add: with tolerance
    1e-10, n (MISS r + m/2)/τ = 125 · 4.4e-10 = 5.5e-8, for each rod and for the block means (measured
    7.8e-9); the energy for e = 1 is kept to 1e-7."""
    config = {"model": "granular", "domain": {"lower": [-2.0], "upper": [2.0], "h": 0.01},
              "time": {"tau": 0.0025, "t_end": 0.5, "output_every": 0.5},
              "restitution": e,
              "granular": {"radius": 0.002, "tolerance": 1e-10, "groups": [
                  {"shape": "box", "lower": [lo], "upper": [hi], "count": round((hi - lo) / 0.004), "velocity": [v]}
                  for lo, hi, v in BLOCKS]}}
    result = run(config, progress=False)
    velocities = result.velocities[-1][:, 0]
    order = np.argsort(result.positions[-1][:, 0])
    exact = rigid_collision(MASSES[0], 1.0, MASSES[1], -1.0, e)
    a, b = velocities[order[:125]], velocities[order[125:]]
    bound = 125 * (MISS + 1e-10 / 2) * 0.002 / 0.0025
    assert np.abs(a - exact[0]).max() <= bound and np.abs(b - exact[1]).max() <= bound
    energy = result.diagnostics["granular_kinetic_energy"]
    if e == 1.0:
        assert energy[-1] == pytest.approx(energy[0], rel=1e-7)


def test_binary_collisions_of_a_cut_block():
    """The conclusion's example worked by hand (elastic-instability.yaml): L (mass 1, v = 1) hits R1
    (mass 1/2): 1/3 and 4/3; R1 hits R2 (mass 1/2): they exchange; L catches R1: 1/9 and 4/9."""
    blocks, times = binary_collisions([(-1.0, 0.0, 1.0), (0.0, 0.5, 0.0), (0.51, 1.01, 0.0)], 1.0, 1.0)
    assert [b.velocity for b in blocks] == pytest.approx([1 / 9, 4 / 9, 4 / 3], abs=1e-14)
    # R1 crosses the gap 0.01 at 4/3; L, at 1/3 and 0.0025 behind R1 then, closes 0.0075 at 1/3
    assert times == pytest.approx([0.0, 0.0075, 0.03], abs=1e-15)
    assert sum(b.mass * b.velocity**2 for b in blocks) == pytest.approx(1.0, abs=1e-14)


def test_lagrangian_1d_resolves_the_cut_block_as_binary_collisions():
    """lagrangian-1d, e = 1, gap ε = 0.04 (larger than τ|v|, so each impact has its own step): the
    explicit solution (1/9, 4/9, 4/3), to 1e-7: one step before the third impact Step 1 (c = 0.1)
    already pools the two elements at the contact (mass 2e-4 each), which bounce alone first
    (measured errors 7.1e-9, 1.2e-8, 1.0e-9; 2.7e-8, 4.7e-8, 2.7e-9 with 20000 elements and
    τ = 0.0005). Before the fix of Step 3's round-off ties this gave (0.145, 0.376, 1.333)."""
    blocks = [(-1.0, 0.0, 1.0), (0.0, 0.5, 0.0), (0.54, 1.04, 0.0)]
    config = {"model": "lagrangian-1d", "domain": {"lower": [-1.5], "upper": [3.0], "h": 0.002},
              "time": {"tau": 0.001, "t_end": 1.0, "output_every": 0.5},
              "lagrangian": {"elements": 10000}, "restitution": 1.0,
              "initial": [{"shape": "box", "lower": [lo], "upper": [hi], "density": 1.0, "velocity": [v]}
                          for lo, hi, v in blocks]}
    result = run(config, progress=False)
    measured = slice_velocities(result.grid.h, result.density[-1], result.momentum[-1][:, 0], [1.0, 0.5, 0.5])
    assert measured == pytest.approx([1 / 9, 4 / 9, 4 / 3], abs=1e-7)
