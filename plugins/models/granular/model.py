"""The microscopic granular model: rigid discs (d = 2) or rods (d = 1) with Maury's contact scheme.

N grains of radius r and equal mass, centres q, velocities u (scheme-notes §4, eq. (3)); each step

    uⁿ⁺¹ = P_{K_τ(qⁿ)}(uⁿ),   K_τ(q) = { v : D_k(q) + τ G_k(q)·v ≥ m  for every candidate contact k },
    qⁿ⁺¹ = qⁿ + τ uⁿ⁺¹,

the candidates being the pairs closer than 2r + reach (scipy's cKDTree) and the grains closer than
r + reach to a wall, reach = τ times the largest relative speed (2 max|u|, enlarged and the step
redone when the projected velocities are faster: then no other pair can meet within the step).
The projection is solved through its dual on the contact impulses λ (:mod:`._contact_solver`:
projected Gauss–Seidel ``pgs``, warm-started from the previous step's impulses; after ``max_sweeps``
the accelerated projected gradient ``apgd`` of :mod:`._contact_apgd` (a jam, which Gauss–Seidel
crosses one contact per sweep); after ``max_gradient_steps`` the interior point ``ipm`` of
:mod:`._contact_ipm`; qpsolvers back-ends as the last fallbacks; the steps after a fall-back start
from the solver that took over, from the first again every ``retry_every`` steps). m = ``tolerance``·r
is the largest gap the solver aims at: a contact's target is t_k = min(m, D_k), and a solution is
accepted when no gap ends more than t_k/2 + 1e-12 r below its target (so no overlap beyond
round-off) and complementarity holds to ½m/τ (a pushing contact ends below t_k + m/2, velocities are
right to about m/τ). Restitution e (``restitution``) is Newton's impact law on the contacts the free flight would
close within the step, G_k·uⁿ⁺¹ ≥ -e G_k·uⁿ (see :mod:`._contacts`); e = 0 is Maury's scheme.

Every step is verified: the exact gaps after the move (not the linearised ones) are ≥ -1e-9 r, and
the KKT residual is within the tolerance; a failure is a StepError naming the step. The grid fields
are the coarse-grained area fraction divided by ``max_fraction`` and its momentum
(:mod:`._coarse_grain`), so the runner's mass and momentum are the grains' (each grain's mass is its
footprint area over ``max_fraction``); positions and velocities are written at every output
(fields.nc, dimension ``particle``).
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree

from schemelab import backends, hookimpl
from schemelab.config import check_reach, raw_tau
from schemelab.errors import ConfigError, SolverError, StepError
from schemelab.grid import State
from schemelab.model import Model
from schemelab.options import given, in_open_interval, option, positive, required
from schemelab.shapes import BoxKeys, DiscKeys, PointsKeys, parse_shape

from ._coarse_grain import coarse_grain, footprint
from ._contact_solver import APGD, IPM, OWN, PGS, Tolerance, kkt_residual, project
from ._contacts import find_contacts, wall_gaps
from .grain_groups import PlacementError, place_group

OVERLAP_TOL = 1e-9  # the largest overlap accepted after a step, in units of r
# what a solution may miss a target gap by beyond half the target, in units of r: half the overlap
# accepted, so that the interior-point back-ends (feasible to about 1e-10) pass on touching contacts
MISS = 0.5 * OVERLAP_TOL
REACH_ROUNDS = 4  # times a step is redone with a longer reach before it fails


def _count(n) -> str | None:
    if n < 1:
        return "expected a positive integer"
    return None if n <= MAX_GRAINS else f"more than the limit of {MAX_GRAINS:.3g} grains (SCHEMELAB_MAX_GRAINS raises it)"


def _seed(n) -> str | None:
    return None if n >= 0 else "expected a non-negative integer"


@dataclass
class BoxGroup(BoxKeys):
    """``count`` grains placed at random in a box (their shape's keys: :mod:`schemelab.shapes`)."""

    count: int = required("how many grains", _count, missing="missing (a positive integer)")
    velocity: list[float] = option([], "their common velocity (default 0)")
    seed: int = option(0, "the seed of their placement", _seed)


@dataclass
class DiscGroup(DiscKeys):
    """``count`` grains placed at random in a disc (2D)."""

    count: int = required("how many grains", _count, missing="missing (a positive integer)")
    velocity: list[float] = option([], "their common velocity (default 0)")
    seed: int = option(0, "the seed of their placement", _seed)


@dataclass
class PointsGroup(PointsKeys):
    """Grains given one by one."""

    velocities: list[list[float]] = option([], "one velocity row per grain (default 0)")


@dataclass
class GranularOptions:
    radius: float = option(0.1, "radius r of every grain (rods: half their length)", positive)
    backend: str | list[str] = backends.chain_option(
        [PGS, APGD, IPM, "piqp", "clarabel"], "the projection's solver or fallback chain: pgs (projected "
        "Gauss-Seidel on the impulses), apgd (accelerated projected gradient on the impulses), ipm (interior point "
        "on the normal equations) or qpsolvers back-ends",
        own={PGS: "projected Gauss-Seidel", APGD: "the accelerated projected gradient",
             IPM: "the interior point on the normal equations"})
    max_fraction: float = option(1.0, "area fraction that the coarse-grained density 1 stands for",
                                 in_open_interval(0.0, 1.0 + 1e-12))
    tolerance: float = option(1e-4, "the gap m kept at the end of a step, in units of r (the solver's KKT "
                                    "residual is held below m/(2 tau): gaps end within [m/2, 1.5m])",
                              in_open_interval(0.0, 0.1))
    max_sweeps: int = option(100, "Gauss-Seidel sweeps before pgs gives way to the next solver", positive)
    max_gradient_steps: int = option(4000, "accelerated gradient iterations before apgd gives way to the next solver",
                                     positive)
    retry_every: int = option(20, "steps after which a chain that fell back starts from its first solver again "
                                  "(until then each step starts from the solver that solved the previous one)",
                              positive)
    groups: list[BoxGroup | DiscGroup | PointsGroup] = option(
        [], "the grains: box, disc (count, velocity, seed) or points (positions, velocities) groups")


@dataclass
class Grains:
    """The bodies as sampled from the groups."""

    positions: np.ndarray
    velocities: np.ndarray
    group: np.ndarray  # index of the group each grain comes from


@dataclass
class GranularSettings:
    options: GranularOptions
    grains: Grains
    resolved_groups: list[dict] = field(default_factory=list)


#: Largest number of grains a granular run accepts (the environment variable raises it).
MAX_GRAINS = int(os.environ.get("SCHEMELAB_MAX_GRAINS", 1_000_000))
#: the shapes a group of grains may have (schemelab.shapes)
GROUP_SHAPES = ("box", "disc", "points")


def _vector(value, dim) -> bool:
    return (isinstance(value, list) and len(value) == dim
            and all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in value))


