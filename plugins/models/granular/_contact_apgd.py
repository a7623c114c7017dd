"""The granular projection by an accelerated projected gradient on its dual (``apgd``).

The dual of the step's projection (:mod:`._contact_solver`, unit masses) is

    min_{λ ≥ 0}  ½|u + Gᵀλ|² - cᵀλ,   gradient G(u + Gᵀλ) - c = G v - c = w,

whose Hessian G Gᵀ has its largest eigenvalue L near 6 on a packing of discs (each touches at
most six others) and its small ones near 0 on a jammed cluster (a long-range stress is a slow mode):
projected Gauss-Seidel carries an impulse one contact further per sweep, a gradient method with
Nesterov's momentum crosses the cluster in about its square root. The iteration is

    λ⁺ = max(0, y - (G(u + Gᵀy) - c)/(1.05 L)),   y ← λ⁺ + β_k (λ⁺ - λ),

restarted (β = 0 for one step) whenever the generalised gradient and the move disagree,
(y - λ⁺)·(λ⁺ - λ) > 0 (O'Donoghue & Candès 2015, the adaptive restart of SCoPI's ``apgd_ar`` and of
Mazhar et al.'s APGD in Chrono, 2015); L is the power method's estimate (30 iterations from a fixed
pseudo-random start, 2.0-2.6 % below scipy's eigsh on Example 2's states), the factor 1.05 covering
what the estimate misses; it is never taken below 1, the smallest diagonal entry |G_k|² (the step
only affects the speed: what is returned is checked). No system is factorised: an iteration is two
passes over the contacts (0.1-0.2 ms on 16 000-28 000 contacts).

It is warm-started from the previous step's impulses and solved on the IPM's working set
(:func:`._contact_ipm.working_set`); the contacts its solution violates join the set and it goes on
from where it stopped. Unlike the interior point it solves the constraints G v ≥ c themselves, not
relaxed: the accepted band [-allowed, slack] of w is then centred on its solution, and a lasting jam
keeps its gaps at their targets (relaxed by r·allowed, every pushing contact ends r·t/2 below its
target, the next step's target t = min(m, D) is that smaller gap, and the tolerance, ½t/τ, shrinks
step after step). On the hyperstatic packings where the exact set has no interior the dual is flat
along the self-stresses, so an iterate keeps the self-stress of its start. The paper's Example 2 to
t = 1 (its three samplings, the warm start extrapolated as tried then): 16.0-17.8 s unrelaxed; relaxed
by 0.05, 0.1, 0.25 and 0.5 times allowed, 16.6-20.2, 18.0-20.6, 25.1-27.2 and 41.6-104.8 s (at 0.5 apgd
reached max_gradient_steps on 14-128 steps, which went on to the interior point).
λ ≥ 0 and v = u + Gᵀλ hold by construction; primal feasibility and complementarity are tested every
CHECK_EVERY iterations by the criterion Gauss-Seidel stops on (:class:`~._contact_solver.Tolerance`).

Stopped as soon as the worst contact is within the tolerance, the iterate's errors have one sign along
a chain of touching grains and add up: three blocks of 50 touching rods (collisions-1d-projectors)
ended 2.1e-3 from the sticky-block solution in L1 at t = 0.3, against 5.0e-5 with Gauss-Seidel,
which converges far below the tolerance there. So a solution goes on towards POLISH of the
tolerance, for at most POLISH_WORK contact-iterations, and is kept if still within it: 2.3e-5 on
the rods; two identical blocks at e = 0 stop to 1.5e-5 (4.6e-5 with Gauss-Seidel, 1.8e-3
unpolished); Example 2 takes 18.9-20.6 s instead of 15.2-17.3 s (a jam of 15 000 contacts gets
about 130 more iterations: reaching 0.01 there takes 1.1 to 12 times the iterations of reaching 1).

Measured on eight states of the paper's Example 2 (2 × 5220 discs, steps 70-330, 15 800-27 600
candidate contacts, captured from a run with the interior point): 240-3040 iterations, 0.013-0.36 s,
against 9-21 interior-point iterations, 0.05-0.65 s. The two solutions, both within the tolerance,
differ by up to 0.034 in a grain's velocity, ten times m/τ: in a jam the tolerance bounds the KKT
residuals, and |v₁ - v₂|² by Σ λ·(slack + allowed) over thousands of contacts, not each velocity to m/τ.
"""

