"""Run configurations: loading (safe YAML), ``--set`` overrides, validation with key paths.

Every problem found is collected and reported at once in a
:class:`~schemelab.errors.ConfigError`, each with the dotted key path it concerns.
"""

from __future__ import annotations

import copy
import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import ConfigError, PluginNotFound, did_you_mean
from .options import given, option, parse_item, parse_options, positive, required
from .grid import Grid
from .shapes import BoxKeys, DiscKeys, dimension_problems, parse_shape, vector
from .registry import MODEL_KIND, Registry, get_registry
from .yamlio import check_numbers, load_yaml, read_yaml_file

COMMON_SECTIONS = ("model", "domain", "time", "initial", "restitution")
DENSITY_TOL = 1e-12  # patches are averaged exactly; sums may exceed 1 by round-off only
PATCH_SHAPES = ("box", "disc")  # the shapes of the initial patches (schemelab.shapes)
MIN_PATCH_DENSITY = 1e-12  # a patch below it is round-off: the transport empties cells under 1e-14
#: Largest number of time steps and of grid cells a run accepts (environment variables raise them).
MAX_STEPS = int(os.environ.get("SCHEMELAB_MAX_STEPS", 10_000_000))
MAX_CELLS = int(os.environ.get("SCHEMELAB_MAX_CELLS", 10_000_000))


@dataclass
class RunConfig:
    """A validated configuration, with every default filled in ``resolved``."""

    resolved: dict
    grid: Grid
    tau: float
    t_end: float
    n_steps: int
    output_stride: int  # an output every this many steps
    density: np.ndarray  # initial, flat
    momentum: np.ndarray  # initial, flat (size, d)
    model_cls: type
    model_settings: object
    restitution: float = 0.0  # e of the top-level key ``restitution``, for every model


def read_source(source) -> dict:
    """A configuration mapping from a dict, or a path to a YAML file (loaded safely)."""
    if isinstance(source, dict):
        check_numbers(source)
        return copy.deepcopy(source)
    if isinstance(source, str) and not source:
        raise ConfigError(("", "the configuration path is empty; give a YAML file or a mapping"))
    path = Path(source)
    data = read_yaml_file(path, "configuration file")
    if not isinstance(data, dict):
        raise ConfigError(("", f"{path} must hold a mapping of sections, got {type(data).__name__}"))
    return data


def apply_overrides(raw: dict, overrides) -> dict:
    """Apply ``key.path=value`` overrides (a sequence of them, or one string); values are parsed as
    YAML (numbers, lists, ...)."""
    if isinstance(overrides, str):
        overrides = [overrides]
    for item in overrides:
        if not isinstance(item, str):
            raise ConfigError(("--set", f"got {item!r}; expected a key.path=value string"))
        if "=" not in item:
            raise ConfigError(("--set", f"{item!r} is not of the form key.path=value"))
        key, text = item.split("=", 1)
        set_path(raw, key.strip(), load_yaml(text, f"--set {key.strip()}"))
    return raw


def set_path(raw: dict, key: str, value) -> None:
    """Set the dotted ``key`` (list items by index: ``initial.0.density``) of ``raw`` to ``value``."""
    parts = key.split(".")
    node = raw
    for depth, part in enumerate(parts[:-1]):
        node = _child(node, part, ".".join(parts[: depth + 1]), create=True)
    last = parts[-1]
    if isinstance(node, list):
        node[_list_index(node, last, key)] = value
    elif isinstance(node, dict):
        node[last] = value
    else:
        raise ConfigError((key, f"{'.'.join(parts[:-1])} is {node!r}, not a mapping: there is no key {last!r} "
                                "to set inside it"))


def _list_index(node: list, part: str, path: str) -> int:
    if not part.isdigit() or int(part) >= len(node):
        raise ConfigError((path, f"{part!r} is not an index of this list (0 to {len(node) - 1})"))
    return int(part)


def _child(node, part, path, create):
    if isinstance(node, list):
        return node[_list_index(node, part, path)]
    if not isinstance(node, dict):
        parent = path.rpartition(".")[0]
        raise ConfigError((path, f"{parent} is {node!r}, not a mapping: there is no key {part!r} to set inside it"))
    if part not in node or node[part] is None:
        node[part] = {}
    return node[part]


class _Checker:
    """Collects the problems of a configuration, every one of them before any is reported."""

    def __init__(self):
        self.problems: list[tuple[str, str]] = []

    def fail(self, path, message):
        self.problems.append((path, message))


