"""The four step interfaces of the time-splitting scheme (11) and the values they exchange.

A variant subclasses one of :class:`VelocityProjection`, :class:`Transport`,
:class:`CongestionProjection` or :class:`Reconstruction`, sets ``name`` and
``summary``, declares its options as a nested dataclass ``Options`` (see
:mod:`schemelab.options`) and implements one method. It knows nothing of the time
loop, the files or the other variants. All fields are flat per cell (see
:mod:`schemelab.grid`): a density is an array (size,), a velocity or a momentum (size, d),
in the scheme's nondimensional units (ρ_max = 1).

The two projections are templates: the base class's public method (``project``) skips what
needs no work, calls the variant's one method (``solve``) and verifies its result against the
step's invariants, with the step's tolerances (class attributes, shared by every variant), so
that a wrong answer is a :class:`~schemelab.errors.SolverError` naming the step, the time and
the back-end's status, never a silent one.

Each method returns its result with an ``info`` mapping of diagnostics; the keys a
variant may report are declared in ``diagnostics`` and end up as
``<step>_<key>`` columns of diagnostics.csv.
"""

from __future__ import annotations

import abc
import dataclasses
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from . import vectors
from .errors import SolverError
from .grid import Grid


@dataclass
class StepContext:
    """What a step may know about where it is called: for error messages and diagnostics."""

    step: int
    t: float
    tau: float
    #: receives the problems the step poses (see :class:`Observer`); None when nobody listens
    observer: Any = None
    #: the impulse pressure π of the previous step's projection (length², per cell), or None: a warm
    #: start for projectors that solve for it
    pressure: np.ndarray | None = None

    def where(self, what: str) -> str:
        """``'<what> at step n (t = ...)'``, the start of every error message of a step."""
        return f"{what} at step {self.step} (t = {self.t:g})"


class Observer:
    """Listens to the problems a run poses, e.g. to capture them for a benchmark.

    Passed explicitly: ``schemelab.run(..., observer=obs)`` puts it in every step's
    :class:`StepContext`; the grid model reports each transported density before Step 3 and the
    back-end layer (:func:`schemelab.backends.solve_qp`, ``solve_lp``) each problem it is asked to solve.
    Methods do nothing by default; override the ones you need.
    """

    def congestion_input(self, density: np.ndarray, ctx: StepContext) -> None:
        """The transported density ρ̃ handed to Step 3, (size,)."""

    def qp(self, what: str, problem: dict, ctx: StepContext | None) -> None:
        """A QP or LP about to be solved: ``problem`` has P (None for an LP), q, G, h, lb."""

    @property
    def listens_to_qp(self) -> bool:
        """Whether :meth:`qp` is overridden: a step that would assemble a QP only to report it skips it."""
        return type(self).qp is not Observer.qp


