"""The neighbour QP (13) solved through its dual by a projected semismooth Newton method.

Private module of ``neighbour-qp`` (its ``newton`` back-end). With the stay mass eliminated, the
restricted problem of :mod:`schemelab_plugins.congestion.neighbour_problem` is

    min Σ_e (|o_e|²/ρ̃_i) ζ_e²   s.t.  Σ_{e from i} ζ_e ≤ ρ̃_i  (q_i ≥ 0),   ρ_j(ζ) ≤ 1  (p_j ≥ 0),  ζ ≥ 0

over the edges e = i → j of offset o_e (in cells). For given multipliers the flux is explicit,

    ζ_e = w_e (p_i - p_j - q_i)₊,   w_e = ρ̃_i / (2|o_e|²),

and the dual is the bound-constrained, concave, piecewise-quadratic problem max g(p, q), p, q ≥ 0,

    -g(p, q) = f(p, q) = ½ Σ_e w_e (p_i - p_j - q_i)₊² + Σ_i ρ̃_i q_i - Σ_j (ρ̃_j - 1) p_j,

whose gradient is ∂f/∂p_j = 1 - ρ_j(ζ) and ∂f/∂q_i = ρ̃_i - Σ_{e from i} ζ_e (the primal
residuals), and whose generalised Hessian Σ_{e active} w_e a_e a_eᵀ (a_e = e_{p_i} - e_{p_j} - e_{q_i})
is a weighted graph Laplacian on the saturated zone: a discrete obstacle problem for the impulse
pressure p (Lemma 2.3). Projected Newton (Bertsekas 1982): the variables at their bound with a
positive gradient are held there, a Newton step (sparse LDLᵀ, :mod:`._ldl`) is taken on the others, and an
Armijo search along the projection arc keeps the decrease (along the scaled gradient arc when the
Newton arc has none). On a piecewise-quadratic dual it ends in finitely many steps once the active
edges are found, with exact zeros on the inactive fluxes.

Centre of mass (``neighbour-qp-com``). With the equality constraints Σ_{e ∈ E_k} ζ_e o_e = 0, one
per group k of edges (a cluster of the region), free multipliers λ_k ∈ R^d join the dual:
ζ_e = w_e (p_i - p_j - q_i - λ_k·o_e)₊, a_e gains -o_e on λ_k, ∂f/∂λ_k = -Σ_{e ∈ E_k} ζ_e o_e (the
cluster's centre-of-mass shift), and λ is never held nor projected.

Weak duality bounds the dual by the cost of any feasible plan, at most d Σ ρ̃_i (|o|² ≤ d and
Σ_e ζ_e² ≤ ρ̃_i² per source): a dual value above it proves the restricted problem infeasible.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from schemelab import vectors
from schemelab.errors import SolverError
from schemelab.steps import CongestionProjection

ARMIJO = 1e-4
MIN_STEP = 1e-8  # the shortest step of a line search before it gives way to the scaled gradient arc
ROUND_OFF = 1e-13  # a predicted decrease below this relative to |f| is round-off: the full step is taken
REGULARISATION = 1e-12  # relative to the largest curvature: keeps the Newton systems definite
SAT_TOL = CongestionProjection.SAT_TOL
MAX_HOLD_ROUNDS = 4  # Newton solves per iteration while saturated cells at their bound are held
HOLD = 1e-3  # the largest gradient (density units) for which ε-activity is judged


class RestrictedInfeasible(SolverError):
    """The dual proved the restricted problem infeasible: the region must grow."""


@dataclass
class DualNewtonResult:
    fluxes: np.ndarray  # ζ_e, density units
    capacity_multipliers: np.ndarray  # p on problem.cells
    stay_multipliers: np.ndarray  # q on problem.sources
    balance_multipliers: np.ndarray  # λ, (groups, d): the centre-of-mass constraints' (empty without)
    iterations: int
    residual: float  # ‖x - P(x - ∇f)‖∞ at the end, density units
    wall_time: float


def ldl_solve(indptr: np.ndarray, indices: np.ndarray, data: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Sparse LDLᵀ (:mod:`._ldl`) of one Newton system and its solve."""
    from . import _ldl as ldl  # numba: imported by the runs that project, not by every plugin listing

    return ldl.Factor(indptr, indices, data).solve(rhs)


