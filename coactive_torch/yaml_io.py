"""YAML reading for data files, with YAML 1.2 booleans and limits against hostile input.

PyYAML follows YAML 1.1, where the bare words ``on``, ``off``, ``yes`` and ``no`` are
booleans. Scene files use ``on:`` as a key (``on: table_1``, ``state: {on: true}``), so
only ``true``/``false`` are booleans here.

Data files hold plain values, lists and mappings, each key once. Aliases (``*name``)
are refused: a few lines of nested aliases expand to billions of nodes ("billion
laughs"). So are a key repeated in a mapping (PyYAML would keep the last silently),
nesting deeper than :data:`MAX_DEPTH`, files larger than :data:`MAX_FILE_BYTES`, and the
tags that build other Python types (``!!binary``, ``!!set``, ``!!timestamp``, ...); a
date-like scalar is read as text.

:class:`FieldReader` is the one set of field checks the data loaders (scenes, categories,
instructions) validate a parsed document with.
"""

from __future__ import annotations

import math
import re
import stat
from collections.abc import Hashable, Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml
from yaml.composer import Composer
from yaml.constructor import SafeConstructor
from yaml.parser import Parser
from yaml.reader import Reader
from yaml.resolver import Resolver
from yaml.scanner import Scanner

from coactive_torch.errors import DataError

ID_PATTERN = re.compile(r"\A[a-z][a-z0-9_]*\Z")
"""What an id in a data file looks like (``\\Z``: a trailing newline is not allowed)."""
MAX_ID_LENGTH = 100
"""Longest id accepted (characters)."""
MAX_FILE_BYTES = 4 * 1024 * 1024
"""Largest data file read (bytes); the shipped files are under 30 kB."""
MAX_DEPTH = 50
"""Deepest nesting of lists and mappings accepted (the shipped files nest five deep)."""
REFUSED_TAGS = ("binary", "timestamp", "omap", "pairs", "set")
"""YAML tags (``!!binary``, ...) whose values are not plain data."""

_SHOWN = 60  # characters of a value quoted in an error message
_PLAIN_KEY = re.compile(r"[A-Za-z0-9_]+")  # keys shown unquoted in a field path


class DataFileRefused(yaml.MarkedYAMLError):
    """Valid YAML that a data file may not contain (an alias, deep nesting, a tag)."""


class _DataComposer(Composer):
    """PyYAML's composer, refusing aliases and nesting deeper than :data:`MAX_DEPTH`."""

    _depth = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        """Compose one node (the only place aliases are resolved and nesting descends)."""
        if self.check_event(yaml.AliasEvent):
            raise DataFileRefused(
                problem="YAML aliases (*name) are not allowed in data files; write the value out",
                problem_mark=self.peek_event().start_mark,
            )
        if self.check_event(yaml.SequenceStartEvent, yaml.MappingStartEvent):
            if self._depth >= MAX_DEPTH:
                raise DataFileRefused(
                    problem=f"lists and mappings nest deeper than {MAX_DEPTH} levels",
                    problem_mark=self.peek_event().start_mark,
                )
            self._depth += 1
            try:
                return super().compose_node(parent, index)
            finally:
                self._depth -= 1
        return super().compose_node(parent, index)


class _DataConstructor(SafeConstructor):
    """PyYAML's safe constructor, refusing a key given twice in one mapping."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict:
        """Build a mapping; a repeated key (PyYAML keeps the last silently) is an error."""
        seen: set[Any] = set()
        for key_node, _ in node.value:
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue
            key = self.construct_object(key_node, deep=deep)
            if not isinstance(key, Hashable):
                continue  # the base class reports it
            if key in seen:
                raise DataFileRefused(
                    problem=f"key {brief(key)} appears twice in one mapping",
                    problem_mark=key_node.start_mark,
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


class PyDataLoader(_DataComposer, Reader, Scanner, Parser, _DataConstructor, Resolver):
    """The data loader on PyYAML's pure-Python parser."""

    def __init__(self, stream: str) -> None:
        Reader.__init__(self, stream)
        Scanner.__init__(self)
        Parser.__init__(self)
        Composer.__init__(self)
        SafeConstructor.__init__(self)
        Resolver.__init__(self)


_LOADERS: list[type] = [PyDataLoader]
try:
    from yaml.cyaml import CParser

    class CDataLoader(_DataComposer, CParser, _DataConstructor, Resolver):  # type: ignore[misc]
        """The data loader on libyaml's parser (same composer and constructor, 4x faster)."""

        def __init__(self, stream: str) -> None:
            CParser.__init__(self, stream)
            Composer.__init__(self)
            SafeConstructor.__init__(self)
            Resolver.__init__(self)

    _LOADERS.append(CDataLoader)