@dataclass
class DomainSection:
    """``domain``: the box and its cells (read by :func:`schemelab.options.parse_options`)."""

    lower: list[float] = required("the box's lower corner: 1, 2 or 3 numbers, the dimension",
                                  missing="missing (a list of d numbers)")
    upper: list[float] = required("the box's upper corner", missing="missing (a list of d numbers)")
    h: float = required("the cell size in every direction", positive, missing="missing (a number)")


@dataclass
class TimeSection:
    """``time``: the step, the final time and the outputs."""

    tau: float = required("the time step τ", positive, missing="missing (a number)")
    t_end: float = required("the final time, rounded up to a whole number of steps", positive,
                            missing="missing (a number)")
    output_every: float | None = option(None, "the interval between field outputs (default: t_end/10)",
                                        lambda v: None if v is None else positive(v))


def _density_range(value) -> str | None:
    if value < MIN_PATCH_DENSITY:
        return f"must be at least {MIN_PATCH_DENSITY}"
    return None if value <= 1.0 else "must be at most 1.0 (the maximal density)"


@dataclass
class BoxPatch(BoxKeys):
    """An initial patch on a box."""

    density: float = required("the patch's density", _density_range, missing="missing (a number)")
    velocity: list[float] = option([], "its velocity (default 0)")


@dataclass
class DiscPatch(DiscKeys):
    """An initial patch on a disc (2D)."""

    density: float = required("the patch's density", _density_range, missing="missing (a number)")
    velocity: list[float] = option([], "its velocity (default 0)")


def _section(raw, key: str, schema, check: _Checker):
    section = raw.get(key)
    parsed, problems = parse_options(schema, {} if section is None else section, key, noun="key")
    check.problems.extend(problems)
    return parsed


def _parse_domain(raw, check: _Checker) -> Grid | None:
    section = _section(raw, "domain", DomainSection, check)
    if section is None:
        return None
    lower, upper, h = np.array(section.lower), np.array(section.upper), section.h
    dim = len(lower)
    if not 1 <= dim <= 3:
        return check.fail("domain.lower", f"got {dim} components; 1, 2 or 3 are supported")
    if len(upper) != dim:
        return check.fail("domain.upper", f"got {len(upper)} components; the domain is {dim}D")
    if np.any(upper <= lower):
        return check.fail("domain.upper", f"got {upper.tolist()}; must exceed lower {lower.tolist()}")
    with np.errstate(over="ignore"):
        counts = (upper - lower) / h
    cells = np.ceil(counts - 1e-9)
    total = float(np.prod(cells))
    if not np.all(np.isfinite(cells)) or total > MAX_CELLS:
        shape = " x ".join(f"{c:.3g}" for c in cells)
        return check.fail("domain.h", f"got {h}; the grid would have {shape} = {total:.3g} cells, more than the "
                                      f"limit {MAX_CELLS:.3g} (SCHEMELAB_MAX_CELLS raises it)")
    if np.any(cells != np.rint(counts)) or np.any(np.abs(counts - cells) > 1e-9 * cells):
        # A whole number of cells, the box enlarged symmetrically (the paper's Ω = [-40, 40]², h = 0.3).
        centre = 0.5 * (lower + upper)
        lower, upper = centre - cells * h / 2, centre + cells * h / 2
        warnings.warn(f"domain: (upper - lower)/h = {counts.tolist()} is not a whole number of cells; "
                      f"the grid covers {lower.tolist()} to {upper.tolist()}", stacklevel=3)
    else:
        upper = lower + cells * h
    return Grid(lower, upper, h)


def _parse_time(raw, check: _Checker):
    section = _section(raw, "time", TimeSection, check)
    if section is None:
        return None
    tau, t_end = section.tau, section.t_end
    with np.errstate(over="ignore"):
        ratio = np.float64(t_end) / np.float64(tau)
    if not np.isfinite(ratio) or ratio > MAX_STEPS:
        check.fail("time.tau", f"got {tau:g}; t_end / tau = {ratio:.3g} steps, more than the limit {MAX_STEPS:.3g} "
                               "(SCHEMELAB_MAX_STEPS raises it)")
        return None
    n_steps = max(1, math.ceil(ratio - 1e-9))
    if abs(n_steps * tau - t_end) > 1e-9 * t_end:
        warnings.warn(f"time.t_end = {t_end} is not a multiple of tau = {tau}; running {n_steps} steps "
                      f"to t = {n_steps * tau:g}", stacklevel=3)
    output_every = section.output_every if section.output_every is not None else max(1, round(n_steps / 10)) * tau
    with np.errstate(over="ignore"):
        per_output = np.float64(output_every) / np.float64(tau)
    if not per_output < 2**53:
        check.fail("time.output_every", f"got {output_every:g}; output_every / tau = {per_output:.3g} steps; "
                                        f"at most t_end = {n_steps * tau:g} is useful")
        return None
    stride = max(1, round(float(per_output)))
    if abs(stride * tau - output_every) > 1e-9 * output_every:
        warnings.warn(f"time.output_every = {output_every} is not a multiple of tau = {tau}; "
                      f"writing every {stride} steps ({stride * tau:g})", stacklevel=3)
    return tau, n_steps * tau, n_steps, stride, {"tau": tau, "t_end": n_steps * tau, "output_every": stride * tau}


