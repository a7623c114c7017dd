"""Benchmark: the linear solvers of Step 3's dual Newton method, side by side on Example 2's states.

Step 3 (``neighbour-qp``, the paper's cost (13)) solves its restricted QP by a projected Newton method
on the dual (plugins/congestion/_dual_newton.py); each Newton step is a linear system H d = -∇f with
H a weighted graph Laplacian on the saturated zone (9-point, in 2D). This script runs the paper's
Example 2 (the bench's configuration, τ = h/40) at each h to the last of ``--times``, keeps the
transported density ρ̃ and the warm-start pressure that Step 3 received at those times, poses the
restricted problem exactly as Step 3 does (``project_on_neighbours``, the same region), and solves it
with the Newton method once per candidate linear solver:

- ``ldl-reuse``: the default (``ReusedFactor``), sparse LDLᵀ ordered by geometric nested dissection
  (QDLDL's algorithm in numba), a later system of the same solve whose couplings changed in at most 1 %
  of the entries solved by conjugate gradients preconditioned with the last factor (at most 8 iterations);
- ``ldl``: the same LDLᵀ, every Newton system factorised;
- ``ldl-pcg``: the first Newton system of a pattern factorised, the later ones solved by conjugate
  gradients preconditioned with that factor (the systems of one step differ in a few edges);
- ``superlu``: scipy's SuperLU (COLAMD) on the whole symmetric matrix;
- ``pardiso``: MKL PARDISO through pypardiso (if installed), symbolic analysis once per pattern;
- ``amg-sa``, ``amg-rs``: pyamg's smoothed-aggregation and Ruge-Stüben hierarchies (if installed) as
  preconditioners of conjugate gradients, built on the first system of a pattern and reused.

Iterative solves stop at a residual of 1e-13 relative to the right-hand side. Reported per state:
the region (capacity cells), the median wall time of the Newton solve over ``--repeat`` runs, its
ratio to the default, the Newton iterations, and the largest flux difference from the default (round-off: the
QP is strictly convex). The states are saved in DIR/states-h<h>.npz and reused by a second call.

    python benchmarks/step3_solvers.py [--h 0.3 0.15 0.075] [--times 0.5 1.0] [-o DIR] [--repeat 3]
"""

from __future__ import annotations

import argparse
import json
import time
import warnings
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from schemelab.config import load_config
from schemelab.runner import run
from schemelab.steps import Observer, StepContext
from schemelab_plugins.congestion import _ldl
from schemelab_plugins.congestion._dual_newton import ReusedFactor, ldl_solve, solve_dual_newton
from schemelab_plugins.congestion.neighbour_problem import project_on_neighbours
from schemelab_plugins.jobs._bench_grid import example2

RTOL = 1e-13
DEFAULT = "ldl-reuse"  # the lab's default, the column the others are compared with


def symmetric(indptr, indices, data):
    """The whole symmetric matrix (CSR) from its upper triangle in CSC form."""
    n = indptr.size - 1
    upper = sp.csc_matrix((data, indices, indptr), shape=(n, n))
    return (upper + sp.triu(upper, 1).T).tocsr()


def conjugate_gradients(A, b, precondition, max_iterations=200):
    """Preconditioned CG to ‖r‖∞ ≤ RTOL ‖b‖∞: ``(x, iterations)``, iterations -1 without convergence."""
    x = precondition(b)
    r = b - A @ x
    z = precondition(r)
    p, rz, target = z.copy(), r @ z, RTOL * max(np.abs(b).max(), 1e-300)
    for k in range(max_iterations):
        if np.abs(r).max() <= target:
            return x, k
        Ap = A @ p
        alpha = rz / (p @ Ap)
        x += alpha * p
        r -= alpha * Ap
        z = precondition(r)
        rz, previous = r @ z, rz
        p = z + (rz / previous) * p
    return x, -1


