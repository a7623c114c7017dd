"""The lab's schema mechanism: a dataclass whose fields are the accepted keys of a mapping.

A variant declares ``class Options:`` as a dataclass; each field's type is checked (``float``
accepts integers and only finite values, ``Literal[...]`` lists its choices, ``X | Y`` either,
``list[X]`` a non-empty list of X, ``dict[str, X]`` a non-empty mapping of names to X) and
:func:`option` adds a documentation line, a check ``f(value) -> message or None`` for ranges and
other constraints, and a conversion to a normal form.
A field whose type is itself such a dataclass, or a list of them, is a nested mapping (a list of
mappings), read with the same rules under its key path (``report.tables[0].columns``), and so is
each entry of a ``dict[str, X]`` (``sweep.product.domain.h``) or of a list of them; a union of a
list and a mapping type is read as the one the value is; ``Annotated[tp, "words"]`` names tp in
messages. A field declared with :func:`required` has no default. Every problem is returned at once,
one line each with its key path, what was found and what is accepted, with a did-you-mean for a
misspelt key. The configuration's sections, the options of steps, metrics, models and jobs, granular
groups and a study file (its cases, sweep, exclude, metrics and report) are read this way.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import types
import typing
from typing import Any, Literal

from .errors import ConfigError, did_you_mean

MAX_FLOAT = sys.float_info.max


class _Required:
    def __repr__(self) -> str:
        return "required"


REQUIRED = _Required()  # the default of a field that must be given (see :func:`required`)


def required(doc: str, check=None, missing: str = ""):
    """A field that must be given: ``missing`` is the message when it is not (default: what its type is)."""
    return dataclasses.field(default=REQUIRED, metadata={"doc": doc, "check": check, "convert": None,
                                                        "missing": missing})


def option(default: Any, doc: str, check=None, convert=None):
    """A dataclass field with a documentation line, an optional value check and an optional
    ``convert(value)`` applied once the value is accepted (the normal form the plugin reads)."""
    metadata = {"doc": doc, "check": check, "convert": convert}
    if isinstance(default, (list, dict)):
        return dataclasses.field(default_factory=lambda: type(default)(default), metadata=metadata)
    return dataclasses.field(default=default, metadata=metadata)


def default_of(f: dataclasses.Field):
    return f.default_factory() if f.default is dataclasses.MISSING else f.default


def _is_schema(tp) -> bool:
    return isinstance(tp, type) and dataclasses.is_dataclass(tp)


def _schema_of(tp):
    """The dataclass of a nested mapping's type (``X`` or ``X | None``), else None."""
    if _is_schema(tp):
        return tp
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        schemas = [a for a in typing.get_args(tp) if _is_schema(a)]
        others = [a for a in typing.get_args(tp) if not _is_schema(a)]
        if len(schemas) == 1 and others == [type(None)]:
            return schemas[0]
    return None


def _tagged(tp) -> tuple | None:
    """The dataclasses of a union of them (``A | B``), told apart by their first field, a ``Literal``
    (``shape: Literal["box"]``): a tagged union; else None."""
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        args = typing.get_args(tp)
        if len(args) > 1 and all(_is_schema(a) for a in args):
            return args
    return None


def _schema_list(tp):
    """The item type of a ``list[X]`` whose X is a dataclass or a tagged union of them, else None."""
    if typing.get_origin(tp) is list:
        (item,) = typing.get_args(tp)
        return item if _is_schema(item) or _tagged(item) else None
    return None


def _bare(tp):
    """``tp`` without its ``Annotated[tp, "words"]`` (the words that name it in messages)."""
    return typing.get_args(tp)[0] if typing.get_origin(tp) is typing.Annotated else tp


def _words(tp) -> str | None:
    """The words given with ``Annotated[tp, "words"]``, else None."""
    if typing.get_origin(tp) is typing.Annotated:
        return next((m for m in tp.__metadata__ if isinstance(m, str)), None)
    return None


def _mapping_of(tp):
    """The value type X of a ``dict[str, X]``, else None."""
    tp = _bare(tp)
    if typing.get_origin(tp) is dict:
        key, item = typing.get_args(tp)
        return item
    return None


def _structured(tp) -> bool:
    """Whether values of ``tp`` are read entry by entry, each problem under its own key path: a
    dataclass, a tagged union, a ``dict[str, X]``, a list of such, or a union holding one."""
    tp = _bare(tp)
    if _is_schema(tp) or _tagged(tp) or _mapping_of(tp) is not None:
        return True
    origin = typing.get_origin(tp)
    if origin is list:
        return _structured(typing.get_args(tp)[0])
    if origin in (typing.Union, types.UnionType):
        return any(_structured(a) for a in typing.get_args(tp))
    return False


