import os
import warnings
from dataclasses import dataclass

import numpy as np
import pytest
from hypothesis import settings

from schemelab.grid import Grid


# The default test run is deterministic: hypothesis draws the same examples on every machine and
# keeps no example database (a failure found once would otherwise be replayed on that machine only).
# SCHEMELAB_HYPOTHESIS_PROFILE=explore draws new examples on each run and remembers failures.
settings.register_profile("deterministic", derandomize=True, database=None, print_blob=True)
settings.register_profile("explore", derandomize=False, print_blob=True)
settings.load_profile(os.environ.get("SCHEMELAB_HYPOTHESIS_PROFILE", "deterministic"))


def blocks_1d(blocks, h=0.01, tau=0.01, t_end=0.3, output_every=None, scheme=None, lower=-1.0, upper=1.0):
    """A 1D configuration of saturated (or not) blocks: blocks = [(lo, hi, density, velocity), ...]."""
    return {
        "domain": {"lower": [lower], "upper": [upper], "h": h},
        "time": {"tau": tau, "t_end": t_end, "output_every": output_every or tau},
        "initial": [{"shape": "box", "lower": [lo], "upper": [hi], "density": rho, "velocity": [v]}
                    for lo, hi, rho, v in blocks],
        "scheme": scheme or {},
    }


@pytest.fixture
def grid2d():
    return Grid([-1.0, -1.0], [1.0, 1.0], 0.1)


@pytest.fixture(autouse=True)
def _no_warning_noise():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        yield


@pytest.fixture
def rng():
    return np.random.default_rng(20151103)


@dataclass
class CliOutcome:
    returncode: int
    stdout: str
    stderr: str


@pytest.fixture
def cli(capsys):
    """``cli(*args)``: the ``schemelab`` command run in this process (no interpreter start-up per call)."""
    from schemelab.cli import main

    def call(*args) -> CliOutcome:
        capsys.readouterr()
        try:
            code = main([str(a) for a in args])
        except SystemExit as exc:  # argparse: --version, usage errors
            code = exc.code
        captured = capsys.readouterr()
        return CliOutcome(code, captured.out, captured.err)

    return call
