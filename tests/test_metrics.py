"""The study metrics against closed forms: Poisson at impact, L1 and W2 between grids, sticky blocks."""

import numpy as np
import pytest
from schemelab_plugins.metrics.impact_pressure import jet_speed, poisson_on_boxes

from schemelab.distances import l1_between, w2_1d
from schemelab.exact import sticky_blocks
from schemelab.grid import Grid
from schemelab.initial import box_fraction


def test_poisson_1d_is_the_hat():
    grid = Grid([-1.0], [1.0], 0.02)
    p, _ = poisson_on_boxes(grid, [(np.array([-0.4]), np.array([0.0])), (np.array([0.0]), np.array([0.2]))],
                            0.0, None, 2.0)
    x = grid.flat_centres[:, 0]
    peak = 2.0 * 0.4 * 0.2 / 0.6  # w L1 L2 / (L1 + L2)
    hat = np.where(x < 0, peak * (x + 0.4) / 0.4, peak * (0.2 - x) / 0.2)
    np.testing.assert_allclose(p, np.where((x > -0.4) & (x < 0.2), hat, 0.0), atol=1e-14)  # FV exact for linear p


def test_poisson_2d_matches_the_fourier_series():
    """Two squares at contact form the rectangle (-L, L) x (-H, H); a sine series solves it exactly."""
    L, H, w, h = 0.5, 0.25, 2.0, 0.01
    grid = Grid([-1.0, -1.0], [1.0, 1.0], h)
    boxes = [(np.array([-L, -H]), np.array([0.0, H])), (np.array([0.0, -H]), np.array([L, H]))]
    p, cells = poisson_on_boxes(grid, boxes, 0.0, (-H, H), w)
    x, y = grid.flat_centres[cells].T
    n = np.arange(1, 400)[:, None]
    mu = n * np.pi / (2 * H)
    b = (1 - np.cos(mu * 2 * H)) / (mu * H)  # sine coefficients of 1 on (0, 2H)
    a = mu * (L - np.abs(x))  # sinh(a)/cosh(μL) without overflow
    ratio = np.exp(a - mu * L) * (1 - np.exp(-2 * a)) / (1 + np.exp(-2 * mu * L))
    series = np.sum(w * b * ratio / (2 * mu) * np.sin(mu * (y + H)), axis=0)
    # second order in h away from the singular line; the peak converges at O(h log h)
    assert np.abs(p[cells] - series).max() < 0.02 * series.max()
    assert np.linalg.norm(p[cells] - series) < 0.01 * np.linalg.norm(series)


def test_exact_jet_grows_like_the_log_of_the_resolution():
    """Where the contact line Γ meets the free boundary p = 0, p ~ (2/π) r ln(1/r) (the line source of
    strength w = 2 and its odd image), so the largest sideways velocity |∂p/∂y| on a grid of step h
    grows by (2/π) ln 2 = 0.4413 per halving of h (measured 0.4402 from h = 0.1 to 0.05, 0.4410 next)."""
    speeds = []
    for h in (0.05, 0.025):
        grid = Grid([-1.2, -0.8], [1.2, 0.8], h)
        boxes = [(np.array([-1.0, -0.5]), np.array([0.0, 0.5])), (np.array([0.0, -0.5]), np.array([1.0, 0.5]))]
        p, cells = poisson_on_boxes(grid, boxes, 0.0, (-0.5, 0.5), 2.0)
        speeds.append(jet_speed(grid, p, cells))
    assert speeds[1] - speeds[0] == pytest.approx(2 / np.pi * np.log(2), abs=0.005)


def test_l1_and_w2_between_different_grids():
    coarse, fine = Grid([0.0], [2.0], 0.1), Grid([0.0], [2.0], 0.05)
    a = box_fraction(coarse, [0.2], [0.7])
    b = box_fraction(fine, [0.2], [0.75])
    assert l1_between(coarse, a, fine, b) == pytest.approx(0.05, abs=1e-14)
    shifted = box_fraction(fine, [0.3], [0.8])
    assert w2_1d(coarse, a, fine, shifted) == pytest.approx(0.1, abs=1e-14)  # a translation by 0.1
    grid2 = Grid([0.0, 0.0], [1.0, 1.0], 0.1)
    a2 = box_fraction(grid2, [0.2, 0.2], [0.5, 0.6])
    b2 = box_fraction(Grid([0.0, 0.0], [1.0, 1.0], 0.05), [0.2, 0.2], [0.5, 0.65])
    assert l1_between(grid2, a2, Grid([0.0, 0.0], [1.0, 1.0], 0.05), b2) == pytest.approx(0.3 * 0.05, abs=1e-14)


