"""YAML reading for data files, with YAML 1.2 booleans.

PyYAML follows YAML 1.1, where the bare words ``on``, ``off``, ``yes`` and ``no`` are
booleans. Scene files use ``on:`` as a key (``on: table_1``, ``state: {on: true}``), so
only ``true``/``false`` are booleans here.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from coactive_torch.errors import DataError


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
        return yaml.load(text, Loader=DataLoader)  # noqa: S506 - DataLoader is a SafeLoader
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