def _container(tp):
    """The Python type a value of ``tp`` must be to be read as ``tp``: dict, list, or None (a leaf)."""
    tp = _bare(tp)
    if _is_schema(tp) or _tagged(tp) or _mapping_of(tp) is not None or tp is dict:
        return dict
    return list if typing.get_origin(tp) is list else None


def _read(tp, value, path: str, noun: str, entry: bool):
    """``(value, problems)`` for ``value`` read as ``tp`` at ``path``; ``entry``: an entry of a list or a
    mapping, whose mismatch reads "expected ..., got ..." (a field's reads "got ...; expected ...")."""
    words, tp = expected(tp), _bare(tp)
    if value is None and typing.get_origin(tp) in (typing.Union, types.UnionType) and type(None) in typing.get_args(tp):
        return None, []
    if _schema_of(tp) is not None or _tagged(tp):
        return parse_item(_schema_of(tp) or tp, value, path, noun)
    if typing.get_origin(tp) in (typing.Union, types.UnionType) and _structured(tp):
        fitting = [a for a in typing.get_args(tp) if _container(a) is not None and isinstance(value, _container(a))]
        if len(fitting) == 1 and _structured(fitting[0]):
            return _read(fitting[0], value, path, noun, entry)
        if not any(_matches(value, a) for a in typing.get_args(tp)):
            return None, [(path, f"expected {words}, got {value!r}")]
        return value, []
    item = _mapping_of(tp)
    if item is not None:
        if not isinstance(value, dict) or not value or not all(isinstance(k, str) for k in value):
            return None, [(path, f"expected {words}, got {value!r}")]
        parsed = {k: _read(item, v, _at(path, k), noun, True) for k, v in value.items()}
        problems = [p for _, ps in parsed.values() for p in ps]
        return (None if problems else {k: v for k, (v, _) in parsed.items()}), problems
    if typing.get_origin(tp) is list and _structured(typing.get_args(tp)[0]):
        if not isinstance(value, list) or not value:
            return None, [(path, f"expected {words}, got {value!r}")]
        parsed = [_read(typing.get_args(tp)[0], v, f"{path}[{n}]", noun, True) for n, v in enumerate(value)]
        problems = [p for _, ps in parsed for p in ps]
        return (None if problems else [v for v, _ in parsed]), problems
    given_value = value
    if isinstance(value, int) and not isinstance(value, bool) and tp is float and abs(value) <= MAX_FLOAT:
        value = float(value)
    if not _matches(value, tp):
        words += " (finite numbers only)" if _not_finite(value) else ""
        return None, [(path, f"expected {words}, got {given_value!r}" if entry
                       else f"got {given_value!r}; expected {words}")]
    return value, []


def parse_item(tp, value, path: str, noun: str = "key"):
    """A mapping of type ``tp``: a dataclass, or a tagged union (its tag picks the dataclass); returns
    ``(parsed, problems)`` as :func:`parse_options` does."""
    classes = _tagged(tp)
    if classes is None:
        return parse_options(tp, value, path, noun)
    tag = dataclasses.fields(classes[0])[0].name
    choices = {typing.get_args(typing.get_type_hints(c)[tag])[0]: c for c in classes}
    if not isinstance(value, dict):
        return None, [(path, f"expected a mapping with a {tag} ({', '.join(choices)}), got {value!r}")]
    name = value.get(tag)
    if not isinstance(name, str) or name not in choices:
        return None, [(_at(path, tag), f"got {name!r}{did_you_mean(name, choices)}; accepted: {', '.join(choices)}")]
    return parse_options(choices[name], value, path, noun)


def describe_type(tp) -> str:
    if _words(tp):
        return _words(tp)
    tp = _bare(tp)
    if tp is Any:
        return "see its documentation"
    if _tagged(tp):
        tag = dataclasses.fields(_tagged(tp)[0])[0].name
        return f"a mapping with a {tag} (" + ", ".join(typing.get_args(typing.get_type_hints(c)[tag])[0]
                                                      for c in _tagged(tp)) + ")"
    if _schema_list(tp) is not None and _tagged(_schema_list(tp)):
        return f"a list of mappings with a {describe_type(_schema_list(tp)).removeprefix('a mapping with a ')}"
    if _schema_of(tp) is not None and not _is_schema(tp):
        return f"{describe_type(_schema_of(tp))} or null"
    if _is_schema(tp):
        return f"a mapping ({', '.join(f.name for f in dataclasses.fields(tp))})"
    if _schema_list(tp) is not None:
        return f"a list of mappings ({', '.join(f.name for f in dataclasses.fields(_schema_list(tp)))})"
    if _mapping_of(tp) is not None:
        return f"a mapping of names to {expected(_mapping_of(tp))}"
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


_WORDS = {float: ("a finite number", "finite numbers"), int: ("an integer", "integers"), str: ("a string", "strings"),
          bool: ("true or false", "true or false"), type(None): ("null", "nulls"), dict: ("a mapping", "mappings"),
          Any: ("a value", "values")}