def test_sticky_blocks_cluster_dynamics():
    blocks = [(-0.7, -0.5, 2.0), (-0.3, -0.1, 1.0), (0.1, 0.3, -1.0)]
    clusters, collisions = sticky_blocks(blocks, 1.0)
    assert len(clusters) == 1 and clusters[0].velocity == pytest.approx(0.4 / 0.6, rel=1e-14)
    # blocks 2 and 3 meet first (gap 0.2 closing at 2) and stop; block 1 closes the gap 0.1 at speed 2
    assert collisions == pytest.approx([0.1, 0.15], rel=1e-12)
    centre = (-0.6 - 0.2 + 0.2) * 0.2 / 0.6  # the centre of mass moves at P/M = 2/3
    assert clusters[0].lower == pytest.approx(centre + 2 / 3 - 0.3, rel=1e-12)


def synthetic_run(tmp_path, states):
    """A run directory written by the run writer itself from given (t, density, velocity) states (1D)."""
    from schemelab.grid import State
    from schemelab.output import RunWriter

    grid = Grid([0.0], [1.0], 0.02)
    writer = RunWriter(tmp_path, grid, ["step", "t", "mass"])
    writer.write_config({"model": "grid", "domain": {"lower": [0.0], "upper": [1.0], "h": 0.02},
                         "time": {"tau": 0.1, "t_end": 0.1 * (len(states) - 1), "output_every": 0.1}})
    for step, (t, density, velocity) in enumerate(states):
        writer.write_row({"step": step, "t": t, "mass": density.sum() * grid.h})
        writer.write_fields(State(t, density, density[:, None] * velocity[:, None]))
    writer.write_summary({"status": "completed", "wall_time": 0.0})
    writer.close()
    return grid


def test_dust_counts_the_mass_faster_than_the_initial_flow(tmp_path):
    from schemelab_plugins.metrics.dust import Dust

    from schemelab.metrics import CaseOutputs

    rho0, u0 = np.zeros(50), np.zeros(50)
    rho0[10:20], u0[10:20] = 0.5, 1.0  # the fastest initial speed is 1
    rho1, u1 = rho0.copy(), u0.copy()
    rho1[19] = 0.3  # mass 0.2 h gone (the walls)
    rho1[30:32], u1[30:32] = 0.1, -2.0  # 0.2 h of dust at twice the initial speed
    synthetic_run(tmp_path, [(0.0, rho0, u0), (0.1, rho1, u1)])
    values = Dust(Dust.Options(factor=1.5, times=[0.0, 0.1])).compute(CaseOutputs(tmp_path), None)
    mass0 = 0.5 * 10
    assert values["dust@0"] == 0.0 and values["dust@0.1"] == pytest.approx(0.2 / mass0, rel=1e-14)
    assert values["max"] == values["final"] == values["dust@0.1"] and values["first_t"] == pytest.approx(0.1)
    assert values["max_speed"] == pytest.approx(2.0, rel=1e-14)
    # the synthetic run lost 0.2 h of 5 h and gained the dust's 0.2 h: no net loss through the walls
    assert values["walls"] == pytest.approx(0.0, abs=1e-14)
    assert Dust(Dust.Options(factor=2.5)).compute(CaseOutputs(tmp_path), None)["max"] == 0.0


def test_striping_is_zero_on_fronts_and_the_amplitude_on_alternating_rows(tmp_path):
    from schemelab_plugins.metrics.striping import Striping, one_cell_oscillation

    from schemelab.metrics import CaseOutputs

    x = np.arange(12)
    front = np.tile(np.clip(1.0 - 0.3 * (x - 3), 0.0, 1.0), (8, 1)).T  # monotone in x, constant in y: no stripes
    assert one_cell_oscillation(front).max() == 0.0
    rows = np.where(x % 2 == 0, 1.0, 0.4)
    stripes = np.tile(rows, (8, 1))  # alternating along the second axis, amplitude 0.6
    z = one_cell_oscillation(stripes)
    np.testing.assert_allclose(z[1:-1, 1:-1], 0.6, rtol=1e-15)
    assert z[:, 0].max() == 0.0 and z[:, -1].max() == 0.0  # wall cells are not judged
    rho0, u0 = np.zeros(50), np.zeros(50)
    rho0[10:20] = 1.0
    rho1 = rho0.copy()
    rho1[12] = 0.5  # one dip of 0.5 inside the block
    synthetic_run(tmp_path, [(0.0, rho0, u0), (0.1, rho1, u0)])
    values = Striping(Striping.Options(times=[0.0, 0.1])).compute(CaseOutputs(tmp_path), None)
    assert values["striping@0"] == 0.0 and values["striping@0.1"] == pytest.approx(0.5 / 10, rel=1e-14)
    assert values["first_t"] == pytest.approx(0.1)


