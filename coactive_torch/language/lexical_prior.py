"""Prior lexical knowledge of words the grounder was never trained on.

Two sources, both read offline:

* **WordNet relations** (:mod:`.wordnet`) between an unknown word and the name of each sense
  it could have (an object category, an attribute value, a verb's frame): a shared synset
  (``couch`` / sofa, ``telly`` / tv, ``shut`` / close), the word being a kind of the sense
  (``settee`` → sofa), the sense being a kind of the word (``shelf`` → bookshelf,
  ``refrigerator`` → fridge) and the word appearing in the sense's definition (``cupboard`` →
  cabinet). Each relation is a feature of the sense table whose weight is part of θ_lang, so
  corrections teach how far each kind of relation can be trusted (the lexical-resource
  features of semantic parsers, e.g. Kwiatkowski et al., EMNLP 2013).
* **Spelling**: a word that is neither in the lexicon nor an English word (a WordNet lemma) but
  within a small edit distance (optimal string alignment, adjacent transpositions included) of a
  lexicon word may be read as that word (``swich`` → switch, ``tabel`` → table), at the cost of a
  learned ``spell_fix`` weight.

Both are pure functions of the word and the database; :class:`LexicalPrior` remembers them for
its own lifetime (the grounder's).
"""

from __future__ import annotations

import re
from collections.abc import Iterable

import numpy as np
from rapidfuzz import process
from rapidfuzz.distance import OSA

from coactive_torch.language.wordnet import WordNet

RELATIONS = ("wn_synonym", "wn_hyponym", "wn_hypernym", "wn_gloss")
"""The relation features, in the order of :meth:`LexicalPrior.relations`' columns."""
WORD_SENSES = {"n": 3, "v": 4, "a": 3}
"""Senses of the unknown word considered, per part of speech (WordNet orders them by frequency)."""
NAME_SENSES = {"n": 2, "v": 10, "a": 2}
"""Senses of a sense's name considered: a seed verb is a word of many senses (*take* has 42),
and the one that names the frame is rarely among its first."""
HYPONYM_DEPTH = 2
"""The word may be this many hypernym steps below the name (a kind of it)."""
HYPERNYM_DEPTH = 3
"""The name may be this many hypernym steps below the word (the word is more general)."""
PHYSICAL_OBJECT = ("n", 2684)
"""WordNet 3.0's ``object.n.01`` (a tangible and visible entity)."""
THING_DEPTH = 18
"""Hypernym steps searched for it (WordNet's noun hierarchy is at most 19 deep)."""
MIN_SPELL_LENGTH = 3
"""Shorter words are never respelled."""
_GLOSS_WORD = re.compile(r"[a-z]+")


def _plural_free(words: Iterable[str]) -> set[str]:
    out = set()
    for w in words:
        out.add(w)
        if len(w) > 3 and w.endswith("s"):
            out.add(w[:-1])
    return out


