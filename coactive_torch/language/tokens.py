"""Tokenisation and lemmatisation of instructions (through ``simplemma``).

An instruction is split into word tokens and the punctuation that can separate
clauses (``,`` ``;`` ``.`` ``!`` ``?``; a dash between words is read as a comma). Every
word is lower-cased and lemmatised with simplemma's English model, so ``mugs`` / ``picked`` /
``grabbing`` reach the lexicon as ``mug`` / ``pick`` / ``grab``. The lexicon matches on lemmas.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import simplemma

from coactive_torch.memo import pure_lru

_TOKEN_RE = re.compile(r"[a-z0-9]+(?:'[a-z]+)?|[,;.!?]")
PUNCTUATION = frozenset(",;.!?")
# A dash between words (" - ", an en or em dash) separates clauses as a comma does
# ("tidy up the table - cup and mug to the shelf"); a hyphen inside a word does not.
_DASH_RE = re.compile(r"\s[-\u2013\u2014]+\s|\u2014|\u2013")
# simplemma maps a few closed-class words in ways the grammar does not want
# ("left" -> "leave", "lying" -> "lie" is fine); keep these surface forms as they are.
_NEGATIONS = {"can't": "can", "won't": "will", "shan't": "shall"}
_KEEP = frozenset({"left", "off", "on", "in", "up", "down", "near", "an", "its", "as", "back"})


@dataclass(frozen=True)
class Token:
    """One token of an instruction.

    Attributes:
        index: Position in the token list.
        surface: The lower-cased word as typed (``grabbing``).
        lemma: Its lemma (``grab``); punctuation is its own lemma.
    """

    index: int
    surface: str
    lemma: str

    @property
    def is_punct(self) -> bool:
        """Whether the token is clause punctuation."""
        return self.surface in PUNCTUATION


@pure_lru(65536, key="one lower-case word")
def lemmatize(word: str) -> str:
    """The English lemma of a lower-case ``word`` (simplemma; cached)."""
    if word in _KEEP or word in PUNCTUATION or word.isdigit():
        return word
    lemma = simplemma.lemmatize(word, lang="en")
    return lemma.lower() if lemma else word


def tokenize(text: str) -> list[Token]:
    """Split ``text`` into lower-cased, lemmatised tokens.

    Args:
        text: The instruction as typed.

    Returns:
        The tokens in order (empty for empty or punctuation-free blank text).
    """
    words = _TOKEN_RE.findall(_DASH_RE.sub(" , ", text.lower().replace("\u2019", "'")))
    out: list[Token] = []
    for w in words:
        if "'" in w:  # contractions: keep the word, drop the clitic (it's → it, don't → do)
            w = _NEGATIONS.get(w, w[:-3] if w.endswith("n't") else w.split("'", 1)[0])
            if not w:
                continue
        out.append(Token(len(out), w, lemmatize(w)))
    # Trailing punctuation carries no meaning; leading punctuation neither.
    while out and out[-1].is_punct:
        out.pop()
    while out and out[0].is_punct:
        out = [Token(i, t.surface, t.lemma) for i, t in enumerate(out[1:])]
    return out


def lemma_phrase(text: str) -> tuple[str, ...]:
    """The lemmas of a phrase (``"watering can"`` -> ``("water", "can")``)."""
    return tuple(t.lemma for t in tokenize(text) if not t.is_punct)
