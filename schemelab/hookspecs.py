"""Hook specifications: how a package adds step variants, models, metrics, jobs, QP/LP back-ends and
scheme presets to schemelab.

A plugin is a module exposed through an entry point in the group ``schemelab``
(``[project.entry-points.schemelab]`` in its pyproject.toml) that implements one or more of these
hooks with ``@schemelab.hookimpl``. A plugin module may also list further plugin modules in a
module-level ``schemelab_plugins`` sequence of dotted names (as pytest's ``pytest_plugins``); they
are imported and registered in that order. The built-ins are registered exactly this way: one entry
point, the package ``schemelab_plugins``, whose ``schemelab_plugins`` lists one module per plugin.

Each hook receives ``register``, a callback taking one object of its kind (a class, or for a
back-end a :class:`~schemelab.backend.Backend` instance); the registry checks its type and
refuses a second object of the same kind and name, naming both providers.
"""

import pluggy

PROJECT = "schemelab"
ENTRY_POINT_GROUP = "schemelab"
#: module-level attribute of a plugin module that lists more plugin modules to register
PLUGIN_LIST = "schemelab_plugins"

hookspec = pluggy.HookspecMarker(PROJECT)
hookimpl = pluggy.HookimplMarker(PROJECT)


@hookspec
def schemelab_register_steps(register):
    """Register variants of the scheme's four steps.

    :param register: call ``register(cls)`` once per variant; ``cls`` subclasses one of
        :class:`schemelab.steps.VelocityProjection`, :class:`~schemelab.steps.Transport`,
        :class:`~schemelab.steps.CongestionProjection` or
        :class:`~schemelab.steps.Reconstruction` and sets ``name``.
    """


@hookspec
def schemelab_register_models(register):
    """Register whole models (the grid scheme, and e.g. Lagrangian or granular models).

    :param register: call ``register(cls)`` once per model; ``cls`` subclasses
        :class:`schemelab.model.Model` and sets ``name``.
    """


@hookspec
def schemelab_register_metrics(register):
    """Register study metrics (numbers computed from a case's outputs, columns of results.csv).

    :param register: call ``register(cls)`` once per metric; ``cls`` subclasses
        :class:`schemelab.metric.Metric` and sets ``name``.
    """


@hookspec
def schemelab_register_jobs(register):
    """Register study jobs (what a case does: a run, a benchmark; ``base.job`` in a study file).

    :param register: call ``register(cls)`` once per job; ``cls`` subclasses
        :class:`schemelab.job.Job` and sets ``name``.
    """


@hookspec
def schemelab_register_backends(register):
    """Register QP/LP back-ends (named in the ``backend`` options of steps and models).

    :param register: call ``register(backend)`` once per back-end; ``backend`` is a
        :class:`schemelab.backend.Backend` (its name, the packages it needs, what it solves,
        its tolerances and its ``solve``). Registration order is the order ``schemelab plugins``
        lists them in.
    """


@hookspec
def schemelab_register_presets(register):
    """Register scheme presets (``scheme: {preset: NAME}``).

    :param register: call ``register(cls)`` once per preset; ``cls`` subclasses
        :class:`schemelab.preset.Preset` and sets ``name`` and ``steps``.
    """
