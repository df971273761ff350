"""YAML reading for data files, with YAML 1.2 booleans.

PyYAML follows YAML 1.1, where the bare words ``on``, ``off``, ``yes`` and ``no`` are
booleans. Scene files use ``on:`` as a key (``on: table_1``, ``state: {on: true}``), so
only ``true``/``false`` are booleans here.

:class:`FieldReader` is the one set of field checks the data loaders (scenes, categories,
instructions) validate a parsed document with.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from coactive_torch.errors import DataError

ID_PATTERN = re.compile(r"^[a-z][a-z0-9_]*$")
"""What an id in a data file looks like."""


class DataLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` whose booleans are only ``true`` and ``false``."""


DataLoader.yaml_implicit_resolvers = {
    key: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:bool"]
    for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
DataLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool",
    re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"),
)


def parse_yaml(text: str, file: str | Path = "<string>") -> Any:
    """Parse YAML text; a syntax error becomes a :class:`DataError` naming ``file``."""
    try:
        return yaml.load(text, Loader=DataLoader)  # DataLoader is a SafeLoader
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "<file>"
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise DataError(file, where, f"not valid YAML: {problem}") from None


def read_yaml(path: str | Path) -> Any:
    """Read and parse a YAML file; missing or unparsable files raise :class:`DataError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(path, "<file>", "file not found") from None
    except (UnicodeDecodeError, IsADirectoryError) as exc:
        raise DataError(path, "<file>", f"cannot read: {exc}") from None
    return parse_yaml(text, path)


class FieldReader:
    """Checked access to a parsed data file's fields.

    Every problem is a :class:`DataError` naming the file and the dotted field path (scene, category
    and instruction files).
    """

    def __init__(self, file: str) -> None:
        self.file = file

    def fail(self, field: str, problem: str) -> DataError:
        """The error to raise for ``problem`` at ``field``."""
        return DataError(self.file, field, problem)

    def mapping(self, value: Any, field: str) -> Mapping[str, Any]:
        """``value``, checked to be a mapping."""
        if not isinstance(value, Mapping):
            raise self.fail(field, f"expected a mapping, got {type(value).__name__}")
        return value

    def require(
        self, m: Mapping[str, Any], key: str, field: str, *, allow_none: bool = False
    ) -> Any:
        """``m[key]``; a missing value is an error.

        Missing includes ``None`` unless ``allow_none``, and ``m`` not being a mapping.
        """
        if not isinstance(m, Mapping) or key not in m or (m[key] is None and not allow_none):
            raise self.fail(f"{field}.{key}" if field else key, "missing required field")
        return m[key]

    def no_unknown(self, m: Mapping[str, Any], allowed: set[str], field: str) -> None:
        """Fail if ``m`` has a key not in ``allowed``."""
        unknown = sorted(set(m) - allowed)
        if unknown:
            where = f"{field}.{unknown[0]}" if field else unknown[0]
            raise self.fail(where, f"unknown field (allowed: {', '.join(sorted(allowed))})")

    def number(self, value: Any, field: str) -> float:
        """``value`` as a finite float (a bool is not a number)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(field, f"expected a number, got {value!r}")
        if not math.isfinite(float(value)):
            raise self.fail(field, f"expected a finite number, got {value!r}")
        return float(value)

    def numbers(self, value: Any, field: str, lengths: Sequence[int]) -> list[float]:
        """``value`` as a list of finite floats, of one of the ``lengths``."""
        if not isinstance(value, Sequence) or isinstance(value, str) or len(value) not in lengths:
            want = " or ".join(str(n) for n in lengths)
            raise self.fail(field, f"expected a list of {want} numbers, got {value!r}")
        return [self.number(v, f"{field}[{i}]") for i, v in enumerate(value)]

    def ident(self, value: Any, field: str) -> str:
        """``value``, checked to be an id (lower-case letters, digits, ``_``)."""
        if not isinstance(value, str) or not ID_PATTERN.match(value):
            raise self.fail(field, f"{value!r} is not an id (lower-case letters, digits, '_')")
        return value

    def choice(self, value: Any, allowed: Sequence[str], field: str, what: str) -> str:
        """``value``, checked to be one of ``allowed`` (``what`` names it in the error)."""
        if value not in allowed:
            raise self.fail(field, f"unknown {what} {value!r} (known: {', '.join(allowed)})")
        return str(value)
