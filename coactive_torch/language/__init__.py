"""TellMeDave-style language grounding with θ_lang as torch parameters.

See ``docs/language.md``. The entry point is :class:`LanguageGrounder`; :class:`SeedGrounder`
grounds with the seed grammar on numpy alone. Both are imported on first use, so a command that
only grounds never imports torch.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from coactive_torch.language.core import Grounding, GroundingResult, SeedGrounder
    from coactive_torch.language.model import LanguageGrounder

__all__ = ["Grounding", "GroundingResult", "LanguageGrounder", "SeedGrounder"]
_HOME = {
    "Grounding": "core",
    "GroundingResult": "core",
    "SeedGrounder": "core",
    "LanguageGrounder": "model",
}


def __getattr__(name: str) -> Any:
    home = _HOME.get(name)
    if home is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    from importlib import import_module

    return getattr(import_module(f"{__name__}.{home}"), name)
