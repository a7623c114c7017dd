"""results.csv: one row per case with its parameters, status, wall time and metrics.

Metric values are cached per case in ``metrics.json`` with a digest of the metric's
configuration and of the reference case, so a re-run computes only what changed.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
from pathlib import Path

from ..errors import SchemelabError
from ..metrics import CaseOutputs
from ..output import read_table, write_atomic
from .jobs import CASE_FILE, identity_of
from .spec import CASE_COLUMNS, Case, MetricSpec, Study, digest, matches, same_value

RESULTS = "results.csv"
METRICS_CACHE = "metrics.json"
FIXED_COLUMNS = CASE_COLUMNS[:-1]


def case_dir(output: Path, case: Case) -> Path:
    return output / "cases" / case.case_id


def outcome_of(output: Path, case: Case) -> dict | None:
    path = case_dir(output, case) / CASE_FILE
    return json.loads(path.read_text()) if path.is_file() else None


def following(study: Study, parameter: str, case: Case) -> dict:
    """The selector ``{parameter: v}`` of ``{next: parameter}``: v is the value that follows the asking
    case's in the order the study's cases first give that parameter's values (``domain.h: [1.2, 0.6,
    0.3]``: the case at 0.6 for the one at 1.2, a convergence study's successive resolutions)."""
    if parameter not in case.parameters:
        known = sorted({k for c in study.cases for k in c.parameters})
        raise SchemelabError(f"reference {{next: {parameter}}}: {parameter!r} is not a parameter of the study; "
                             f"accepted: {', '.join(known) or 'none'}")
    values = []
    for other in study.cases:
        value = other.parameters.get(parameter)
        if parameter in other.parameters and not any(same_value(value, v) for v in values):
            values.append(value)
    position = next(k for k, v in enumerate(values) if same_value(v, case.parameters[parameter]))
    if position == len(values) - 1:
        raise SchemelabError(f"reference {{next: {parameter}}}: {parameter} = {case.parameters[parameter]!r} is the "
                             f"last of its values ({', '.join(map(str, values))}): no case follows")
    return {parameter: values[position + 1]}


def find_references(study: Study, selector, case: Case | None = None) -> list[Case]:
    """The cases ``selector`` names. When a mapping matches several cases, those that share the asking
    ``case``'s values of the parameters they differ in (other than the selector's own) are kept
    (``reference: {model: micro}`` in a study whose micro cases vary ``source``: the micro case of the
    asking case's source; ``reference: {model: [micro, micro-seed2]}``: both). ``{next: parameter}``
    names the case at the parameter's next value (:func:`following`)."""
    if isinstance(selector, dict) and set(selector) == {"next"} and case is not None:
        selector = following(study, selector["next"], case)
    found = [c for c in study.cases if matches(c, selector)]
    if len(found) > 1 and case is not None and isinstance(selector, dict):
        keys = {k for c in found for k in c.parameters if k in case.parameters and k not in selector}
        differing = [k for k in keys if len({repr(c.parameters.get(k)) for c in found}) > 1]
        found = [c for c in found if all(same_value(c.parameters.get(k), case.parameters[k]) for k in differing)]
    return found


def find_reference(study: Study, selector, case: Case | None = None) -> Case:
    """The one case ``selector`` names (see :func:`find_references`)."""
    found = find_references(study, selector, case)
    if len(found) != 1:
        names = ", ".join(c.case_id for c in found) or "none"
        raise SchemelabError(f"reference {selector!r} matches {len(found)} cases ({names}); it must match one")
    return found[0]


def case_metrics(study: Study, output: Path, case: Case, with_reference: bool,
                 compute: bool = True) -> tuple[dict, list[str]]:
    """The metric columns of a completed case, and the errors of metrics that do not apply; with
    ``compute`` False only the values cached in metrics.json are given (after a signal)."""
    directory = case_dir(output, case)
    cache_path = directory / METRICS_CACHE
    cache = _cached(directory)
    values, errors, changed = {}, [], False
    outputs = CaseOutputs(directory, case.parameters)
    for spec in study.metrics:
        references = []
        if spec.metric.needs_reference:
            if not with_reference:
                continue
            try:
                references = _completed_references(study, output, spec, case)
            except SchemelabError as exc:
                errors.append(f"{spec.label}: {exc}")
                continue
        key = _cache_key(spec, output, case, references)
        entry = cache.get(spec.label)
        if entry is None or entry.get("key") != key:
            if not compute:
                continue
            try:
                ref_outputs = [CaseOutputs(case_dir(output, r), r.parameters) for r in references]
                given = ref_outputs if spec.metric.multiple_references else (ref_outputs[0] if ref_outputs else None)
                entry = {"key": key, "values": spec.metric.compute(outputs, given), "error": None}
            except Exception as exc:  # noqa: BLE001 - a metric that cannot apply is that case's note, not a crash
                entry = {"key": key, "values": {}, "error": f"{type(exc).__name__}: {exc}"}
            cache[spec.label] = entry
            changed = True
        if entry["error"]:
            errors.append(f"{spec.label}: {entry['error']}")
        values.update({f"{spec.label}.{k}": v for k, v in entry["values"].items()})
    if changed:
        write_atomic(cache_path, json.dumps(cache, indent=1, default=float))
    return values, errors


