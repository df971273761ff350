"""Lexical analysis of an instruction: tokens, lexical items, skips, clause and sentence bounds.

What the chart parser needs to know about a text before θ_lang enters: the seed entries
(:mod:`.lexicon`) and induced candidates for unknown words (:mod:`.induction`) on every
span, the features of skipping each token, where a clause may begin and where sentences
end. Independent of θ, so the grounder keeps it per text.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

from coactive_torch.language import features as lex_features
from coactive_torch.language.chart import LexItem
from coactive_torch.language.conditions import Construction, find_construction
from coactive_torch.language.induction import (
    ANYTHING,
    CLASS_STARTS,
    candidate_categories,
    inducible,
)
from coactive_torch.language.lexical_prior import LexicalPrior
from coactive_torch.language.lexicon import EMPTY_WORDS, MAX_PHRASE, LexEntry, Lexicon
from coactive_torch.language.semantics import Word
from coactive_torch.language.tokens import Token, tokenize

SENTENCE_END = frozenset({".", "?", "!", ";"})
MAX_SENTENCE = 24
"""Longer sentences are cut at coordinators (``,``/``and``/``then``) so CKY stays cheap."""
SPLITTERS = frozenset({",", "and", "then"})
CLAUSE_BOUNDARY = frozenset(
    {
        ",",
        ";",
        ".",
        "!",
        "?",
        "and",
        "then",
        "first",
        "next",
        "finally",
        "also",
        "afterwards",
        "that",
    }
)
"""Tokens after which a new clause may begin (for the topic / verbless rules)."""


def is_plural(token: Token) -> bool:
    """Whether ``token`` is typed in the plural (``pillows``, ``boxes``; its lemma differs)."""
    return token.surface != token.lemma and token.surface.endswith("s") and token.lemma.isalpha()


def _sentence_ends(tokens: Sequence[Token]) -> list[int]:
    """Positions that end a sentence.

    Final punctuation, plus coordinators (or, failing those, a hard cut) inside sentences longer
    than :data:`MAX_SENTENCE` tokens.
    """
    ends = [t.index for t in tokens if t.surface in SENTENCE_END]
    out: list[int] = []
    start = 0
    for end in [*ends, len(tokens)]:
        while end - start > MAX_SENTENCE:
            window = [
                t.index
                for t in tokens[start + 1 : start + MAX_SENTENCE + 1]
                if t.lemma in SPLITTERS
            ]
            cut = window[-1] if window else start + MAX_SENTENCE
            out.append(cut)
            start = cut + 1
        if end < len(tokens):
            out.append(end)
        start = end + 1
    return out


@dataclass
class Parsed:
    """The θ-independent analysis of one instruction's text.

    Attributes:
        tokens: The tokens.
        lexical: Every lexical item (seed and induced) on every span.
        skips: Per token, the θ indices of skipping it.
        known: Whether some word is in the seed lexicon (or semantically empty).
        clause_starts: Token positions where a clause may begin.
        sentence_ends: Positions that end a sentence (see :func:`_sentence_ends`).
        construction: Where a request on an object's state lies, if it is one
            (:func:`~coactive_torch.language.conditions.find_construction`).
    """

    tokens: list[Token]
    lexical: list[LexItem]
    skips: list[tuple[int, ...]]
    known: bool
    clause_starts: frozenset[int]
    sentence_ends: frozenset[int]
    construction: Construction | None = None


def _respelled(
    lexicon: Lexicon, tokens: list[Token], covered: set[int], prior: LexicalPrior
) -> list[tuple[int, int, LexEntry, int]]:
    """Seed entries a misspelt unknown word takes part in once respelled.

    ``(start, end, entry, edits)``: the entry spans the respelled word (alone or inside a
    phrase: ``swich on`` → *switch on*).
    """
    out = []
    for t in tokens:
        if t.index in covered or t.lemma in EMPTY_WORDS or t.is_punct:
            continue
        for word, edits in prior.spellings(t.lemma, lexicon.spelling_words):
            alt = [*tokens[: t.index], Token(t.index, word, word), *tokens[t.index + 1 :]]
            lo, hi = max(0, t.index - MAX_PHRASE + 1), min(len(tokens), t.index + MAX_PHRASE)
            for i, j, e in lexicon.lookup(alt[lo:hi]):
                if i + lo <= t.index < j + lo:
                    out.append((i + lo, j + lo, e, edits))
    return out


def analyse(
    lexicon: Lexicon, text: str, *, prior: LexicalPrior | None = None, denominal: bool = True
) -> Parsed:
    """Tokens, lexical items (seed and induced), skip features, clause starts and sentence ends.

    A function of ``text``, the lexicon and the prior alone (θ-independent).

    Args:
        lexicon: The seed lexicon.
        text: The instruction.
        prior: Lexical knowledge (spelling: a misspelt unknown word may be read as the
            lexicon word it misspells, at the cost of ``spell_fix`` per edit).
        denominal: Give nouns in a verb's place their denominal entries.
    """
    tokens = tokenize(text)
    matches = lexicon.lookup(tokens)
    covered: set[int] = set()
    content: set[int] = set()
    items: list[LexItem] = []
    for i, j, e in matches:
        covered.update(range(i, j))
        if e.cls in ("noun", "verb", "adj"):
            content.update(range(i, j))
        # A plural seed noun means every object it fits; an induced one would fit them all.
        w = Word(e.key, e.cls, (i, j), e.seed, e.cls == "noun" and is_plural(tokens[j - 1]))
        items.append(
            LexItem(i, j, e.cat, w, lex_features.lexical_features(e.key, e.cat, e.cls, True))
        )
    respelled = _respelled(lexicon, tokens, covered, prior) if prior is not None else []
    for i, j, e, edits in respelled:
        w = Word(e.key, e.cls, (i, j), e.seed)
        feats = lex_features.lexical_features(e.key, e.cat, e.cls, True)
        items.append(LexItem(i, j, e.cat, w, feats + (lex_features.g("spell_fix"),) * edits))
    known = bool(covered or respelled) or any(t.lemma in EMPTY_WORDS for t in tokens)
    starts: list[frozenset[str]] = []
    for t in tokens:
        classes = {e.cls for i, j, e in matches if i == t.index}
        if t.is_punct:
            starts.append(frozenset())
        elif t.index not in covered and t.lemma not in EMPTY_WORDS:
            starts.append(ANYTHING)
        else:
            starts.append(frozenset(k for c in classes for k in CLASS_STARTS.get(c, ())))
    prt_at = [any(e.cls == "prt" for i, j, e in matches if i == t.index) for t in tokens]
    for t in tokens:
        if t.index in covered or t.lemma in EMPTY_WORDS:
            continue
        nxt = t.index + 1
        while nxt < len(tokens) and tokens[nxt].lemma in EMPTY_WORDS and not starts[nxt]:
            nxt += 1
        next_starts = starts[nxt] if nxt < len(tokens) else frozenset()
        for cat, cls in candidate_categories(t, next_starts, any(prt_at[t.index + 1 :])):
            if cls == "noun" and prior is not None and not prior.may_be_noun(t.lemma):
                continue
            w = Word(t.lemma, cls, (t.index, t.index + 1))
            items.append(
                LexItem(
                    t.index,
                    t.index + 1,
                    cat,
                    w,
                    lex_features.lexical_features(t.lemma, cat, cls, False),
                )
            )
    # A noun in a verb's place names where the object goes ("microwave the bowl", "bin it"):
    # a category that holds things, or an unknown word WordNet relates to one (bin → trash can).
    for t in tokens if denominal else ():
        nxt = t.index + 1
        if t.is_punct or nxt >= len(tokens) or "NP" not in starts[nxt]:
            continue
        holds = [
            e.seed
            for i, j, e in matches
            if i == t.index and j == nxt and e.cls == "noun" and lexicon.receives(e.seed)
        ]
        unknown_thing = (
            prior is not None
            and t.index not in covered
            and t.lemma not in EMPTY_WORDS
            and inducible(t)
            and bool(prior.relations(t.lemma, lexicon.receiving_names, "n").any())
        )
        for seed in holds or ([()] if unknown_thing else []):
            w = Word(t.lemma, "denominal", (t.index, nxt), seed)
            feats = (lex_features.h(f"L|{t.lemma}|denominal"), lex_features.g("denominal"))
            items.append(LexItem(t.index, nxt, "S/NP", w, feats))
    # Induced two-word nouns over unknown words ("bedside table", "breakfast bar").
    for a, b in itertools.pairwise(tokens):
        if a.is_punct or b.is_punct or a.lemma in EMPTY_WORDS or b.lemma in EMPTY_WORDS:
            continue
        unknown = [t.index not in covered for t in (a, b)]
        open_class = [t.index not in covered or t.index in content for t in (a, b)]
        if (
            any(unknown)
            and all(open_class)
            and a.lemma.isalpha()
            and b.lemma.isalpha()
            and (prior is None or prior.may_be_noun(b.lemma))
        ):
            key = f"{a.lemma}_{b.lemma}"
            w = Word(key, "noun", (a.index, b.index + 1))
            items.append(
                LexItem(
                    a.index,
                    b.index + 1,
                    "N",
                    w,
                    lex_features.lexical_features(key, "N", "noun", False),
                )
            )
    # Skipping a word the seed lexicon gives a meaning (a determiner, preposition, noun,
    # verb ...) is expensive; only semantically empty words and unknown words skip cheaply.
    function = [t.lemma in EMPTY_WORDS or t.is_punct for t in tokens]
    skips = [
        lex_features.skip_features(
            t.lemma, function[t.index], t.index in covered and not function[t.index]
        )
        for t in tokens
    ]
    # A clause may begin at the start, after a clause boundary, or after a run of
    # function words from such a place ("could you ..., then please ...").
    clause_starts: set[int] = set()
    at_boundary = True
    for t in tokens:
        if at_boundary:
            clause_starts.add(t.index)
        at_boundary = t.lemma in CLAUSE_BOUNDARY or (at_boundary and t.lemma in EMPTY_WORDS)
    ends = frozenset(_sentence_ends(tokens))
    return Parsed(
        tokens, items, skips, known, frozenset(clause_starts), ends, find_construction(tokens, ends)
    )
