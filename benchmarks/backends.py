"""Benchmark: every installed back-end on the scheme's own Step 1 and Step 3 problems.

Runs a configuration (default: the coarse Example 2), captures the QPs its steps solve,
solves each again with every back-end and prints, side by side, the shifted geometric mean
of the solve times relative to piqp (shift 1 ms, as in qpbenchmark), the failures, and the
worst objective gap and constraint violation against a high-accuracy Clarabel solve. The
study studies/qp-backends.yaml runs the same comparison with a report.

    python benchmarks/backends.py [CONFIG] [--set key=value ...] [--backends piqp clarabel ...]
"""

from __future__ import annotations

import argparse

import numpy as np

from schemelab import backends
from schemelab_plugins.jobs.capture_job import shifted_geometric_mean
from schemelab_plugins.jobs.qp_benchmark import capture, solve_all


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("config", nargs="?", default="studies/paper-example2-coarse.yaml")
    parser.add_argument("--set", action="append", default=["time.t_end=0.9"])
    parser.add_argument("--max-problems", type=int, default=20)
    parser.add_argument("--backends", nargs="+", help="default: every installed back-end")
    args = parser.parse_args()
    problems = capture(args.config, args.set, args.max_problems)
    reference = [row["objective"] for row in solve_all(problems, "clarabel")]
    names = args.backends or backends.available_backends("qp")
    results = {name: solve_all(problems, name, reference) for name in names}
    base = shifted_geometric_mean([r["time"] for r in results.get("piqp", results[names[0]])])
    print(f"{len(problems)} problems captured from {args.config} ({' '.join(args.set)})")
    print(f"{'back-end':>10} {'sgm time':>10} {'ratio':>7} {'failed':>7} {'max gap':>10} {'max viol':>10}")
    for backend, rows in results.items():
        sgm = shifted_geometric_mean([r["time"] for r in rows])
        failed = sum(r["status"] != "solved" for r in rows)
        gap = np.nanmax([r["gap"] for r in rows] + [0.0])
        violation = np.nanmax([r["violation"] for r in rows] + [0.0])
        print(f"{backend:>10} {sgm * 1e3:>8.2f}ms {sgm / base:>7.2f} {failed:>7d} {gap:>10.1e} {violation:>10.1e}")


if __name__ == "__main__":
    main()
