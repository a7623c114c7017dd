"""Reading YAML safely: run configurations, study files and ``--set`` values.

The loader is PyYAML's safe loader (libyaml's parser where installed) with these guards:

- numbers written as ``1e-2`` (no dot) are floats, as in YAML 1.2, not the strings YAML 1.1
  makes of them;
- a document larger than :data:`MAX_DOCUMENT_BYTES`, nested deeper than :data:`MAX_DEPTH`, or
  whose aliases expand to more than :data:`MAX_EXPANDED_NODES` values beyond its own (a "billion
  laughs" bomb), is refused; depth and aliases are read from the parser's events before any value
  is built;
- a key repeated within one mapping is an error (YAML forbids it; PyYAML keeps the last);
- an integer beyond the range of a float (:data:`MAX_NUMBER`) is an error, since every number of a
  configuration ends up as a float or a machine integer;
- a file that is not UTF-8 text, or not YAML, is a one-line :class:`~schemelab.errors.ConfigError`.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import yaml

from .errors import ConfigError

MAX_DOCUMENT_BYTES = 4_000_000
MAX_EXPANDED_NODES = 200_000
MAX_DEPTH = 100
MAX_NUMBER = sys.float_info.max

_Base = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_Base):
    """The safe loader with YAML 1.2 floats (``1e-2``, ``5E3``), unique keys and bounded integers."""

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":  # ``<<``: merged keys may be overridden
                    continue
                key = self.construct_object(key_node, deep=True)
                try:
                    repeated = key in seen
                    seen.add(key)
                except TypeError:  # an unhashable key: SafeConstructor reports it
                    continue
                if repeated:
                    raise yaml.constructor.ConstructorError(None, None, f"duplicate key {key!r}",
                                                            key_node.start_mark)
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node):
        text = str(node.value)
        if sum(c.isdigit() for c in text) > 308 and not text.lstrip("+-").startswith(("0x", "0o", "0b")):
            raise yaml.constructor.ConstructorError(
                None, None, f"the integer of {len(text)} digits is out of range (at most about 1.8e308)",
                node.start_mark)
        value = super().construct_yaml_int(node)
        if abs(value) > MAX_NUMBER:
            raise yaml.constructor.ConstructorError(None, None, "the integer is out of range (at most about 1.8e308)",
                                                    node.start_mark)
        return value


_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _expanded_size(value, limit: int) -> int:
    """Number of values in ``value`` with aliases expanded, counted up to ``limit`` + 1."""
    count, stack = 0, [value]
    while stack and count <= limit:
        node = stack.pop()
        count += 1
        if isinstance(node, dict):
            stack.extend(node.keys())
            stack.extend(node.values())
        elif isinstance(node, list):
            stack.extend(node)
    return count


def _yaml_problem(exc: yaml.YAMLError) -> str:
    problem, mark = getattr(exc, "problem", None), getattr(exc, "problem_mark", None)
    detail = " ".join(str(problem or exc).split())
    if mark is not None:
        detail += f" (line {mark.line + 1}, column {mark.column + 1})"
    return detail


def _scan(text: str, where: str) -> tuple[int, int]:
    """Depth check over the parser's events; returns ``(values, aliases)`` of the document as written."""
    depth, values, aliases = 0, 0, 0
    for event in yaml.parse(text, Loader=_Base):
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            values += 1
            if depth > MAX_DEPTH:
                line = event.start_mark.line + 1 if event.start_mark else "?"
                raise ConfigError((where, f"is nested deeper than {MAX_DEPTH} levels (line {line}); "
                                          "a configuration needs a few"))
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1
        elif isinstance(event, yaml.ScalarEvent):
            values += 1
        elif isinstance(event, yaml.AliasEvent):
            aliases += 1
    return values, aliases


def load_yaml(text: str, where: str):
    """Parse one YAML document; ``where`` names it in error messages (a file, ``--set key``)."""
    if len(text) > MAX_DOCUMENT_BYTES:
        raise ConfigError((where, f"is {len(text)} bytes; at most {MAX_DOCUMENT_BYTES} are read"))
    try:
        values, aliases = _scan(text, where)
        data = yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except yaml.YAMLError as exc:
        raise ConfigError((where, f"is not valid YAML: {_yaml_problem(exc)}")) from None
    except RecursionError:  # the depth scan bounds nesting; kept as the last guard
        raise ConfigError((where, f"is nested too deeply; at most {MAX_DEPTH} levels are read")) from None
    if aliases and _expanded_size(data, values + MAX_EXPANDED_NODES) > values + MAX_EXPANDED_NODES:
        raise ConfigError((where, f"expands to more than {MAX_EXPANDED_NODES} values beyond those written "
                                  f"through its {aliases} YAML aliases; write the configuration out without nested aliases"))
    return data


def check_numbers(data, where: str = "") -> None:
    """Refuse integers beyond a float's range anywhere in ``data`` (a configuration given as a dict),
    naming the first one's key path; YAML text is checked by :func:`load_yaml` as it is read."""
    stack = [(where, data)]
    while stack:
        path, node = stack.pop()
        if isinstance(node, dict):
            stack.extend((f"{path}.{k}" if path else str(k), v) for k, v in node.items())
        elif isinstance(node, (list, tuple)):
            stack.extend((f"{path}[{n}]", v) for n, v in enumerate(node))
        elif isinstance(node, int) and not isinstance(node, bool) and abs(node) > MAX_NUMBER:
            raise ConfigError((path, f"an integer of {len(str(abs(node)))} digits is out of range "
                                     "(at most about 1.8e308)"))


def read_yaml_file(path, what: str = "file"):
    """Load a YAML file (UTF-8); a missing, unreadable or invalid file is a ConfigError naming it."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(("", f"{what} {str(path)!r} does not exist" if not path.exists()
                           else f"{what} {str(path)!r} is not a file"))
    if path.stat().st_size > MAX_DOCUMENT_BYTES:
        raise ConfigError(("", f"{path} is {path.stat().st_size} bytes; at most {MAX_DOCUMENT_BYTES} are read"))
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(("", f"{path} is not UTF-8 text (byte {exc.start}); save it as UTF-8")) from None
    except OSError as exc:
        raise ConfigError(("", f"cannot read {path}: {exc.strerror}")) from None
    return load_yaml(text, str(path))


def dump_yaml(data) -> str:
    return yaml.safe_dump(data, sort_keys=False)
