"""The scheme preset interface: a named choice of the four steps (``scheme: {preset: NAME}``).

A preset subclasses :class:`Preset`, sets ``name``, ``summary`` and ``steps`` (step kind -> the
variant's name, or a mapping with ``plugin`` and its options), and registers through the hook
``schemelab_register_presets``. A configuration may still name any step beside its preset; that
step's entry replaces the preset's. The built-ins live in plugins/presets/. This module is a leaf.
"""

from __future__ import annotations

from typing import ClassVar


class Preset:
    """A named combination of step variants. ``default``: the preset a configuration gets when its
    ``scheme`` section names none (one registered preset at most says so)."""

    name: ClassVar[str]
    summary: ClassVar[str] = ""
    default: ClassVar[bool] = False
    #: step kind -> variant name, or {"plugin": name, option: value, ...}
    steps: ClassVar[dict[str, str | dict]] = {}

    @classmethod
    def entry(cls, kind: str) -> dict:
        """The preset's entry for ``kind`` as a mapping ``{"plugin": name, option: value, ...}``."""
        step = cls.steps[kind]
        return {"plugin": step} if isinstance(step, str) else dict(step)