class PerPattern:
    """A linear solver that prepares once per pattern (the Newton systems of one NewtonSystem share
    their ``indptr`` array) and solves each system with what it prepared."""

    def __init__(self):
        self.pattern, self.prepared = None, None

    def __call__(self, indptr, indices, data, rhs):
        if self.pattern is not indptr:
            self.pattern, self.prepared = indptr, self.prepare(indptr, indices, data)
        return self.solve(self.prepared, indptr, indices, data, rhs)


class LdlPcg(PerPattern):
    def prepare(self, indptr, indices, data):
        return _ldl.Factor(indptr, indices, data)

    def solve(self, factor, indptr, indices, data, rhs):
        x, iterations = conjugate_gradients(symmetric(indptr, indices, data), rhs, factor.solve, 30)
        if iterations < 0:  # the system moved too far from the factorised one: factorise it
            self.prepared = _ldl.Factor(indptr, indices, data)
            return self.prepared.solve(rhs)
        return x


class Amg(PerPattern):
    def __init__(self, kind):
        super().__init__()
        self.kind = kind

    def prepare(self, indptr, indices, data):
        import pyamg

        build = pyamg.smoothed_aggregation_solver if self.kind == "sa" else pyamg.ruge_stuben_solver
        return build(symmetric(indptr, indices, data), max_coarse=500).aspreconditioner(cycle="V")

    def solve(self, preconditioner, indptr, indices, data, rhs):
        A = symmetric(indptr, indices, data)
        x, iterations = conjugate_gradients(A, rhs, preconditioner)
        if iterations < 0:
            self.prepared = self.prepare(indptr, indices, data)
            x, iterations = conjugate_gradients(A, rhs, self.prepared)
        return x


class Pardiso(PerPattern):
    shared = None  # one PARDISO instance for the process: creating one costs about 0.25 s

    def prepare(self, indptr, indices, data):
        import pypardiso

        if Pardiso.shared is None:
            Pardiso.shared = pypardiso.PyPardisoSolver(mtype=2)  # real symmetric positive definite
        solver = Pardiso.shared
        solver.set_phase(11)
        solver._call_pardiso(self._upper_csr(indptr, indices, data), np.zeros((indptr.size - 1, 1)))
        return solver

    @staticmethod
    def _upper_csr(indptr, indices, data):
        """The upper triangle as PARDISO reads it (CSR), with the pattern's zeros kept."""
        n = indptr.size - 1
        upper = sp.csc_matrix((data, indices, indptr), shape=(n, n)).tocsr()
        upper.sort_indices()
        return upper

    def solve(self, solver, indptr, indices, data, rhs):
        solver.set_phase(23)  # numerical factorisation and solve, on the analysed pattern
        return np.ravel(solver._call_pardiso(self._upper_csr(indptr, indices, data), rhs.reshape(-1, 1).copy()))


def superlu(indptr, indices, data, rhs):
    return spla.splu(symmetric(indptr, indices, data).tocsc(), permc_spec="COLAMD").solve(rhs)


def candidates() -> dict:
    found = {DEFAULT: ReusedFactor, "ldl": lambda: ldl_solve, "ldl-pcg": LdlPcg, "superlu": lambda: superlu}
    try:
        import pypardiso  # noqa: F401

        found["pardiso"] = Pardiso
    except ImportError:
        pass
    try:
        import pyamg  # noqa: F401

        found["amg-sa"] = lambda: Amg("sa")
        found["amg-rs"] = lambda: Amg("rs")
    except ImportError:
        pass
    return found


class _Inputs(Observer):
    def __init__(self, steps):
        self.steps, self.states = set(steps), {}

    def congestion_input(self, density, ctx):
        if ctx.step in self.steps:
            self.states[ctx.step] = (density.copy(), np.zeros_like(density) if ctx.pressure is None else ctx.pressure.copy())


