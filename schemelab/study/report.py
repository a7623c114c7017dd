"""report.md: the study's tables, observed orders and plots (PNG files it embeds).

``report`` keys of a study file (each a list):

- ``tables``: ``{title, columns, where, ratio: {column, to: {parameter: value}}}``; columns default
  to the parameters and every metric; ``where`` keeps the matching cases (as for plots); ``ratio``
  adds ``<column>/ref``, the value over the one of the case matching ``to`` (e.g. solve times
  relative to piqp);
- ``orders``: ``{x, y, group}``: per group, the observed order log(y_k/y_k+1)/log(x_k/x_k+1)
  between successive values of x (refinement studies);
- ``plots``: ``{x, y, group, where, kind: line | bar, logx, logy, title, file}``; y may be a list;
  ``where`` (``{parameter: value or [values]}``) keeps the matching cases;
- ``snapshots``: ``{times, where}``: the density (and velocity) of every completed case matching
  ``where`` (``{parameter: value}``; all cases without it) at the outputs nearest to ``times``, e.g.
  the paper's snapshot times, as ``snapshots/<case>.png`` (a granular case: its density beside its
  grains);
- ``figures``: ``{file, where, title}``: a picture that every matching completed case has in its
  directory (one a metric drew, such as macro-micro.png), embedded as it is.
"""

from __future__ import annotations

import math
from collections import Counter
from datetime import datetime, timezone
from pathlib import Path

from .. import rundir
from ..output import write_atomic
from .spec import row_matches


REPORT = "report.md"


def _fmt(value) -> str:
    if isinstance(value, float):
        if not math.isfinite(value):
            return str(value)
        if value == int(value) and abs(value) < 1e6:
            return str(int(value))
        return f"{value:.4g}"
    return str(value).replace("|", "\\|")


def _markdown_table(rows: list[dict], columns: list[str]) -> str:
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(_fmt(row.get(c, "")) for c in columns) + " |" for row in rows]
    return "\n".join(lines)


def _as_list(value) -> list:
    return [] if value is None else value if isinstance(value, list) else [value]


def _groups(rows, group_keys):
    groups: dict[tuple, list[dict]] = {}
    for row in rows:
        groups.setdefault(tuple(row.get(k, "") for k in group_keys), []).append(row)
    return groups


def _numeric(rows, key):
    return [r for r in rows if isinstance(r.get(key), float) and math.isfinite(r[key])]


def ratio_column(rows: list[dict], spec: dict) -> str:
    column, to = spec["column"], spec.get("to", {})
    reference = [r for r in rows if row_matches(r, to)]
    name = f"{column}/ref"
    base = reference[0].get(column) if len(reference) == 1 else None
    for row in rows:
        value = row.get(column)
        row[name] = value / base if isinstance(value, float) and isinstance(base, float) and base else ""
    return name


def orders_rows(rows: list[dict], spec: dict) -> tuple[list[dict], list[str]]:
    x, y, group_keys = spec["x"], spec["y"], _as_list(spec.get("group"))
    out = []
    for key, members in _groups(_numeric(_numeric(rows, x), y), group_keys).items():
        members = sorted(members, key=lambda r: -r[x])
        for k, row in enumerate(members):
            order = ""
            if k > 0:
                prev = members[k - 1]
                if row[y] > 0 and prev[y] > 0 and row[x] != prev[x]:
                    order = math.log(prev[y] / row[y]) / math.log(prev[x] / row[x])
            out.append({**dict(zip(group_keys, key)), x: row[x], y: row[y], "order": order})
    return out, [*group_keys, x, y, "order"]


def plot(rows: list[dict], spec: dict, path: Path) -> Path:
    from ..plot import plt  # matplotlib (Agg), imported when a plot is drawn

    x, ys, group_keys = spec["x"], _as_list(spec["y"]), _as_list(spec.get("group"))
    fig, ax = plt.subplots(figsize=(7, 4.5), layout="constrained")
    if spec.get("kind", "line") == "bar":
        labels = [" ".join(_fmt(r.get(k, "")) for k in [x, *group_keys]) for r in rows]
        width = 0.8 / len(ys)
        for n, y in enumerate(ys):
            values = [r[y] if isinstance(r.get(y), float) else 0.0 for r in rows]
            ax.bar([k + n * width for k in range(len(rows))], values, width, label=y)
        ax.set_xticks([k + 0.4 - width / 2 for k in range(len(rows))], labels, rotation=30, ha="right",
                      fontsize="small")
    else:
        for y in ys:
            for key, members in _groups(_numeric(_numeric(rows, x), y), group_keys).items():
                members = sorted(members, key=lambda r: r[x])
                label = " ".join(_fmt(v) for v in key)
                label = f"{y} {label}".strip() if len(ys) > 1 else (label or y)
                ax.plot([r[x] for r in members], [r[y] for r in members], "o-", label=label)
        ax.set_xlabel(x)
    ax.set_ylabel(ys[0] if len(ys) == 1 else "value")
    if spec.get("logx"):
        ax.set_xscale("log")
    if spec.get("logy"):
        ax.set_yscale("log")
    ax.set_title(spec.get("title", f"{', '.join(ys)} vs {x}"), fontsize="medium")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(rundir.target(path), dpi=100)
    plt.close(fig)
    return path


