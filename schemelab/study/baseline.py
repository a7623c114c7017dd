"""Regression baselines of studies: key results.csv columns stored with their tolerances, so that a
change that moves a study's findings fails a test instead of passing unnoticed.

A baseline is ``tests/regression/<study>.yaml``::

    study: paper-fig2-collision-1d
    columns: [exact.inexact_outputs, exact.l1_density@0.3]
    tolerance:                       # |now - baseline| <= abs + rel |baseline|, per column or default
      default: {abs: 1.0e-9, rel: 1.0e-6, why: ...}
      exact.inexact_outputs: {abs: 0, rel: 0, why: a count of steps}
    case_tolerance:                  # optional: the tolerances of the cases whose label matches a pattern
      "entropic-ot-*": {default: {abs: 1.0e-4, rel: 1.0e-6, why: ...}}
    cases:                           # by case name (or the case id without its hash)
      neighbour-qp: {exact.inexact_outputs: 19, exact.l1_density@0.3: 0.0092359...}

``python -m schemelab.study.baseline DIR`` compares a study directory's results.csv with its
baseline and prints what moved; ``--write`` rewrites the baseline's values (keeping its columns and
tolerances), for a change that moves them on purpose. Documentation quotes a stored value as
``0.973 <!-- baseline: study/case/column -->`` or ``2.5e-03 <!-- ... -->`` (tests/test_docs.py holds
every quote to its baseline, to the digits quoted); ``--quotes FILE`` rewrites the quoted numbers of
FILE from the baselines, at the precision each is quoted to, and prints those that changed.
"""

from __future__ import annotations

import argparse
import fnmatch
import math
import re
import sys
from pathlib import Path

import yaml

from ..errors import ConfigError
from ..yamlio import read_yaml_file
from .results import read_results

ROOT = Path(__file__).resolve().parents[2]
BASELINES = ROOT / "tests" / "regression"


def case_labels(rows: list[dict]) -> dict[str, dict]:
    """Each case by its label: its name where the names tell the cases apart, else its id without the
    hash of its resolved configuration (which any new default would change; a sweep's cases share a
    name and differ in the id's values)."""
    names = [str(row.get("name") or "") for row in rows]
    if all(names) and len(set(names)) == len(names):
        return dict(zip(names, rows))
    return {re.sub(r"-[0-9a-f]{10}$", "", str(row["case"])): row for row in rows}


def tolerance_of(baseline: dict, column: str, label: str = "") -> tuple[float, float]:
    """(abs, rel) of ``column`` in the case ``label``. A case whose label matches a ``case_tolerance``
    pattern (fnmatch, the first that matches) takes that pattern's mapping, shaped as ``tolerance``
    (per column, ``default``); what it does not give comes from ``tolerance``."""
    for pattern, spec in (baseline.get("case_tolerance") or {}).items():
        if fnmatch.fnmatchcase(label, pattern):
            chosen = spec.get(column) or spec.get("default")
            if chosen:
                return float(chosen.get("abs", 0.0)), float(chosen.get("rel", 0.0))
            break
    tolerances = baseline.get("tolerance") or {}
    spec = tolerances.get(column) or tolerances.get("default") or {}
    return float(spec.get("abs", 0.0)), float(spec.get("rel", 0.0))


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def compare(rows: list[dict], baseline: dict) -> list[str]:
    """What moved beyond its tolerance, one line per case and column (empty: nothing)."""
    by_label = case_labels(rows)
    moved = []
    for label, expected in (baseline.get("cases") or {}).items():
        row = by_label.get(label)
        if row is None or row.get("status") != "completed":
            moved.append(f"{label}: {'missing' if row is None else row.get('status')} (the baseline has it completed)")
            continue
        for column, value in expected.items():
            now = row.get(column)
            absolute, relative = tolerance_of(baseline, column, label)
            if not _number(now):
                moved.append(f"{label} {column}: {now!r}, the baseline {value!r}")
            elif abs(now - value) > absolute + relative * abs(value):
                moved.append(f"{label} {column}: {now!r}, the baseline {value!r} (allowed ± {absolute:g} + "
                             f"{relative:g}·|baseline|)")
    return moved


