"""Configuration entries of step variants: ``{plugin: NAME, option: value, ...}`` or just ``NAME``."""

from __future__ import annotations

from .errors import PluginNotFound
from .grid import Grid
from .options import parse_options


def parse_variant_entry(kind: str, entry, grid: Grid, registry, path: str, default: str):
    """Resolve one step entry: ``(cls, options, resolved entry, problems)``; ``default`` is the plugin
    used when the entry names none."""
    if entry is None:
        entry = {}
    if isinstance(entry, str):
        entry = {"plugin": entry}
    if not isinstance(entry, dict):
        return None, None, None, [(path, f"expected a mapping with 'plugin' and options, got {entry!r}")]
    options = dict(entry)
    name = options.pop("plugin", default)
    try:
        cls = registry.get(kind, name, f"{path}.plugin")
    except PluginNotFound as exc:
        return None, None, None, exc.problems
    if grid.dim not in cls.dimensions:
        dims = ", ".join(f"{d}D" for d in cls.dimensions)
        return None, None, None, [(f"{path}.plugin", f"{name!r} supports {dims} only; the domain is {grid.dim}D")]
    parsed, problems = parse_options(cls.Options, options, path)
    if problems:
        return None, None, None, problems
    return cls, parsed, cls.config(parsed), []