def test_symmetry_is_the_largest_mirror_difference(tmp_path):
    from schemelab_plugins.metrics.symmetry import Symmetry

    from schemelab.metrics import CaseOutputs

    rho, u = np.zeros(50), np.zeros(50)
    rho[10:20], u[10:20] = 1.0, 1.0
    rho[30:40], u[30:40] = 1.0, -1.0  # the mirror image of the first block about x = 0.5
    rho1, u1 = rho.copy(), u.copy()
    u1[30] = -0.75
    synthetic_run(tmp_path, [(0.0, rho, u), (0.1, rho1, u1)])
    values = Symmetry().compute(CaseOutputs(tmp_path), None)
    assert values == {"density": 0.0, "momentum": pytest.approx(0.25, rel=1e-14)}


def test_remap_conserves_mass_and_is_block_means_on_aligned_blocks():
    """schemelab.distances.remap: with blocks of k^d cells aligned, the coarse density is the block mean
    (exactly what macro-micro uses); on grids that do not share a box (Example 2 at h = 0.3 covers
    [-40.05, 40.05], at h = 0.075 [-40.0125, 40.0125]) the mass is conserved and a constant stays
    constant where the coarse cell is covered."""
    from schemelab.distances import block_means, common_grid, remap

    rng = np.random.default_rng(3)
    fine = Grid([0.0, 0.0], [1.2, 0.8], 0.1)
    rho = rng.random(fine.size)
    coarse = Grid([0.0, 0.0], [1.2, 0.8], 0.4)
    np.testing.assert_allclose(remap(fine, rho, coarse), block_means(fine, rho, 4), rtol=1e-13)
    a, b = Grid([-40.05, -40.05], [40.05, 40.05], 0.3), Grid([-40.0125, -40.0125], [40.0125, 40.0125], 0.075)
    common = common_grid(a, b, 2.4)
    assert np.allclose(common.lower, -common.upper) and common.lower[0] <= -40.05 and common.h == 2.4
    for grid in (a, b):
        rho = rng.random(grid.size)
        mass = rho.sum() * grid.cell_volume
        assert remap(grid, rho, common).sum() * common.cell_volume == pytest.approx(mass, rel=1e-12)
        inner = remap(grid, np.ones(grid.size), common).reshape(common.shape)[1:-1, 1:-1]
        np.testing.assert_allclose(inner, 1.0, rtol=1e-12)


def test_saturated_area_counts_the_cells_at_the_bound(tmp_path):
    """saturated-area: the measure of {rho >= 0.999} at an output, h^d per cell (two saturated blocks
    of 0.4 each at t = 0: area 0.8, one cell of h = 0.02 partly filled at the block's edge not counted)."""
    import schemelab
    from schemelab.metrics import CaseOutputs
    from schemelab_plugins.metrics.saturated_area import SaturatedArea

    config = {"domain": {"lower": [-1.0], "upper": [1.0], "h": 0.02},
              "time": {"tau": 0.01, "t_end": 0.02, "output_every": 0.01},
              "initial": [{"shape": "box", "lower": [-0.61], "upper": [-0.2], "density": 1.0, "velocity": [1.0]},
                          {"shape": "box", "lower": [0.2], "upper": [0.6], "density": 1.0, "velocity": [-1.0]}]}
    schemelab.run(config, tmp_path / "run")
    metric = SaturatedArea(SaturatedArea.Options(times=[0.0]))
    values = metric.compute(CaseOutputs(tmp_path / "run", {}), None)
    assert values["area@0"] == pytest.approx(0.8, abs=1e-12) and values["max"] >= values["area@0"]