def snapshot_pictures(completed: list[dict], spec: dict, output: Path) -> list[tuple[str, Path]]:
    """``report.snapshots``: each matching case's density at the outputs nearest to ``spec['times']``."""
    from ..metrics import CaseOutputs
    from ..plot import plot_snapshots

    pictures = []
    for row in (r for r in completed if row_matches(r, spec.get("where") or {})):
        case = CaseOutputs(output / "cases" / row["case"])
        if not (case.directory / "fields.nc").is_file():
            continue  # a benchmark job: no fields
        grid, (times, density, momentum) = case.grid, case.fields
        label = row.get("name") or row["case"]
        path = output / "snapshots" / f"{row['case']}.png"
        path.parent.mkdir(exist_ok=True)
        density = density.reshape((len(times), *grid.shape))
        model = case.model
        if model.picture:  # the model's own picture (a granular case: its density beside its grains)
            model.draw(grid, times, density, case.outputs, case.config, path, spec.get("times"), title=label)
            pictures.append((f"{model.picture_caption} of {label}", path))
            continue
        plot_snapshots(grid, times, density, momentum.reshape((len(times), *grid.shape, grid.dim)), path,
                       spec.get("times"), title=f"{label}: density")
        pictures.append((f"density of {label}", path))
    return pictures


def plot_all(rows: list[dict], report: dict, output: Path) -> list[tuple[str, Path]]:
    pictures = []
    completed = [r for r in rows if r.get("status") == "completed"]
    for n, spec in enumerate(report.get("plots", [])):
        path = output / "plots" / spec.get("file", f"plot-{n + 1}.png")
        rows_shown = [r for r in completed if row_matches(r, spec.get("where") or {})]
        pictures.append((spec.get("title", f"{spec['y']} vs {spec['x']}"), plot(rows_shown, spec, path)))
    for spec in report.get("snapshots", []):
        pictures += snapshot_pictures(completed, spec, output)
    for spec in report.get("figures", []):
        for row in (r for r in completed if row_matches(r, spec.get("where") or {})):
            path = output / "cases" / row["case"] / spec["file"]
            if path.is_file():
                pictures.append((f"{spec.get('title', spec['file'])}: {row.get('name') or row['case']}", path))
    return pictures


def write_report(title: str, description: str, report: dict, rows: list[dict], output: Path,
                 parameter_keys: list[str], study_file: str) -> Path:
    completed = [r for r in rows if r.get("status") == "completed"]
    failed = [r for r in rows if r.get("status") != "completed"]
    from .jobs import describe_identity
    from .spec import CASE_COLUMNS

    metric_columns = [k for r in rows for k in r if k not in CASE_COLUMNS and k not in parameter_keys]
    metric_columns = list(dict.fromkeys(metric_columns))
    now = datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    versions = Counter((str(row.get("schemelab_version", "unknown")), str(row.get("schemelab_commit", "")))
                       for row in completed)
    made_by = "; ".join(f"{describe_identity(identity)} ({count} case{'s' * (count != 1)})"
                        for identity, count in versions.items())
    parts = [f"# {title}", "", description, "",
             f"Study `{study_file}`: {len(rows)} cases, {len(completed)} completed, {len(failed)} failed "
             f"({now}). Every number is in results.csv; each case's outputs are in cases/<case>/.", "",
             f"Computed by {made_by or 'no completed case'}.", ""]
    tables = report.get("tables") or [{"title": "Results"}]
    for spec in tables:
        columns = list(spec.get("columns") or (["name"] if any(r.get("name") for r in rows) else [])
                       + parameter_keys + metric_columns)
        shown = [r for r in completed if row_matches(r, spec.get("where") or {})]
        if "ratio" in spec:
            columns.append(ratio_column(shown, spec["ratio"]))
        parts += [f"## {spec.get('title', 'Results')}", "", _markdown_table(shown, columns), ""]
    for spec in report.get("orders", []):
        order_rows, columns = orders_rows(completed, spec)
        parts += [f"## {spec.get('title', 'Observed orders of ' + spec['y'])}", "",
                  _markdown_table(order_rows, columns), ""]
    for caption, path in plot_all(rows, report, output):
        parts += [f"![{caption}]({path.relative_to(output).as_posix()})", ""]
    if failed:
        parts += ["## Failed cases", "", _markdown_table(failed, ["case", "error"]), ""]
    notes = [r for r in completed if r.get("metric_errors")]
    if notes:
        parts += ["## Metrics that did not apply", "", _markdown_table(notes, ["case", "metric_errors"]), ""]
    path = output / REPORT
    write_atomic(path, "\n".join(parts))
    return path
