"""Hook specifications: how a package adds step variants, models, study metrics and study jobs to schemelab.

A plugin is a module exposed through an entry point in the group ``schemelab``
(``[project.entry-points.schemelab]`` in its pyproject.toml) that implements one
or more of these hooks with ``@schemelab.hookimpl``. The built-in variants in
plugins/ are registered exactly this way.
"""

import pluggy

PROJECT = "schemelab"
ENTRY_POINT_GROUP = "schemelab"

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
        :class:`schemelab.metrics.Metric` and sets ``name``.
    """


@hookspec
def schemelab_register_jobs(register):
    """Register study jobs (what a case does: a run, a benchmark; ``base.job`` in a study file).

    :param register: call ``register(cls)`` once per job; ``cls`` subclasses
        :class:`schemelab.study.jobs.Job` and sets ``name``.
    """