def states(h: float, times: list[float], directory: Path):
    """Step 3's inputs (ρ̃, pressure) of Example 2 at ``h`` at the steps nearest ``times``."""
    path = directory / f"states-h{h:g}.npz"
    config = example2(h, max(times) + h / 40)
    grid = load_config(config).grid
    if path.exists():
        saved = np.load(path)
        return grid, [(float(t), saved[f"density{k}"], saved[f"pressure{k}"]) for k, t in enumerate(saved["times"])]
    steps = [int(round(t / (h / 40))) for t in times]
    observer = _Inputs(steps)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        print(f"running Example 2 at h = {h:g} to t = {max(times):g} to capture its states", flush=True)
        run(config, directory / f"run-h{h:g}", progress=False, overwrite=True, observer=observer)
    found = [(n * h / 40, *observer.states[n]) for n in steps if n in observer.states]
    np.savez(path, times=[t for t, _, _ in found], **{f"density{k}": d for k, (_, d, _) in enumerate(found)},
             **{f"pressure{k}": p for k, (_, _, p) in enumerate(found)})
    return grid, found


def restricted_problem(grid, density, pressure, t):
    """The restricted problem Step 3 solves on this state (its region, as ``neighbour-qp`` poses it)."""
    problems = []

    def solve(problem, ctx):
        result = solve_dual_newton(problem, 2 * pressure[problem.cells] / grid.h**2)
        problems.append(problem)
        from schemelab import backends

        return result.fluxes, result.capacity_multipliers, backends.QPSolution(
            result.fluxes, None, "newton", "converged", result.iterations, result.wall_time, [], exact_zeros=True)

    seed = grid.neighbourhood(np.flatnonzero(pressure > 0)) if pressure.any() else None
    project_on_neighbours(grid, density, StepContext(0, t, grid.h / 40), solve, seed=seed,
                          offsets=grid.neighbour_offsets(faces_only=False, reach=1))
    return problems[-1]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--h", type=float, nargs="+", default=[0.3, 0.15, 0.075])
    parser.add_argument("--times", type=float, nargs="+", default=[0.5, 1.0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--only", nargs="+", help="these candidates (default: every installed one)")
    parser.add_argument("-o", "--output", type=Path, default=Path("bench-step3"))
    args = parser.parse_args()
    args.output.mkdir(parents=True, exist_ok=True)
    chosen = {k: v for k, v in candidates().items() if not args.only or k in args.only or k == DEFAULT}
    rows = []
    print("h | t | cells | " + " | ".join(f"{name} ms (x {DEFAULT})" for name in chosen) + " | Newton its | max |dflux|")
    for h in args.h:
        grid, found = states(h, args.times, args.output)
        for t, density, pressure in found:
            problem = restricted_problem(grid, density, pressure, t)
            guess = 2 * pressure[problem.cells] / grid.h**2
            row = {"h": h, "t": t, "cells": int(problem.cells.size), "candidates": {}}
            reference = None
            for name, make in chosen.items():
                seconds = []
                for _ in range(args.repeat + 1):  # the first run compiles and warms the caches
                    started = time.perf_counter()
                    result = solve_dual_newton(problem, guess, linear_solver=make())
                    seconds.append(time.perf_counter() - started)
                reference = result.fluxes if reference is None else reference
                row["candidates"][name] = {"median_s": float(np.median(seconds[1:])), "iterations": result.iterations,
                                           "max_flux_diff": float(np.abs(result.fluxes - reference).max(initial=0.0))}
            base = row["candidates"][DEFAULT]["median_s"]
            rows.append(row)
            (args.output / "step3_solvers.json").write_text(json.dumps(rows, indent=1))
            print(f"{h:g} | {t:g} | {row['cells']} | " + " | ".join(
                f"{1e3 * c['median_s']:.1f} ({c['median_s'] / base:.2f})" for c in row["candidates"].values())
                + " | " + ",".join(str(c["iterations"]) for c in row["candidates"].values())
                + f" | {max(c['max_flux_diff'] for c in row['candidates'].values()):.1e}", flush=True)
    print(f"wrote {args.output / 'step3_solvers.json'}")


if __name__ == "__main__":
    main()
