"""The shapes of the lab's inputs, defined once for the initial patches and the granular groups.

``box`` (``lower``, ``upper``), ``disc`` (``center``, ``radius``; 2D, and the ball in 3D) and ``points`` (``positions``,
one row per point). :class:`BoxKeys`, :class:`DiscKeys`, :class:`PointsKeys` declare each shape's keys
for the schema mechanism (:mod:`schemelab.options`; an input extends them with its own keys, as an
initial patch adds ``density`` and ``velocity``), and :func:`parse_shape` makes the shape itself
with the checks that need the domain's dimension. A shape knows its bounds, which points lie inside
it (at a margin: a grain's radius), and the cells it covers on a grid with their exact fractions
(:mod:`schemelab.initial`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from typing import Literal

from .errors import did_you_mean
from .grid import Grid
from .initial import ball_cells, box_cells, disc_cells
from .options import positive, required


@dataclass
class BoxKeys:
    """The keys of a box: ``lower`` and ``upper`` corners."""

    shape: Literal["box"] = required("box")
    lower: list[float] = required("the lower corner", missing="missing (a list of d numbers)")
    upper: list[float] = required("the upper corner", missing="missing (a list of d numbers)")


@dataclass
class DiscKeys:
    """The keys of a disc (2D; in 3D the ball): ``center`` and ``radius``."""

    shape: Literal["disc"] = required("disc (in 3D, the ball)")
    center: list[float] = required("the centre", missing="missing (a list of d numbers)")
    radius: float = required("the radius", positive, missing="missing (a positive number)")


@dataclass
class PointsKeys:
    """The keys of points given one by one: ``positions``, one row per point."""

    shape: Literal["points"] = required("points")
    positions: list[list[float]] = required("one row of d numbers per point", missing="missing (a list of rows)")


def vector(section: dict, key: str, path: str, dim: int, problems: list) -> np.ndarray | None:
    """``section[key]`` as a vector of ``dim`` finite numbers, or None with its problem added."""
    value = section.get(key)
    ok = isinstance(value, list) and len(value) > 0 and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)
    if not ok:
        problems.append((f"{path}.{key}", f"got {value!r}; expected a list of {dim} finite numbers"
                         if key in section else f"missing (a list of {dim} numbers)"))
        return None
    if len(value) != dim:
        problems.append((f"{path}.{key}", f"got {len(value)} components; the domain is {dim}D"))
        return None
    return np.array(value, dtype=float)


@dataclass(frozen=True)
class Box:
    """The box [lower, upper]."""

    lower: np.ndarray
    upper: np.ndarray
    name: ClassVar[str] = "box"
    keys: ClassVar[tuple[str, ...]] = tuple(f.name for f in dataclasses.fields(BoxKeys))[1:]

    @classmethod
    def parse(cls, section, path, dim, problems):
        lower, upper = (vector(section, key, path, dim, problems) for key in cls.keys)
        if lower is None or upper is None:
            return None
        if np.any(upper <= lower):
            problems.append((f"{path}.upper", f"got {upper.tolist()}; must exceed lower {lower.tolist()}"))
            return None
        return cls(lower, upper)

    def bounds(self, margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        return self.lower + margin, self.upper - margin

    def contains(self, points: np.ndarray, margin: float = 0.0) -> np.ndarray:
        lo, hi = self.bounds(margin)
        return np.all((points >= lo) & (points <= hi), axis=1)

    def measure(self) -> float:
        return float(np.prod(self.upper - self.lower))

    def cells(self, grid: Grid) -> tuple[np.ndarray, np.ndarray]:
        return box_cells(grid, self.lower, self.upper)

    def resolved(self) -> dict:
        return {"lower": self.lower.tolist(), "upper": self.upper.tolist()}


@dataclass(frozen=True)
class Disc:
    """The disc of centre ``center`` and radius ``radius`` (2D), or the ball (3D)."""

    center: np.ndarray
    radius: float
    name: ClassVar[str] = "disc"
    keys: ClassVar[tuple[str, ...]] = tuple(f.name for f in dataclasses.fields(DiscKeys))[1:]

    dimensions: ClassVar[tuple[int, ...]] = (2, 3)

    @classmethod
    def parse(cls, section, path, dim, problems):
        center = vector(section, "center", path, dim, problems)
        radius = section.get("radius")
        if isinstance(radius, bool) or not isinstance(radius, (int, float)) or not math.isfinite(radius) or radius <= 0:
            problems.append((f"{path}.radius", f"got {radius!r}; expected a positive number" if "radius" in section
                             else "missing (a positive number)"))
            return None
        return None if center is None else cls(center, float(radius))

    def bounds(self, margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        return self.center - (self.radius - margin), self.center + (self.radius - margin)

    def contains(self, points: np.ndarray, margin: float = 0.0) -> np.ndarray:
        return np.linalg.norm(points - self.center, axis=1) <= self.radius - margin

    def measure(self) -> float:
        return math.pi * self.radius**2 if self.center.size == 2 else 4 * math.pi * self.radius**3 / 3

    def cells(self, grid: Grid) -> tuple[np.ndarray, np.ndarray]:
        return (disc_cells if grid.dim == 2 else ball_cells)(grid, self.center, self.radius)

    def resolved(self) -> dict:
        return {"center": self.center.tolist(), "radius": self.radius}


@dataclass(frozen=True)
class Points:
    """Points given one by one, ``positions`` (n, d)."""

    positions: np.ndarray
    name: ClassVar[str] = "points"
    keys: ClassVar[tuple[str, ...]] = tuple(f.name for f in dataclasses.fields(PointsKeys))[1:]

    @classmethod
    def parse(cls, section, path, dim, problems):
        rows = section.get("positions")
        if not isinstance(rows, list) or not rows or not all(_row(x, dim) for x in rows):
            problems.append((f"{path}.positions", f"expected a non-empty list of [{', '.join('xyz'[:dim])}] rows"))
            return None
        return cls(np.array(rows, dtype=float))

    def bounds(self, margin: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        return self.positions.min(axis=0) - margin, self.positions.max(axis=0) + margin

    def resolved(self) -> dict:
        return {"positions": self.positions.tolist()}


def _row(value, dim: int) -> bool:
    return (isinstance(value, list) and len(value) == dim
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value))


SHAPES = {shape.name: shape for shape in (Box, Disc, Points)}


def dimension_problems(name, path: str, dim: int) -> list[tuple[str, str]]:
    """The problem of a shape named ``name`` in a ``dim``-D domain it does not exist in (a disc in 1D)."""
    shape = SHAPES.get(name) if isinstance(name, str) else None
    allowed = getattr(shape, "dimensions", (1, 2, 3))
    if shape is None or dim in allowed:
        return []
    return [(f"{path}.shape", f"a {name} needs a {' or '.join(f'{d}D' for d in allowed)} domain (this one is "
                              f"{dim}D); use box")]


def parse_shape(section: dict, path: str, dim: int, accepted: tuple[str, ...]):
    """The shape a mapping gives (its ``shape`` key, one of ``accepted``, and the shape's own keys):
    ``(shape, problems)``, the shape None when there are problems; the mapping's other keys are the
    caller's."""
    name = section.get("shape")
    if name not in accepted:
        return None, [(f"{path}.shape", f"got {name!r}{did_you_mean(name, accepted)}; accepted: {', '.join(accepted)}")]
    problems = dimension_problems(name, path, dim)
    if problems:
        return None, problems
    shape = SHAPES[name].parse(section, path, dim, problems)
    return (None if problems else shape), problems
