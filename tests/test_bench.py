"""``schemelab bench``: its configuration check, and (slow) the records it writes on the coarse case."""

import json

import pytest

from schemelab.errors import ConfigError
from schemelab.registry import JOB_KIND, get_registry

FIELDS = ("case", "active_cells", "median_step_s", "median_transport_s", "ratio_step_transport", "speedup_vs_naive",
          "max_abs_diff")


def bench():
    return get_registry().get(JOB_KIND, "bench")


def test_an_unknown_bench_key_is_named():
    with pytest.raises(ConfigError, match="sizez"):
        bench().resolve({"sizez": [10]}, None)
    assert bench().resolve({"large": True}, None)["h"] == [1.2, 0.6, 0.3, 0.15, 0.075]


def test_the_exponent_is_fitted_over_the_fine_cases_and_names_them():
    """Over h <= 0.3 once two cases have it (at h >= 0.6 dust fills the coarse domains: the active cells
    are not monotonic in h), else over h <= 0.6; time = active^2 gives exponent 2 exactly."""
    from schemelab_plugins.jobs.bench import grid_exponents

    rows = [{"case": f"example2-h{h:g}", "h": h, "active_cells": a, "median_step_s": a**2 * 1e-9,
             "region_cells": a / 4, "median_congestion_projection_s": a * 1e-6}
            for h, a in ((1.2, 3611), (0.6, 3092), (0.3, 23101))]
    first = grid_exponents(rows)
    assert first["exponent_cases"] == ["example2-h0.6", "example2-h0.3"] and first["exponent"] == pytest.approx(2)
    rows.append({**rows[-1], "case": "example2-h0.15", "h": 0.15, "active_cells": 45296,
                 "median_step_s": 45296**2 * 1e-9, "region_cells": 45296 / 4, "median_congestion_projection_s": 45296e-6})
    second = grid_exponents(rows + [{"case": "granular-packing", "n_particles": 1000}])
    assert second["exponent_cases"] == ["example2-h0.3", "example2-h0.15"]
    assert second["exponent"] == pytest.approx(2) and second["region_exponent"] == pytest.approx(1)


@pytest.mark.slow
def test_bench_json_has_every_field_and_the_default_path_equals_the_naive_one(tmp_path):
    job = bench()
    job.execute(job.resolve({"h": [1.2], "sizes": [1000], "naive": ["osqp"], "balls_3d": False}, tmp_path), tmp_path)
    report = json.loads((tmp_path / "bench.json").read_text())
    grid, granular = report["cases"]
    assert all(key in grid for key in (*FIELDS, "h")) and all(key in granular for key in (*FIELDS, "n_particles"))
    assert grid["h"] == 1.2 and granular["n_particles"] == 1000
    # OSQP polishes on the active set: the same Step 1 velocities and Step 3 densities to round-off
    assert grid["max_abs_diff"] <= 1e-9
    assert (tmp_path / "runs" / "example2-h1.2" / "fields.nc").is_file()


def test_bench_options_are_checked_with_their_types():
    """The bench's keys go through the options module like every plugin's: every problem at once, one
    line each with its key path and what is accepted."""
    with pytest.raises(ConfigError) as info:
        bench().resolve({"h": "abc", "naive": ["cvxpy", "osqpp"], "granular_steps": 0}, None)
    problems = dict(info.value.problems)
    assert problems["bench.h"] == "got 'abc'; expected a non-empty list of finite numbers or null"
    assert "unknown back-end 'osqpp'" in problems["bench.naive"] and "did you mean 'osqp'" in problems["bench.naive"]
    assert problems["bench.granular_steps"] == "got 0; must be positive"
    assert bench().resolve({"h": [0.6, 0.3]}, None)["h"] == [0.6, 0.3]
