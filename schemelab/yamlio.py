"""Reading YAML safely: run configurations, study files and ``--set`` values.

The loader is PyYAML's safe loader with three guards:

- numbers written as ``1e-2`` (no dot) are floats, as in YAML 1.2, not the strings YAML 1.1
  makes of them;
- a document larger than :data:`MAX_DOCUMENT_BYTES`, or whose aliases expand to more than
  :data:`MAX_EXPANDED_NODES` values (a "billion laughs" bomb), is refused before anything reads it;
- a file that is not UTF-8 text, or not YAML, is a one-line :class:`~schemelab.errors.ConfigError`.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from .errors import ConfigError

MAX_DOCUMENT_BYTES = 4_000_000
MAX_EXPANDED_NODES = 200_000


class _Loader(yaml.SafeLoader):
    """The safe loader with YAML 1.2 floats (``1e-2``, ``5E3``)."""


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


def load_yaml(text: str, where: str):
    """Parse one YAML document; ``where`` names it in error messages (a file, ``--set key``)."""
    if len(text) > MAX_DOCUMENT_BYTES:
        raise ConfigError((where, f"is {len(text)} bytes; at most {MAX_DOCUMENT_BYTES} are read"))
    try:
        data = yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except yaml.YAMLError as exc:
        problem, mark = getattr(exc, "problem", None), getattr(exc, "problem_mark", None)
        detail = " ".join(str(problem or exc).split())
        if mark is not None:
            detail += f" (line {mark.line + 1}, column {mark.column + 1})"
        raise ConfigError((where, f"is not valid YAML: {detail}")) from None
    if _expanded_size(data, MAX_EXPANDED_NODES) > MAX_EXPANDED_NODES:
        raise ConfigError((where, f"expands to more than {MAX_EXPANDED_NODES} values (YAML aliases); "
                                  "write the configuration out without nested aliases"))
    return data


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
