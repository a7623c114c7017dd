"""Declared options of a plugin variant: a dataclass whose fields are the accepted keys.

A variant declares ``class Options:`` as a dataclass; each field's type is checked
(``float`` accepts integers, ``Literal[...]`` lists its choices) and
``field(metadata={"doc": ..., "check": f})`` adds a documentation line and a check
``f(value) -> message or None`` for ranges and other constraints.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import types
import typing
from typing import Any, Literal

from .errors import did_you_mean

MAX_FLOAT = sys.float_info.max


def option(default: Any, doc: str, check=None, convert=None):
    """A dataclass field with a documentation line, an optional value check and an optional
    ``convert(value)`` applied once the value is accepted (the normal form the plugin reads)."""
    metadata = {"doc": doc, "check": check, "convert": convert}
    if isinstance(default, list):
        return dataclasses.field(default_factory=lambda: list(default), metadata=metadata)
    return dataclasses.field(default=default, metadata=metadata)


def default_of(f: dataclasses.Field):
    return f.default_factory() if f.default is dataclasses.MISSING else f.default


def describe_type(tp) -> str:
    origin = typing.get_origin(tp)
    if origin is Literal:
        return " | ".join(repr(a) for a in typing.get_args(tp))
    if origin in (typing.Union, types.UnionType):
        return " or ".join(describe_type(a) for a in typing.get_args(tp))
    if origin is list:
        (item,) = typing.get_args(tp)
        return f"list of {describe_type(item)}"
    if tp is type(None):
        return "null"
    return getattr(tp, "__name__", str(tp))


def _matches(value, tp) -> bool:
    origin = typing.get_origin(tp)
    if origin is Literal:
        return any(value == a and type(value) is type(a) for a in typing.get_args(tp))
    if origin in (typing.Union, types.UnionType):
        return any(_matches(value, a) for a in typing.get_args(tp))
    if origin is list:
        (item,) = typing.get_args(tp)
        return isinstance(value, list) and len(value) > 0 and all(_matches(v, item) for v in value)
    if tp is float:  # finite: no option means "infinitely many" or "not a number"
        return (isinstance(value, (int, float)) and not isinstance(value, bool) and abs(value) <= MAX_FLOAT
                and math.isfinite(value))
    if tp is int:
        return isinstance(value, int) and not isinstance(value, bool) and abs(value) < 2**63
    if tp is type(None):
        return value is None
    return isinstance(value, tp)


def _not_finite(value) -> bool:
    """Whether ``value`` is, or a list holds, a number that is not a finite float (nan, inf, a huge int)."""
    if isinstance(value, list):
        return any(_not_finite(v) for v in value)
    if isinstance(value, float):
        return not math.isfinite(value)
    return isinstance(value, int) and not isinstance(value, bool) and abs(value) > MAX_FLOAT


def parse_options(options_cls, values: dict, path: str):
    """Build ``options_cls`` from a mapping; returns ``(options, problems)``.

    ``problems`` is a list of ``(key path, message)``; on problems the returned
    options are ``None``.
    """
    fields = {f.name: f for f in dataclasses.fields(options_cls)}
    hints = typing.get_type_hints(options_cls)
    problems = []
    for key in values:
        if key not in fields:
            accepted = ", ".join(sorted(fields)) or "no options"
            problems.append((f"{path}.{key}", f"unknown option{did_you_mean(key, fields)}; accepted: {accepted}"))
    kwargs = {}
    for name, f in fields.items():
        if name not in values:
            if f.metadata.get("convert"):  # the default in the same normal form as a given value
                kwargs[name] = f.metadata["convert"](default_of(f))
            continue
        value = values[name]
        if isinstance(value, int) and not isinstance(value, bool) and hints[name] is float and abs(value) <= MAX_FLOAT:
            value = float(value)
        if not _matches(value, hints[name]):
            finite = " (finite numbers only)" if _not_finite(value) else ""
            problems.append((f"{path}.{name}", f"got {value!r}; expected {describe_type(hints[name])}{finite}"))
            continue
        check = f.metadata.get("check")
        message = check(value) if check else None
        if message:
            problems.append((f"{path}.{name}", f"got {value!r}; {message}"))
            continue
        convert = f.metadata.get("convert")
        kwargs[name] = convert(value) if convert else value
    if problems:
        return None, problems
    return options_cls(**kwargs), []


def describe_options(options_cls) -> list[tuple[str, str, Any, str]]:
    """``(name, type, default, doc)`` for each declared option."""
    hints = typing.get_type_hints(options_cls)
    return [
        (f.name, describe_type(hints[f.name]), default_of(f), f.metadata.get("doc", ""))
        for f in dataclasses.fields(options_cls)
    ]


def in_open_interval(lo: float, hi: float):
    return lambda v: None if lo < v < hi else f"must lie in ({lo}, {hi})"


def in_closed_interval(lo: float, hi: float):
    return lambda v: None if lo <= v <= hi else f"must lie in [{lo}, {hi}]"


def positive(v) -> str | None:
    return None if v > 0 else "must be positive"
