"""TellMeDave-style language grounding with θ_lang as torch parameters.

See ``docs/language.md``. The entry point is :class:`LanguageGrounder`.
"""

from coactive_torch.language.model import (
    Grounding,
    GroundingResult,
    LanguageGrounder,
)

__all__ = ["Grounding", "GroundingResult", "LanguageGrounder"]
