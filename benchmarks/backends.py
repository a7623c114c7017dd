"""Benchmark: every installed back-end on the scheme's own Step 1 and Step 3 problems.

Runs a configuration (default: the coarse Example 2), captures the restricted congestion
QPs and velocity QPs it solves, solves each again with every back-end and prints, side by
side, the shifted geometric mean of the solve times relative to piqp (shift 1 ms, as in
qpbenchmark), the failures, and the worst objective gap and constraint violation against
the best solution found.

    python benchmarks/backends.py [CONFIG] [--set key=value ...]
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np
import scipy.sparse as sp

import schemelab
from schemelab import qp
from schemelab.errors import SolverError

SHIFT = 1e-3  # seconds


def capture(config, overrides):
    problems = []
    original = qp.solve_qp

    def recording(P, q, G, h, lb=None, backends="piqp", what="QP"):
        problems.append((what, sp.csc_matrix(P), q.copy(), sp.csc_matrix(G), h.copy(),
                         None if lb is None else lb.copy()))
        return original(P, q, G, h, lb=lb, backends=backends, what=what)

    qp.solve_qp = recording
    try:
        schemelab.run(config, overrides=overrides)
    finally:
        qp.solve_qp = original
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("config", nargs="?", default="studies/paper-example2-coarse.yaml")
    parser.add_argument("--set", action="append", default=["time.t_end=0.9"])
    parser.add_argument("--max-problems", type=int, default=20)
    parser.add_argument("--backends", nargs="+", help="default: every installed back-end")
    args = parser.parse_args()
    warnings.simplefilter("ignore")
    problems = capture(args.config, args.set)
    step = max(1, len(problems) // args.max_problems)
    problems = problems[::step]
    backends = args.backends or qp.available_backends()
    results = {b: [] for b in backends}
    for n, (what, P, q, G, h, lb) in enumerate(problems):
        print(f"problem {n + 1}/{len(problems)}: {what}, {q.size} unknowns, {h.size} constraints", flush=True)
        for backend in backends:
            start = time.perf_counter()
            try:
                solution = qp.solve_qp(P, q, G, h, lb=lb, backends=backend, what=what)
                x, ok = solution.x, True
            except SolverError:
                x, ok = None, False
            elapsed = time.perf_counter() - start
            if ok:
                objective = 0.5 * x @ (P @ x) + q @ x
                violation = max(float((G @ x - h).max(initial=0.0)), float((lb - x).max(initial=0.0)) if lb is not None else 0.0)
            else:
                objective, violation = np.nan, np.nan
            results[backend].append((elapsed, ok, objective, violation))
    best = np.nanmin(np.array([[r[2] for r in results[b]] for b in backends]), axis=0)
    scale = np.maximum(1.0, np.abs(best))
    reference = None
    print(f"{len(problems)} problems captured from {args.config} ({' '.join(args.set)})")
    print(f"{'back-end':>10} {'sgm time':>10} {'vs piqp':>8} {'failed':>7} {'max gap':>10} {'max viol':>10}")
    for backend in backends:
        times = np.array([r[0] for r in results[backend]])
        ok = np.array([r[1] for r in results[backend]])
        sgm = np.exp(np.mean(np.log(times + SHIFT))) - SHIFT
        if reference is None or backend == "piqp":
            reference = sgm if backend == "piqp" else reference
        gaps = (np.array([r[2] for r in results[backend]]) - best) / scale
        viol = np.array([r[3] for r in results[backend]])
        print(f"{backend:>10} {sgm * 1e3:>8.2f}ms {sgm / reference if reference else float('nan'):>8.2f} "
              f"{int((~ok).sum()):>7d} {np.nanmax(gaps, initial=0):>10.1e} {np.nanmax(viol, initial=0):>10.1e}")


if __name__ == "__main__":
    main()
