"""Errors that name the file, the field and the problem."""

from __future__ import annotations

from pathlib import Path


class DataError(ValueError):
    """A data file (scene, instruction, checkpoint, config) is malformed.

    The message always reads ``FILE: FIELD: PROBLEM`` so a user can fix the file
    without reading a stack trace.

    Args:
        file: The offending file (or a short description of the source).
        field: A dotted path to the field, e.g. ``objects[3].category``.
        problem: What is wrong, in plain words.
    """

    def __init__(self, file: str | Path, field: str, problem: str) -> None:
        self.file = str(file)
        self.field = field
        self.problem = problem
        super().__init__(f"{self.file}: {field}: {problem}")


class CheckpointError(RuntimeError):
    """A checkpoint is missing, truncated or does not match the code or data."""
