"""The layout of θ_lang and the features every score is built from.

The effective weight vector ``w`` is one flat vector ``(G + H,)``; θ_lang starts at 0,
``w[:G] = w0 + s ⊙ θ[:G]`` with ``w0`` the priors below and ``s`` = :data:`GLOBAL_SCALE`,
and ``w[G:] = θ[G:]``:

* ``[0, G)`` — named global weights (:data:`GLOBAL_FEATURES`): rule weights, priors of
  seed vs. induced entries, grounding weights (attribute match, spatial relation,
  pronoun antecedents), domain penalties. Their starting values encode the seed
  grammar's preferences.
* ``[G, G + H)`` — a hashed table of per-entry weights (the hashing trick): one slot per
  lexical entry ``L|word|category``, per sense ``S|word|class|sense``, per skip
  ``K|word``, and templates shared by all induced entries (``T|category``,
  ``T|kind|sense``: what unknown words tend to be). All start at 0 (neutral), so an
  induced entry's candidate senses tie until learning separates them. The table has a fixed size, so
  the lexicon may grow without changing the state dict; the keys are hashed with CRC-32 (stable
  across runs).

Index 0 is ``pad``: a weight that always meets a zero value (padding of index arrays).
"""

from __future__ import annotations

import zlib
from collections.abc import Iterable

import numpy as np
from rapidfuzz import fuzz

from coactive_torch.language.lexical_prior import RELATIONS as PRIOR_RELATIONS

HASH_SIZE = 1 << 18
"""Slots of the hashed lexical table."""

# name → (initial value, what it weighs)
GLOBAL_FEATURES: dict[str, tuple[float, str]] = {
    "pad": (0.0, "padding; always multiplied by 0"),
    # --- lexical entries -------------------------------------------------------
    "seed_entry": (1.0, "a seed lexical entry is used"),
    "induced_noun": (0.0, "an induced noun entry (word ⊢ N) is used"),
    "induced_adj": (0.0, "an induced adjective entry (word ⊢ N/N) is used"),
    "induced_rel": (0.0, "an induced relation entry (PP/NP or (N\\N)/NP) is used"),
    "induced_verb": (0.0, "an induced verb entry (S/NP, S/PP, (S/PP)/NP, particle) is used"),
    "denominal": (-1.0, "a noun used as a verb: put the object in/on what it names (bin it)"),
    "skip": (-1.0, "a word is skipped (treated as semantically empty)"),
    "skip_function": (1.0, "the skipped word is a seed function word (please, you, me)"),
    "skip_content": (
        -3.0,
        "the skipped word has a seed entry (a determiner, preposition, noun, verb, ...)",
    ),
    "skip_sentence": (
        -1.5,
        "a whole sentence is skipped (chatty asides: 'it's getting dark in here.')",
    ),
    # --- rules -----------------------------------------------------------------
    "rule_fapp": (0.0, "forward application"),
    "rule_bapp": (0.0, "backward application"),
    "rule_fcomp": (-0.05, "forward composition"),
    "rule_bcomp": (-0.05, "backward composition"),
    "rule_conj": (0.0, "CONJ X → X[conj]"),
    "rule_coord": (0.0, "X X[conj] → X"),
    "rule_bare_np": (-0.5, "bare noun N → NP"),
    "rule_ellipsis": (-1.0, "(S/PP)/NP → S/PP with an implicit pronoun"),
    "rule_topic": (-2.0, "NP → S: a lone noun phrase read as a clause (go there / mention it)"),
    "rule_verbless": (-2.0, "NP → S/PP: a verbless goal clause ('blanket onto the bed')"),
    "rule_skip": (0.0, "skip rule X ∅ → X (added to every skip)"),
    "rule_discourse": (0.0, "sequencing of separate sentences"),
    # --- senses ----------------------------------------------------------------
    "seed_sense": (3.0, "the seed sense of a seed entry"),
    "sense_mismatch": (-4.0, "a sense of a seed entry other than its seed sense"),
    "fuzzy_sense": (3.0, "× character similarity of an induced word to the sense's name"),
    "head_sense": (
        1.0,
        "induced noun = head word of a multi-word category name (table → coffee table)",
    ),
    "wn_synonym": (3.0, "an induced word shares a WordNet synset with the sense's name"),
    "wn_hyponym": (2.0, "an induced word is a kind of the sense's name (WordNet: settee → sofa)"),
    "wn_hypernym": (
        0.5,
        "the sense's name is a kind of an induced word (WordNet: shelf → bookshelf)",
    ),
    "wn_gloss": (1.0, "an induced word occurs in the WordNet definition of the sense's name"),
    "spell_fix": (
        -1.0,
        "a word outside lexicon and dictionary is read as a lexicon word it misspells",
    ),
    # --- grounding ---------------------------------------------------------------
    "attr_match": (2.0, "the object has the adjective's attribute value"),
    "attr_conflict": (-2.0, "the object has another value of that attribute"),
    "lateral": (1.5, "× how far left/right the object is, seen from the robot (left/right)"),
    "rel_weight": (1.0, "× log P(relation holds between object and landmark)"),
    "sal_near_robot": (
        0.5,
        "× closeness of the object to the robot's start (0..1): salience, breaks ties",
    ),
    "sal_item": (0.0, "the object is a small item (not furniture/appliance)"),
    "pron_recent": (2.0, "pronoun resolved to the most recently mentioned object"),
    "pron_second": (1.0, "pronoun resolved to the second most recently mentioned object"),
    "pron_held": (2.5, "pronoun resolved to the object in the gripper"),
    "pron_group": (3.0, "plural pronoun (them) resolved to a whole coordinated group"),
    "pron_none": (-2.0, "pronoun with no antecedent resolved to some object"),
    "pron_other": (-4.0, "pronoun resolved to an object that is no antecedent"),
    "implicit_place": (0.0, "a container the words leave out ('put it inside') is filled in"),
    "implicit_mentioned": (2.0, "the left-out container is one mentioned earlier"),
    "implicit_nearest": (1.0, "the left-out container is the one nearest the object"),
    # --- domain ------------------------------------------------------------------
    "clause": (-1.0, "per clause (verb application): prefers readings with fewer clauses"),
    "dom_violation": (-6.0, "per precondition the completed sequence still violates"),
    "dom_inserted": (0.0, "per step the domain (or an implicit PICK) inserted"),
    "dom_redundant": (-3.0, "per PLACE that puts an object straight back where it was picked from"),
    "empty_plan": (-4.0, "the empty action sequence"),
}
GLOBAL_NAMES: tuple[str, ...] = tuple(GLOBAL_FEATURES)
G = len(GLOBAL_NAMES)
_GIDX = {n: i for i, n in enumerate(GLOBAL_NAMES)}
RULE_FEATURE = {
    r: _GIDX[f"rule_{r}"]
    for r in (
        "fapp",
        "bapp",
        "fcomp",
        "bcomp",
        "conj",
        "coord",
        "bare_np",
        "ellipsis",
        "topic",
        "verbless",
        "skip",
    )
}
RULE_FEATURE["discourse"] = _GIDX["rule_discourse"]
RULE_FEATURE["skip_sentence"] = _GIDX["skip_sentence"]


