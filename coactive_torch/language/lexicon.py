"""The seed lexicon: canonical category names, attribute values, a few verbs, function words.

The seed deliberately knows little: each category's canonical ``name`` from
``coactive_torch/scenes/categories.yaml`` (``sofa``, ``fridge``, ``coffee table``), the attribute
values, the verbs *go, put, pick (up), open, close, turn (on/off), pour, take*, spatial
prepositions, determiners, pronouns, sequencing words and a few semantically empty
words. Everything else (``couch``, ``refrigerator``, ``grab``, ``beside``) goes through
:mod:`coactive_torch.language.induction`.

Each entry pairs lemma(s) with a CCG category, an entry class and its seed senses;
see ``docs/language.md`` for how to add words.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from coactive_torch.language.tokens import Token, lemma_phrase
from coactive_torch.world.categories import Vocabulary

MAX_PHRASE = 4
"""Longest multi-word entry (``to the left of``)."""

LATERAL_SENSES: tuple[str, ...] = ("@left", "@right")
"""Adjective senses that pick by position as seen from the robot (``the left lamp``)."""


@dataclass(frozen=True)
class LexEntry:
    """One seed lexical entry.

    Attributes:
        words: Lemmas it spans (``("next", "to")``).
        cat: CCG category text.
        cls: Entry class: ``noun``, ``any``, ``adj``, ``det``, ``pron``, ``rel``, ``prt``,
            ``verb``, ``seq``, ``order``, ``conj``.
        seed: Seed senses (category key, attribute value, relations, frames, particle).
    """

    words: tuple[str, ...]
    cat: str
    cls: str
    seed: tuple[str, ...] = ()

    @property
    def key(self) -> str:
        """The word key used in feature names (``next_to``)."""
        return "_".join(self.words)


REL = ("PP/NP", "(N\\N)/NP")
# Function words and verbs: phrase → list of (category, class, seed senses).
FUNCTION_WORDS: dict[str, list[tuple[str, str, tuple[str, ...]]]] = {
    # determiners and pronouns
    "the": [("NP/N", "det", ("the",))],
    "a": [("NP/N", "det", ("a",))],
    "another": [("NP/N", "det", ("a",))],
    "this": [("NP/N", "det", ("the",)), ("NP", "pron", ("it",))],
    "that": [("NP/N", "det", ("the",)), ("NP", "pron", ("it",))],
    "these": [("NP/N", "det", ("the",))],
    "those": [("NP/N", "det", ("the",))],
    "my": [("NP/N", "det", ("the",))],
    # the addressee, the robot itself: "position yourself by the bed", "make your way to the door"
    "your": [("NP/N", "det", ("self",))],
    "yourself": [("NP", "pron", ("self",))],
    "it": [("NP", "pron", ("it",))],
    "them": [("NP", "pron", ("them",))],
    "both": [("NP", "pron", ("them",)), ("NP/N", "det", ("every",))],
    "every": [("NP/N", "det", ("every",))],
    "each": [("NP/N", "det", ("every",))],
    "there": [("NP", "pron", ("it",))],
    "some": [("NP/N", "det", ("a",)), ("NP", "pron", ("it",))],
    "one": [("N", "any", ("any",))],
    # spatial relations (verb goals PP/NP and noun modifiers (N\N)/NP)
    "on": [(c, "rel", ("on",)) for c in REL] + [("PRT", "prt", ("on",))],
    "onto": [(c, "rel", ("on",)) for c in REL],
    "on top of": [(c, "rel", ("on",)) for c in REL],
    "in": [(c, "rel", ("in",)) for c in REL],
    "into": [(c, "rel", ("in",)) for c in REL],
    "inside": [(c, "rel", ("in",)) for c in REL] + [("PP", "rel", ("in",))],
    "inside of": [(c, "rel", ("in",)) for c in REL],
    "to": [("PP/NP", "rel", ("on", "in", "near"))],
    "near": [(c, "rel", ("near",)) for c in REL],
    "next to": [(c, "rel", ("near",)) for c in REL],
    "close to": [(c, "rel", ("near",)) for c in REL],
    "left of": [(c, "rel", ("left",)) for c in REL],
    "to the left of": [(c, "rel", ("left",)) for c in REL],
    "right of": [(c, "rel", ("right",)) for c in REL],
    "to the right of": [(c, "rel", ("right",)) for c in REL],
    "in front of": [(c, "rel", ("front",)) for c in REL],
    "behind": [(c, "rel", ("behind",)) for c in REL],
    "from": [("(N\\N)/NP", "rel", ("on", "in"))],
    "off": [("(N\\N)/NP", "rel", ("on", "in")), ("PRT", "prt", ("off",))],
    "off of": [("(N\\N)/NP", "rel", ("on", "in"))],
    "with": [("(N\\N)/NP", "rel", ("with",))],
    "out of": [("(N\\N)/NP", "rel", ("in",))],
    "back": [("PP", "rel", ("back",))],
    "two": [("N/N", "num", ("2",))],
    "three": [("N/N", "num", ("3",))],
    "left": [("N/N", "adj", ("@left",))],
    "right": [("N/N", "adj", ("@right",))],
    "leftmost": [("N/N", "adj", ("@left",))],
    "rightmost": [("N/N", "adj", ("@right",))],
    "on the left": [("N\\N", "adj", ("@left",))],
    "on the right": [("N\\N", "adj", ("@right",))],
    # particles
    "up": [("PRT", "prt", ("up",))],
    "out": [("PRT", "prt", ("out",))],
    # verbs
    "go": [("S/PP", "verb", ("nav",)), ("(S\\NP)/PP", "verb", ("place",))],
    "put": [("(S/PP)/NP", "verb", ("place",))],
    "pick": [("(S/PRT)/NP", "verb", ("pick",)), ("(S/NP)/PRT", "verb", ("pick",))],
    "open": [("S/NP", "verb", ("open",))],
    "close": [("S/NP", "verb", ("close",))],
    "turn": [
        ("(S/PRT)/NP", "verb", ("turn_on", "turn_off")),
        ("(S/NP)/PRT", "verb", ("turn_on", "turn_off")),
    ],
    "pour": [("(S/PP)/NP", "verb", ("pour",))],
    "take": [
        ("S/NP", "verb", ("pick",)),
        ("(S/PP)/NP", "verb", ("place",)),
        ("(S/PRT)/NP", "verb", ("pick",)),
        ("(S/NP)/PRT", "verb", ("pick",)),
    ],
    # sequencing
    "and": [("CONJ", "conj", ("and",))],
    ",": [("CONJ", "conj", ("and",))],
    ";": [("CONJ", "conj", ("and",))],
    ".": [("CONJ", "conj", ("and",))],
    "then": [("CONJ", "conj", ("then",)), ("S/S", "seq", ("then",))],
    "after that": [("CONJ", "conj", ("then",)), ("S/S", "seq", ("then",))],
    "afterwards": [("CONJ", "conj", ("then",)), ("S/S", "seq", ("then",))],
    "next": [("S/S", "seq", ("then",))],
    "finally": [("S/S", "seq", ("then",))],
    "first": [("S/S", "seq", ("first",))],
    "after": [("(S/S)/S", "order", ("after",)), ("(S\\S)/S", "order", ("after",))],
    "before": [("(S/S)/S", "order", ("before",)), ("(S\\S)/S", "order", ("before",))],
    "once": [("(S/S)/S", "order", ("after",))],
}
# Semantically empty function words: their skip is cheap (skip_function).
EMPTY_WORDS: frozenset[str] = frozenset(
    [
        "please",
        "pls",
        "all",  # "all the pillows": the plural noun says every one
        "can",
        "could",
        "would",
        "will",
        "you",
        "i",
        "me",
        "us",
        "robot",
        "hey",
        "now",
        "just",
        "kindly",
        "also",
        "for",
        "thanks",
        "thank",
        "ok",
        "okay",
        "so",
        "here",
        "there",
        "over",
        "ahead",
        "be",
        "do",
    ]
)
# Verbs whose frames the fuzzy prior compares induced verbs with.
FRAME_NAMES: dict[str, str] = {
    "nav": "go",
    "pick": "pick",
    "open": "open",
    "close": "close",
    "turn_on": "turn",
    "turn_off": "turn",
    "place": "put",
    "pour": "pour",
}


class Lexicon:
    """The seed lexicon over lemma sequences.

    Args:
        vocab: The category vocabulary (names and attribute values come from it).
    """

    def __init__(self, vocab: Vocabulary) -> None:
        self.vocab = vocab
        self.entries: dict[tuple[str, ...], list[LexEntry]] = {}
        self.category_names: dict[str, str] = {}
        self.category_heads: dict[str, str] = {}
        for key, cat in vocab.categories.items():
            words = lemma_phrase(cat.name)
            self.category_names[key] = " ".join(words)
            if len(words) > 1:
                self.category_heads[key] = words[-1]
            self._add(LexEntry(words, "N", "noun", (key,)))
        self.attribute_values: tuple[str, ...] = tuple(
            v for vals in vocab.attributes.values() for v in vals
        )
        self.attribute_of: dict[str, str] = {
            v: a for a, vals in vocab.attributes.items() for v in vals
        }
        for v in self.attribute_values:
            self._add(LexEntry(lemma_phrase(v), "N/N", "adj", (v,)))
        for phrase, specs in FUNCTION_WORDS.items():
            words = tuple(phrase.split()) if phrase in ",;." else lemma_phrase(phrase) or (phrase,)
            for cat, cls, seed in specs:
                self._add(LexEntry(words, cat, cls, seed))
        # Names of the categories that hold things (what a noun used as a verb may name).
        self.receiving_names: tuple[str, ...] = tuple(
            c.name for key, c in vocab.categories.items() if self.receives((key,))
        )
        self.known_words: frozenset[str] = (
            frozenset(w for ws in self.entries for w in ws) | EMPTY_WORDS
        )
        # What a misspelt word may be read as: the words of seed entries (not the empty words,
        # which a misreading could only skip).
        self.spelling_words: tuple[str, ...] = tuple(
            sorted({w for ws in self.entries for w in ws if w.isalpha() and len(w) >= 2})
        )

    def _add(self, entry: LexEntry) -> None:
        lst = self.entries.setdefault(entry.words, [])
        if entry not in lst:
            lst.append(entry)

    def lookup(self, tokens: Sequence[Token]) -> list[tuple[int, int, LexEntry]]:
        """Every seed entry matching a span of ``tokens``: ``(start, end, entry)``."""
        lemmas = [t.lemma for t in tokens]
        surfaces = [t.surface for t in tokens]
        out: list[tuple[int, int, LexEntry]] = []
        n = len(tokens)
        for i in range(n):
            for j in range(i + 1, min(n, i + MAX_PHRASE) + 1):
                seen: set[LexEntry] = set()
                for key in (tuple(lemmas[i:j]), tuple(surfaces[i:j])):
                    for e in self.entries.get(key, ()):
                        if e not in seen:
                            seen.add(e)
                            out.append((i, j, e))
        return out

    def receives(self, categories: tuple[str, ...]) -> bool:
        """Whether one of these categories can hold things (a container or a surface)."""
        cats = self.vocab.categories
        return any(
            c in cats and {"container", "surface"} & set(cats[c].affordances) for c in categories
        )

    def is_known(self, lemma: str) -> bool:
        """Whether the seed lexicon has the word (alone or inside a phrase)."""
        return lemma in self.known_words
