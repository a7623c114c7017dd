"""Job ``gallery`` (and ``schemelab gallery``): every figure and example of the paper the lab
reproduces, each picture made by its study, on one page.

For each entry of :data:`ENTRIES` the study is run (a finished case is reused, as
``schemelab study`` does) into ``runs/<study>`` of the working directory ``work`` and the picture it
drew is copied to ``<output>/<entry>.png``; ``<output>/index.md`` gets, per entry, what the paper
shows or says, the lab's picture, the study, its command and its computing time (the sum of its
cases' wall times, and the wall time of this regeneration). The long studies have coarse versions
(``-coarse``), named as such. ``schemelab gallery -o docs/gallery`` regenerates the documentation's
gallery page and pictures.
"""

from __future__ import annotations

import dataclasses
import json
import time
from dataclasses import dataclass
from pathlib import Path

from schemelab import hookimpl
from schemelab.errors import SchemelabError
from schemelab.job import Job
from schemelab.options import option, read_options
from schemelab.output import write_atomic

ROOT = Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class Entry:
    """One figure of the gallery: ``picture`` is a path in the study's output directory, where
    ``{case:NAME}`` stands for the id of the case named NAME."""

    key: str
    title: str
    paper: str  # what the paper shows or says
    study: str
    picture: str
    lab: str  # what the lab's picture shows


ENTRIES = (
    Entry("figure-1", "Figure 1: the impulse pressure of a collision, 1D and 2D",
          "At impact the pressure is a hat function on the merged 1D block, and in 2D the solution of a "
          "Poisson problem on the two-block domain with right-hand side −div(u⁻); its gradient annihilates "
          "the pre-collision velocity.",
          "paper-fig1-collision-2d", "plots/pressure-ratios.png",
          "The scheme's impulse pressure (Σπ over the collision steps) against the exact one, peak and "
          "total, for every Step 3 and both transports (1 = exact)."),
    Entry("figure-2", "Figure 2 and Proposition 3: a 1D collision of two saturated blocks",
          "The scheme treats a 1D collision step by step (Figure 2); for c ≤ √2 − 1 it gives the exact "
          "sticky-block solution away from the steps around the contact (Proposition 3).",
          "paper-fig2-collision-1d", "plots/l1-density.png",
          "L1 error of the density against the exact sticky blocks after the collision, for ten variants "
          "(the exact ones at round-off; the paper's scheme keeps an error from the contact steps)."),
    Entry("example-1", "Example 1: a small disc hitting a large one at rest (coarse: h = 1.2)",
          "Snapshots at t = 0, 1, 2, 5, 10, 12 on Ω = [−40, 40]², h = 0.3: the small disc at velocity "
          "(10, 0) congests the front of the large one and pushes it.",
          "paper-examples", "snapshots/{case:example1/neighbour-qp}.png",
          "The paper's scheme on h = 1.2 at the paper's times (the full resolution: paper-example1-micro)."),
    Entry("example-2", "Example 2: two squares colliding head-on (coarse: h = 1.2)",
          "Two squares of density 0.5 at velocities ∓10 collide at the origin; snapshots from t = 0 and "
          "t = 1 on.",
          "paper-examples", "snapshots/{case:example2/neighbour-qp}.png",
          "The paper's scheme on h = 1.2 (the full resolution: paper-example2-micro)."),
    Entry("figures-3-4", "Figures 3–4: Example 1 against the grains (coarse)",
          "The macroscopic density at t = 0, 1, 2, 5 (Figure 3) and 10, 12 (Figure 4) beside the granular "
          "model's discs (500 + 12 500 discs of radius 0.1).",
          "paper-example1-micro-coarse", "cases/{case:macro}/macro-micro-snapshots.png",
          "The paper's scheme on h = 1.2 beside 20 + 500 discs of radius 0.5 covering the same area "
          "fraction (scores and their noise floor over three seeds: see the findings)."),
    Entry("figures-5-6", "Figures 5–6: Example 2 against the grains (coarse)",
          "The macroscopic density beside the discs (2 × 5220 of radius 0.1) from t = 0 and t = 1 on.",
          "paper-example2-micro-coarse", "cases/{case:macro}/macro-micro-snapshots.png",
          "The paper's scheme on h = 1.2 beside 2 × 209 discs of radius 0.5."),
    Entry("remark-4", "Remark 4: the straight cost locks, the modified cost is the upwind scheme",
          "With the straight cost Σζ|x_i − x_j|² (an LP) mass moves by whole cells or not at all (it "
          "locks below half a cell per step); the modified cost Σ(ζ²/ρ)|x_i − x_j|² is the upwind scheme.",
          "remark4-locking", "plots/com-speed.png",
          "Centre-of-mass speed over |U| against ν = τ|U|/h, 1D and 2D, 4 and 8 neighbours: the straight "
          "cost stays at 0 below ν = 1/2 (it locks) and jumps above; the modified cost moves at |U| with 4 "
          "neighbours, and at up to 2|U| with 8 below ν = 1/2 (the diagonal neighbours), along an axis and "
          "obliquely."),
)


