# TellMeDave-style CCG parsing + probabilistic grounding (coactive_torch.language).
_target_: coactive_torch.language.LanguageGrounder