class LexicalPrior:
    """WordNet relations and spelling neighbours, remembered per word.

    Args:
        wordnet: The database.
    """

    def __init__(self, wordnet: WordNet) -> None:
        self.wordnet = wordnet
        self._relations: dict[tuple, np.ndarray] = {}
        self._ancestors: dict[tuple, dict[tuple[str, int], int]] = {}
        self._spellings: dict[tuple, tuple[tuple[str, int], ...]] = {}
        self._words: dict[str, bool] = {}
        self._things: dict[str, bool] = {}
        self._nouns: dict[str, bool] = {}

    def key(self) -> str:
        """What the prior's answers depend on (for content digests)."""
        return "wordnet:" + self.wordnet.version_key()

    # ------------------------------------------------------------ relations
    def _up(self, pos: str, offset: int, depth: int) -> dict[tuple[str, int], int]:
        """Synsets reachable upward from ``offset`` within ``depth`` steps → their distance."""
        key = (pos, offset, depth)
        out = self._ancestors.get(key)
        if out is None:
            out = {}
            frontier = [(pos, offset)]
            for d in range(1, depth + 1):
                nxt = []
                for p, o in frontier:
                    for h in self.wordnet.synset(p, o).hypernyms:
                        if h not in out:
                            out[h] = d
                            nxt.append(h)
                frontier = nxt
            self._ancestors[key] = out
        return out

    def relations(self, word: str, names: Iterable[str], pos: str = "n") -> np.ndarray:
        """``r: (K, 4)`` — for each name, which relations ``word`` has with it (0 or 1).

        Columns as :data:`RELATIONS`. A name of several words is looked up as one lemma
        (``trash can`` → ``trash_can``).

        Args:
            word: The unknown word (a lemma; ``_`` joins multi-word keys).
            names: Per sense, the word(s) naming it (several alternatives joined by ``|``).
            pos: WordNet part of speech of both.
        """
        names = tuple(names)
        key = (word, names, pos)
        out = self._relations.get(key)
        if out is not None:
            return out
        wn = self.wordnet
        out = np.zeros((len(names), len(RELATIONS)))
        mine = wn.synsets(word, pos, limit=WORD_SENSES[pos])
        if mine:
            my_ids = {(s.pos, s.offset) for s in mine}
            my_up: dict[tuple[str, int], int] = {}
            for s in mine:
                my_up.update(self._up(s.pos, s.offset, HYPONYM_DEPTH))
            for k, alternatives in enumerate(names):
                for name in alternatives.split("|"):
                    if not name or name.replace(" ", "_") == word:
                        continue
                    theirs = wn.synsets(name.replace(" ", "_"), pos, limit=NAME_SENSES[pos])
                    their_ids = {(s.pos, s.offset) for s in theirs}
                    if my_ids & their_ids:
                        out[k, 0] = 1.0
                    elif my_up.keys() & their_ids:
                        out[k, 1] = 1.0
                    elif any(
                        my_ids & self._up(s.pos, s.offset, HYPERNYM_DEPTH).keys() for s in theirs
                    ):
                        out[k, 2] = 1.0
                    if theirs and word in _plural_free(_GLOSS_WORD.findall(theirs[0].gloss)):
                        out[k, 3] = 1.0
        out.setflags(write=False)
        self._relations[key] = out
        return out

    def names_a_thing(self, word: str) -> bool:
        """Whether ``word``'s most frequent noun sense is a physical object (WordNet).

        *cat*, *garbage*, *bookcase* name things; *way*, *reason*, *sec* do not: a request about
        a thing no scene object is known to be is not understood, while a filler word the
        parser read as a noun is no reason to refuse. A compound WordNet lacks is judged by
        its head, its last word (*ceiling fan*: a fan).
        """
        v = self._things.get(word)
        if v is None:
            first = self.wordnet.offsets(word, "n")[:1]
            if first:
                v = PHYSICAL_OBJECT in self._up("n", first[0], THING_DEPTH)
            else:
                head = word.rsplit("_", 1)
                v = len(head) == 2 and bool(head[1]) and self.names_a_thing(head[1])
            self._things[word] = v
        return v

    def may_be_noun(self, word: str) -> bool:
        """Whether ``word`` may be a noun: WordNet gives it a noun sense, or does not know it.

        *away*, *quickly*, *gently* are English words of other parts of speech only.
        """
        v = self._nouns.get(word)
        if v is None:
            v = self._nouns[word] = bool(self.wordnet.offsets(word, "n")) or not self.is_word(word)
        return v

    def is_adverb(self, word: str) -> bool:
        """Whether WordNet gives ``word`` an adverb sense (*down*, *still*)."""
        return bool(self.wordnet.offsets(word, "r"))

    # ------------------------------------------------------------ spelling
    def is_word(self, lemma: str) -> bool:
        """Whether ``lemma`` is an English word (a WordNet lemma)."""
        v = self._words.get(lemma)
        if v is None:
            v = self._words[lemma] = self.wordnet.is_word(lemma)
        return v

    def spellings(self, lemma: str, vocabulary: tuple[str, ...]) -> tuple[tuple[str, int], ...]:
        """Lexicon words ``lemma`` may be a misspelling of, nearest first: ``(word, distance)``.

        Only a word that is not itself an English word, of at least
        :data:`MIN_SPELL_LENGTH` letters, within one edit (two from seven letters on).

        Args:
            lemma: The unknown word.
            vocabulary: The lexicon's words.
        """
        key = (lemma, vocabulary)
        out = self._spellings.get(key)
        if out is not None:
            return out
        out = ()
        if len(lemma) >= MIN_SPELL_LENGTH and lemma.isalpha() and not self.is_word(lemma):
            limit = 2 if len(lemma) >= 7 else 1
            hits = process.extract(
                lemma, vocabulary, scorer=OSA.distance, score_cutoff=limit, limit=None
            )
            # Nearest first, then alphabetical: independent of the vocabulary's order.
            out = tuple(sorted(((w, int(d)) for w, d, _ in hits), key=lambda t: (t[1], t[0])))
        self._spellings[key] = out
        return out
