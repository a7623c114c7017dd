"""The four step interfaces of the time-splitting scheme (11) and the values they exchange.

A variant subclasses one of :class:`VelocityProjection`, :class:`Transport`,
:class:`CongestionProjection` or :class:`Reconstruction`, sets ``name`` and
``summary``, declares its options as a nested dataclass ``Options`` (see
:mod:`schemelab.options`) and implements one method. It knows nothing of the time
loop, the files or the other variants. All fields are flat per cell (see
:mod:`schemelab.grid`).

Each method returns its result with an ``info`` mapping of diagnostics; the keys a
variant may report are declared in ``diagnostics`` and end up as
``<step>_<key>`` columns of diagnostics.csv.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from .grid import Grid


@dataclass
class StepContext:
    """What a step may know about where it is called: for error messages and diagnostics."""

    step: int
    t: float
    tau: float


class StepVariant:
    """Common metadata of a variant of one of the four steps."""

    kind: ClassVar[str]
    name: ClassVar[str]
    summary: ClassVar[str] = ""
    dimensions: ClassVar[tuple[int, ...]] = (1, 2, 3)
    diagnostics: ClassVar[tuple[str, ...]] = ()
    #: False for a variant that switches its step off (``none``): its result need not satisfy the
    #: step's constraint (the cone M^c for Step 1, ρ ≤ 1 for Step 3); contract tests read it.
    enforces_constraint: ClassVar[bool] = True

    @dataclass
    class Options:
        pass

    def __init__(self, options=None, grid: Grid | None = None):
        self.options = options if options is not None else self.Options()
        self.grid = grid

    @classmethod
    def config(cls, options) -> dict:
        """The resolved configuration entry of this variant (plugin name and every option)."""
        return {"plugin": cls.name, **dataclasses.asdict(options)}


@dataclass
class VelocityResult:
    velocity: np.ndarray  # (size, d)
    info: dict = field(default_factory=dict)


class VelocityProjection(StepVariant):
    """Step 1: the L2_rho projection of the velocity on the non-crossing cone M^c_rho (12)."""

    kind = "velocity_projection"

    def project(self, density: np.ndarray, velocity: np.ndarray, ctx: StepContext) -> VelocityResult:
        raise NotImplementedError


@dataclass
class TransportResult:
    density: np.ndarray  # (size,)
    momentum: np.ndarray  # (size, d)
    info: dict = field(default_factory=dict)


class Transport(StepVariant):
    """Step 2: push rho and rho v forward by Id + tau v (Remark 3)."""

    kind = "transport"

    def transport(self, density: np.ndarray, velocity: np.ndarray, ctx: StepContext) -> TransportResult:
        raise NotImplementedError


@dataclass
class Plan:
    """A discrete transport plan zeta from the transported density to the projected one.

    Entry k moves ``mass[k]`` (in density units, so that ``sum_j zeta_ij = rho~_i``)
    from cell ``source[k]`` to cell ``target[k]``; ``displacement[k]`` is the mean
    displacement of that mass (x_j - x_i for neighbour plans, the true sub-cell
    displacement for projectors that compute one). Staying mass is an entry with
    source == target and zero displacement. ``pressure`` is the discrete impulse
    pressure pi (r = Id + grad pi, Lemma 2.3), in units of length^2, where the
    projector computes one.
    """

    source: np.ndarray
    target: np.ndarray
    mass: np.ndarray
    displacement: np.ndarray
    pressure: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    @classmethod
    def identity(cls, density: np.ndarray, dim: int, info: dict | None = None) -> Plan:
        cells = np.flatnonzero(density > 0)
        return cls(cells, cells.copy(), density[cells].copy(), np.zeros((cells.size, dim)), None, info or {})

    def first_marginal(self, size: int) -> np.ndarray:
        return np.bincount(self.source, weights=self.mass, minlength=size)

    def second_marginal(self, size: int) -> np.ndarray:
        return np.bincount(self.target, weights=self.mass, minlength=size)

    def mean_displacement(self) -> np.ndarray:
        """sum zeta_ij d_ij / sum zeta_ij: the centre-of-mass shift of the projection."""
        total = self.mass.sum()
        if total == 0:
            return np.zeros(self.displacement.shape[1])
        return self.mass @ self.displacement / total


class CongestionProjection(StepVariant):
    """Step 3: the (discrete) Wasserstein projection of rho~ on K = {rho <= 1}."""

    kind = "congestion_projection"

    def project(self, density: np.ndarray, ctx: StepContext) -> Plan:
        raise NotImplementedError


@dataclass
class ReconstructionResult:
    density: np.ndarray
    momentum: np.ndarray
    info: dict = field(default_factory=dict)


class Reconstruction(StepVariant):
    """Step 4: the new velocity from the whole displacement over the step."""

    kind = "reconstruction"

    def reconstruct(
        self, density: np.ndarray, momentum: np.ndarray, plan: Plan, ctx: StepContext
    ) -> ReconstructionResult:
        """``density``, ``momentum``: the transported rho~, E~; ``plan``: Step 3's plan."""
        raise NotImplementedError


STEP_KINDS: dict[str, type[StepVariant]] = {
    cls.kind: cls for cls in (VelocityProjection, Transport, CongestionProjection, Reconstruction)
}
