"""Loggers the training loop writes to: TensorBoard event files, or memory (for tests)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from pathlib import Path

import numpy as np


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

    def flush(self) -> None:  # noqa: B027 - optional hook
        """Make records durable."""

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release resources."""


class TensorBoardLogger(Logger):
    """Writes TensorBoard event files under ``log_dir`` (``torch.utils.tensorboard``).

    Args:
        log_dir: Directory for the event files.
        purge_step: On resume, drop events at or after this step (so curves don't double).
    """

    def __init__(self, log_dir: str | Path, *, purge_step: int | None = None) -> None:
        from torch.utils.tensorboard import SummaryWriter

        self.log_dir = Path(log_dir)
        # A run logs thousands of scalars: queue them and write in large chunks (flushed every
        # 30 s, at every checkpoint and at the end) rather than a few records per write.
        self.writer = SummaryWriter(str(self.log_dir), purge_step=purge_step, max_queue=2000, flush_secs=30)

    def scalar(self, tag: str, value: float, step: int) -> None:
        self.writer.add_scalar(tag, float(value), step)

    def image(self, tag: str, image: np.ndarray, step: int) -> None:
        self.writer.add_image(tag, image, step, dataformats="HWC")

    def text(self, tag: str, text: str, step: int) -> None:  # noqa: B027 - optional hook
        self.writer.add_text(tag, text, step)

    def flush(self) -> None:  # noqa: B027 - optional hook
        self.writer.flush()

    def close(self) -> None:  # noqa: B027 - optional hook
        self.writer.close()


class MemoryLogger(Logger):
    """Keeps everything in lists (tests, notebooks)."""

    def __init__(self) -> None:
        self.scalars: dict[str, list[tuple[int, float]]] = {}
        self.images: dict[str, list[tuple[int, tuple[int, ...]]]] = {}
        self.texts: dict[str, list[tuple[int, str]]] = {}

    def scalar(self, tag: str, value: float, step: int) -> None:
        self.scalars.setdefault(tag, []).append((step, float(value)))

    def image(self, tag: str, image: np.ndarray, step: int) -> None:
        self.images.setdefault(tag, []).append((step, tuple(image.shape)))

    def text(self, tag: str, text: str, step: int) -> None:  # noqa: B027 - optional hook
        self.texts.setdefault(tag, []).append((step, text))
