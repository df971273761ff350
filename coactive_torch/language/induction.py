"""Lexicon induction: candidate entries for words the seed lexicon lacks.

A word outside the seed lexicon (``couch``, ``refrigerator``, ``grab``, ``beside``,
``telly``) gets one candidate entry per syntactic category it could have — noun,
adjective, relation (as verb goal and as noun modifier), verb in every frame shape — and
may always be skipped as semantically empty. Each entry's *senses* are all senses of its
class (every object category, attribute value, relation or frame); entry and sense
weights live in θ_lang's hashed table and start at 0, so the untrained grounder guesses
and learning sets them (GENLEX-style candidate generation, Zettlemoyer & Collins 2005,
with learned rather than pruned candidates).

The only priors are cheap and honest: character similarity to a sense's name (typos:
``frige`` → fridge) and the head word of multi-word names (``table`` → coffee table);
no gold label is read here.
"""

from __future__ import annotations

from coactive_torch.language.tokens import Token

INDUCED_CATEGORIES: tuple[tuple[str, str], ...] = (
    ("N", "noun"),
    ("N/N", "adj"),
    ("PP/NP", "rel"),
    ("(N\\N)/NP", "rel"),
    ("S/NP", "verb"),
    ("S/PP", "verb"),
    ("(S/PP)/NP", "verb"),
    ("(S/PRT)/NP", "verb"),
    ("(S/NP)/PRT", "verb"),
)
"""(category, class) of the candidate entries every unknown word gets."""


def inducible(token: Token) -> bool:
    """Whether an unknown token gets candidate entries (words, not numbers or punctuation)."""
    return token.lemma.isalpha() and len(token.lemma) >= 2


# What the first word of an argument of each category must be able to begin.
_ARGUMENT_START = {
    "N": "N",
    "N/N": "N",
    "PP/NP": "NP",
    "(N\\N)/NP": "NP",
    "S/NP": "NP",
    "S/PP": "PP",
    "(S/PP)/NP": "NP",
    "(S/PRT)/NP": "NP",
    "(S/NP)/PRT": "PRT",
}
# What a word of each entry class can begin (an unknown word can begin anything).
CLASS_STARTS = {
    "det": {"NP"},
    "adj": {"N", "NP"},
    "num": {"N", "NP"},
    "noun": {"N", "NP"},
    "any": {"N", "NP"},
    "pron": {"NP"},
    "rel": {"PP"},
    "prt": {"PRT"},
    "verb": {"S"},
    "seq": {"S"},
    "order": {"S"},
    "conj": set(),
}
ANYTHING = frozenset({"N", "NP", "PP", "PRT", "S"})


def candidate_categories(
    token: Token, next_starts: frozenset[str] = ANYTHING, particle_later: bool = True
) -> tuple[tuple[str, str], ...]:
    """The (category, class) pairs of the candidate entries of an unknown ``token``.

    A candidate whose argument (on its right) could not begin with the next meaningful
    word is left out (``grab`` before ``the`` can be S/NP, not S/PP): a necessary
    condition for the entry to take part in any derivation, which keeps the chart small.

    Args:
        token: The unknown token.
        next_starts: What the next non-empty word can begin (``N``, ``NP``, ``PP``, ...).
        particle_later: Whether a verb particle occurs later in the sentence.
    """
    if not inducible(token):
        return ()
    out = []
    for cat, cls in INDUCED_CATEGORIES:
        if cat == "N":
            out.append((cat, cls))  # a noun needs nothing on its right
            continue
        if _ARGUMENT_START[cat] not in next_starts:
            continue
        if cat == "(S/PRT)/NP" and not particle_later:
            continue
        out.append((cat, cls))
    return tuple(out)
