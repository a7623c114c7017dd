"""The four steps of scheme (11) in 1D on the mass coordinate: no grid, no numerical diffusion, O(N).

The density is its quantile function, sampled on N mass elements k (mass μ_k, centre X_k, sorted,
mass coordinate of the centre M_k = Σ_{j<k} μ_j + μ_k/2), each with one velocity v_k:

1. Step 1, the projection on M^c (12): the weighted isotonic regression of w = v + (1 - c)X/τ
   with weights μ (scheme-notes §3; for point masses this is the all-pairs constraint);
2. Step 2, exact transport: X̃ = X + τṽ;
3. Step 3, the W2 projection on {ρ ≤ 1} in the domain: Y = M + g, g the weighted isotonic
   regression of X̃ - M clipped to [lower, upper - mass], i.e. element centres at least
   (μ_k + μ_{k+1})/2 apart (one unit of length per unit of mass) and inside the walls;
4. Step 4: v = (Y - X)/τ, each element's whole displacement over the step.

Restitution (the top-level ``restitution`` = e > 0): a collision is a cluster of consecutive elements
that Step 1 or Step 3 pooled together in this step, whose velocities at the start of the step
differ (or that Step 3 pressed against a wall), and whose velocities the step changed (by more
than KICK_TOL of the largest speed: bodies left touching by an impact and separating are pooled
by Step 3's round-off ties, and must not collide again). Its elements leave the step with Newton's law for
rigid bodies, v⁺ = V - e(v - V), V = Σμv/Σμ the cluster's velocity (V = 0 against a wall): the
impulse of the perfectly inelastic collision, V - v, multiplied by 1 + e. It is applied once: on
the next step the cluster's parts separate (e > 0), so no step pools them again. Momentum is
conserved exactly (ΣμV - eΣμ(v - V) = Σμv), and for e = 1 the kinetic energy too
(Σμ(2V - v)² = Σμv²), to round-off; positions are the step's inelastic ones (in contact at its
end), an O(τ|v|) shift. Several bodies meeting in one step share one V (a simultaneous impact):
a sequence of binary collisions is resolved only when the time step separates them (the elastic
instability of the paper's conclusion). With e = 0 nothing changes: Step 4's v = (Y - X)/τ, which
in the step containing a contact is the mean velocity over the step (free flight then sticking),
and the next step's pooling gives V.

Both regressions keep the weighted mean of each pool, so the momentum Σμv and the centre of mass
are conserved to round-off at every step (walls apart). Fields on the ``domain`` grid are cell
averages of the elements seen as segments of length ℓ_k ≥ μ_k centred at X_k (their own density
μ_k/ℓ_k ≤ 1): ℓ_k starts as the patch length over its element count and shrinks when Step 3
packs the element closer to its neighbours, so segments never overlap. The elements themselves
are in checkpoint.npz (``model_*`` arrays).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.grid import State
from schemelab.model import Model
from schemelab.options import in_open_interval, option, positive


SPREAD_TOL = 1e-10  # relative velocity spread below which a pooled cluster is one body, not a collision
# relative velocity change below which a step did not make a collision: Step 3's round-off ties move
# touching (separating) bodies by about n ulp(x), a velocity change of n ulp(x)/τ (5e-10 measured)
KICK_TOL = 1e-6


@dataclass
class LagrangianOptions:
    elements: int = option(10_000, "number of mass elements, shared among the patches in proportion to mass",
                           positive)
    c: float = option(0.1, "minimal relative distance kept between elements in Step 1, in (0, 1)",
                      in_open_interval(0, 1))


@dataclass
class Elements:
    mass: np.ndarray
    x: np.ndarray
    v: np.ndarray
    length: np.ndarray


def initial_elements(patches: list[dict], count: int) -> Elements:
    """Elements of equal mass within each patch (their number in proportion to the patch's mass)."""
    lo = np.array([p["lower"][0] for p in patches])
    hi = np.array([p["upper"][0] for p in patches])
    rho = np.array([p["density"] for p in patches])
    patch_mass = rho * (hi - lo)
    n = np.maximum(1, np.round(count * patch_mass / patch_mass.sum()).astype(int))
    owner = np.repeat(np.arange(len(patches)), n)
    j = np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)
    length = (hi - lo)[owner] / n[owner]
    x = lo[owner] + (j + 0.5) * length
    order = np.argsort(x, kind="stable")
    v = np.array([p["velocity"][0] for p in patches])[owner]
    return Elements((patch_mass / n)[owner][order], x[order], v[order], length[order])


