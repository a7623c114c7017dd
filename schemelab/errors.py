"""Exception hierarchy: every error schemelab raises on purpose derives from SchemelabError."""

from __future__ import annotations

import difflib

MAX_MESSAGE = 300  # characters of one problem's message; longer ones (a quoted huge value) are cut


def did_you_mean(word, choices) -> str:
    """`` (did you mean 'x'?)`` for the closest of ``choices`` to a misspelt ``word``, or ''."""
    if not isinstance(word, str):
        return ""
    close = difflib.get_close_matches(word, [str(c) for c in choices], n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _cut(message: str) -> str:
    return message if len(message) <= MAX_MESSAGE else message[: MAX_MESSAGE - 12] + " …[cut]"


class SchemelabError(Exception):
    """Base class of the errors schemelab raises on purpose."""


class ConfigError(SchemelabError, ValueError):
    """One or more problems in a configuration, each as ``(key path, message)``."""

    def __init__(self, problems: list[tuple[str, str]] | tuple[str, str]):
        if isinstance(problems, tuple):
            problems = [problems]
        self.problems = [(path, _cut(str(msg))) for path, msg in problems]
        super().__init__("; ".join(f"{path}: {msg}" if path else msg for path, msg in self.problems))


class PluginNotFound(ConfigError, KeyError):
    """An unknown plugin name; the message lists the registered ones."""

    def __str__(self) -> str:  # KeyError would quote the message
        return ValueError.__str__(self)


class DuplicatePluginError(SchemelabError):
    """Two providers registered the same variant name for the same step."""


class StepError(SchemelabError):
    """A step could not produce a valid result; says which step, at which time and why."""


class SolverError(StepError):
    """An optimisation back-end failed; the message carries the back-end's status."""


class InfeasibleProjection(StepError):
    """The congestion projection has no admissible plan (the mass cannot be redistributed)."""


class DomainExit(StepError):
    """Mass was transported out of the computational domain."""
