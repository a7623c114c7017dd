"""What a run records about where it came from: package versions, the command, the git commit."""

from __future__ import annotations

import functools
import hashlib
import platform
import re
import subprocess
import sys
from importlib import metadata
from pathlib import Path

def recorded() -> tuple[str, ...]:
    """Distributions whose versions every run records (besides its model's back-ends): schemelab and
    its runtime dependencies, as its metadata declares them (extras left out)."""
    names = []
    for requirement in metadata.requires("schemelab") or ():
        if "extra ==" not in requirement:
            names.append(re.match(r"[A-Za-z0-9_.-]+", requirement).group(0))
    return ("schemelab", *names)


def package_versions(names=None) -> dict[str, str]:
    """Installed versions, read from the distributions' metadata (nothing is imported)."""
    names = recorded() if names is None else names
    versions = {"python": platform.python_version()}
    for name in names:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


@functools.lru_cache(maxsize=1)
def git_commit() -> str | None:
    """The commit of the schemelab checkout this code runs from, or None when schemelab is installed
    from a wheel or git is not available. With local changes to tracked files it is followed by
    ``+dirty.`` and the first 8 hex digits of the SHA-1 of ``git diff HEAD``, so that two different
    sets of changes on one commit are told apart."""
    root = Path(__file__).resolve().parents[1]
    if not (root / ".git").exists():
        return None
    try:
        def git(*args) -> bytes:
            return subprocess.run(["git", "-C", str(root), *args], capture_output=True, timeout=10, check=True).stdout

        commit = git("rev-parse", "HEAD").decode().strip()
        diff = git("diff", "HEAD", "--no-ext-diff", "--binary")
    except (OSError, subprocess.SubprocessError):
        return None
    return commit + (f"+dirty.{hashlib.sha1(diff).hexdigest()[:8]}" if diff.strip() else "")


def code_identity() -> dict[str, str | None]:
    """What computed a result: the schemelab version and :func:`git_commit` (a study case records it,
    so that cases cached from other code are known)."""
    return {"schemelab": metadata.version("schemelab"), "commit": git_commit()}


def provenance(overrides, command_line: list[str] | None = None) -> dict:
    """The command line, the ``--set`` overrides and the git commit, as recorded in config.yaml."""
    return {"command": " ".join(command_line if command_line is not None else sys.argv),
            "overrides": list(overrides), "git_commit": git_commit()}