def _check_group(group: dict, path: str, dim: int, grid, radius: float) -> tuple[dict | None, list]:
    """What the schema (:class:`BoxGroup`, :class:`DiscGroup`, :class:`PointsGroup`) cannot check, as it
    needs the domain and the radius: the shape in this dimension (:func:`schemelab.shapes.parse_shape`),
    vectors of d components, the grains inside the walls. Returns the group with its defaults
    (velocity 0) or the problems."""
    shape, problems = parse_shape(group, path, dim, GROUP_SHAPES)
    if shape is None:
        return None, problems
    out = {"shape": shape.name, **shape.resolved()}
    if shape.name == "points":
        rows = group["velocities"] or [[0.0] * dim for _ in out["positions"]]
        if not all(_vector(x, dim) for x in rows):
            return None, [(f"{path}.velocities", f"expected a list of [{', '.join('xyz'[:dim])}] rows")]
        if len(rows) != len(out["positions"]):
            return None, [(f"{path}.velocities", f"{len(rows)} rows for {len(out['positions'])} positions")]
        if np.any(shape.positions - radius < grid.lower - 1e-12) or np.any(shape.positions + radius > grid.upper + 1e-12):
            return None, [(f"{path}.positions", "every grain must lie inside the domain (walls)")]
        return {**out, "velocities": rows}, []
    velocity = group["velocity"] or [0.0] * dim
    if not _vector(velocity, dim):
        return None, [(f"{path}.velocity", f"got {velocity!r}; expected a list of {dim} numbers")]
    out.update(count=group["count"], velocity=velocity, seed=group["seed"])
    lo, hi = shape.bounds()
    if np.any(hi - lo < 2 * radius):
        return None, [(path, f"smaller than one grain of radius {radius:g}")]
    if np.any(lo < grid.lower - 1e-12) or np.any(hi > grid.upper + 1e-12):
        return None, [(path, f"spans {lo.tolist()} to {hi.tolist()}, outside the domain "
                             f"{grid.lower.tolist()} to {grid.upper.tolist()}")]
    return out, []


