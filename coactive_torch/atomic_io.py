"""Atomic file writes: a reader sees the old file or the new one, never half of one.

Every write goes to a temporary file in the target's directory and is ``os.replace``d
into place; with ``durable=True`` the file and the rename are fsynced too, so a crash
leaves either version on disk. Checkpoints, run results, the pool store and the language
tool's θ files are written through here.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any


def atomic_write(
    path: Path | str, write: Callable[[IO[bytes]], None], *, durable: bool = True
) -> None:
    """Call ``write(f)`` on a temporary binary file next to ``path``, then rename it to ``path``.

    Args:
        path: The file to (re)place; its directory is created if needed.
        write: Writes the content to the open file.
        durable: Also fsync the file and its directory (a cache can skip this).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            if durable:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    if not durable:
        return
    try:  # make the rename itself durable
        dir_fd = os.open(path.parent, os.O_RDONLY)
        try:
            os.fsync(dir_fd)
        finally:
            os.close(dir_fd)
    except OSError:
        pass


def atomic_write_bytes(path: Path | str, data: bytes, *, durable: bool = True) -> None:
    """Write ``data`` to ``path`` atomically."""
    atomic_write(path, lambda f: f.write(data), durable=durable)


def atomic_write_json(path: Path | str, obj: Any) -> None:
    """Write ``obj`` as pretty JSON (sorted keys, trailing newline), atomically and durably."""
    atomic_write_bytes(
        path, (json.dumps(obj, indent=2, sort_keys=True, default=str) + "\n").encode()
    )


__all__ = ["atomic_write", "atomic_write_bytes", "atomic_write_json"]
