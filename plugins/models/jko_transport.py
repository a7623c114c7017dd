"""The Remark 4 experiment as a model: the JKO scheme for transport at a constant velocity U.

    ρⁿ⁺¹ = argmin_ρ  ∫ -U·x dρ + C(ρⁿ → ρ) / (2τ)      [+ ρ ≤ 1 with ``congestion: true``]

over plans ζ from ρⁿ moving mass to neighbouring cells only (stay mass eliminated), with the
discrete transport cost C either ``straight`` (Σ ζ_ij |x_i - x_j|², an LP) or ``modified``
(Σ (ζ_ij²/ρ_i)|x_i - x_j|², the cost (13)). With ``modified`` the optimal flux to the downwind
neighbour in 1D is τUρ_i/h: the upwind scheme. With ``straight`` moving mass gains hU per unit
and costs h²/(2τ), so the density does not move at all when τ|U| < h/2 (locking). The
neighbourhood is edges only (4) or edges and vertices (8, the paper's); in 1D both are the two
adjacent cells. ``initial`` gives the density (the patches' velocity is ignored); the momentum
written is ρ times the velocity of the mass actually moved, Σ_j ζ_ij (x_j - x_i)/τ.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.sparse as sp

from schemelab import backends, hookimpl, vectors
from schemelab.config import check_reach, raw_tau
from schemelab.errors import SolverError
from schemelab.grid import State
from schemelab.model import Model
from schemelab_plugins.congestion.neighbour_problem import CAPACITY_TOL, assemble
from schemelab.options import option


@dataclass
class JKOOptions:
    velocity: list[float] = option([1.0], "the constant velocity U, one component per dimension")
    cost: Literal["straight", "modified"] = option("modified", "straight: Σζ|Δx|² (LP); modified: Σ(ζ²/ρ)|Δx|²")
    neighbourhood: Literal[4, 8] = option(8, "4: cells sharing an edge; 8: also a vertex (in 1D both: 2 cells)")
    congestion: bool = option(False, "add the constraint ρ ≤ 1 (crowd motion model (7))")
    backend: str | list[str] = backends.chain_option(["piqp", "clarabel", "osqp"], "QP back-end or fallback chain")


class JKOTransport(Model):
    name = "jko-transport"
    summary = "JKO scheme for transport at constant velocity with the costs of Remark 4 (locking vs upwind)"
    sections = ("jko",)

    @classmethod
    def example(cls):
        """A box transported at constant velocity with the modified cost (the upwind scheme, Remark 4)."""
        return {"model": cls.name, "domain": {"lower": [0.0], "upper": [2.0], "h": 0.04},
                "time": {"tau": 0.01, "t_end": 0.2, "output_every": 0.05},
                "initial": [{"shape": "box", "lower": [0.1], "upper": [0.5], "density": 0.8}],
                "jko": {"velocity": [1.0], "cost": "modified"}}

    @classmethod
    def parse(cls, raw, grid, registry):
        options, problems = cls.options_section(raw, "jko", JKOOptions)
        if options is not None and len(options.velocity) != grid.dim:
            problems.append(("jko.velocity", f"got {len(options.velocity)} components; the domain is {grid.dim}D"))
        tau = raw_tau(raw)
        if options is not None and not problems and tau is not None:
            check_reach(problems, "jko.velocity", options.velocity, tau, grid)
        if problems:
            return None, {}, problems
        options.velocity = [float(v) for v in options.velocity]
        return options, {"jko": dict(vars(options))}, []

    def __init__(self, grid, tau, settings: JKOOptions, registry):
        super().__init__(grid, tau, settings, registry)
        self.offsets = grid.neighbour_offsets(faces_only=settings.neighbourhood == 4 or grid.dim == 1)
        self.velocity = np.array(settings.velocity)

    def diagnostic_columns(self):
        return ["jko_moved_mass", "jko_backend", "jko_stay_violation"]

    def versions(self):
        return backends.backend_versions(["qpsolvers", *self.settings.backend])

    def step(self, state: State, ctx):
        grid, tau = self.grid, self.tau
        density = state.density
        problem = assemble(grid, density, np.flatnonzero(density > 0), self.offsets, self.settings.congestion)
        sources, src, tgt, off = problem.sources, problem.edge_source, problem.edge_target, problem.edge_offset
        displacement = off * grid.h
        m = src.size
        # in units of h²: gain -τ U·Δx ζ (×2, the JKO weight 1/(2τ) moved to the cost) plus the cost
        gain = -2 * tau * displacement @ self.velocity / grid.h**2
        offset2 = np.sum(off**2, axis=1).astype(float)
        G, h = problem.G, problem.h
        if self.settings.cost == "straight":
            solution = backends.solve_lp(gain + offset2, G, h, lb=np.zeros(m), backends="scipy-highs",
                                         what="JKO transport LP", ctx=ctx)
            flux = solution.x
        else:  # in y = ζ / sqrt(ρ_i), so that nearly empty cells put no 1/ρ into the Hessian
            scale = np.sqrt(density[src])
            solution = backends.solve_qp(sp.diags(2 * offset2), gain * scale, G @ sp.diags(scale), h,
                                         lb=np.zeros(m), backends=self.settings.backend, what="JKO transport QP",
                                         ctx=ctx)
            flux = scale * solution.x
        flux = np.where(flux > 1e-13, flux, 0.0)
        out = np.bincount(src, weights=flux, minlength=grid.size)
        # the back-end's outflow may exceed a cell's mass by its tolerance: scaled so that stay mass ≥ 0
        stay_violation = float(np.max(out[sources] - density[sources], initial=0.0))  # in density units
        flux *= np.minimum(1.0, density[src] / np.maximum(out[src], 1e-300))
        out = np.bincount(src, weights=flux, minlength=grid.size)
        new_density = density - out + np.bincount(tgt, weights=flux, minlength=grid.size)
        if new_density.min() < -CAPACITY_TOL:
            raise SolverError(f"JKO step {ctx.step}: density {new_density.min():.3g} < 0 after the solve")
        if self.settings.congestion and new_density.max() > 1 + CAPACITY_TOL:
            raise SolverError(f"JKO step {ctx.step}: density {new_density.max():.12g} > 1 after the solve")
        momentum = vectors.grouped_sums(tgt, displacement, grid.size, weights=flux / tau)
        info = {"jko_moved_mass": float(flux.sum() * grid.cell_volume), "jko_backend": solution.backend,
                "jko_stay_violation": stay_violation}
        return State(ctx.t + tau, np.maximum(new_density, 0.0), momentum), info  # round-off below 0 only


@hookimpl
def schemelab_register_models(register):
    register(JKOTransport)
