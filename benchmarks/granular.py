"""Benchmark: the granular model's time per step against the number of discs, and its projection
solvers (pgs, apgd, ipm) against qpsolvers back-ends on the same steps.

Each case is a square packing of N discs of radius 0.1 at area fraction 0.5 (random sequential
addition) between walls, compressed uniformly: u = -5 (q - centre) / L (L the half side, so the
speeds are the same for every N) plus a random velocity of size 0.5. Collisions happen
everywhere (1.4 to 3 % of the discs in an active contact at each step), so the work per step
grows with N. It is not a jam: a jammed packing compressed from all sides is the hard case of
Gauss-Seidel (at fraction 0.8 on a jittered lattice with u = -2 q, N = 1000, pgs did not reach
the tolerance in 200 000 sweeps at step 10; ipm solves it in 5 to 16 iterations a step); Example 2
(``--example2``, minutes) is the paper's jam, run with pgs alone, apgd alone, ipm alone and the default
chain.
The first ``--warmup`` steps are not timed; the median wall time of the others is reported, with
the fitted exponent of the time per step against N. apgd, ipm and the qpsolvers back-ends solve the same
initial state for the same steps (the back-ends for the sizes up to ``--qp-max``); ``max |dv|`` is
the largest difference of the final velocities (the runs drift apart within the tolerance).

    python benchmarks/granular.py [--sizes 1000 10000 100000] [--steps 12] [-o DIR] [--example2]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from schemelab.errors import SchemelabError
from schemelab_plugins.jobs._bench_granular import example2, packing, time_steps


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000, 100000])
    parser.add_argument("--steps", type=int, default=12)
    parser.add_argument("--warmup", type=int, default=4)
    parser.add_argument("--qp", nargs="+", default=["apgd", "ipm", "piqp", "clarabel"],
                        help="solvers to compare with pgs: apgd, ipm and qpsolvers back-ends")
    parser.add_argument("--qp-max", type=int, default=1000, help="largest N solved by the back-ends too")
    parser.add_argument("--example2", action="store_true", help="also run Example 2 with 2 x 5220 discs to t = 1")
    parser.add_argument("-o", "--output", type=Path, default=Path("bench-granular"))
    args = parser.parse_args()
    rows = []
    print(f"{'N':>8} {'solver':>9} {'active':>8} {'iterations':>10} {'step (s)':>9} {'vs pgs':>7} {'max |dv|':>9}")
    for n in args.sizes:
        q, u, half = packing(n)
        ours = time_steps(q, u, half, "pgs", args.steps, args.warmup)
        rows.append({"case": "compressed-packing", "n_particles": n, "solver": "pgs",
                     **{k: v for k, v in ours.items() if k != "final_velocities"}})
        print(f"{n:>8} {'pgs':>9} {ours['median_active']:>8.0f} {ours['median_iterations']:>10.0f} "
              f"{ours['median_step_s']:>9.4f} {1.0:>7.2f}")
        for name in [name for name in args.qp if name in ("apgd", "ipm") or n <= args.qp_max]:
            try:
                theirs = time_steps(q, u, half, name, args.steps, args.warmup)
            except SchemelabError as exc:  # a back-end that misses the tolerance: reported, not timed
                rows.append({"case": "compressed-packing", "n_particles": n, "solver": name, "failed": str(exc)})
                print(f"{n:>8} {name:>9} failed: {str(exc)[-120:]}")
                continue
            gap = float(np.abs(theirs["final_velocities"] - ours["final_velocities"]).max())
            ratio = theirs["median_step_s"] / ours["median_step_s"]
            rows.append({"case": "compressed-packing", "n_particles": n, "solver": name, "ratio_to_pgs": ratio,
                         "max_abs_diff": gap, **{k: v for k, v in theirs.items() if k != "final_velocities"}})
            print(f"{n:>8} {name:>9} {'':>8} {'':>10} {theirs['median_step_s']:>9.4f} "
                  f"{ratio:>7.2f} {gap:>9.2g}")
    ours = [r for r in rows if r["solver"] == "pgs"]
    exponent = float(np.polyfit(np.log([r["n_particles"] for r in ours]), np.log([r["median_step_s"] for r in ours]),
                                1)[0]) if len(ours) > 1 else float("nan")
    print(f"time per step ~ N^{exponent:.2f} (pgs, N = {', '.join(str(r['n_particles']) for r in ours)})")
    chains = ((["pgs"], {"max_sweeps": 200_000}), (["apgd"], {"max_gradient_steps": 200_000}), (["ipm"], {}), (None, {}))
    for backend, options in chains if args.example2 else ():
        row = example2(backend, **options)
        rows.append(row)
        print(f"Example 2, 2 x 5220 discs to t = 1, {row['backend']}: {row['steps']} steps in {row['wall_s']:.1f} s "
              f"({row['projection_s']:.1f} s in the projection; steps by solver {row['steps_by_solver']})")
    args.output.mkdir(parents=True, exist_ok=True)
    (args.output / "bench.json").write_text(json.dumps({"exponent": exponent, "cases": rows}, indent=1))
    print(f"wrote {args.output / 'bench.json'}")


if __name__ == "__main__":
    main()