def g(name: str) -> int:
    """Index of the global feature ``name``."""
    return _GIDX[name]


def h(key: str) -> int:
    """Index of the hashed feature ``key`` (``L|couch|N``)."""
    return G + (zlib.crc32(key.encode("utf-8")) % HASH_SIZE)


def initial_theta() -> np.ndarray:
    """(G + H,) float64 starting weights: global defaults, hashed table zero."""
    theta = np.zeros(G + HASH_SIZE, dtype=np.float64)
    for name, (value, _doc) in GLOBAL_FEATURES.items():
        theta[_GIDX[name]] = value
    return theta


GLOBAL_SCALE = 0.25
"""Step scale of the shared global weights relative to per-entry weights."""


GLOBAL_RADIUS = 4.0
"""Default of how far learning may move a global weight from its prior, in weight units."""

NEVER_POSITIVE = frozenset({"rule_skip"})
"""Globals with a zero prior that learning may lower but never raise above 0.

Skipping a word is always added ``rule_skip``; a positive value would make every skip a gain.
"""


def global_bounds(
    radius: float | None = GLOBAL_RADIUS, *, keep_signs: bool = True
) -> tuple[np.ndarray, np.ndarray]:
    """(G,) lower and upper bounds of the effective global weights ``w[:G]``.

    Learning may re-weight the seed grammar's preferences but not invert them: a weight with a
    positive prior stays ≥ 0, one with a negative prior stays ≤ 0 (a relation's likelihood
    cannot come to count against the object it describes, a skipped content word cannot come
    to earn score), and none moves more than ``radius`` from its prior. Weights with a zero
    prior may take either sign (:data:`NEVER_POSITIVE` excepted). ``radius=None`` keeps only
    the signs; ``keep_signs=False`` keeps only the radius. Noisy or partial targets then
    cannot drive the shared weights without bound (the weights of single words, ``w[G:]``,
    are unbounded).
    """
    r = np.inf if radius is None else float(radius)
    if not r >= 0:
        raise ValueError(f"radius must be >= 0 or None, got {radius!r}")
    w0 = initial_theta()[:G]
    lo, hi = w0 - r, w0 + r
    if keep_signs:
        lo = np.where(w0 > 0, np.maximum(0.0, lo), lo)
        hi = np.where(w0 < 0, np.minimum(0.0, hi), hi)
        for name in NEVER_POSITIVE:
            hi[_GIDX[name]] = 0.0
    lo[_GIDX["pad"]] = hi[_GIDX["pad"]] = 0.0
    return lo, hi