@dataclass
class GalleryOptions:
    work: str = option("gallery-runs", "the directory the studies run into (runs/<study>); finished cases are reused")
    jobs: int = option(2, "processes per study", lambda n: None if n >= 1 else "must be at least 1")
    only: list[str] = option([e.key for e in ENTRIES], "the entries to make",
                             lambda keys: next((f"unknown entry {k!r}; entries: {', '.join(e.key for e in ENTRIES)}"
                                                for k in keys if k not in {e.key for e in ENTRIES}), None))


def _picture(entry: Entry, directory: Path, rows: list[dict]) -> Path:
    path = entry.picture
    while "{case:" in path:
        start = path.index("{case:")
        end = path.index("}", start)
        name = path[start + 6:end]
        case = next((row["case"] for row in rows if row.get("name") == name), None)
        if case is None:
            raise SchemelabError(f"gallery entry {entry.key}: study {entry.study} has no case named {name!r}")
        path = path[:start] + case + path[end + 1:]
    if not (directory / path).is_file():
        raise SchemelabError(f"gallery entry {entry.key}: study {entry.study} drew no {path}")
    return directory / path


def page(made: list[dict]) -> str:
    """The gallery page (docs/gallery/index.md) for the entries made."""
    lines = ["# Gallery: the paper's figures", "",
             "Each figure and example of the paper the lab reproduces, with what the paper shows or says, the "
             "lab's picture, the study that made it and its command. The long studies are shown in their coarse "
             "versions (named as such; their full versions are in the [studies](../studies.md#shipped-studies)). "
             "Regenerated by `schemelab gallery -o docs/gallery` (generated page: do not edit by hand).", ""]
    for entry in made:
        lines += [f"## {entry['title']}", "",
                  f"**The paper.** {entry['paper']}", "",
                  f"**The lab.** {entry['lab']}", "",
                  f"![{entry['title']}]({entry['file']})", "",
                  f"Study `studies/{entry['study']}.yaml`: `schemelab study studies/{entry['study']}.yaml -o out "
                  f"--jobs 2`; {entry['cases']} cases, {entry['case_seconds']:.0f} s of computing (the sum of their "
                  f"wall times on the machine that drew this page).", ""]
    return "\n".join(lines)


class GalleryJob(Job):
    name = "gallery"
    summary = "the paper's figures and examples, each picture made by its study, on one page (docs/gallery)"
    command = "gallery"
    command_help = "regenerate the gallery of the paper's figures from the studies (-o docs/gallery)"

    @classmethod
    def add_arguments(cls, parser):
        parser.add_argument("--work", default="gallery-runs", help="where the studies run (default: gallery-runs)")
        parser.add_argument("--only", nargs="+", metavar="ENTRY", help="make only these entries")

    @classmethod
    def config_from_arguments(cls, args):
        return {"work": args.work, **({"only": args.only} if args.only else {})}

    @classmethod
    def resolve(cls, config, base_dir):
        options = read_options(GalleryOptions, config, "gallery")
        resolved = dataclasses.asdict(options)
        resolved["work"] = str((Path(base_dir or ".") / options.work).resolve())
        return resolved

    @classmethod
    def execute(cls, config, directory):
        from schemelab.study import run_study
        from schemelab.study.results import read_results

        made = []
        for entry in (e for e in ENTRIES if e.key in config["only"]):
            runs = Path(config["work"]) / "runs" / entry.study
            start = time.perf_counter()
            result = run_study(ROOT / "studies" / f"{entry.study}.yaml", runs, jobs=config["jobs"], progress=False,
                               log=lambda *a: None)
            if not result.ok:
                raise SchemelabError(f"gallery entry {entry.key}: study {entry.study} has failed cases; see {runs}")
            rows = read_results(runs)
            target = directory / f"{entry.key}.png"
            write_atomic(target, _picture(entry, runs, rows).read_bytes())
            made.append({**dataclasses.asdict(entry), "file": target.name, "cases": len(rows),
                         "case_seconds": sum(float(r["wall_time"]) for r in rows),
                         "this_run_seconds": time.perf_counter() - start})
            print(f"{entry.key}: {target} ({made[-1]['case_seconds']:.0f} s of cases)", flush=True)
        write_atomic(directory / "index.md", page(made))
        write_atomic(directory / "gallery.json", json.dumps(made, indent=1))


@hookimpl
def schemelab_register_jobs(register):
    register(GalleryJob)
