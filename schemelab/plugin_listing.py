"""What the registry holds, as ``schemelab plugins`` lists it and as the documentation's reference page
(docs/reference/plugins.md) shows it: every model, step variant, metric and job with its summary,
dimensions, default, provider and options, and every QP/LP back-end.

The reference page is generated, never written by hand (``schemelab plugins --format markdown``), and a
test fails when the committed page and the registry disagree, so an option's description lives once,
in the code.
"""

from __future__ import annotations

from .options import describe_options


def listing() -> dict[str, list[dict]]:
    """kind -> one dict per registered plugin: name, summary, dimensions (step variants), default,
    provider and options (``(name, type, default, doc)``)."""
    from .registry import JOB_KIND, METRIC_KIND, MODEL_KIND, PRESET_KIND, get_registry
    from .steps import STEP_KINDS

    registry = get_registry()
    # kind -> the plugins that are a default: the marked model, job and preset, the default steps of models
    defaults: dict[str, set] = {kind: {registry.default(kind)} for kind in (MODEL_KIND, JOB_KIND, PRESET_KIND)}
    for model in registry.names(MODEL_KIND):
        for kind, name in registry.get(MODEL_KIND, model).default_variants(registry).items():
            defaults.setdefault(kind, set()).add(name)
    out = {}
    for kind in (MODEL_KIND, *STEP_KINDS, PRESET_KIND, METRIC_KIND, JOB_KIND):
        out[kind] = []
        for name in registry.names(kind):
            cls = registry.get(kind, name)
            out[kind].append({
                "name": name, "summary": cls.summary, "default": name in defaults.get(kind, ()),
                "dimensions": tuple(cls.dimensions) if kind in STEP_KINDS else (),
                "provider": registry.provider(kind, name),
                "options": describe_options(cls.Options) if kind in (*STEP_KINDS, METRIC_KIND) else [],
            })
    return out


TITLES = {"model": "Models", "velocity_projection": "Step 1: velocity projection", "transport": "Step 2: transport",
          "congestion_projection": "Step 3: congestion projection", "reconstruction": "Step 4: reconstruction",
          "preset": "Scheme presets", "metric": "Metrics (studies)", "job": "Jobs (studies)"}
KEYS = {"model": "`model: NAME`", "velocity_projection": "`scheme.velocity_projection.plugin: NAME`",
        "transport": "`scheme.transport.plugin: NAME`", "congestion_projection": "`scheme.congestion_projection.plugin: NAME`",
        "reconstruction": "`scheme.reconstruction.plugin: NAME`", "metric": "`metrics: [{metric: NAME, ...}]`",
        "preset": "`scheme: {preset: NAME}` (any step named beside it replaces the preset's)",
        "job": "`base: {job: NAME, ...}`"}


def _cell(text) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown(entries: dict[str, list[dict]]) -> str:
    """The reference page: one section per kind, a table of the lab's own plugins (a third party's are
    left out, so that the page does not depend on what else is installed), then each one's options."""
    from . import backends

    lines = ["# Reference: plugins and options", "",
             "Generated from the registry by `schemelab plugins --format markdown`; do not edit by hand "
             "(`tests/test_docs.py` fails when this page and the code disagree).", ""]
    for kind, plugins in entries.items():
        plugins = [p for p in plugins if p["provider"].split(" ")[0] == "schemelab"]  # the lab's own
        lines += [f"## {TITLES.get(kind, kind)}", "", f"Chosen with {KEYS.get(kind, kind)}.", "",
                  "| name | dimensions | summary |", "| --- | --- | --- |"]
        for plugin in plugins:
            name = f"`{plugin['name']}`" + (" (default)" if plugin["default"] else "")
            dims = ", ".join(f"{d}D" for d in plugin["dimensions"]) or "–"
            lines.append(f"| {name} | {dims} | {_cell(plugin['summary'])} |")
        lines.append("")
        for plugin in plugins:
            if not plugin["options"]:
                continue
            lines += [f"### `{plugin['name']}` options", "", "| option | type | default | meaning |",
                      "| --- | --- | --- | --- |"]
            lines += [f"| `{option}` | {_cell(type_name)} | `{value!r}` | {_cell(doc)} |"
                      for option, type_name, value, doc in plugin["options"]]
            lines.append("")
    lines += ["## QP and LP back-ends", "",
              "Named in a `backend:` option (a name, or a fallback chain tried in order); "
              "`schemelab plugins` says which are installed.", "",
              "| name | solves | summary |", "| --- | --- | --- |"]
    lines += [f"| `{name}` | {', '.join(k.upper() for k in backend.solves)} | {_cell(backend.summary)} |"
              for name, backend in backends.registered().items()]
    return "\n".join(lines) + "\n"
