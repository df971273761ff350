"""Loggers the training loop writes to: TensorBoard event files, or memory (for tests)."""

from __future__ import annotations

import itertools
import os
import socket
import time
from abc import ABC, abstractmethod
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

_FILES = itertools.count()
"""Event files this process opened (part of each file's name)."""


def hparam_value(value: Any) -> str | float | int | bool:
    """``value`` as a type TensorBoard's HParams plugin accepts (str, float, int, bool).

    NumPy scalars become their Python value; anything else (``None``, lists, dicts) its
    ``str``, so every run declares the same hparams whatever its config holds.
    """
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, str | bool | int | float):
        return value
    return str(value)


class Logger(ABC):
    """What the loop needs from a logger: scalars and pictures, keyed by step."""

    @abstractmethod
    def scalar(self, tag: str, value: float, step: int) -> None:
        """Record a scalar."""

    @abstractmethod
    def image(self, tag: str, image: np.ndarray, step: int) -> None:
        """Record an (H, W, 3) uint8 image."""

    def text(self, tag: str, text: str, step: int) -> None:  # noqa: B027 - optional hook
        """Record text (optional)."""

    def hparams(  # noqa: B027 - optional hook
        self,
        hparams: Mapping[str, Any],
        metrics: Mapping[str, float],
        *,
        step: int = 0,
    ) -> None:
        """Record a run's hyperparameters and the metrics to compare runs by (optional).

        Args:
            hparams: Name → value (see :func:`hparam_value` for the accepted types).
            metrics: Scalar tag → value; each is also recorded as a scalar at ``step``.
            step: The step the metric scalars are recorded at (the run's last).
        """

    def flush(self) -> None:  # noqa: B027 - optional hook
        """Make records durable."""

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release resources."""


class TensorBoardLogger(Logger):
    """Writes a TensorBoard event file under ``log_dir``.

    The records are TensorBoard's own (``torch.utils.tensorboard.summary`` protos framed by
    ``tensorboard``'s ``RecordWriter``), written through one buffered file: a run logs
    thousands of scalars, and TensorBoard's file layer opens and closes the file for every
    record. :meth:`flush` (every checkpoint, and at the end) makes them durable.

    Args:
        log_dir: Directory for the event file.
        purge_step: On resume, events at or after this step in earlier files are ignored by
            TensorBoard (so curves don't double).
    """

    def __init__(self, log_dir: str | Path, *, purge_step: int | None = None) -> None:
        from tensorboard.compat.proto import event_pb2
        from tensorboard.summary.writer.record_writer import RecordWriter

        self._event = event_pb2
        self.log_dir = Path(log_dir)
        self.log_dir.mkdir(parents=True, exist_ok=True)
        name = (
            f"events.out.tfevents.{int(time.time()):010d}."
            f"{socket.gethostname()}.{os.getpid()}.{next(_FILES)}"
        )
        self._file = open(self.log_dir / name, "wb", buffering=1 << 20)  # noqa: SIM115 - closed in close()
        self._records = RecordWriter(self._file)
        self._write(event_pb2.Event(wall_time=time.time(), file_version="brain.Event:2"))
        if purge_step is not None:
            self._write(
                event_pb2.Event(
                    wall_time=time.time(),
                    step=int(purge_step),
                    session_log=event_pb2.SessionLog(status=event_pb2.SessionLog.START),
                )
            )

    def _write(self, event) -> None:
        self._records.write(event.SerializeToString())

    def _summary(self, summary, step: int) -> None:
        self._write(self._event.Event(wall_time=time.time(), step=int(step), summary=summary))

    def scalar(self, tag: str, value: float, step: int) -> None:
        """Write a scalar summary."""
        from torch.utils.tensorboard import summary

        self._summary(summary.scalar(tag, float(value)), step)

    def image(self, tag: str, image: np.ndarray, step: int) -> None:
        """Write an (H, W, 3) uint8 image summary."""
        from torch.utils.tensorboard import summary

        self._summary(summary.image(tag, image, dataformats="HWC"), step)

    def text(self, tag: str, text: str, step: int) -> None:
        """Write a text summary."""
        from torch.utils.tensorboard import summary

        self._summary(summary.text(tag, text), step)

    def hparams(
        self, hparams: Mapping[str, Any], metrics: Mapping[str, float], *, step: int = 0
    ) -> None:
        """Write the HParams plugin's experiment, session-start and session-end summaries.

        The HParams tab reads a metric's value from the scalar series of the same tag in the
        same run, so each metric is written as a scalar too.
        """
        from torch.utils.tensorboard import summary

        values = {str(k): hparam_value(v) for k, v in hparams.items()}
        scores = {str(k): float(v) for k, v in metrics.items()}
        for s in summary.hparams(values, scores):  # experiment, session start, session end
            self._summary(s, step)
        for tag, v in scores.items():
            self.scalar(tag, v, step)

    def flush(self) -> None:
        """Flush the event file to disk."""
        if not self._file.closed:
            self._file.flush()
            os.fsync(self._file.fileno())

    def close(self) -> None:
        """Flush and close the event file."""
        if not self._file.closed:
            self.flush()
            self._file.close()


class MemoryLogger(Logger):
    """Keeps everything in lists (tests, notebooks)."""

    def __init__(self) -> None:
        self.scalars: dict[str, list[tuple[int, float]]] = {}
        self.images: dict[str, list[tuple[int, tuple[int, ...]]]] = {}
        self.texts: dict[str, list[tuple[int, str]]] = {}
        self.hparam_sets: list[
            tuple[int, dict[str, str | float | int | bool], dict[str, float]]
        ] = []

    def scalar(self, tag: str, value: float, step: int) -> None:
        """Remember the scalar."""
        self.scalars.setdefault(tag, []).append((step, float(value)))

    def image(self, tag: str, image: np.ndarray, step: int) -> None:
        """Remember the image's shape."""
        self.images.setdefault(tag, []).append((step, tuple(image.shape)))

    def text(self, tag: str, text: str, step: int) -> None:
        """Remember the text."""
        self.texts.setdefault(tag, []).append((step, text))

    def hparams(
        self, hparams: Mapping[str, Any], metrics: Mapping[str, float], *, step: int = 0
    ) -> None:
        """Remember the hyperparameters and metrics; the metrics are also recorded as scalars."""
        scores = {str(k): float(v) for k, v in metrics.items()}
        self.hparam_sets.append(
            (step, {str(k): hparam_value(v) for k, v in hparams.items()}, scores)
        )
        for tag, v in scores.items():  # as TensorBoardLogger: the metrics are scalars too
            self.scalar(tag, v, step)
