"""TellMeDave-style language grounding with θ_lang as torch parameters.

See ``docs/language.md``. The entry point is :class:`LanguageGrounder`.
"""

from coactive_torch.language.model import (
    Grounding,
    GroundingResult,
    LanguageGrounder,
    token_edit_distance,
)

__all__ = ["Grounding", "GroundingResult", "LanguageGrounder", "token_edit_distance"]