def check_reach(problems: list, path: str, velocity, tau: float, grid: Grid) -> None:
    """Refuse a velocity that carries mass across the whole domain in one step, τ|v| > diam(Ω): the
    steps' neighbour searches reach |v|τ/h cells, which would then exceed the grid (and overflow for
    huge |v|)."""
    speed = float(np.hypot.reduce(np.asarray(velocity, dtype=float)))  # no overflow for |v| near 1e300
    diameter = float(np.linalg.norm(grid.upper - grid.lower))
    if not np.isfinite(speed) or tau * speed > diameter:
        problems.append((path, f"|v| = {speed:.3g} moves mass tau|v| = {tau * speed:.3g} in one step, more than the "
                               f"domain's diameter {diameter:.3g}; lower the velocity or time.tau"))


def raw_tau(raw: dict) -> float | None:
    """τ as the configuration gives it, when it is a positive finite number (for a model's own checks
    that need it before the time section is validated), else None."""
    tau = raw.get("time", {}).get("tau") if isinstance(raw.get("time"), dict) else None
    ok = isinstance(tau, (int, float)) and not isinstance(tau, bool) and math.isfinite(tau) and tau > 0
    return float(tau) if ok else None


def _stand_in_grid(raw) -> Grid | None:
    """A unit grid of the configuration's dimension, to check the other sections of a configuration
    whose domain is invalid (every problem is reported at once); None when the dimension is unknown."""
    section = raw.get("domain") if isinstance(raw.get("domain"), dict) else {}
    for key in ("lower", "upper"):
        value = section.get(key)
        if isinstance(value, list) and 1 <= len(value) <= 3:
            return Grid(np.zeros(len(value)), np.ones(len(value)), 0.5)
    return None


def _parse_initial(raw, grid: Grid, check: _Checker, on_grid: bool = True):
    """The initial patches, averaged on ``grid``; with ``on_grid`` False (a stand-in grid, the domain
    being invalid) only their keys and values are checked."""
    patches = raw.get("initial")
    if not isinstance(patches, list) or not patches:
        check.fail("initial", f"expected a non-empty list of patches, got {patches!r}")
        return None
    density = np.zeros(grid.size)
    momentum = np.zeros((grid.size, grid.dim))
    resolved = []
    for n, given_patch in enumerate(patches):
        path = f"initial[{n}]"
        patch, found = parse_item(BoxPatch | DiscPatch, given_patch, path)  # each patch's problems at once
        check.problems.extend(found)
        if patch is None:
            check.problems.extend(dimension_problems(given_patch.get("shape") if isinstance(given_patch, dict)
                                                     else None, path, grid.dim))
            continue
        shape, found = parse_shape(given(patch), path, grid.dim, PATCH_SHAPES)
        check.problems.extend(found)
        rho = patch.density
        velocity = (vector({"velocity": patch.velocity}, "velocity", path, grid.dim, check.problems)
                    if patch.velocity else np.zeros(grid.dim))
        if shape is None:
            continue
        bounds = shape.bounds()
        outside = on_grid and (np.any(bounds[0] < grid.lower - 1e-12) or np.any(bounds[1] > grid.upper + 1e-12))
        covered = None if outside or not on_grid else shape.cells(grid)
        geometry_values = shape.resolved()
        if outside:
            check.fail(path, f"patch spans {bounds[0].tolist()} to {bounds[1].tolist()}, outside the domain "
                       f"{grid.lower.tolist()} to {grid.upper.tolist()}")
            continue
        if rho is None or velocity is None or not on_grid:
            continue
        cells, fraction = covered  # the patch's own cells: distinct indices, so += on them is exact
        if not fraction.any():
            check.fail(path, f"patch has zero mass on this grid (it covers no part of any cell of size "
                             f"{grid.h:g}); enlarge it or refine domain.h")
            continue
        density[cells] += rho * fraction
        momentum[cells] += (rho * fraction)[:, None] * velocity[None, :]
        resolved.append({"shape": shape.name, **geometry_values, "density": rho, "velocity": velocity.tolist()})
    if check.problems or not on_grid:
        return None
    if density.max() > 1 + DENSITY_TOL:
        worst = int(np.argmax(density))
        check.fail("initial", f"patches sum to density {density[worst]:.6g} > 1 at x = "
                   f"{grid.flat_centres[worst].tolist()}; the maximal density is 1")
        return None
    return np.minimum(density, 1.0), momentum, resolved