class StepVariant(abc.ABC):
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
    """Step 1: the L2_ρ projection of the velocity on the non-crossing cone M^c_ρ (12).

    Template: :meth:`project` returns the velocity unchanged where fewer than two cells are
    occupied, else calls :meth:`solve` and verifies the result (finite, and, for a variant that
    enforces the cone, total momentum Σρṽ = Σρv to :attr:`MOMENTUM_TOL` relative: the cone
    contains the rigid translations, so a projection on it conserves momentum).
    """

    kind = "velocity_projection"
    #: relative violation of a pair's constraint (12) a back-end's solution may keep
    VERIFY_TOL: ClassVar[float] = 1e-7
    #: relative change of the total momentum the projection may make (its back-end's accuracy)
    MOMENTUM_TOL: ClassVar[float] = 1e-6

    def project(self, density: np.ndarray, velocity: np.ndarray, ctx: StepContext) -> VelocityResult:
        """ṽ = P_{M^c_ρ}(v).

        Parameters
        ----------
        density : ndarray, shape (size,)
            ρ ≥ 0 per cell.
        velocity : ndarray, shape (size, d)
            v per cell (0 where ρ = 0).
        ctx : StepContext
            Step, time and τ.

        Returns
        -------
        VelocityResult
            ṽ of shape (size, d) and the variant's diagnostics.
        """
        if np.count_nonzero(density > 0) < 2:
            return VelocityResult(velocity.copy(), {})
        result = self.solve(density, velocity, ctx)
        self._verify(density, velocity, result, ctx)
        return result

    @abc.abstractmethod
    def solve(self, density: np.ndarray, velocity: np.ndarray, ctx: StepContext) -> VelocityResult:
        """The variant's projection (at least two occupied cells); see :meth:`project`."""

    def _verify(self, density, velocity, result, ctx) -> None:
        where = ctx.where(f"velocity projection ({self.name})")
        if result.velocity.shape != velocity.shape or not np.all(np.isfinite(result.velocity)):
            raise SolverError(f"{where}: the result is not a finite ({velocity.shape}) velocity "
                              f"(back-end {result.info.get('backend', '-')})")
        if not self.enforces_constraint:
            return
        before, after = density @ velocity, density @ result.velocity
        scale = float(density @ vectors.norms(velocity)) + np.finfo(float).tiny
        if np.abs(after - before).max() > self.MOMENTUM_TOL * scale:
            raise SolverError(f"{where}: the projection changed the total momentum by "
                              f"{np.abs(after - before).max() / scale:.3g} (relative) > {self.MOMENTUM_TOL:g} "
                              f"(back-end {result.info.get('backend', '-')})")


@dataclass
class TransportResult:
    density: np.ndarray  # (size,)
    momentum: np.ndarray  # (size, d)
    info: dict = field(default_factory=dict)
    carried: np.ndarray | None = None  # (size, k): (Id + τṽ)#(ρ c) of the ``carried`` fields c, if given


