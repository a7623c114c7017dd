"""The paper's Example 2 at its own resolution (h = 0.3, 267 x 267 cells): slow, run with -m slow."""

import numpy as np
import pytest

import schemelab


@pytest.mark.slow
def test_paper_example2_full_resolution(tmp_path):
    result = schemelab.run("studies/paper-example2.yaml", tmp_path, overrides=["time.t_end=1.0"])
    d = result.diagnostics
    assert result.summary["status"] == "completed"
    assert d["max_density"].max() <= 1 + 1e-9
    removed = np.cumsum(d["transport_mass_removed"])
    assert np.abs(d["mass"] + removed - d["mass"][0]).max() <= 1e-12 * d["mass"][0]
    # dust ejected at h/τ = 40 reaches the walls from t ≈ 0.9: measured 7.5e-6 of the mass by t = 1
    assert removed[-1] <= 2e-5 * d["mass"][0]
    rho = result.density[-1]
    assert np.abs(rho - rho[:, ::-1]).max() <= 1e-6  # mirror symmetry in y
    assert np.abs(rho - rho[::-1, :]).max() <= 1e-6  # and in x
    saturated = rho >= 1 - 1e-9
    assert saturated.sum() > 100  # the saturated zone of Figure 5 has formed
    print(f"\nExample 2, h = 0.3, to t = 1: {result.summary['steps']} steps in {result.summary['wall_time']:.1f} s; "
          f"congestion projection {d['time_congestion_projection'].mean() * 1e3:.1f} ms/step "
          f"(max {d['time_congestion_projection'].max() * 1e3:.1f} ms, region up to "
          f"{int(d['congestion_projection_region_cells'].max())} cells); velocity projection "
          f"{d['time_velocity_projection'].mean() * 1e3:.1f} ms/step")