def test_a_ball_is_averaged_onto_the_cells_from_its_exact_slices():
    """A disc in 3D is the ball: its cells' volume fractions integrate the exact disc slices along z,
    so the ball's mass is 4πr³/3 to round-off, each fraction is within 2e-7 of a 40-node rule's (3 cells
    per radius; the error comes from the square-root singularity at the poles), a cell well inside is
    full and one outside empty; a 3D configuration accepts it."""
    import math

    from schemelab import initial
    from schemelab.config import load_config

    grid = Grid([-1.0, -1.0, -1.0], [1.0, 1.0, 1.0], 0.2)
    centre, radius = np.array([0.03, -0.02, 0.011]), 0.6
    cells, fraction = initial.ball_cells(grid, centre, radius)
    assert fraction.sum() * grid.cell_volume == pytest.approx(4 * math.pi * radius**3 / 3, rel=1e-13)
    dense = np.zeros(grid.size)
    dense[cells] = fraction
    finer = initial.BALL_NODES
    try:
        initial.BALL_NODES = 40
        cells40, fraction40 = initial.ball_cells(grid, centre, radius)
    finally:
        initial.BALL_NODES = finer
    reference = np.zeros(grid.size)
    reference[cells40] = fraction40
    assert np.abs(dense - reference).max() < 2e-7
    distance = np.linalg.norm(grid.flat_centres - centre, axis=1)
    assert np.all(dense[distance < radius - 0.18] == 1.0) and np.all(dense[distance > radius + 0.18] == 0.0)
    config = load_config({"domain": {"lower": [-1.0] * 3, "upper": [1.0] * 3, "h": 0.2},
                          "time": {"tau": 0.05, "t_end": 0.1},
                          "initial": [{"shape": "disc", "center": centre.tolist(), "radius": radius, "density": 0.8}]})
    assert config.density.sum() * grid.cell_volume == pytest.approx(0.8 * 4 * math.pi * radius**3 / 3, rel=1e-12)


def test_reference_distance_takes_one_time_or_a_list():
    """``time``: one output time (an integer too), a list of them, or -1 for the last; another negative
    value is named with what is accepted, and so is a non-positive ``coarse_h``."""
    from schemelab.options import parse_options
    from schemelab_plugins.metrics.reference_distance import ReferenceDistance

    assert parse_options(ReferenceDistance.Options, {"time": 1}, "m")[0].time == 1
    assert parse_options(ReferenceDistance.Options, {"time": [0.5, -1]}, "m")[1] == []
    assert parse_options(ReferenceDistance.Options, {"time": [0.5, -2]}, "m")[1] == [
        ("m.time", "got [0.5, -2]; expected output times (t >= 0), or -1 for the last output")]
    assert parse_options(ReferenceDistance.Options, {"coarse_h": 0}, "m")[1] == [("m.coarse_h", "got 0; must be positive")]


def test_cloud_velocities_leave_out_the_cells_on_the_line():
    """Two mirror-image clouds on a grid with an odd number of cells across [-1, 1] (a column of centres on
    x = 0, holding both clouds' edges and no momentum): the clouds move at +1 and -1, exactly; counting
    that column on one side would give 1 and -3/4 here (three columns a side and the middle one)."""
    from schemelab.grid import Grid
    from schemelab_plugins.metrics.cloud_velocities import cloud_velocities

    grid = Grid([-1.0, -1.0], [1.0, 1.0], 2.0 / 9)  # 9 × 9 cells, the middle column centred on x = 0
    x = grid.flat_centres[:, 0]
    rho = np.where(np.abs(x) < 0.8, 1.0, 0.0)[None]
    momentum = np.zeros((1, grid.size, 2))
    momentum[0, :, 0] = -np.sign(np.round(x, 12)) * rho[0]  # +1 on the left, -1 on the right, 0 on the line
    clouds = cloud_velocities(grid, rho, momentum, 0.0)
    assert clouds["left"][0, 0] == -clouds["right"][0, 0] == 1.0


def test_a_metric_of_a_new_revision_is_computed_again(tmp_path, monkeypatch):
    """The cache key of a metric value holds the metric's revision: a cached value computed by an earlier
    revision of the code is computed again, not reported as if the new code had made it."""
    from schemelab.study.results import _cache_key
    from schemelab.study.spec import MetricSpec
    from schemelab_plugins.metrics.cloud_velocities import CloudVelocities

    spec = MetricSpec("cloud-velocities", CloudVelocities())
    before = _cache_key(spec, tmp_path, None, [])
    monkeypatch.setattr(CloudVelocities, "revision", CloudVelocities.revision + 1)
    assert _cache_key(spec, tmp_path, None, []) != before
