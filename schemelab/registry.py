"""The plugin manager and the registry of variants it fills.

Variants come only from entry points of the group ``schemelab`` (see
:mod:`schemelab.hookspecs`); nothing in a configuration is imported or evaluated.
"""

from __future__ import annotations

import importlib.metadata
from dataclasses import dataclass, field

import pluggy

from . import hookspecs
from .errors import DuplicatePluginError, PluginNotFound, did_you_mean
from .steps import STEP_KINDS, StepVariant

MODEL_KIND = "model"
METRIC_KIND = "metric"
JOB_KIND = "job"


def get_plugin_manager() -> pluggy.PluginManager:
    """A plugin manager with schemelab's hookspecs and every installed plugin loaded."""
    pm = pluggy.PluginManager(hookspecs.PROJECT)
    pm.add_hookspecs(hookspecs)
    pm.load_setuptools_entrypoints(hookspecs.ENTRY_POINT_GROUP)
    pm.check_pending()
    return pm


@dataclass
class Entry:
    cls: type
    provider: str


@dataclass
class Registry:
    """Registered plugins by kind (the four step kinds, ``model``, ``metric`` and ``job``) and name."""

    entries: dict[str, dict[str, Entry]] = field(default_factory=dict)

    def add(self, kind: str, cls: type, provider: str) -> None:
        by_name = self.entries.setdefault(kind, {})
        if cls.name in by_name:
            raise DuplicatePluginError(
                f"{kind} variant {cls.name!r} is registered twice: by {by_name[cls.name].provider} "
                f"and by {provider}; uninstall or rename one of them"
            )
        by_name[cls.name] = Entry(cls, provider)

    def names(self, kind: str) -> list[str]:
        return sorted(self.entries.get(kind, {}))

    def get(self, kind: str, name: str, path: str | None = None) -> type:
        try:
            return self.entries[kind][name].cls
        except (KeyError, TypeError):  # TypeError: a name that is not a string (a list, a mapping)
            known = ", ".join(self.names(kind)) or "none"
            raise PluginNotFound(
                (path or kind, f"unknown {kind} plugin {name!r}{did_you_mean(name, self.names(kind))}; "
                               f"registered: {known}")
            ) from None

    def provider(self, kind: str, name: str) -> str:
        return self.entries[kind][name].provider


def _provider_names(pm: pluggy.PluginManager) -> dict[int, str]:
    """``id(plugin)`` -> "project (entry point 'name')", or the plugin's name when it has no entry point.

    Each distribution's metadata is parsed once: pluggy's ``list_plugin_distinfo`` parses it again for
    every entry point (96 against 11 ms for the lab's 39)."""
    names = {id(plugin): pm.get_name(plugin) for plugin in pm.get_plugins()}
    named = set()
    for dist in importlib.metadata.distributions():
        entry_points = [ep.name for ep in dist.entry_points if ep.group == hookspecs.ENTRY_POINT_GROUP]
        project = dist.metadata["Name"] if entry_points else None
        for name in entry_points:
            plugin = pm.get_plugin(name)
            if plugin is not None and id(plugin) not in named:  # the first distribution, as pluggy loaded it
                names[id(plugin)] = f"{project} (entry point {name!r})"
                named.add(id(plugin))
    return names


def build_registry(pm: pluggy.PluginManager | None = None) -> Registry:
    """Ask every plugin to register its variants; a duplicate name is an error naming both."""
    pm = pm or get_plugin_manager()
    providers = _provider_names(pm)
    registry = Registry()

    def collect(hook, check):
        for impl in hook.get_hookimpls():
            provider = providers.get(id(impl.plugin), impl.plugin_name)

            def register(cls, provider=provider):
                kind = check(cls, provider)
                registry.add(kind, cls, provider)

            impl.function(register=register)

    def check_step(cls, provider):
        if not (isinstance(cls, type) and issubclass(cls, StepVariant) and cls.kind in STEP_KINDS):
            raise TypeError(f"{provider} registered {cls!r}, which is not a step variant class")
        missing = sorted(getattr(cls, "__abstractmethods__", ()))
        if missing:
            raise TypeError(f"{provider} registered {cls.__name__}, which does not implement "
                            f"{', '.join(missing)} (see schemelab.steps.{STEP_KINDS[cls.kind].__name__})")
        return cls.kind

    def check_model(cls, provider):
        from .model import Model

        if not (isinstance(cls, type) and issubclass(cls, Model)):
            raise TypeError(f"{provider} registered {cls!r}, which is not a Model subclass")
        return MODEL_KIND

    def check_metric(cls, provider):
        from .metrics import Metric

        if not (isinstance(cls, type) and issubclass(cls, Metric)):
            raise TypeError(f"{provider} registered {cls!r}, which is not a Metric subclass")
        return METRIC_KIND

    def check_job(cls, provider):
        from .study.jobs import Job

        if not (isinstance(cls, type) and issubclass(cls, Job)):
            raise TypeError(f"{provider} registered {cls!r}, which is not a study Job subclass")
        return JOB_KIND

    collect(pm.hook.schemelab_register_steps, check_step)
    collect(pm.hook.schemelab_register_models, check_model)
    collect(pm.hook.schemelab_register_metrics, check_metric)
    collect(pm.hook.schemelab_register_jobs, check_job)
    return registry


_cached: Registry | None = None


def get_registry(refresh: bool = False) -> Registry:
    """The registry of installed plugins, built once per process (``refresh`` rebuilds it)."""
    global _cached
    if _cached is None or refresh:
        _cached = build_registry()
    return _cached