def theta_scale() -> np.ndarray:
    """(G + H,) float64 scale ``s`` of the parametrisation ``w = w0 + s ⊙ θ``."""
    s = np.ones(G + HASH_SIZE, dtype=np.float64)
    s[:G] = GLOBAL_SCALE
    s[_GIDX["pad"]] = 0.0
    return s


def fuzzy(word: str, name: str) -> float:
    """Character-similarity prior in [0, 1]: 0 below 72% similarity (rapidfuzz ratio).

    Words shorter than 4 letters get 0 (``up`` vs ``cup`` is not a typo).
    """
    if len(word) < 4 or word == name:
        return 0.0
    r = fuzz.ratio(word, name)
    return max(0.0, (r - 72.0) / 28.0)


def lexical_features(key: str, cat: str, cls: str, seed: bool) -> tuple[int, ...]:
    """θ indices of using the entry ``key ⊢ cat``.

    Its own weight, the seed/induced prior and, for an induced entry, a template weight ``T|cat``
    shared by all induced entries of that category (so learning that unknown words are often verbs
    generalises).
    """
    if seed:
        return (h(f"L|{key}|{cat}"), g("seed_entry"))
    return (h(f"L|{key}|{cat}"), g(f"induced_{cls}"), h(f"T|{cat}"))


def skip_features(key: str, function_word: bool, content_word: bool) -> tuple[int, ...]:
    """θ indices of skipping the word ``key``."""
    fs = [h(f"K|{key}"), g("skip")]
    if function_word:
        fs.append(g("skip_function"))
    if content_word:
        fs.append(g("skip_content"))
    return tuple(fs)


SENSE_COLUMNS = 4 + len(PRIOR_RELATIONS)
"""Columns of a sense table: own weight, seed or fuzzy prior, head prior, template, relations."""


def sense_table(
    key: str,
    cls: str,
    senses: Iterable[str],
    seed: tuple[str, ...],
    names: dict[str, str] | None = None,
    heads: dict[str, str] | None = None,
    template: str | None = None,
    relations: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Sense feature arrays of one entry: ``idx (K, C)`` int64, ``val (K, C)`` float64.

    Row k scores sense k: its hashed weight ``S|key|cls|sense``, plus the seed prior
    (``seed_sense`` / ``sense_mismatch``) for a seed entry, or for an induced one the
    priors ``fuzzy_sense`` × similarity to the sense's name, ``head_sense``, and a
    template weight ``T|template|sense`` shared by every induced entry of that kind
    (unknown transitive verbs → which frame; unknown prepositions → which relation), and
    the WordNet relations of the word with the sense's name (``wn_*``).

    Args:
        key: The entry's word key.
        cls: Its class (``noun``, ``adj``, ``rel``, ``verb``).
        senses: Candidate senses, in order.
        seed: The entry's seed senses (empty: induced).
        names: Sense → the word(s) it is named by (for the fuzzy prior).
        heads: Sense → head word of a multi-word name (for the head prior).
        template: Template name for induced entries (``None``: no template weight).
        relations: ``(K, 4)`` the word's lexical-resource relations with each sense's name
            (:meth:`~.lexical_prior.LexicalPrior.relations`; induced entries only).
    """
    senses = list(senses)
    idx = np.zeros((len(senses), SENSE_COLUMNS), dtype=np.int64)
    val = np.zeros((len(senses), SENSE_COLUMNS), dtype=np.float64)
    word = key.replace("_", " ")
    last = word.split()[-1] if word else word
    for k, s in enumerate(senses):
        idx[k, 0], val[k, 0] = h(f"S|{key}|{cls}|{s}"), 1.0
        if seed:
            idx[k, 1], val[k, 1] = (
                (g("seed_sense"), 1.0) if s in seed else (g("sense_mismatch"), 1.0)
            )
        else:
            if names and s in names:
                sim = fuzzy(word, names[s])
                if sim > 0:
                    idx[k, 1], val[k, 1] = g("fuzzy_sense"), sim
            if heads and heads.get(s) in (word, last):
                idx[k, 2], val[k, 2] = g("head_sense"), 1.0
            if template is not None:
                idx[k, 3], val[k, 3] = h(f"T|{template}|{s}"), 1.0
            if relations is not None:
                for c, name in enumerate(PRIOR_RELATIONS):
                    if relations[k, c]:
                        idx[k, 4 + c], val[k, 4 + c] = g(name), float(relations[k, c])
    return idx, val