class Granular(Model):
    name = "granular"
    summary = "rigid discs (2D) or rods (1D), Maury's contact scheme, restitution e, coarse-grained fields"
    supports_restitution = True  # Newton's impact law per contact
    sections = ("granular",)
    uses_initial = False
    resume_keys = ("granular.radius", "granular.groups", "granular.max_fraction")
    picture, picture_caption = "grains.png", "density and grains"

    @classmethod
    def draw(cls, grid, times, density, outputs, config, path, wanted=None, title="", **style):
        """grains.png: the coarse-grained density beside the grains (:func:`.pictures.plot_grains`);
        ``style["colour"]``: ``speed`` (default) or ``group``."""
        from .pictures import plot_grains

        colour = style.get("colour", "speed")
        if colour not in ("speed", "group"):
            raise ConfigError(("--grains-colour", f"got {colour!r}; the grains are coloured by speed or group"))
        group = outputs["group"][0] if colour == "group" else None
        return plot_grains(grid, times, density, outputs["positions"], outputs["velocities"],
                           config["granular"]["radius"], path, wanted, title=f"{title}: density and grains" if title else "",
                           group=group)

    @classmethod
    def saturated_blocks(cls, config):
        """The box groups of rods filling their box (count × 2r = its length, ``max_fraction`` 1), in 1D."""
        section = config["granular"]
        r, groups = section["radius"], section["groups"]
        if len(config["domain"]["lower"]) != 1 or section["max_fraction"] != 1.0 or any(
                g["shape"] != "box" or abs(g["count"] * 2 * r - (g["upper"][0] - g["lower"][0])) > 1e-9 * r
                for g in groups):
            return None
        return [(g["lower"][0], g["upper"][0], g["velocity"][0]) for g in groups]

    @classmethod
    def example(cls):
        """Two groups of 30 discs meeting head-on, restitution 1/2."""
        return {"model": cls.name, "restitution": 0.5, "domain": {"lower": [-3.0, -2.0], "upper": [3.0, 2.0], "h": 0.2},
                "time": {"tau": 0.01, "t_end": 1.0, "output_every": 0.1},
                "granular": {"radius": 0.1, "groups": [
                    {"shape": "box", "lower": [0.2, -1.0], "upper": [2.2, 1.0], "count": 30, "velocity": [-1.0, 0.0],
                     "seed": 3},
                    {"shape": "disc", "center": [-1.5, 0.0], "radius": 1.0, "count": 30, "velocity": [2.0, 0.0],
                     "seed": 4}]}}

    @classmethod
    def parse(cls, raw, grid, registry):
        options, problems = cls.options_section(raw, "granular", GranularOptions)
        if grid.dim > 2:
            problems.append(("model", f"granular needs a 1D or 2D domain (this one is {grid.dim}D)"))
        if problems:
            return None, {}, problems
        if not options.groups:
            return None, {}, [("granular.groups", "missing: give at least one group of grains")]
        resolved, positions, velocities, owner = [], [], [], []
        tau = raw_tau(raw)
        groups = [given(group) for group in options.groups]
        total = sum(g.get("count", 0) or len(g.get("positions", [])) for g in groups)
        if total > MAX_GRAINS:
            return None, {}, [("granular.groups", f"{total} grains in all, more than the limit of {MAX_GRAINS:.3g} "
                                                  "(SCHEMELAB_MAX_GRAINS raises it)")]
        for n, group in enumerate(groups):
            path = f"granular.groups[{n}]"
            checked, found = _check_group(group, path, grid.dim, grid, options.radius)
            problems.extend(found)
            if checked is None:
                continue
            placed = np.concatenate(positions) if positions else np.empty((0, grid.dim))
            try:
                q, u = place_group(checked, options.radius, placed, path)
            except PlacementError as exc:
                problems.append((path, str(exc).removeprefix(f"{path}: ")))
                continue
            if tau is not None and len(u):
                fastest = int(np.argmax(np.hypot.reduce(u, axis=1)))
                check_reach(problems, f"{path}.{'velocities' if checked['shape'] == 'points' else 'velocity'}",
                            u[fastest], tau, grid)
            resolved.append(checked)
            positions.append(q)
            velocities.append(u)
            owner.append(np.full(len(q), n))
        if problems:
            return None, {}, problems
        grains = Grains(np.concatenate(positions), np.concatenate(velocities), np.concatenate(owner))
        section = {**{k: v for k, v in vars(options).items() if k != "groups"}, "groups": resolved}
        return GranularSettings(options, grains, resolved), {"granular": section}, []

    def __init__(self, grid, tau, settings: GranularSettings, registry):
        super().__init__(grid, tau, settings, registry)
        self.options = settings.options
        self.chain = backends.as_chain(self.options.backend)
        self.mass = footprint(self.options.radius, grid.dim)[1] / self.options.max_fraction

    def start(self, resolved: dict) -> None:
        grains = self.settings.grains
        self.q, self.u, self.group = grains.positions.copy(), grains.velocities.copy(), grains.group.copy()
        self.warm_keys, self.warm_impulses = np.empty(0, dtype=np.int64), np.empty(0)
        self.fallback = np.array([0, 0])  # (index in the chain the steps start from, steps since it was chosen)

    def internal_state(self) -> dict:
        return {"positions": self.q, "velocities": self.u, "group": self.group,
                "warm_keys": self.warm_keys, "warm_impulses": self.warm_impulses, "fallback": self.fallback}

    def restore(self, arrays: dict) -> None:
        self.q, self.u, self.group = arrays["positions"], arrays["velocities"], arrays["group"]
        self.warm_keys, self.warm_impulses = arrays["warm_keys"], arrays["warm_impulses"]
        self.fallback = np.asarray(arrays.get("fallback", [0, 0]))

    def _first_solver(self) -> int:
        """Where in the chain this step starts: at the solver that solved the previous step, and at the
        first one again every ``retry_every`` steps. A jam that Gauss-Seidel cannot cross within
        max_sweeps lasts many steps; paying those sweeps on each of them before the fallback would
        double their cost."""
        first, since = (int(k) for k in self.fallback)
        return 0 if since >= self.options.retry_every else first

    def _solved_by(self, first: int, name: str) -> None:
        solver = self.chain.index(name)
        self.fallback = np.array([solver, self.fallback[1] + 1 if first and solver else 0])

    def initial_fields(self):
        return coarse_grain(self.grid, self.q, self.u, self.options.radius, self.options.max_fraction)

    def initial_diagnostics(self):
        return {"granular_kinetic_energy": self._kinetic_energy(),
                "granular_min_gap": self._smallest_gap(self.q)}

    def _smallest_gap(self, q: np.ndarray) -> float:
        """The smallest gap between any two grains or a grain and a wall."""
        r = self.options.radius
        walls = float(wall_gaps(q, r, self.grid.lower, self.grid.upper).min())
        if len(q) < 2:
            return walls
        distance, _ = cKDTree(q).query(q, k=2)
        return min(walls, float(distance[:, 1].min()) - 2 * r)

    def _kinetic_energy(self) -> float:
        return 0.5 * self.mass * float(np.sum(self.u**2))

    def _contacts(self, reach: float):
        return find_contacts(self.q, self.options.radius, self.grid.lower, self.grid.upper, reach)

    def timing_columns(self):
        return ["time_contacts", "time_projection", "time_fields"]

    def diagnostic_columns(self):
        return ["granular_kinetic_energy", "granular_min_gap", "granular_contacts", "granular_active",
                "granular_iterations", "granular_residual", "granular_solver"]

    def output_variables(self):
        dims = (("particle", len(self.settings.grains.positions)), ("component", self.grid.dim))
        return {"positions": dims, "velocities": dims, "group": dims[:1]}

    def outputs(self, state):
        return {"positions": self.q, "velocities": self.u, "group": self.group}

    def versions(self):
        packages = {"numba"} if {PGS, APGD} & set(self.chain) else set()  # what the lab's own solvers compute with
        packages |= {"qdldl"} if IPM in self.chain else set()
        return backends.backend_versions(sorted(packages) + [name for name in self.chain if name not in OWN])

    def _warm_start(self, keys: np.ndarray) -> np.ndarray:
        """The previous step's impulses of the same contacts (0 for new ones)."""
        lam = np.zeros(keys.size)
        if self.warm_keys.size:
            index = np.minimum(np.searchsorted(self.warm_keys, keys), self.warm_keys.size - 1)
            same = self.warm_keys[index] == keys
            lam[same] = self.warm_impulses[index[same]]
        return lam

    def step(self, state, ctx):
        opts, tau, r = self.options, self.tau, self.options.radius
        margin = opts.tolerance * r
        reach = tau * 2 * float(np.abs(self.u).max(initial=0.0)) * math.sqrt(self.grid.dim)
        started = time.perf_counter()
        solve_time = 0.0
        for _ in range(REACH_ROUNDS):
            contacts = self._contacts(reach + margin)
            c = contacts.rhs(self.u, tau, self.restitution, margin)
            tol = Tolerance((0.5 * contacts.targets(margin) + MISS * r) / tau, 0.5 * margin / tau)
            begin = time.perf_counter()
            try:
                first = self._first_solver()
                solution = project(contacts, c, self.u, self._warm_start(contacts.key), self.chain[first:], tol,
                                   opts.max_sweeps, ctx, opts.max_gradient_steps)
            except SolverError as exc:
                raise StepError(f"{ctx.where('granular projection')}: {exc}") from None
            solve_time += time.perf_counter() - begin
            fastest = float(np.linalg.norm(solution.v, axis=1).max(initial=0.0))
            if 2 * tau * fastest <= reach:
                break
            reach = 2 * tau * fastest * 1.25  # a grain outran the search: look further and redo the step
        else:
            raise StepError(f"{ctx.where('granular contacts')}: the projected velocities kept outrunning the "
                            f"contact search ({REACH_ROUNDS} rounds)")
        q = self.q + tau * solution.v
        gaps = self._gaps(contacts, q)
        residual = kkt_residual(contacts, c, self.u, solution.lam, solution.v, tol)
        worst = float(gaps.min()) if gaps.size else self._smallest_gap(q)
        if not (worst >= -OVERLAP_TOL * r and residual <= 1 and np.isfinite(solution.v).all()):  # NaN fails too
            raise StepError(f"{ctx.where('granular projection')}: verification failed (smallest gap "
                            f"{worst:.3g} = {worst / r:.3g} r, KKT residual {residual:.3g} times the tolerance; "
                            f"{solution.backend})")
        self.warm_keys, self.warm_impulses = contacts.key, solution.lam
        self._solved_by(first, solution.backend)
        self.q, self.u = q, solution.v
        fields_start = time.perf_counter()
        density, momentum = coarse_grain(self.grid, q, self.u, r, opts.max_fraction)
        info = {"time_contacts": fields_start - started - solve_time, "time_projection": solve_time,
                "time_fields": time.perf_counter() - fields_start,
                "granular_kinetic_energy": self._kinetic_energy(),
                "granular_min_gap": worst, "granular_contacts": contacts.size,
                "granular_active": int((solution.lam > 0).sum()), "granular_iterations": solution.iterations,
                "granular_residual": residual, "granular_solver": self.chain.index(solution.backend)}
        return State(ctx.t + tau, density, momentum), info

    def _gaps(self, contacts, q: np.ndarray) -> np.ndarray:
        """Exact gaps of the candidate contacts at the positions q (the constraints are linearised)."""
        r = self.options.radius
        pairs = contacts.a >= 0
        gaps = np.empty(contacts.size)
        gaps[pairs] = np.linalg.norm(q[contacts.b[pairs]] - q[contacts.a[pairs]], axis=1) - 2 * r
        walls = ~pairs
        inward = contacts.normal[walls]
        axis = np.argmax(np.abs(inward), axis=1)
        position = q[contacts.b[walls], axis]
        gaps[walls] = np.where(inward[np.arange(axis.size), axis] > 0, position - self.grid.lower[axis],
                               self.grid.upper[axis] - position) - r
        return gaps


@hookimpl
def schemelab_register_models(register):
    register(Granular)
