"""The plugin manager and the registry it fills: one table of kinds, each with its hook and base type.

Plugins come from entry points of the group ``schemelab`` and from the module lists those plugins
give (``schemelab_plugins``, see :mod:`schemelab.hookspecs`); nothing in a configuration is imported
or evaluated. The registry imports only the interfaces (leaf modules), never the runner or the
study code, so building it costs the plugins' own imports and nothing else.
"""

from __future__ import annotations

import importlib
import importlib.metadata
from collections.abc import Callable
from dataclasses import dataclass, field

import pluggy

from . import hookspecs
from .backend import Backend
from .errors import DuplicatePluginError, PluginNotFound, did_you_mean
from .job import Job
from .metric import Metric
from .model import Model
from .preset import Preset
from .steps import STEP_KINDS, StepVariant

MODEL_KIND = "model"
METRIC_KIND = "metric"
JOB_KIND = "job"
BACKEND_KIND = "backend"
PRESET_KIND = "preset"


@dataclass(frozen=True)
class Kind:
    """One row of the table: the hook that registers objects of a kind and the type they must have.

    ``kind_of`` gives the registry kind of an accepted object (the step hook serves four kinds);
    ``instances``: the hook registers instances of ``base`` rather than subclasses."""

    hook: str
    base: type
    kind_of: Callable[[object], str]
    instances: bool = False


KINDS = (
    Kind("schemelab_register_steps", StepVariant, lambda cls: cls.kind),
    Kind("schemelab_register_models", Model, lambda cls: MODEL_KIND),
    Kind("schemelab_register_metrics", Metric, lambda cls: METRIC_KIND),
    Kind("schemelab_register_jobs", Job, lambda cls: JOB_KIND),
    Kind("schemelab_register_backends", Backend, lambda backend: BACKEND_KIND, instances=True),
    Kind("schemelab_register_presets", Preset, lambda cls: PRESET_KIND),
)


def _register_listed(pm: pluggy.PluginManager, plugin, listed_by: dict[str, object]) -> None:
    """Import and register the modules a plugin lists in ``schemelab_plugins``, depth first."""
    for name in getattr(plugin, hookspecs.PLUGIN_LIST, ()):
        if pm.get_plugin(name) is not None:
            continue
        module = importlib.import_module(name)
        pm.register(module, name)
        listed_by[name] = plugin
        _register_listed(pm, module, listed_by)


def get_plugin_manager() -> tuple[pluggy.PluginManager, dict[str, object]]:
    """A plugin manager with schemelab's hookspecs and every installed plugin loaded, and for each
    plugin registered from a module list the plugin that listed it."""
    pm = pluggy.PluginManager(hookspecs.PROJECT)
    pm.add_hookspecs(hookspecs)
    pm.load_setuptools_entrypoints(hookspecs.ENTRY_POINT_GROUP)
    listed_by: dict[str, object] = {}
    for plugin in list(pm.get_plugins()):
        _register_listed(pm, plugin, listed_by)
    pm.check_pending()
    return pm, listed_by


@dataclass
class Entry:
    obj: object  # a class, or a Backend instance
    provider: str


@dataclass
class Registry:
    """Registered plugins by kind (the four step kinds, ``model``, ``metric``, ``job``, ``backend``,
    ``preset``) and name, in registration order."""

    entries: dict[str, dict[str, Entry]] = field(default_factory=dict)

    def add(self, kind: str, obj, provider: str) -> None:
        by_name = self.entries.setdefault(kind, {})
        if obj.name in by_name:
            raise DuplicatePluginError(
                f"{kind} plugin {obj.name!r} is registered twice: by {by_name[obj.name].provider} "
                f"and by {provider}; uninstall or rename one of them"
            )
        if getattr(obj, "default", False) is True and self.default(kind) is not None:
            raise DuplicatePluginError(
                f"{kind} plugins {self.default(kind)!r} ({self.provider(kind, self.default(kind))}) and "
                f"{obj.name!r} ({provider}) both say they are the default; only one may"
            )
        by_name[obj.name] = Entry(obj, provider)

    def names(self, kind: str) -> list[str]:
        return sorted(self.entries.get(kind, {}))

    def ordered(self, kind: str) -> list[str]:
        """The names of ``kind`` in registration order (the back-ends' order of preference)."""
        return list(self.entries.get(kind, {}))

    def default(self, kind: str) -> str | None:
        """The plugin of ``kind`` whose class says ``default = True``, if any."""
        for name, entry in self.entries.get(kind, {}).items():
            if getattr(entry.obj, "default", False) is True:
                return name
        return None

    def get(self, kind: str, name: str, path: str | None = None):
        try:
            return self.entries[kind][name].obj
        except (KeyError, TypeError):  # TypeError: a name that is not a string (a list, a mapping)
            known = ", ".join(self.names(kind)) or "none"
            raise PluginNotFound(
                (path or kind, f"unknown {kind} plugin {name!r}{did_you_mean(name, self.names(kind))}; "
                               f"registered: {known}")
            ) from None

    def provider(self, kind: str, name: str) -> str:
        return self.entries[kind][name].provider

    def model_of(self, config: dict) -> type:
        """The model class a (resolved) run configuration names, or the default model."""
        return self.get(MODEL_KIND, config.get("model", self.default(MODEL_KIND)), "model")