from __future__ import annotations

import numpy as np

from ._contact_ipm import MAX_ROUNDS, near_violation, working_set
from ._contacts import Contacts

APGD = "apgd"
POWER_ITERATIONS = 30
SAFETY = 1.05  # the step is 1/(SAFETY·L) for the power method's L
POLISH = 0.01  # once within the tolerance, the iteration goes on towards this fraction of it ...
POLISH_WORK = 2_000_000  # ... for at most this many contact-iterations (10-15 ms)


def _components(contacts: Contacts, u: np.ndarray):
    """The normals and velocities as two contiguous components each (the second zero in 1D)."""
    normal = contacts.normal
    second = normal[:, 1] if normal.shape[1] > 1 else np.zeros(contacts.size)
    u_second = u[:, 1] if u.shape[1] > 1 else np.zeros(u.shape[0])
    return (np.ascontiguousarray(normal[:, 0]), np.ascontiguousarray(second),
            np.ascontiguousarray(u[:, 0]), np.ascontiguousarray(u_second))


def solve_apgd(contacts: Contacts, c, u, lam0, tolerance, max_iterations: int):
    """The projection on every candidate contact: (v, λ, iterations, status), v and λ None on failure.

    ``tolerance`` (:class:`~._contact_solver.Tolerance`) is what (λ, v = u + Gᵀλ) must satisfy;
    ``max_iterations`` bounds the iterations of all rounds together; λ = 0 outside the working set.
    Once within the tolerance, the iteration goes on towards POLISH of it for at most POLISH_WORK
    contact-iterations (see the module docstring), and keeps the result only if it is still within it."""
    from . import _apgd_kernels as kernels
    from ._pgs_kernels import scaled_residual, velocities

    if u.shape[1] > 2:
        return None, None, 0, "apgd works on discs and rods (d ≤ 2)"
    normal = np.ascontiguousarray(contacts.normal)
    work = working_set(contacts, c, u, lam0)
    lam = np.where(work, np.maximum(lam0, 0.0), 0.0)
    done = 0

    def within(impulses):  # (velocities, whether every candidate contact is within the tolerance)
        v = velocities(contacts.a, contacts.b, normal, impulses, u)
        return v, scaled_residual(contacts.a, contacts.b, normal, c, impulses, v, tolerance.allowed,
                                  tolerance.slack) <= 1

    for _ in range(MAX_ROUNDS):
        index = np.flatnonzero(work)
        if index.size:
            sub = contacts.subset(index)
            nx, ny, ux, uy = _components(sub, u)
            start = np.random.default_rng(0).uniform(0.5, 1.5, index.size)  # fixed: the runs stay deterministic
            estimate = kernels.largest_eigenvalue(sub.a, sub.b, nx, ny, u.shape[0], start, POWER_ITERATIONS)
            step = 1.0 / (SAFETY * max(estimate, 1.0))  # L is never below the largest diagonal entry |G_k|² ≥ 1
            arguments = (sub.a, sub.b, nx, ny, c[index])
            impulses = lam[index].copy()
            rest = (ux, uy, tolerance.allowed[index], tolerance.slack, step)
            iterations, residual = kernels.accelerated_gradient(*arguments, impulses, *rest, max_iterations - done, 1.0)
            done += iterations
            lam[index] = impulses
            if residual > 1:
                return None, None, done, (f"not converged (scaled residual {residual:.3g} > 1 after {done} "
                                          f"iterations on {index.size} contacts, granular.max_gradient_steps)")
        v, ok = within(lam)
        if ok:
            if index.size:
                polished = lam.copy()
                extra, residual = kernels.accelerated_gradient(*arguments, impulses, *rest,
                                                               max(POLISH_WORK // index.size, 1), POLISH)
                polished[index] = impulses
                v_polished, polished_ok = within(polished)
                if residual <= 1 and polished_ok:
                    v, lam, done = v_polished, polished, done + extra
            return v, lam, done, "converged"
        work |= near_violation(contacts, c, v, tolerance)
        if done >= max_iterations:
            break
    return None, None, done, f"the working set kept growing ({MAX_ROUNDS} rounds, {done} iterations)"
