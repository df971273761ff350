"""What a grounder derives from its vocabulary and lexical prior alone, shared in the process.

A grounder's sense tables, lexical analyses, per-scene features and WordNet lookups do not read
θ_lang: they are functions of the words, the category vocabulary, the WordNet database and the
``denominal`` and ``noun_template`` switches. A sweep worker builds a new grounder for every run,
and without sharing each run would rebuild them (several seconds of WordNet lookups per run).
Grounders built with the same vocabulary, database and switches therefore share one
:class:`LexicalTables`; the memo that holds them is registered (``COACTIVE_TORCH_CACHES=off``:
every grounder builds its own).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field

from coactive_torch.language.grounding import SceneFeatures, SenseTable
from coactive_torch.language.lexical import Parsed
from coactive_torch.language.lexical_prior import LexicalPrior
from coactive_torch.language.wordnet import DEFAULT_DIR as DEFAULT_WORDNET_DIR
from coactive_torch.language.wordnet import WordNet
from coactive_torch.memo import OwnedMemo
from coactive_torch.world.categories import Vocabulary

ANALYSES = 4096
"""Lexical analyses (one per instruction text) kept before starting afresh."""

_SHARED = OwnedMemo(
    32,
    name=f"{__name__}._SHARED",
    key="the category vocabulary, the WordNet database's version key and the denominal and "
    "noun-template switches",
)
_OWNER = object()  # the memo's one owner: the tables are the process's


@dataclass
class LexicalTables:
    """θ-independent lookups of one kind of grounder.

    Attributes:
        prior: WordNet relations and spellings (``None`` without a lexical prior).
        senses: ``(word key, class, kind, seed senses)`` → the word's sense table.
        scenes: Scene id → its features (valid for that very scene object).
        analyses: Instruction text → its lexical analysis.
    """

    prior: LexicalPrior | None
    senses: dict[tuple, SenseTable] = field(default_factory=dict)
    scenes: dict[str, SceneFeatures] = field(default_factory=dict)
    analyses: dict[str, Parsed] = field(default_factory=dict)


def lexical_tables(
    vocab: Vocabulary,
    *,
    lexical_prior: str | None,
    wordnet_dir: str | None,
    denominal: bool,
    noun_template: bool = True,
) -> LexicalTables:
    """The tables of grounders built with this vocabulary, prior and switches (shared).

    Args:
        vocab: The category vocabulary (its ``repr`` is its content).
        lexical_prior: ``"wordnet"`` or ``None``.
        wordnet_dir: The WordNet database (default: Debian's ``/usr/share/wordnet``).
        denominal: The grounder's ``denominal`` switch (it changes the lexical analyses).
        noun_template: The grounder's ``noun_template`` switch (it changes unknown nouns'
            sense tables).

    Raises:
        DataError: if the WordNet database is missing.
    """
    wordnet = WordNet(wordnet_dir or DEFAULT_WORDNET_DIR) if lexical_prior == "wordnet" else None
    digest = hashlib.sha256(repr(vocab).encode()).digest()
    key = (digest, wordnet.version_key() if wordnet else None, bool(denominal), bool(noun_template))
    return _SHARED.get_or_compute(
        key, _OWNER, lambda: LexicalTables(LexicalPrior(wordnet) if wordnet else None)
    )