except ImportError:  # pragma: no cover - PyYAML built without libyaml
    pass

DataLoader: type = _LOADERS[-1]
"""The loader :func:`parse_yaml` uses: libyaml's parser if PyYAML has it, else PyYAML's.

Either way a safe loader whose booleans are only ``true`` and ``false``.
"""


def _refuse_tag(loader: SafeConstructor, node: yaml.Node) -> Any:
    raise DataFileRefused(
        problem=f"YAML tag {node.tag.replace('tag:yaml.org,2002:', '!!')} is not allowed in "
        "data files (plain values, lists and mappings only)",
        problem_mark=node.start_mark,
    )


for _loader in _LOADERS:
    for _tag in REFUSED_TAGS:
        _loader.add_constructor(f"tag:yaml.org,2002:{_tag}", _refuse_tag)
    _loader.yaml_implicit_resolvers = {
        key: [
            (tag, regexp)
            for tag, regexp in resolvers
            if tag not in ("tag:yaml.org,2002:bool", "tag:yaml.org,2002:timestamp")
        ]
        for key, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
    }
    _loader.add_implicit_resolver(
        "tag:yaml.org,2002:bool",
        re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
        list("tTfF"),
    )


def brief(value: Any) -> str:
    """``repr(value)``, shortened for an error message."""
    try:
        text = repr(value)
    except ValueError:  # an int too long to print (Python's digit limit)
        return f"<{type(value).__name__}>"
    return text if len(text) <= _SHOWN else f"{text[:_SHOWN]}... ({len(text)} characters)"


def parse_yaml(text: str, file: str | Path = "<string>") -> Any:
    """Parse YAML text; a syntax error or a refused construct is a :class:`DataError`."""
    loader = None
    try:
        loader = DataLoader(text)
        return loader.get_single_data()
    except DataFileRefused as exc:
        mark = exc.problem_mark
        raise DataError(file, f"line {mark.line + 1}", str(exc.problem)) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "<file>"
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise DataError(file, where, f"not valid YAML: {problem}") from None
    except (ValueError, TypeError, AttributeError, OverflowError, RecursionError) as exc:
        # PyYAML's constructors raise these for values its resolver accepted
        # (an integer of more than 4300 digits, ``!!float abc``).
        why = str(exc).split(";")[0]  # drop PyYAML's and Python's advice on settings
        raise DataError(file, "<file>", f"not valid YAML: {why[:100]}") from None
    finally:
        if loader is not None:
            loader.dispose()


def read_yaml(path: str | Path, max_bytes: int = MAX_FILE_BYTES) -> Any:
    """Read and parse a YAML file.

    Args:
        path: The file.
        max_bytes: Larger files are refused before they are parsed.

    Raises:
        DataError: if the file is missing, not a regular file, too large, unreadable
            or not valid YAML.
    """
    path = Path(path)
    try:
        info = path.stat()
        if not stat.S_ISREG(info.st_mode):
            # A directory or a FIFO (which would block reading) is not a data file.
            raise DataError(path, "<file>", "not a regular file")
        if info.st_size > max_bytes:
            raise DataError(
                path, "<file>", f"file is {info.st_size} bytes, more than the {max_bytes} allowed"
            )
        with path.open("rb") as fh:
            data = fh.read(max_bytes + 1)
        if len(data) > max_bytes:  # grew since stat()
            raise DataError(path, "<file>", f"file is more than the {max_bytes} bytes allowed")
        # Universal newlines, as text-mode reading gives.
        text = data.decode("utf-8").replace("\r\n", "\n").replace("\r", "\n")
    except FileNotFoundError:
        raise DataError(path, "<file>", "file not found") from None
    except (UnicodeDecodeError, OSError) as exc:
        raise DataError(path, "<file>", f"cannot read: {exc}") from None
    return parse_yaml(text, path)