def _provider_names(pm: pluggy.PluginManager, listed_by: dict[str, object]) -> dict[int, str]:
    """``id(plugin)`` -> "project (entry point 'name')", "project (module 'dotted.name')" for a module
    listed by such a plugin, or the plugin's name otherwise.

    Each distribution's metadata is parsed once: pluggy's ``list_plugin_distinfo`` parses it again for
    every entry point."""
    names = {id(plugin): pm.get_name(plugin) for plugin in pm.get_plugins()}
    projects: dict[int, str] = {}
    for dist in importlib.metadata.distributions():
        entry_points = [ep.name for ep in dist.entry_points if ep.group == hookspecs.ENTRY_POINT_GROUP]
        for name in entry_points:
            plugin = pm.get_plugin(name)
            if plugin is not None and id(plugin) not in projects:  # the first distribution, as pluggy loaded it
                projects[id(plugin)] = dist.metadata["Name"]
                names[id(plugin)] = f"{dist.metadata['Name']} (entry point {name!r})"
    for name, parent in listed_by.items():
        root = parent
        while pm.get_name(root) in listed_by:
            root = listed_by[pm.get_name(root)]
        names[id(pm.get_plugin(name))] = f"{projects.get(id(root), pm.get_name(root))} (module {name!r})"
    return names


def _register_callback(kind: Kind, registry: Registry, provider: str):
    """The typed ``register`` a plugin's hook gets: refuses an object that is not of the kind."""

    def register(obj) -> None:
        if kind.instances:
            ok = isinstance(obj, kind.base)
        else:
            ok = isinstance(obj, type) and issubclass(obj, kind.base)
        if not ok:
            what = f"a {kind.base.__name__}" if kind.instances else f"a {kind.base.__name__} subclass"
            raise TypeError(f"{provider} registered {obj!r} through {kind.hook}, which is not {what} "
                            f"(see {kind.base.__module__}.{kind.base.__name__})")
        if kind.base is StepVariant and obj.kind not in STEP_KINDS:
            raise TypeError(f"{provider} registered {obj!r}, whose kind {obj.kind!r} is not a step kind")
        missing = sorted(getattr(obj, "__abstractmethods__", ()))
        if missing:
            base = STEP_KINDS[obj.kind] if kind.base is StepVariant else kind.base
            raise TypeError(f"{provider} registered {obj.__name__}, which does not implement "
                            f"{', '.join(missing)} (see {base.__module__}.{base.__name__})")
        if not isinstance(getattr(obj, "name", None), str) or not obj.name:
            raise TypeError(f"{provider} registered {obj!r} without a name")
        registry.add(kind.kind_of(obj), obj, provider)

    return register


def build_registry(pm: pluggy.PluginManager | None = None) -> Registry:
    """Ask every plugin to register its objects, kind by kind; a duplicate name is an error naming both."""
    listed_by: dict[str, object] = {}
    if pm is None:
        pm, listed_by = get_plugin_manager()
    providers = _provider_names(pm, listed_by)
    registry = Registry()
    for kind in KINDS:
        for impl in getattr(pm.hook, kind.hook).get_hookimpls():  # in registration order
            provider = providers.get(id(impl.plugin), impl.plugin_name)
            impl.function(register=_register_callback(kind, registry, provider))
    return registry


_cached: Registry | None = None


def get_registry(refresh: bool = False) -> Registry:
    """The registry of installed plugins, built once per process (``refresh`` rebuilds it)."""
    global _cached
    if _cached is None or refresh:
        _cached = build_registry()
    return _cached