class Lagrangian1D(Model):
    name = "lagrangian-1d"
    summary = "scheme (11) in 1D on mass elements: isotonic Steps 1 and 3, exact transport, O(N) per step"
    sections = ("lagrangian",)
    supports_restitution = True  # colliding clusters leave with V - e(v - V) (Newton's law)

    @classmethod
    def example(cls):
        """Two saturated blocks colliding head-on on 400 elements."""
        return {"model": cls.name, "lagrangian": {"elements": 400}, "domain": {"lower": [-1.0], "upper": [1.0], "h": 0.02},
                "time": {"tau": 0.01, "t_end": 0.4, "output_every": 0.05},
                "initial": [{"shape": "box", "lower": [-0.6], "upper": [-0.2], "density": 1.0, "velocity": [1.0]},
                            {"shape": "box", "lower": [0.1], "upper": [0.4], "density": 1.0, "velocity": [-1.0]}]}

    @classmethod
    def parse(cls, raw, grid, registry):
        options, problems = cls.options_section(raw, "lagrangian", LagrangianOptions)
        if grid.dim != 1:
            problems.append(("model", f"lagrangian-1d needs a 1D domain (this one is {grid.dim}D); use model: grid"))
        patches = raw.get("initial") if isinstance(raw.get("initial"), list) else []
        boxes = [p for p in patches if isinstance(p, dict) and p.get("shape") == "box"
                 and isinstance(p.get("lower"), list) and isinstance(p.get("upper"), list)]
        if grid.dim == 1 and len(boxes) == len(patches) > 1:
            spans = sorted((float(p["lower"][0]), float(p["upper"][0]), n) for n, p in enumerate(boxes))
            for (_, hi, a), (lo, _, b) in zip(spans, spans[1:]):
                if lo < hi:
                    problems.append((f"initial[{b}]", f"overlaps initial[{a}]; lagrangian-1d needs disjoint "
                                                      f"patches (merge them into one of the summed density)"))
        if problems:
            return None, {}, problems
        return options, {"lagrangian": dict(vars(options))}, []

    def __init__(self, grid, tau, settings: LagrangianOptions, registry):
        super().__init__(grid, tau, settings, registry)
        self.elements: Elements | None = None

    def start(self, resolved: dict) -> None:
        self.elements = initial_elements(resolved["initial"], self.settings.elements)

    def internal_state(self) -> dict[str, np.ndarray]:
        e = self.elements
        return {"mass": e.mass, "x": e.x, "v": e.v, "length": e.length}

    def restore(self, arrays: dict[str, np.ndarray]) -> None:
        self.elements = Elements(arrays["mass"], arrays["x"], arrays["v"], arrays["length"])

    def diagnostic_columns(self):
        return ["lagrangian_elements", "lagrangian_pooled_velocity", "lagrangian_pooled_position",
                "lagrangian_com", "lagrangian_collided"]

    def step(self, state, ctx):
        from scipy.optimize import isotonic_regression  # scipy.optimize takes 0.4 s to import

        e, tau, c = self.elements, self.tau, self.settings.c
        lower, upper = float(self.grid.lower[0]), float(self.grid.upper[0])
        w = e.v + (1 - c) * e.x / tau
        w_iso = isotonic_regression(w, weights=e.mass).x
        v_tilde = np.where(w_iso != w, w_iso - (1 - c) * e.x / tau, e.v)
        x_tilde = e.x + tau * v_tilde
        total = e.mass.sum()
        m = np.cumsum(e.mass) - e.mass / 2
        g = np.clip(isotonic_regression(x_tilde - m, weights=e.mass).x, lower, upper - total)
        moved = g != x_tilde - m
        y = np.where(moved, m + g, x_tilde)
        spacing = np.diff(y) / ((e.mass[1:] + e.mass[:-1]) / 2)
        room = np.minimum(np.append(spacing, np.inf), np.insert(spacing, 0, np.inf))
        length = np.maximum(e.mass, np.minimum(e.length, e.mass * room))
        velocity, collided = (y - e.x) / tau, 0
        if self.restitution > 0:
            at_wall = moved & ((g <= lower) | (g >= upper - total))
            velocity, collided = self._restitution(e, velocity, w_iso != w, w_iso, moved, g, at_wall)
        self.elements = Elements(e.mass, y, velocity, length)
        info = {"lagrangian_elements": e.mass.size, "lagrangian_pooled_velocity": int((w_iso != w).sum()),
                "lagrangian_pooled_position": int(moved.sum()), "lagrangian_com": float(e.mass @ y / total),
                "lagrangian_collided": collided}
        return self.state(ctx.t + tau), info

    def _restitution(self, e: Elements, velocity, pooled, w_iso, moved, g, at_wall):
        """v⁺ = V - e(v - V) on every colliding cluster (see the module docstring); returns the new
        velocities and the number of elements that collided."""
        linked = ((pooled[1:] & pooled[:-1] & (w_iso[1:] == w_iso[:-1]))
                  | (moved[1:] & moved[:-1] & (g[1:] == g[:-1])))
        cluster = np.concatenate([[0], np.cumsum(~linked)])
        starts = np.flatnonzero(np.concatenate([[True], ~linked]))
        mass = np.bincount(cluster, weights=e.mass)
        V = np.bincount(cluster, weights=e.mass * e.v) / mass
        wall = np.bincount(cluster, weights=at_wall) > 0
        V[wall] = 0.0
        # a cluster collides when its velocities differ beyond round-off (PAVA also pools elements of one
        # block moving together, whose x - m differ by round-off only) or when it moves into a wall
        noise = SPREAD_TOL * max(float(np.abs(e.v).max(initial=0.0)), np.finfo(float).tiny)
        spread = np.maximum.reduceat(e.v, starts) - np.minimum.reduceat(e.v, starts) > noise
        into_wall = wall & (np.maximum.reduceat(np.abs(e.v), starts) > noise)
        # and the step changed their velocities: bodies left touching by the previous impact and
        # separating are pooled by round-off ties of Step 3 (x̃ - m equal), not colliding
        kick = KICK_TOL * max(float(np.abs(e.v).max(initial=0.0)), np.finfo(float).tiny)
        kicked = np.maximum.reduceat(np.abs(velocity - e.v), starts) > kick
        hit = ((spread | into_wall) & kicked)[cluster] & (pooled | moved)
        restitution = self.restitution
        V_k = V[cluster]
        return np.where(hit, V_k - restitution * (e.v - V_k), velocity), int(hit.sum())

    def state(self, t: float) -> State:
        """Cell averages of density and momentum on the grid."""
        grid, e = self.grid, self.elements
        edges = grid.lower[0] + grid.h * np.arange(grid.size + 1)
        start = e.x - e.length / 2
        j = np.searchsorted(start, edges, side="right") - 1
        inside = j >= 0
        jj = np.maximum(j, 0)
        fraction = np.where(inside, np.clip((edges - start[jj]) / e.length[jj], 0.0, 1.0), 0.0)

        def cell_averages(weight):
            before = np.concatenate([[0.0], np.cumsum(weight)])
            cumulative = np.where(inside, before[jj] + weight[jj] * fraction, 0.0)
            return np.diff(cumulative) / grid.h

        density = cell_averages(e.mass)
        momentum = cell_averages(e.mass * e.v)[:, None]
        return State(t, density, momentum)


@hookimpl
def schemelab_register_models(register):
    register(Lagrangian1D)
