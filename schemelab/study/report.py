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

import numpy as np

from .. import rundir
from ..output import write_atomic
from .spec import row_matches


REPORT = "report.md"
MARKERS, LINES = "osD^v", ("-", "--", ":", "-.")  # the 11th series on: another marker and line style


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


def frame(rows: list[dict]):
    """A study's rows (results.csv, numbers parsed) as a pandas DataFrame, one row per case."""
    import pandas as pd

    return pd.DataFrame(rows)


def selected(df, where: dict | None):
    """The cases of ``df`` that have each parameter of ``where`` at its value (:func:`row_matches`)."""
    if not where or df.empty:
        return df
    return df[[row_matches(row, where) for row in df.to_dict("records")]]


def numeric(df, *keys):
    """The cases whose ``keys`` are all finite numbers, those columns as floats."""
    import pandas as pd

    out = df.copy()
    for key in keys:
        out[key] = pd.to_numeric(out[key], errors="coerce") if key in out else float("nan")
    return out[np.isfinite(out[list(keys)].to_numpy(dtype=float)).all(axis=1)] if keys else out


def groups(df, group_keys: list[str]):
    """``(key tuple, cases)`` per combination of ``group_keys``, in order of first appearance."""
    if not group_keys:
        yield (), df
        return
    df = df.assign(**{k: df[k].fillna("") if k in df else "" for k in group_keys})  # a case without one: ""
    for key, members in df.groupby(group_keys, sort=False, dropna=False):
        yield (key if isinstance(key, tuple) else (key,)), members


def ratio_column(df, spec: dict) -> str:
    """Add ``<column>/ref``: each case's ``column`` over that of the one case matching ``spec['to']``
    (empty where either is not a number, or no single case matches)."""
    column, to = spec["column"], spec.get("to", {})
    name = f"{column}/ref"
    values = numeric(df, column)[column] if column in df else None
    reference = selected(df, to)
    base = values.get(reference.index[0]) if values is not None and len(reference) == 1 else None
    df[name] = "" if not base else [values.get(i, float("nan")) / base if i in values.index else "" for i in df.index]
    return name


def orders_rows(df, spec: dict) -> tuple[list[dict], list[str]]:
    """Observed orders log(y_prev / y) / log(x_prev / x) between successive x (largest first) per group."""
    x, y, group_keys = spec["x"], spec["y"], _as_list(spec.get("group"))
    out = []
    for key, members in groups(numeric(df, x, y), group_keys):
        members = members.sort_values(x, ascending=False, kind="stable")
        xs, ys = members[x].to_numpy(), members[y].to_numpy()
        for k in range(len(members)):
            order = ""
            if k > 0 and ys[k] > 0 and ys[k - 1] > 0 and xs[k] != xs[k - 1]:
                order = math.log(ys[k - 1] / ys[k]) / math.log(xs[k - 1] / xs[k])
            out.append({**dict(zip(group_keys, key)), x: float(xs[k]), y: float(ys[k]), "order": order})
    return out, [*group_keys, x, y, "order"]


def plot(df, spec: dict, path: Path) -> Path:
    from ..plot import plt  # matplotlib (Agg), imported when a plot is drawn

    x, ys, group_keys = spec["x"], _as_list(spec["y"]), _as_list(spec.get("group"))
    rows = df.to_dict("records")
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
        series = 0  # colour and marker per series: beyond matplotlib's 10 colours a marker tells them apart
        for y in ys:
            for key, members in groups(numeric(df, x, y), group_keys):
                members = members.sort_values(x, kind="stable")
                label = " ".join(_fmt(v) for v in key)
                label = f"{y} {label}".strip() if len(ys) > 1 else (label or y)
                ax.plot(members[x].to_numpy(), members[y].to_numpy(), marker=MARKERS[series // 10 % len(MARKERS)],
                        color=f"C{series % 10}", ls=LINES[series // 10 % len(LINES)], label=label)
                series += 1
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
        shown = selected(frame(completed), spec.get("where"))
        pictures.append((spec.get("title", f"{spec['y']} vs {spec['x']}"), plot(shown, spec, path)))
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
        shown = selected(frame(completed), spec.get("where")).copy()
        table = [completed[i] for i in shown.index]  # the rows as read: a column a case lacks stays blank
        if "ratio" in spec:
            name = ratio_column(shown, spec["ratio"])
            table = [{**row, name: shown.at[i, name]} for row, i in zip(table, shown.index)]
            columns.append(name)
        parts += [f"## {spec.get('title', 'Results')}", "", _markdown_table(table, columns), ""]
    for spec in report.get("orders", []):
        order_rows, columns = orders_rows(selected(frame(completed), spec.get("where")), spec)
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