class FieldReader:
    """Checked access to a parsed data file's fields.

    Every problem is a :class:`DataError` naming the file and the dotted field path (scene, category
    and instruction files). No check applies ``float``, ``str`` or iteration to a value before
    its type is known, so a wrongly typed value is an error, never a crash.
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

    def optional_mapping(self, value: Any, field: str) -> Mapping[str, Any]:
        """``value`` checked to be a mapping; an absent value (``None``) is an empty one."""
        return {} if value is None else self.mapping(value, field)

    def sequence(
        self, value: Any, field: str, *, non_empty: bool = False, max_len: int | None = None
    ) -> Sequence[Any]:
        """``value``, checked to be a list (``non_empty``: with an item; at most ``max_len``)."""
        if not isinstance(value, (list, tuple)):
            raise self.fail(field, f"expected a list, got {type(value).__name__}")
        if non_empty and not value:
            raise self.fail(field, "expected a non-empty list")
        if max_len is not None and len(value) > max_len:
            raise self.fail(field, f"{len(value)} entries, more than the {max_len} allowed")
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

    @staticmethod
    def at(field: str, key: Any) -> str:
        """The path of ``key`` in the mapping at ``field`` (``objects[2].pose``).

        A key that is not a plain word (``''``, ``'a b'``, ``1.5``) is quoted as Python
        would print it, so the path stays readable.
        """
        shown = key if isinstance(key, str) and _PLAIN_KEY.fullmatch(key) else brief(key)
        return f"{field}.{shown}" if field else shown

    def no_unknown(self, m: Mapping[str, Any], allowed: set[str], field: str) -> None:
        """Fail if ``m`` has a key not in ``allowed``."""
        # Keys may be of any type (``1: x``, ``null: x``); order them by their text.
        unknown = sorted((k for k in m if not (isinstance(k, str) and k in allowed)), key=str)
        if unknown:
            raise self.fail(
                self.at(field, unknown[0]), f"unknown field (allowed: {', '.join(sorted(allowed))})"
            )

    def number(
        self, value: Any, field: str, *, lo: float | None = None, hi: float | None = None
    ) -> float:
        """``value`` as a finite float (a bool is not a number), within ``[lo, hi]`` if given."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(field, f"expected a number, got {brief(value)}")
        try:
            out = float(value)
        except OverflowError:  # an integer of hundreds of digits
            raise self.fail(
                field, f"expected a finite number, got an integer beyond ±1.8e308: {brief(value)}"
            ) from None
        if not math.isfinite(out):
            raise self.fail(field, f"expected a finite number, got {value!r}")
        if lo is not None and out < lo:
            raise self.fail(field, f"{out:g} is less than the {lo:g} allowed")
        if hi is not None and out > hi:
            raise self.fail(field, f"{out:g} is more than the {hi:g} allowed")
        return out

    def numbers(
        self,
        value: Any,
        field: str,
        lengths: Sequence[int],
        *,
        lo: float | None = None,
        hi: float | None = None,
    ) -> list[float]:
        """``value`` as a list of one of the ``lengths`` of numbers (see :meth:`number`)."""
        if not isinstance(value, (list, tuple)) or len(value) not in lengths:
            want = " or ".join(str(n) for n in lengths)
            raise self.fail(field, f"expected a list of {want} numbers, got {brief(value)}")
        return [self.number(v, f"{field}[{i}]", lo=lo, hi=hi) for i, v in enumerate(value)]

    def boolean(self, value: Any, field: str) -> bool:
        """``value``, checked to be ``true`` or ``false`` (not a string such as ``"no"``)."""
        if not isinstance(value, bool):
            raise self.fail(field, f"expected true or false, got {brief(value)}")
        return value

    def text(self, value: Any, field: str, *, non_empty: bool = False) -> str:
        """``value``, checked to be a string (``non_empty``: with a non-blank character)."""
        if not isinstance(value, str):
            raise self.fail(field, f"expected text, got {brief(value)}")
        if non_empty and not value.strip():
            raise self.fail(field, "expected non-empty text")
        return value

    def strings(self, value: Any, field: str) -> list[str]:
        """``value``, checked to be a list of strings."""
        items = self.sequence(value, field)
        return [self.text(v, f"{field}[{i}]") for i, v in enumerate(items)]

    def ident(self, value: Any, field: str) -> str:
        """``value``, checked to be an id (lower-case letters, digits, ``_``)."""
        if (
            not isinstance(value, str)
            or len(value) > MAX_ID_LENGTH
            or not ID_PATTERN.fullmatch(value)
        ):
            raise self.fail(
                field,
                f"{brief(value)} is not an id (lower-case letters, digits, '_'; "
                f"at most {MAX_ID_LENGTH} characters)",
            )
        return value

    def choice(self, value: Any, allowed: Sequence[str], field: str, what: str) -> str:
        """``value``, checked to be one of ``allowed`` (``what`` names it in the error)."""
        if not isinstance(value, str) or value not in allowed:
            raise self.fail(field, f"unknown {what} {brief(value)} (known: {', '.join(allowed)})")
        return value
