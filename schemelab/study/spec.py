"""Study files: a base configuration, cases and sweeps over dotted keys, metrics and a report.

    title: ...                       # optional; the header comment is the description
    base: run-config.yaml            # or an inline mapping; paths are relative to the study file
    cases:                           # optional: named sets of overrides ...
      - {name: coarse, domain.h: 0.02}
    # ... or named groups of them, combined as a product (the group names become columns):
    # cases: {projector: [{name: qp}, ...], blocks: [{name: two, initial: [...]}, ...]}
    # (an entry with only: {group: name or [names]} is combined only with those entries of that group)
    sweep:                           # optional: product and/or zip over dotted keys
      product: {scheme.congestion_projection.plugin: [neighbour-qp, exact-ot]}
      zip: {domain.h: [0.02, 0.01], time.tau: [0.02, 0.01]}
    exclude: [{projector: isotonic-1d, source: example2}]   # optional: combinations to leave out
    metrics: [conservation, {metric: sticky-blocks, as: exact, times: [0.3]}]
    report: {tables: [...], orders: [...], plots: [...]}

Every case is one of ``cases`` (or the base alone) combined with one point of the sweep (the
product of the ``product`` keys, times the ``zip`` keys taken together). A case's id is a slug of
its parameter values and a hash of its resolved configuration, so re-running a study finds the
cases it already has. ``job: qp-benchmark`` in the base makes the cases QP benchmarks instead of
runs (see :mod:`schemelab.study.jobs`).
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Literal

from ..config import read_source, set_path
from ..errors import ConfigError, PluginNotFound, SchemelabError, did_you_mean
from ..metrics import Metric
from ..options import given, option, parse_fields, parse_options, required
from ..registry import JOB_KIND, METRIC_KIND, get_registry

Values = Annotated[dict[str, list[Any]], "a mapping of dotted keys to non-empty lists of values"]
#: a case: its name, only, and dotted keys of the configuration (checked once applied to the base)
Entry = Annotated[dict[str, Any], "a mapping of dotted keys (and name, only)"]


@dataclass
class SweepSpec:
    """A study's ``sweep``: every combination of the ``product`` keys' values, times the ``zip`` keys'
    values taken together."""

    product: Values | None = option(None, "dotted key -> its values: every combination")
    zip: Values | None = option(None, "dotted key -> values taken together (lists of one length)")


@dataclass
class StudyFile:
    """The keys of a study file, read by the schema mechanism (:mod:`schemelab.options`). What the schema
    cannot say is checked by the readers below under the same key paths: that ``zip``'s lists have one
    length, that ``only`` names groups and their entries, each metric's options (its own ``Options``),
    the report's columns (once the parameters are known), and the cases' dotted keys (when applied to
    the base, by the job's ``resolve``)."""

    title: str | None = option(None, "the study's title (default: the file's name)")
    description: str | None = option(None, "what it shows (default: the file's header comment)")
    base: str | dict = required("the base run configuration: a mapping or a path to a YAML file")
    cases: Annotated[list[Entry] | dict[str, list[Entry]] | None,
                     "a list of cases, or a mapping of group names to lists of cases"] = option(
        None, "named cases (name, only, dotted keys): a list, or groups of them combined as a product")
    sweep: SweepSpec | None = option(None, "product and/or zip of dotted keys to lists of values")
    exclude: Annotated[list[dict[str, Any]] | None, "a list of mappings of parameter values"] = option(
        None, "combinations left out: mappings of parameter values")
    metrics: Annotated[list[str | dict[str, Any]] | None, "a list of metric names or {metric, as, options}"] = option(
        None, "metric names or {metric, as, options} mappings")
    report: ReportSpec | None = option(None, "tables, orders, plots, snapshots, figures")


REPORT_KEYS = ("tables", "orders", "plots", "snapshots", "figures")


@dataclass
class Case:
    case_id: str
    name: str
    parameters: dict  # the case's columns: dotted key -> value, or group -> case name for grouped cases
    config: dict  # the configuration to run (base with the overrides applied)
    job: str
    error: str | None = None  # the configuration does not validate: the case fails without running


@dataclass
class MetricSpec:
    label: str
    metric: Metric


@dataclass
class Study:
    path: Path
    title: str
    description: str
    cases: list[Case]
    parameter_keys: list[str]
    metrics: list[MetricSpec]
    report: dict = field(default_factory=dict)
    raw: dict = field(default_factory=dict)


def matches(case: Case, selector) -> bool:
    """A case name, or a mapping of parameter values (numbers compared to 1e-12) the case has; a list
    given for a parameter whose value is not a list is a list of alternatives, as in a report's ``where``."""
    if isinstance(selector, str):
        return case.name == selector

    def has(value, wanted) -> bool:
        if isinstance(wanted, list) and not isinstance(value, list):
            return any(same_value(value, w) for w in wanted)
        return same_value(value, wanted)

    return all(key in case.parameters and has(case.parameters[key], value) for key, value in selector.items())


def _as_number(value):
    """A number, or a text that reads as one (results.csv's cells), as a float; anything else as is."""
    if isinstance(value, bool):
        return value
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            return value
    return value


def same_value(a, b) -> bool:
    """The one rule by which a study matches values (a metric's reference, a report's ``where`` and a
    ratio's ``to``): numbers, or texts that read as numbers, equal to 1e-12 relative; anything else
    equal."""
    if isinstance(a, bool) or isinstance(b, bool):
        return a is b  # True is not 1
    a, b = _as_number(a), _as_number(b)
    if isinstance(a, float) and isinstance(b, float):
        return abs(a - b) <= 1e-12 * max(1.0, abs(a), abs(b))
    return a == b


def row_matches(row: dict, where: dict) -> bool:
    """Whether a results.csv row has each parameter of ``where`` at its value (a list: one of them)."""
    return all(any(same_value(row.get(k), v) for v in (values if isinstance(values, list) else [values]))
               for k, values in where.items())


def header_comment(text: str) -> str:
    lines = []
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        lines.append(line.lstrip("#").strip())
    return " ".join(line for line in lines if line) if lines else ""


def slug(name: str, parameters: dict) -> str:
    words = [name] if name else []
    words += [str(v) for v in parameters.values()]
    text = "_".join(words) or "base"
    return re.sub(r"[^A-Za-z0-9.+-]+", "-", text).strip("-")[:48] or "case"


def digest(config: dict) -> str:
    return hashlib.sha1(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()[:10]


def _sweep_points(sweep: SweepSpec | None, problems) -> list[dict]:
    if sweep is None:
        return [{}]
    if sweep.product is None and sweep.zip is None:
        problems.append(("sweep", "give product and/or zip (mappings of dotted keys to lists of values)"))
    axes = [[{key: value} for value in values] for key, values in (sweep.product or {}).items()]
    if sweep.zip is not None:
        lengths = {len(v) for v in sweep.zip.values()}
        if len(lengths) > 1:
            problems.append(("sweep.zip", f"lists of different lengths {sorted(lengths)}; zip needs equal ones"))
        else:
            axes.append([dict(zip(sweep.zip, values)) for values in zip(*sweep.zip.values())])
    return [{k: v for part in combo for k, v in part.items()} for combo in itertools.product(*axes)] or [{}]


def _named(entries: list[Entry]) -> list[tuple[str, dict]]:
    return [(str(case.get("name", n)), {k: v for k, v in case.items() if k != "name"}) for n, case in enumerate(entries)]


def _allowed(combo, groups) -> bool:
    """Whether a combination of group entries respects every entry's ``only: {group: name(s)}``."""
    labels = {group: name for group, (name, _) in zip(groups, combo)}
    for _, entry in combo:
        for group, names in (entry.get("only") or {}).items():
            if labels.get(group) not in ([names] if isinstance(names, str) else names):
                return False
    return True


def _check_only(groups: dict, problems) -> None:
    """Every ``only:`` names groups of the study and entries of those groups."""
    for group, entries in groups.items():
        for n, (_, entry) in enumerate(entries):
            only = entry.get("only")
            if only is None:
                continue
            path = f"cases.{group}[{n}].only"
            if not isinstance(only, dict):
                problems.append((path, f"expected a mapping of group names to entry names, got {only!r}"))
                continue
            for other, names in only.items():
                if other not in groups or other == group:
                    accepted = ", ".join(g for g in groups if g != group) or "none"
                    problems.append((f"{path}.{other}", f"unknown group{did_you_mean(other, groups)}; accepted: "
                                                        f"{accepted}"))
                    continue
                known = [name for name, _ in groups[other]]
                for name in [names] if isinstance(names, str) else names if isinstance(names, list) else [names]:
                    if name not in known:
                        problems.append((f"{path}.{other}", f"{name!r} is not an entry of group {other}"
                                                            f"{did_you_mean(name, known)}; accepted: {', '.join(known)}"))


def _case_overrides(cases, problems) -> list[tuple[str, dict, dict]]:
    """``(name, labels, overrides)`` per case: a list of cases, or named groups of them combined as a product."""
    if cases is None:
        return [("", {}, {})]
    if isinstance(cases, dict):
        groups = {group: _named(entries) for group, entries in cases.items()}
        _check_only(groups, problems)
        if problems:
            return []
        out = []
        for combo in itertools.product(*groups.values()):
            if not _allowed(combo, groups):
                continue
            labels = {group: name for group, (name, _) in zip(groups, combo)}
            overrides = {k: v for _, entry in combo for k, v in entry.items() if k != "only"}
            out.append(("/".join(labels.values()), labels, overrides))
        return out or [("", {}, {})]
    return [(name, {}, overrides) for name, overrides in _named(cases)]


def _metrics(entries, problems) -> list[MetricSpec]:
    registry = get_registry()
    if entries is None:
        entries = [name for name in registry.ordered(METRIC_KIND) if registry.get(METRIC_KIND, name).in_default_study]
    specs = []
    for n, entry in enumerate(entries):
        path = f"metrics[{n}]"
        entry = {"metric": entry} if isinstance(entry, str) else entry
        if "metric" not in entry:
            problems.append((f"{path}.metric", "missing; a metric entry is a name or {metric, as, its options}"))
            continue
        options = {k: v for k, v in entry.items() if k not in ("metric", "as")}
        try:
            cls = registry.get(METRIC_KIND, entry["metric"], f"{path}.metric")
        except PluginNotFound as exc:
            problems.extend(exc.problems)
            continue
        parsed, more = parse_options(cls.Options, options, path)
        problems.extend(more)
        if parsed is not None:
            specs.append(MetricSpec(str(entry.get("as", cls.name)), cls(parsed)))
    labels = [s.label for s in specs]
    for label in {x for x in labels if labels.count(x) > 1}:
        problems.append(("metrics", f"two metrics labelled {label!r}; give one of them as: <label>"))
    return specs


#: results.csv's columns of every case (metric_errors only where a metric did not apply)
CASE_COLUMNS = ("case", "name", "status", "error", "wall_time", "schemelab_version", "schemelab_commit",
                "metric_errors")
PICTURE_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]*\.(png|svg|pdf)")


def _plot_file(value) -> str | None:
    return None if PICTURE_NAME.fullmatch(value) else ("expected a file name in plots/ (letters, digits, . _ -, no "
                                                       "folder) ending in .png, .svg or .pdf")


def _case_picture(value) -> str | None:
    return None if PICTURE_NAME.fullmatch(value) else ("expected the name of a picture in each case's directory "
                                                       "(no folder), e.g. macro-micro.png")


WHERE_DOC = "parameter -> value (or a list of values): the cases kept"


@dataclass
class RatioSpec:
    column: str = required("the column divided", missing="missing; a ratio needs {column, to: {parameter: value}}")
    to: dict = option({}, "the parameter values of the one case the column is divided by")


@dataclass
class TableSpec:
    title: str | None = option(None, "the table's heading (default: Results)")
    columns: list[str] | None = option(None, "its columns (default: the parameters and every metric)")
    where: dict | None = option(None, WHERE_DOC)
    ratio: RatioSpec | None = option(None, "a column over that of one reference case, as <column>/ref")


@dataclass
class OrdersSpec:
    title: str | None = option(None, "the table's heading")
    x: str = required("the refined parameter, e.g. domain.h", missing="missing; orders need x (e.g. domain.h) and y")
    y: str = required("the error column", missing="missing; orders need x (e.g. domain.h) and y")
    group: str | list[str] | None = option(None, "the columns that make a series")
    where: dict | None = option(None, WHERE_DOC)


@dataclass
class PlotSpec:
    title: str | None = option(None, "the plot's title")
    x: str = required("the column on the x axis", missing="missing; plots need x and y columns")
    y: str | list[str] = required("the column(s) on the y axis", missing="missing; plots need x and y columns")
    group: str | list[str] | None = option(None, "the columns that make a series")
    where: dict | None = option(None, WHERE_DOC)
    kind: Literal["line", "bar"] | None = option(None, "line (default) or bar")
    logx: bool | None = option(None, "a logarithmic x axis")
    logy: bool | None = option(None, "a logarithmic y axis")
    file: str | None = option(None, "its file name in plots/", _plot_file)


@dataclass
class SnapshotsSpec:
    times: list[float] = required("the output times drawn (the nearest output to each)",
                                  missing="missing; expected a list of times")
    where: dict | None = option(None, WHERE_DOC)


@dataclass
class FiguresSpec:
    file: str = required("a picture every matching case has in its directory", _case_picture,
                         missing="missing; expected the name of a picture in each case's directory "
                                 "(e.g. macro-micro.png)")
    title: str | None = option(None, "its caption")
    where: dict | None = option(None, WHERE_DOC)


@dataclass
class ReportSpec:
    """A study's ``report`` section, read by the schema mechanism (:mod:`schemelab.options`)."""

    tables: list[TableSpec] = option([], "tables of results.csv's columns")
    orders: list[OrdersSpec] = option([], "observed orders between successive x")
    plots: list[PlotSpec] = option([], "plots of columns, in plots/")
    snapshots: list[SnapshotsSpec] = option([], "density snapshots of the matching cases")
    figures: list[FiguresSpec] = option([], "pictures the cases drew, embedded")


def _report(report, problems) -> dict:
    if report is None:
        return {}
    parsed, found = parse_options(ReportSpec, report, "report", noun="key")
    problems += found
    return {} if parsed is None else given(parsed)


def _report_columns(report: dict, parameters: list[str], labels: list[str]) -> list[tuple[str, str]]:
    """Problems with the report's columns, kinds and file names, once the study's parameters and
    metric labels are known: a column is a case column, a parameter, or ``<metric label>.<value>``."""
    problems = []

    def column(path, name):
        if isinstance(name, str) and (name in CASE_COLUMNS or name in parameters
                                      or any(name.startswith(f"{label}.") for label in labels)):
            return
        known = [*CASE_COLUMNS, *parameters, *(f"{label}.<value>" for label in labels)]
        problems.append((path, f"unknown column {name!r}{did_you_mean(name, [*CASE_COLUMNS, *parameters])}; "
                               f"accepted: {', '.join(known)}"))

    for kind in REPORT_KEYS:
        for n, spec in enumerate(report.get(kind) or []):
            path = f"report.{kind}[{n}]"
            for key in ("x", "y", "group", "columns"):
                for name in ([] if key not in spec else spec[key] if isinstance(spec[key], list) else [spec[key]]):
                    column(f"{path}.{key}", name)
            for name in spec.get("where") or {}:
                column(f"{path}.where", name)
            if "ratio" in spec:
                column(f"{path}.ratio.column", spec["ratio"]["column"])
                for name in spec["ratio"].get("to") or {}:
                    column(f"{path}.ratio.to", name)
    return problems


def check_report(report, columns: list[str], labels: list[str] = ()) -> dict:
    """A study's ``report`` checked as :func:`load_study` checks it, given the columns it may name
    (``schemelab plot`` on a study directory: those of its results.csv); raises ConfigError."""
    problems = []
    report = _report(report, problems)
    problems += [] if problems else _report_columns(report, columns, list(labels))
    if problems:
        raise ConfigError(problems)
    return report


def load_study(path) -> Study:
    """Read and validate a study file; raises ConfigError listing every problem with its key."""
    path = Path(path)
    raw = read_source(path)
    if "base" not in raw:
        looks_like_a_run = "domain" in raw or "initial" in raw
        raise ConfigError(("base", "missing: a study needs a base run configuration (a mapping or a path)"
                           + ("; this file is a run configuration: run it with schemelab run, or write a study "
                              "with base: " + path.name if looks_like_a_run else "")))
    study, problems = parse_fields(StudyFile, raw, "", noun="key")  # the good keys, read on below
    problems = [p for p in problems if p[0] != "base"]  # base is read below, with its own messages
    base = raw["base"]
    if isinstance(base, str):
        try:
            base = read_source(path.parent / base)
        except ConfigError as exc:
            raise ConfigError([("base", message) for _, message in exc.problems]) from None
    elif not isinstance(base, dict):
        problems.append(("base", f"expected a mapping or a path to a YAML file, got {base!r}"))
        base = {}
    base = copy.deepcopy(base)
    job = base.pop("job", get_registry().default(JOB_KIND))
    job_cls = None
    try:
        job_cls = get_registry().get(JOB_KIND, job, "base.job")
    except PluginNotFound as exc:
        problems.extend(exc.problems)
    points = _sweep_points(study.get("sweep"), problems)
    case_overrides = _case_overrides(study.get("cases"), problems)
    exclude = study.get("exclude") or []
    metrics = _metrics(study.get("metrics"), problems)
    report = {} if study.get("report") is None else given(study["report"])
    if problems:
        raise ConfigError(problems)

    cases, keys = [], []
    for (name, labels, overrides), point in itertools.product(case_overrides, points):
        changes = {**overrides, **point}
        parameters = {**labels, **point} if labels else changes
        if any(matches(Case("", name, parameters, {}, job), e) for e in exclude):
            continue
        keys += [k for k in parameters if k not in keys]
        config = copy.deepcopy(base)
        error, resolved = None, None
        try:
            for key, value in changes.items():
                set_path(config, key, copy.deepcopy(value))
            resolved = job_cls.resolve(config, path.parent)
        except SchemelabError as exc:
            error = str(exc)
        case_id = f"{slug(name, point)}-{digest(resolved if resolved is not None else config)}"
        cases.append(Case(case_id, name, parameters, resolved if resolved is not None else config, job, error))
    problems = _report_columns(report, keys, [spec.label for spec in metrics])
    if problems:
        raise ConfigError(problems)
    ids = [c.case_id for c in cases]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise ConfigError(("sweep", f"cases {', '.join(duplicates)} have the same resolved configuration; "
                                    "remove the repeated values"))
    description = study.get("description") or header_comment(path.read_text())
    return Study(path, study.get("title") or path.stem, description, cases, keys, metrics, report, raw)