class ReusedFactor:
    """The default linear solver of one Newton solve: sparse LDLᵀ, its factor reused by the later systems.

    The Newton systems of one solve share their pattern and differ in the edges that switched: on
    Example 2's states at h = 0.3, 500–750 couplings of 19 000 between the first system and the
    second, 8–56 between the second and the third. A system whose couplings differ from the
    factorised one's in at most ``REUSE_SHARE`` of the entries is solved by conjugate gradients
    preconditioned with that factor (1–5 iterations there, each one triangular solve); the others,
    and any whose CG has not reached ‖r‖∞ ≤ ``REUSE_TOL`` ‖b‖∞ in ``REUSE_ITERATIONS``, are
    factorised. The Newton method certifies its result by its own residual, whatever solved the steps.
    """

    REUSE_SHARE = 0.01
    REUSE_ITERATIONS = 8
    REUSE_TOL = 1e-13

    def __init__(self):
        self.factor, self.indptr, self.data = None, None, None
        self.factorisations = 0  # of this solve, for benchmarks and tests

    def __call__(self, indptr: np.ndarray, indices: np.ndarray, data: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        from . import _dual_kernels as kernels
        from . import _ldl as ldl

        if self.factor is not None and self.indptr is indptr:
            diagonal = indptr[1:] - 1  # the diagonals move with the regularisation, not with the edges
            changed = np.count_nonzero(data != self.data) - np.count_nonzero(data[diagonal] != self.data[diagonal])
            if changed <= self.REUSE_SHARE * (data.size - diagonal.size):
                x, converged = kernels.preconditioned_cg(indptr, indices, data, rhs, self.factor.Lp, self.factor.Li,
                                                         self.factor.Lx, self.factor.D, self.REUSE_TOL,
                                                         self.REUSE_ITERATIONS)
                if converged:
                    return x
        self.factor, self.indptr, self.data = ldl.Factor(indptr, indices, data), indptr, data
        self.factorisations += 1
        return self.factor.solve(rhs)


def solve_dual_newton(problem, p_start: np.ndarray | None = None, tol: float = 1e-12,
                      max_iterations: int = 60, linear_solver=None) -> DualNewtonResult:
    """Solve the restricted neighbour QP (13) of ``problem`` (a ``NeighbourProblem``) by its dual.

    Parameters
    ----------
    problem : NeighbourProblem
        Sources, capacity cells, edges and ρ̃.
    p_start : ndarray, optional
        A guess of the capacity multipliers on ``problem.cells`` (the previous step's pressure).
    tol : float
        Stop when the projected gradient, i.e. the violation of ρ ≤ 1, of the stay bounds and of
        complementary slackness, is below ``tol`` (density units).
    max_iterations : int
    linear_solver : callable
        ``(indptr, indices, data, rhs) -> x``: solves a Newton system given by its upper triangle in
        CSC form, in the order of elimination (nested dissection); its pattern (the same arrays) is
        kept while the set of free stay multipliers is. Default: a new :class:`ReusedFactor`
        (``benchmarks/step3_solvers.py`` passes others).

    ``problem.edge_group`` (optional, -1 for none) puts edge e in the centre-of-mass constraint of
    its group.

    Returns
    -------
    DualNewtonResult

    Raises
    ------
    RestrictedInfeasible
        When the dual proves the restricted problem infeasible.
    SolverError
        When Newton does not converge.
    """
    from . import _dual_kernels as kernels

    start = time.perf_counter()
    linear_solver = ReusedFactor() if linear_solver is None else linear_solver
    density = problem.density
    cells, sources = problem.cells, problem.sources
    nc, ns = cells.size, sources.size
    d = problem.edge_offset.shape[1]
    n_groups = problem.n_groups
    n_bounded = nc + ns
    # a_e = e_{p_i} - e_{p_j} - e_{q_i} (- o_e on λ_k): the problem's one assembly of its constraints
    columns, coefficients = problem.incidence
    w = density[problem.edge_source] / (2.0 * vectors.squared_norms(problem.edge_offset))
    linear = np.concatenate([1.0 - density[cells], density[sources], np.zeros(d * n_groups)])
    bound = d * density[sources].sum()
    points = np.column_stack(np.unravel_index(np.concatenate([cells, sources]), problem.grid_shape))  # of p, q
    reach = int(np.abs(problem.edge_offset).max(initial=1))
    bounded = np.arange(linear.size) < n_bounded

    def project(x):
        y = x.copy()
        np.maximum(y[:n_bounded], 0.0, out=y[:n_bounded])
        return y

    def search(x, f, gradient, step):
        """Armijo backtracking along the projection arc x(α) = max(x + α step, 0): (x(α), f, s) or None."""
        alpha = 1.0
        while alpha >= MIN_STEP:
            trial, predicted = kernels.arc_point(x, step, alpha, n_bounded, gradient)
            if predicted <= 0:
                f_trial, s_trial = kernels.evaluate(columns, coefficients, w, linear, trial)
                if f_trial <= f + ARMIJO * predicted or -predicted <= ROUND_OFF * max(abs(f), 1e-300):
                    return trial, f_trial, s_trial
            alpha *= 0.5
        return None

    x = np.zeros(linear.size)
    if p_start is not None:
        x[:nc] = np.maximum(p_start, 0.0)
    f, s = kernels.evaluate(columns, coefficients, w, linear, x)
    system = None
    for iteration in range(max_iterations + 1):
        # the weights count exact ties half: at a cold start every flux sits at its switching point
        gradient, curvature, weight = kernels.derivatives(columns, coefficients, w, s, linear)
        residual = float(np.abs(x - project(x - gradient)).max(initial=0.0))
        if residual <= tol:
            break
        if -f > bound * (1 + 1e-9):
            raise RestrictedInfeasible(f"the dual value {-f:.6g} exceeds the cost {bound:.6g} of any feasible "
                              f"plan: the restricted problem is infeasible")
        if iteration == max_iterations:
            raise SolverError(f"no convergence in {max_iterations} iterations "
                              f"(projected gradient {residual:.3g} > {tol:g})")
        regularisation = max(float(curvature.max(initial=0.0)), 1.0) * REGULARISATION
        # Bertsekas's ε-active set, in the units of x: a variable that the scaled gradient step
        # -∇f/curvature would take to its bound is held there. A saturated cell (gradient
        # 1 - ρ_j within SAT_TOL of 0) is held only if the Newton step pushes it against its bound:
        # holding those at a cold start would let the pressure front advance by one cell per
        # iteration through a saturated block, leaving them free when the step would cross the bound
        # makes the step vanish in the projection.
        at_bound = bounded & (gradient > 0) & (x * np.maximum(curvature, regularisation) <= np.minimum(gradient, HOLD))
        held = at_bound & (gradient > SAT_TOL)
        step = -gradient / np.maximum(curvature, regularisation)  # the held variables' scaled gradient step
        for _ in range(MAX_HOLD_ROUNDS):
            if held.all():
                break
            if system is None or not system.fits(held):
                system = NewtonSystem(columns, coefficients, held, nc, n_bounded, points, reach)
            newton = ~held[system.variables]
            step[system.variables[newton]] = -system.solve(weight, curvature, held, regularisation, gradient,
                                                           linear_solver)[newton]
            blocked = at_bound & ~held & (step < 0)
            if not blocked.any():
                break
            held |= blocked
            step[blocked] = -gradient[blocked] / np.maximum(curvature[blocked], regularisation)
        found = search(x, f, gradient, step)
        if found is None:  # no decrease along the Newton arc: the scaled gradient arc always has one
            found = search(x, f, gradient, -gradient / np.maximum(curvature, regularisation))
        if found is None:
            raise SolverError(f"the line search failed at iteration {iteration} (projected gradient {residual:.3g})")
        x, f, s = found
    return DualNewtonResult(w * np.maximum(s, 0.0), x[:nc], x[nc:n_bounded], x[n_bounded:].reshape(n_groups, d),
                            iteration, residual, time.perf_counter() - start)


class NewtonSystem:
    """The Newton systems (H + μI) d = -∇f on the capacity multipliers, the free stay multipliers and
    the centre-of-mass multipliers.

    H = Σ_e weight_e a_e a_eᵀ, assembled as an upper triangle on a pattern fixed by the edges (every
    edge's block), in the order of elimination: the capacity and free stay multipliers by nested
    dissection of their cells (:mod:`._ldl`; a multiplier couples cells at most ``reach``
    apart), then the centre-of-mass multipliers, each a dense row over its cluster. Held variables keep
    their row and column with zero coupling and a unit diagonal; the factorisation leaves the zero
    couplings out (the held variables' and the inactive edges'), so the pattern is rebuilt only when
    the set of free stay multipliers changes (rarely: the stay bounds were never active on the paper's
    examples).
    """

    def __init__(self, columns: np.ndarray, coefficients: np.ndarray, held: np.ndarray, n_capacity: int,
                 n_bounded: int, points: np.ndarray, reach: int):
        from . import _dual_kernels as kernels
        from . import _ldl as ldl

        self.n_capacity = n_capacity
        self.n_bounded = n_bounded
        self.free_stay = np.flatnonzero(~held[n_capacity:n_bounded]) + n_capacity
        located = np.concatenate([np.arange(n_capacity), self.free_stay])
        located = located[ldl.nested_dissection(vectors.rows(points, located), reach)]
        self.variables = np.concatenate([located, np.arange(n_bounded, held.size)])
        n = self.variables.size
        index = np.full(held.size, -1)
        index[self.variables] = np.arange(n)
        self.indptr, self.indices, self.by_entry, self.edge, self.sign = kernels.newton_pattern(columns, coefficients,
                                                                                             index, n)

    def fits(self, held: np.ndarray) -> bool:
        return np.array_equal(np.flatnonzero(~held[self.n_capacity:self.n_bounded]) + self.n_capacity, self.free_stay)

    def solve(self, weight: np.ndarray, curvature: np.ndarray, held: np.ndarray, regularisation: float,
              gradient: np.ndarray, linear_solver) -> np.ndarray:
        """The Newton step's solution for the edge weights ``weight``, whose diagonal Σ_e weight_e a_e²
        is ``curvature`` (both over every variable of x), by ``linear_solver`` (see :func:`solve_dual_newton`)."""
        from . import _dual_kernels as kernels

        free = ~held[self.variables]
        data, rhs = kernels.newton_values(self.indptr, self.indices, self.by_entry, self.sign, self.edge, weight, free,
                                          curvature + regularisation, gradient, self.variables)
        return linear_solver(self.indptr, self.indices, data, rhs)
