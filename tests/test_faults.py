"""Fault injection: a back-end that fails at a given step; the fallback chain; every back-end failing."""

import json

import numpy as np
import pytest
import xarray as xr

import schemelab
from schemelab import backends
from schemelab.errors import SolverError
from schemelab.registry import BACKEND_KIND, Entry, get_registry
from schemelab_plugins.models.grid import FourStepGridModel
from tests.conftest import blocks_1d

FAIL_AT = 13  # the symmetric collision's projections start at step 11


@pytest.fixture
def failing_backends(monkeypatch):
    """Make the named qpsolvers back-ends fail (as a status, not an exception) at step FAIL_AT."""
    import dataclasses

    from schemelab.backend import RawResult

    current = {"step": 0}
    failing = set()
    original_step = FourStepGridModel.step

    def step(self, state, ctx):
        current["step"] = ctx.step
        return original_step(self, state, ctx)

    def failing_at_step(name, original):
        def solve(problem, tolerances):
            if name in failing and current["step"] == FAIL_AT:
                return RawResult(False, None, None, None, "injected failure")
            return original(problem, tolerances)
        return solve

    monkeypatch.setattr(FourStepGridModel, "step", step)
    entries = get_registry().entries[BACKEND_KIND]
    for name, entry in list(entries.items()):
        backend = entry.obj
        monkeypatch.setitem(entries, name, Entry(dataclasses.replace(backend, solve=failing_at_step(name, backend.solve)),
                                                 entry.provider))
    return failing


def collision(backend):
    return blocks_1d([(-0.5, -0.1, 1.0, 1.0), (0.1, 0.5, 1.0, -1.0)], t_end=0.2,
                     scheme={"congestion_projection": {"plugin": "neighbour-qp", "backend": backend}})


def test_fallback_is_used_and_recorded(failing_backends):
    failing_backends.add("piqp")
    result = schemelab.run(collision(["piqp", "clarabel"]))
    used = result.diagnostics["congestion_projection_backend"]
    assert used[FAIL_AT] == "clarabel"
    assert set(used[11:FAIL_AT]) == {"piqp"} and used[FAIL_AT + 1] == "piqp"
    assert result.diagnostics["max_density"].max() <= 1 + 1e-9


def test_every_backend_failing_stops_with_statuses_and_keeps_outputs(failing_backends, tmp_path):
    failing_backends.update({"piqp", "clarabel"})
    with pytest.raises(SolverError) as info:
        schemelab.run(collision(["piqp", "clarabel"]), tmp_path, checkpoint_every=5)
    message = str(info.value)
    for words in (f"step {FAIL_AT} ", "t = 0.12", "cells", "piqp: injected failure", "clarabel: injected failure",
                  "outputs up to step 10", "--resume"):
        assert words in message, message
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["status"] == "failed" and summary["steps"] == FAIL_AT - 1
    with xr.open_dataset(tmp_path / "fields.nc") as fields:
        assert fields.sizes["t"] == FAIL_AT  # outputs at every step 0 .. FAIL_AT - 1
        assert np.isfinite(fields["density"].values).all()
    # change the back-end and continue from the checkpoint
    resumed = schemelab.run(collision("osqp"), tmp_path, resume=True)
    assert resumed.summary["status"] == "completed" and resumed.summary["steps"] == 20
