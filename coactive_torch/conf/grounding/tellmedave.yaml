# TellMeDave-style CCG parsing + probabilistic grounding (coactive_torch.language).
_target_: coactive_torch.language.LanguageGrounder
# Prior knowledge of words outside the lexicon: WordNet 3.0 relations and spelling neighbours
# as learned sense features (wordnet), or only character similarity and head words (null).
lexical_prior: wordnet
wordnet_dir: null          # null = Debian's wordnet-base (/usr/share/wordnet)
abstain: true              # act on nothing not understood or breaking a precondition
denominal: true            # a noun as a verb: put the object in/on what it names (bin it)
noun_template: true        # unknown nouns share learned per-category weights (T|noun|category)
# Projected updates: the named global weights stay on their prior's side of 0 and within
# global_radius of it (null: no radius); the weights of single words are unbounded.
global_radius: 4.0
keep_signs: true