def expected(tp) -> str:
    """What a value of type ``tp`` is, in the words of an error message ("a list of finite numbers")."""
    if _words(tp):
        return _words(tp)
    tp = _bare(tp)
    origin = typing.get_origin(tp)
    if _is_schema(tp) or _schema_list(tp) is not None or origin is Literal:
        return describe_type(tp)
    if _mapping_of(tp) is not None:
        item = _mapping_of(tp)
        return "a non-empty mapping" if item is Any else f"a non-empty mapping of names to {expected(item)}"
    if origin in (typing.Union, types.UnionType):
        return " or ".join(expected(a) for a in typing.get_args(tp))
    if origin is list:
        (item,) = typing.get_args(tp)
        if item in _WORDS:
            return f"a non-empty list of {_WORDS[item][1]}"
        return f"a non-empty list, each {expected(item)}" if _structured(item) else f"a non-empty list of {describe_type(item)}"
    return _WORDS.get(tp, (describe_type(tp),))[0]


def _matches(value, tp) -> bool:
    tp = _bare(tp)
    if tp is Any:  # a key whose content is checked by the reader of the section (a study's sweep)
        return True
    origin = typing.get_origin(tp)
    if origin is Literal:
        return any(value == a and type(value) is type(a) for a in typing.get_args(tp))
    if origin in (typing.Union, types.UnionType):
        return any(_matches(value, a) for a in typing.get_args(tp))
    if origin is list:
        (item,) = typing.get_args(tp)
        return isinstance(value, list) and len(value) > 0 and all(_matches(v, item) for v in value)
    if origin is dict:
        return isinstance(value, dict) and len(value) > 0 and all(isinstance(k, str) and _matches(v, _mapping_of(tp))
                                                                  for k, v in value.items())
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


def _at(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def parse_options(options_cls, values: dict, path: str, noun: str = "option"):
    """Build ``options_cls`` from a mapping; returns ``(options, problems)``.

    ``problems`` is a list of ``(key path, message)``; on problems the returned options are ``None``.
    ``noun`` names a key in the messages ("unknown option", or "unknown key" for an input section).
    """
    kwargs, problems = parse_fields(options_cls, values, path, noun)
    if problems:
        return None, problems
    return options_cls(**kwargs), []


def parse_fields(options_cls, values: dict, path: str, noun: str = "option"):
    """The fields of ``options_cls`` that read well, as a mapping, and every problem: ``(fields,
    problems)``. For a reader that goes on with the good fields, to report the problems its own
    checks find in them beside the schema's (a study file's)."""
    fields = {f.name: f for f in dataclasses.fields(options_cls)}
    hints = typing.get_type_hints(options_cls, include_extras=True)
    problems = []
    if not isinstance(values, dict):
        return {}, [(path, f"expected {describe_type(options_cls)}, got {values!r}")]
    for key in values:
        if key not in fields:
            accepted = ", ".join(fields) if noun != "option" else ", ".join(sorted(fields)) or "no options"
            problems.append((_at(path, key), f"unknown {noun}{did_you_mean(key, fields)}; accepted: {accepted}"))
    kwargs = {}
    for name, f in fields.items():
        if name not in values:
            if f.default is REQUIRED:
                problems.append((_at(path, name), f.metadata.get("missing") or f"missing ({describe_type(hints[name])})"))
            elif f.metadata.get("convert"):  # the default in the same normal form as a given value
                kwargs[name] = f.metadata["convert"](default_of(f))
            continue
        value, found = _read(hints[name], values[name], _at(path, name), noun, False)
        if found:
            problems += found
            continue
        check = f.metadata.get("check")
        message = check(value) if check and value is not None else None
        if message:
            problems.append((_at(path, name), f"got {values[name]!r}; {message}"))
            continue
        convert = f.metadata.get("convert")
        kwargs[name] = convert(value) if convert else value
    return kwargs, problems


def read_options(options_cls, values: dict, path: str, noun: str = "option"):
    """:func:`parse_options` for a reader that stops at the first bad section: the options, or a
    :class:`~schemelab.errors.ConfigError` with every problem."""
    options, problems = parse_options(options_cls, values, path, noun)
    if problems:
        raise ConfigError(problems)
    return options


def given(options) -> dict:
    """The fields of parsed ``options`` as a plain mapping, nested schemas and lists of them included,
    without the optional fields left at None (so ``key in mapping`` says whether it was given)."""
    out = {}
    for f in dataclasses.fields(options):
        value = getattr(options, f.name)
        if dataclasses.is_dataclass(value):
            value = given(value)
        elif isinstance(value, list) and value and dataclasses.is_dataclass(value[0]):
            value = [given(v) for v in value]
        if value is not None:
            out[f.name] = value
    return out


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
