# TellMeDave-style CCG parsing + probabilistic grounding (coactive_torch.language).
_target_: coactive_torch.language.LanguageGrounder
k: 5                      # k-best groundings kept per query (read by the learner)
