"""What a run records about where it came from: package versions, the command, the git commit."""

from __future__ import annotations

import functools
import platform
import subprocess
import sys
from importlib import metadata
from pathlib import Path

#: Distributions whose versions every run records (besides its model's back-ends).
RECORDED = ("schemelab", "numpy", "scipy", "POT", "cvxpy", "qpsolvers", "matplotlib", "netCDF4", "pluggy")


def package_versions(names=RECORDED) -> dict[str, str]:
    """Installed versions, read from the distributions' metadata (nothing is imported)."""
    versions = {"python": platform.python_version()}
    for name in names:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


@functools.lru_cache(maxsize=1)
def git_commit() -> str | None:
    """The commit of the schemelab checkout this code runs from (``+dirty`` with local changes), or None
    when schemelab is installed from a wheel or git is not available."""
    root = Path(__file__).resolve().parents[1]
    if not (root / ".git").exists():
        return None
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                                timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=5, check=True).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return commit + ("+dirty" if dirty else "")


def provenance(overrides, command_line: list[str] | None = None) -> dict:
    """The command line, the ``--set`` overrides and the git commit, as recorded in config.yaml."""
    return {"command": " ".join(command_line if command_line is not None else sys.argv),
            "overrides": list(overrides), "git_commit": git_commit()}