def _cached(directory: Path) -> dict:
    """A case's cached metric values (metrics.json), by metric label."""
    path = directory / METRICS_CACHE
    return json.loads(path.read_text()) if path.is_file() else {}


def _completed_references(study: Study, output: Path, spec: MetricSpec, case: Case) -> list[Case]:
    """The reference cases of ``spec`` for ``case``; raises SchemelabError when there are none or one
    did not complete."""
    if spec.metric.multiple_references:
        references = find_references(study, spec.metric.reference(), case)
        if not references:
            raise SchemelabError(f"reference {spec.metric.reference()!r} matches no case")
    else:
        references = [find_reference(study, spec.metric.reference(), case)]
    for reference in references:
        if (outcome_of(output, reference) or {}).get("status") != "completed":
            raise SchemelabError(f"reference case {reference.case_id} did not complete")
    return references


def _cache_key(spec: MetricSpec, output: Path, case: Case, references: list[Case]) -> str:
    """The metric (and its revision), its options, and the outcomes (case.json) of the case and of its
    references: a value is computed again when any of them was run again, not only when a reference
    changes (a value cached against an earlier run of the reference was reported beside values of the
    new one). A metric with one reference keeps the key it had before references could be several."""
    def outcome(c: Case | None):
        return None if c is None else outcome_of(output, c)

    revision = {"revision": spec.metric.revision} if spec.metric.revision else {}  # revision 0 keeps the keys it had
    if not spec.metric.multiple_references:
        reference = references[0] if references else None
        return digest({"metric": spec.metric.name, "options": dataclasses.asdict(spec.metric.options),
                       "reference": reference.case_id if reference else None,
                       "outcomes": [outcome(case), outcome(reference)], **revision})
    return digest({"metric": spec.metric.name, "options": dataclasses.asdict(spec.metric.options),
                   "references": [r.case_id for r in references],
                   "outcomes": [outcome(case), *(outcome(r) for r in references)], **revision})


def needs_computing(study: Study, output: Path, case: Case) -> bool:
    """Whether a completed case has a metric that compares it with references (the study's slow ones:
    W2 distances, pictures) whose cached value is missing or stale."""
    if (outcome_of(output, case) or {}).get("status") != "completed":
        return False
    cache = _cached(case_dir(output, case))
    for spec in study.metrics:
        if not spec.metric.needs_reference:
            continue
        try:
            references = _completed_references(study, output, spec, case)
        except SchemelabError:
            continue  # recorded as the case's metric error by the study process
        if (cache.get(spec.label) or {}).get("key") != _cache_key(spec, output, case, references):
            return True
    return False


_loaded: dict[str, Study] = {}  # a metric worker's study, loaded once


def metrics_in_worker(study_path: str, output: str, case_id: str) -> None:
    """:func:`case_metrics` of one case in a worker process, for its cache (metrics.json): the study
    process then reads the values from there."""
    from .spec import load_study

    if study_path not in _loaded:
        _loaded[study_path] = load_study(study_path)
    study = _loaded[study_path]
    case = next(c for c in study.cases if c.case_id == case_id)
    case_metrics(study, Path(output), case, with_reference=True)


def result_rows(study: Study, output: Path, with_reference: bool = True, compute: bool = True) -> list[dict]:
    """A row per case that has an outcome (finished or failed); cases not run yet are left out."""
    rows = []
    for case in study.cases:
        outcome = outcome_of(output, case)
        if outcome is None:
            continue
        version, commit = identity_of(outcome)
        row = {"case": case.case_id, "name": case.name, "status": outcome["status"],
               "error": (outcome["error"] or "").splitlines()[0] if outcome["error"] else "",
               "wall_time": outcome["wall_time"], "schemelab_version": version, "schemelab_commit": commit,
               **{k: _cell(v) for k, v in case.parameters.items()}}
        if outcome["status"] == "completed":
            values, errors = case_metrics(study, output, case, with_reference, compute)
            row.update(values)
            if errors:
                row["metric_errors"] = "; ".join(errors)
        rows.append(row)
    return rows


def _cell(value):
    return json.dumps(value) if isinstance(value, (list, dict)) else value


def write_results(study: Study, output: Path, rows: list[dict]) -> Path:
    columns = list(FIXED_COLUMNS) + [k for k in study.parameter_keys]
    for row in rows:
        columns += [k for k in row if k not in columns]
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=columns, restval="")
    writer.writeheader()
    writer.writerows(rows)
    write_atomic(output / RESULTS, text.getvalue())
    return output / RESULTS


def read_results(output: Path) -> list[dict]:
    """results.csv with numbers parsed back (floats written with repr round-trip exactly; the case's
    identifying columns stay text, a commit of digits included)."""
    def parse(key, value):
        if key in CASE_COLUMNS and key != "wall_time":
            return value
        try:
            return float(value) if value not in ("", "True", "False") else value
        except ValueError:
            return value

    return [{k: parse(k, v) for k, v in row.items()} for row in read_table(Path(output) / RESULTS)]