class Transport(StepVariant):
    """Step 2: push ρ and ρṽ forward by Id + τṽ (Remark 3)."""

    kind = "transport"

    @abc.abstractmethod
    def transport(self, density: np.ndarray, velocity: np.ndarray, ctx: StepContext,
                  carried: np.ndarray | None = None) -> TransportResult:
        """ρ̃ = (Id + τṽ)#ρ and Ẽ = (Id + τṽ)#(ρṽ).

        Parameters
        ----------
        density : ndarray, shape (size,)
        velocity : ndarray, shape (size, d)
            ṽ, Step 1's result.
        ctx : StepContext
        carried : ndarray, shape (size, k), optional
            Other per-mass fields c moved with the mass like the velocity: the result's ``carried`` is
            (Id + τṽ)#(ρc) (the grid scheme's restitution law carries the collision impulses).

        Returns
        -------
        TransportResult
            ρ̃ (size,) and Ẽ (size, d); mass and momentum are conserved unless mass leaves the domain
            (reported in ``info``).
        """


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
    """Step 3: the (discrete) Wasserstein projection of ρ̃ on K = {ρ ≤ 1} (13).

    Template: :meth:`project` returns the identity plan when ρ̃ is admissible (no cell above
    1 + :attr:`admissible_tolerance`), else calls :meth:`solve` and verifies its plan: finite,
    non-negative masses, first marginal ρ̃ to :attr:`MARGINAL_TOL`, and, for a variant that
    enforces the constraint, second marginal ≤ 1 + :attr:`capacity_tolerance`. It fills the
    diagnostics every projector shares (``max_density`` of ρ̃, ``status``) and the error context.
    """

    kind = "congestion_projection"
    #: ρ̃ above 1 + OVER_TOL is over-congested (below, round-off of the transport's sums)
    OVER_TOL: ClassVar[float] = 1e-10
    #: ρ within SAT_TOL of 1 may carry pressure: treated as saturated
    SAT_TOL: ClassVar[float] = 1e-7
    #: verified bound on the projected density: ρ ≤ 1 + CAPACITY_TOL
    CAPACITY_TOL: ClassVar[float] = 1e-9
    #: verified |Σ_j ζ_ij - ρ̃_i|, relative to max(1, max ρ̃)
    MARGINAL_TOL: ClassVar[float] = 1e-9

    @property
    def capacity_tolerance(self) -> float:
        """The bound ρ ≤ 1 + this that the variant's plans satisfy (a regularised one may need more)."""
        return self.CAPACITY_TOL

    @property
    def admissible_tolerance(self) -> float:
        """ρ̃ ≤ 1 + this needs no projection."""
        return self.OVER_TOL

    def where(self, ctx: StepContext) -> str:
        return ctx.where(f"congestion projection ({self.name})")

    def project(self, density: np.ndarray, ctx: StepContext) -> Plan:
        """The plan ζ of P^{W2}_K(ρ̃), verified.

        Parameters
        ----------
        density : ndarray, shape (size,)
            ρ̃ ≥ 0, Step 2's result (may exceed 1).
        ctx : StepContext

        Returns
        -------
        Plan
            ζ with first marginal ρ̃ and second marginal ρ ≤ 1 (+ :attr:`capacity_tolerance`).
        """
        info = {"max_density": float(density.max(initial=0))}
        if not (density > 1 + self.admissible_tolerance).any():
            return Plan.identity(density, self.grid.dim, {**info, "status": "skipped"})
        where = self.where(ctx)
        if ctx.observer is not None:
            ctx.observer.congestion_input(density, ctx)
        plan = self.solve(density, ctx, where)
        self._verify(plan, density, where)
        plan.info = {**info, **plan.info}
        return plan

    @abc.abstractmethod
    def solve(self, density: np.ndarray, ctx: StepContext, where: str) -> Plan:
        """The variant's plan for an over-congested ρ̃; ``where`` starts its error messages."""

    def _verify(self, plan: Plan, density: np.ndarray, where: str) -> None:
        size = self.grid.size
        status = f" (status {plan.info.get('status', '-')}, back-end {plan.info.get('backend', '-')})"
        if not (np.all(np.isfinite(plan.mass)) and np.all(np.isfinite(plan.displacement))):
            raise SolverError(f"{where}: the plan has non-finite entries{status}")
        if plan.mass.size and plan.mass.min() < 0:
            raise SolverError(f"{where}: the plan moves a negative mass {plan.mass.min():.3g}{status}")
        off = np.abs(plan.first_marginal(size) - density).max(initial=0.0)
        if off > self.MARGINAL_TOL * max(1.0, float(density.max(initial=0.0))):
            raise SolverError(f"{where}: the plan's first marginal is off ρ̃ by {off:.3g}{status}")
        if self.enforces_constraint:
            worst = plan.second_marginal(size).max(initial=0.0)
            if worst > 1 + self.capacity_tolerance:
                raise SolverError(f"{where}: the plan leaves density {worst:.12g} > 1 + "
                                  f"{self.capacity_tolerance:g}{status}")


@dataclass
class ReconstructionResult:
    density: np.ndarray
    momentum: np.ndarray
    info: dict = field(default_factory=dict)


class Reconstruction(StepVariant):
    """Step 4: the new velocity from the whole displacement over the step."""

    kind = "reconstruction"

    @abc.abstractmethod
    def reconstruct(
        self, density: np.ndarray, momentum: np.ndarray, plan: Plan, ctx: StepContext
    ) -> ReconstructionResult:
        """ρ and E = ρu from the transported ρ̃, Ẽ and Step 3's plan.

        Parameters
        ----------
        density : ndarray, shape (size,)
            ρ̃.
        momentum : ndarray, shape (size, d)
            Ẽ.
        plan : Plan
            Step 3's plan (first marginal ρ̃).
        ctx : StepContext

        Returns
        -------
        ReconstructionResult
            ρ = the plan's second marginal and the new momentum (size, d).
        """


STEP_KINDS: dict[str, type[StepVariant]] = {
    cls.kind: cls for cls in (VelocityProjection, Transport, CongestionProjection, Reconstruction)
}