def with_values(rows: list[dict], baseline: dict) -> dict:
    """The baseline with its columns' values taken from ``rows`` (every completed case)."""
    cases = {label: {column: float(row[column]) for column in baseline["columns"] if _number(row.get(column))}
             for label, row in case_labels(rows).items() if row.get("status") == "completed"}
    return {**baseline, "cases": cases}


# a number, then its mark: study, case label (which may hold /), column
QUOTE = re.compile(r"(-?[0-9][0-9.]*(?:e[-+]?[0-9]+)?) <!-- baseline: ([\w.-]+)/(\S+)/([^/\s]+) -->")


def quoted_as(value: float, quote: str) -> str:
    """``value`` written as ``quote`` is: the same number of decimals, in scientific notation if it is
    (with the exponent's leading zero, ``2.5e-03``, or without, ``2.5e-3``, as in ``quote``)."""
    mantissa, _, exponent = quote.partition("e")
    digits = len(mantissa.split(".")[1]) if "." in mantissa else 0
    if not exponent:
        return f"{value:.{digits}f}"
    written, power = f"{value:.{digits}e}".split("e")
    sign = "-" if int(power) < 0 else "+" if exponent.startswith("+") else ""
    width = 2 if exponent.lstrip("+-").startswith("0") else 1
    return f"{written}e{sign}{abs(int(power)):0{width}d}"


def refresh_quotes(text: str) -> tuple[str, list[str]]:
    """``text`` with every number quoted from a baseline (see the module docstring) replaced by the stored
    value at the number of decimals quoted, and a line for each that changed."""
    baselines, changed = {}, []

    def replace(match):
        value, study, case, column = match.groups()
        if study not in baselines:
            baselines[study] = read_yaml_file(baseline_path(study), "baseline")
        now = quoted_as(baselines[study]["cases"][case][column], value)
        if now != value:
            changed.append(f"{study}/{case}/{column}: {value} -> {now}")
        return match.group(0).replace(value, now, 1)

    return QUOTE.sub(replace, text), changed


def baseline_path(study_name: str) -> Path:
    return BASELINES / f"{study_name}.yaml"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m schemelab.study.baseline", description=__doc__.split("\n")[0])
    parser.add_argument("directory", nargs="?", help="a study's output directory (its results.csv)")
    parser.add_argument("--quotes", metavar="FILE", help="rewrite the numbers FILE quotes from the baselines")
    parser.add_argument("--baseline", help="the baseline file (default: tests/regression/<study>.yaml)")
    parser.add_argument("--write", action="store_true", help="rewrite the baseline's values from results.csv")
    args = parser.parse_args(argv)
    if args.quotes:
        path = Path(args.quotes)
        text, changed = refresh_quotes(path.read_text())
        path.write_text(text)
        print("\n".join(changed) if changed else f"every number {path} quotes is its baseline's")
        return 0
    if args.directory is None:
        parser.error("give a study's output directory, or --quotes FILE")
    directory = Path(args.directory)
    path = Path(args.baseline) if args.baseline else baseline_path(_study_name(directory))
    baseline = read_yaml_file(path, "baseline")
    rows = read_results(directory)
    moved = compare(rows, baseline)
    print("\n".join(moved) if moved else f"nothing moved beyond the tolerances of {path}")
    if args.write:
        path.write_text(_dump(with_values(rows, baseline)))
        print(f"wrote {path}")
    return 0 if not moved or args.write else 1


def _study_name(directory: Path) -> str:
    """The study file's name, from the header of the directory's report.md."""
    report = directory / "report.md"
    match = re.search(r"Study `([^`]+)\.yaml`", report.read_text()) if report.is_file() else None
    if match:
        return match.group(1)
    raise ConfigError(("--baseline", f"cannot tell which study {directory} ran; give --baseline FILE"))


def _dump(baseline: dict) -> str:
    head = ["# Regression baseline: rewrite with python -m schemelab.study.baseline DIR --write after running",
            f"# schemelab study studies/{baseline['study']}.yaml -o DIR, and say in the commit what moved and why."]
    return "\n".join(head) + "\n" + yaml.dump(baseline, Dumper=_NoAliases, sort_keys=False, width=110)


class _NoAliases(yaml.SafeDumper):
    """Writes a tolerance shared by several columns out in full at each, not as an anchor and aliases."""

    def ignore_aliases(self, data):
        return True


if __name__ == "__main__":
    sys.exit(main())