def _parse_restitution(raw, model_cls, check: _Checker) -> float | None:
    """The top-level ``restitution: e`` in [0, 1] (default 0), the one key every model reads. A key
    ``restitution`` inside a section (where it lived before) is refused, naming the new key, and removed
    so that the section's own parser does not report it a second time."""
    def moved(node, path):
        if not isinstance(node, dict):
            return
        if "restitution" in node:
            node.pop("restitution")
            check.fail(f"{path}.restitution", "moved to the top-level key restitution (one coefficient e in [0, 1] "
                                              "for every model): write restitution: e at the top of the file")
        for key, value in node.items():
            moved(value, f"{path}.{key}")

    for key, section in raw.items():
        moved(section, key)
    e = raw.get("restitution", 0.0)
    if isinstance(e, bool) or not isinstance(e, (int, float)) or not 0.0 <= e <= 1.0:
        return check.fail("restitution", f"got {e!r}; expected a number e in [0, 1] (0: inelastic, 1: elastic)")
    if e > 0 and model_cls is not None and not model_cls.supports_restitution:
        return check.fail("restitution", f"got {e!r}; model {model_cls.name} has no restitution law (models with "
                                         "one: those that say supports_restitution)")
    return float(e)


def load_config(source, overrides=(), registry: Registry | None = None) -> RunConfig:
    """Read, override and validate a run configuration; raises ConfigError listing every problem."""
    registry = registry or get_registry()
    raw = apply_overrides(read_source(source), overrides)
    # an empty section is an absent one (so a study can remove one); an empty model name is an error
    raw = {key: value for key, value in raw.items() if value is not None or key == "model"}
    check = _Checker()
    model_name = raw.get("model", registry.default(MODEL_KIND))
    try:
        model_cls = registry.get(MODEL_KIND, model_name, "model")
    except PluginNotFound as exc:
        model_cls = None
        check.problems.extend(exc.problems)
    accepted = COMMON_SECTIONS + (model_cls.sections if model_cls else ())
    for key in raw:
        if key not in accepted and model_cls is not None:
            check.fail(key, f"unknown section{did_you_mean(key, accepted)}; accepted: {', '.join(accepted)}")
    restitution = _parse_restitution(raw, model_cls, check)
    grid = _parse_domain(raw, check)
    timing = _parse_time(raw, check)
    checked_on = grid if grid is not None else _stand_in_grid(raw)
    initial = None
    own_initial = model_cls is not None and not model_cls.uses_initial
    if own_initial:
        if "initial" in raw:
            check.fail("initial", f"model {model_name} makes its own initial state (see its section "
                                  f"{', '.join(model_cls.sections)}); remove initial")
        elif checked_on is not None:
            initial = (np.zeros(checked_on.size), np.zeros((checked_on.size, checked_on.dim)), None)
    elif checked_on is not None:
        initial = _parse_initial(raw, checked_on, check, on_grid=grid is not None)
    settings, model_sections = None, {}
    if model_cls is not None and checked_on is not None:
        settings, model_sections, problems = model_cls.parse(raw, checked_on, registry)
        check.problems.extend(problems)
    if timing is not None and initial is not None and initial[2] is not None:
        for n, patch in enumerate(initial[2]):
            check_reach(check.problems, f"initial[{n}].velocity", patch["velocity"], timing[0], grid)
    if check.problems:
        raise ConfigError(check.problems)
    tau, t_end, n_steps, stride, time_section = timing
    density, momentum, patches = initial
    resolved = {
        "model": model_name,
        "domain": {"lower": grid.lower.tolist(), "upper": grid.upper.tolist(), "h": grid.h},
        "time": time_section,
        **({} if own_initial else {"initial": patches}),
        "restitution": restitution,
        **model_sections,
    }
    return RunConfig(resolved, grid, tau, t_end, n_steps, stride, density, momentum, model_cls, settings, restitution)
