"""Grounding instructions with the seed grammar and any θ_lang, on numpy alone.

The pipeline for one instruction (Misra et al., RSS 2014 / IJRR 2016, with the CCG parser of
Zettlemoyer & Collins, UAI 2005):

1. :func:`~coactive_torch.language.tokens.tokenize` (simplemma lemmas);
2. lexical analysis (:mod:`.lexical`) — seed entries (:mod:`.lexicon`) and induced
   candidates for unknown words (:mod:`.induction`);
3. CKY chart parsing over CCG categories with a beam (:mod:`.chart`), items scored by
   θ_lang (entry, rule, skip weights) plus the best grounding of their noun phrases;
4. decoding (:mod:`.decode`): verb frames, referents (:mod:`.grounding`, spatial
   relations from :mod:`.spatial`), pronouns, implicit PICK, domain completion/check;
5. ranking by the total score ``S_θ(x, d, g)`` — a log-linear score of derivation ``d``
   and grounding ``g``.

:class:`GroundingCore` is that pipeline for whatever effective weights ``w`` its subclass
provides: :class:`~coactive_torch.language.model.LanguageGrounder` holds θ_lang as a torch
parameter (learning, checkpoints, gradients of ``U_lang``); :class:`SeedGrounder` grounds with
the seed grammar's weights and never imports torch (the ``ground`` command's quick start).
"""

from __future__ import annotations

import hashlib
import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from contextlib import AbstractContextManager, nullcontext
from dataclasses import dataclass, field

import numpy as np

from coactive_torch.data.instructions import Task
from coactive_torch.language import explain as explanations
from coactive_torch.language import features as lex_features
from coactive_torch.language import forced as forcing
from coactive_torch.language.chart import ChartParser, Item, LexItem, ParseConfig
from coactive_torch.language.conditions import conditional_roots
from coactive_torch.language.decode import Candidate, DecodeConfig, Decoder, Recipe, sense_scores
from coactive_torch.language.grounding import NUMPY_OPS, ReferenceModel, SceneFeatures, SenseTable
from coactive_torch.language.lexical import Parsed, analyse
from coactive_torch.language.lexical_prior import LexicalPrior
from coactive_torch.language.lexicon import FRAME_NAMES, LATERAL_SENSES, Lexicon
from coactive_torch.language.semantics import FRAMES, PARTICLE_FRAMES, RELATIONS, Ref, Word
from coactive_torch.language.tables import ANALYSES, lexical_tables
from coactive_torch.memo import OwnedMemo
from coactive_torch.world.categories import Vocabulary, load_vocabulary
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action
from coactive_torch.world.scene import Scene

MEMO_SIZE = 2048
"""Groundings remembered per process (cleared when full)."""
_GROUNDINGS = OwnedMemo(
    MEMO_SIZE,
    name=f"{__name__}._GROUNDINGS",
    key="text, scene, k and the grounder's content digest (θ_lang, priors, vocabulary, beams)",
)
"""Groundings by text, scene and the grounder's content (weights, vocabulary, beams).

Shared by every grounder in the process: the runs of a sweep worker start from the same θ_lang, some
never change it, and a run that repeats another's updates repeats its groundings.
"""
SCORE_MEMO = 64
"""Per-θ noun-phrase score memos remembered per process (cleared when full)."""
_SCORES = OwnedMemo(
    SCORE_MEMO,
    name=f"{__name__}._SCORES",
    key="a grounder's scene features and its content digest (θ_lang, priors, vocabulary, beams)",
)
"""The memo of noun-phrase scores and referents each parse and decode fills, per θ and scene.

Every instruction grounded in one scene under one θ (an evaluation's, a correction's widened
parse after the grounding it corrects) scores its phrases in it: a phrase's scores are a
function of the phrase, the scene's features and θ alone.
"""


def _frame_verbs(lexicon: Lexicon) -> dict[str, str]:
    """Frame → the seed verbs that evoke it (``|``-joined lemmas; WordNet relations' names)."""
    out: dict[str, set[str]] = {}
    for words, entries in lexicon.entries.items():
        for e in entries:
            if e.cls == "verb":
                for frame in e.seed:
                    out.setdefault(frame, set()).add("_".join(words))
    return {f: "|".join(sorted(v)) for f, v in out.items()}


@dataclass(frozen=True)
class Grounding:
    """One ranked interpretation.

    Attributes:
        sequence: Domain-completed actions (executable unless ``violations``).
        score: ``S_θ`` of its best derivation and grounding.
        probability: Softmax of the k-best scores (a confidence for attribution).
        violations: Preconditions it still breaks (plain words).
        derivation: Bracketed CCG derivation (``""`` for the empty plan).
    """

    sequence: tuple[Action, ...]
    score: float
    probability: float = 1.0
    violations: tuple[str, ...] = ()
    derivation: str = ""
    candidate: Candidate | None = field(default=None, repr=False, compare=False)

    def __str__(self) -> str:
        return " ".join(str(a) for a in self.sequence) or "<empty>"


@dataclass(frozen=True)
class GroundingResult:
    """The k-best list of one instruction.

    Attributes:
        candidates: Groundings, best first (never empty).
        reason: ``None``, or why the result is degenerate (empty text, no known words,
            no parse, a missing object, a violated precondition).
        tokens: The lemmas the parser saw.
        understood: ``False`` when the grounder abstains: a word that carries the request's
            content is not understood, or every reading breaks a precondition. The best
            candidate is then the empty sequence (the robot does nothing and says why).
        unknown_words: The words that were not understood (as typed).
    """

    candidates: tuple[Grounding, ...]
    reason: str | None = None
    tokens: tuple[str, ...] = ()
    understood: bool = True
    unknown_words: tuple[str, ...] = ()

    @property
    def best(self) -> Grounding:
        """The top-ranked grounding."""
        return self.candidates[0]

    @property
    def margin(self) -> float:
        """Score gap top-1 − top-2 (``inf`` with a single candidate)."""
        if len(self.candidates) < 2:
            return math.inf
        return self.candidates[0].score - self.candidates[1].score


class GroundingCore(ABC):
    """The grounding pipeline over the effective weights a subclass provides.

    Subclasses call :meth:`_init_core` and provide :meth:`_weights_np` (the effective weights
    ``w: (P,)``), :meth:`content_key` (a digest of everything ``ground`` reads besides its
    arguments) and, where weights are tensors, :meth:`no_grad`.
    """

    def _init_core(
        self,
        vocab: Vocabulary | None,
        *,
        parse: ParseConfig | None,
        decode: DecodeConfig | None,
        lexical_prior: str | None,
        wordnet_dir: str | None,
        abstain: bool,
        denominal: bool,
        noun_template: bool = True,
    ) -> None:
        """Build the lexicon, the shared tables, the parser and the decoder.

        Raises:
            ValueError: if ``lexical_prior`` is neither ``"wordnet"`` nor ``None``.
        """
        self.vocab = vocab or load_vocabulary()
        self.lexicon = Lexicon(self.vocab)
        if lexical_prior not in (None, "wordnet"):
            raise ValueError(f"lexical_prior must be 'wordnet' or null, got {lexical_prior!r}")
        self.abstain = bool(abstain)
        self.denominal = bool(denominal)
        self.noun_template = bool(noun_template)
        # θ-independent lookups, shared by every grounder of this vocabulary, prior and switches.
        self._shared = lexical_tables(
            self.vocab,
            lexical_prior=lexical_prior,
            wordnet_dir=wordnet_dir,
            denominal=self.denominal,
            noun_template=self.noun_template,
        )
        self.prior_knowledge: LexicalPrior | None = self._shared.prior
        self._frame_verbs = _frame_verbs(self.lexicon)
        self.parser = ChartParser(lex_features.RULE_FEATURE, parse or ParseConfig())
        self.refs = ReferenceModel(self.sense_table)
        self.decoder = Decoder(self.refs, self.sense_table, decode or DecodeConfig())
        self._tables = self._shared.senses
        self._scenes = self._shared.scenes
        self._lexical = self._shared.analyses
        self._categories = list(self.vocab.categories)

    @abstractmethod
    def _weights_np(self) -> np.ndarray:
        """The effective weights ``w: (P,)`` as read-only numpy."""

    @abstractmethod
    def content_key(self) -> bytes:
        """A digest of everything ``ground`` reads besides its arguments."""

    def no_grad(self) -> AbstractContextManager:
        """Where weights are tensors: a block that records no graph (numpy: nothing to do)."""
        return nullcontext()

    def _config_digest(self) -> hashlib._Hash:
        """A hash fed with the vocabulary, beams, prior and switches (weights not included)."""
        prior = self.prior_knowledge.key() if self.prior_knowledge else None
        return hashlib.sha256(
            repr(
                (
                    self.vocab,
                    self.parser.config,
                    self.decoder.config,
                    prior,
                    self.abstain,
                    self.denominal,
                    self.noun_template,
                )
            ).encode()
        )

    # ------------------------------------------------------------ tables
    def sense_table(self, word: Word, cat: str) -> SenseTable:
        """Sense features ``idx, val: (K, C)`` of ``word`` used as ``cat`` (cached)."""
        kind = (
            "N"
            if cat == "N"
            else "ADJ"
            if cat in ("N/N", "N\\N")
            else "REL"
            if cat in ("PP/NP", "(N\\N)/NP")
            else cat
        )
        key = (word.key, word.cls, kind, word.seed)
        t = self._tables.get(key)
        if t is not None:
            return t
        lx = self.lexicon
        prior = self.prior_knowledge if not word.seed else None
        if kind == "N":
            if word.cls == "any":
                c = len(self._categories)
                cols = lex_features.SENSE_COLUMNS
                t = (np.zeros((c, cols), dtype=np.int64), np.zeros((c, cols)))
            else:
                t = lex_features.sense_table(
                    word.key,
                    "noun",
                    self._categories,
                    word.seed,
                    lx.category_names,
                    lx.category_heads,
                    template="noun" if self.noun_template else None,
                    relations=prior.relations(
                        word.key, [self.vocab.categories[c].name for c in self._categories], "n"
                    )
                    if prior
                    else None,
                )
        elif kind == "ADJ":
            senses = list(lx.attribute_values) + list(LATERAL_SENSES)
            t = lex_features.sense_table(
                word.key,
                "adj",
                senses,
                word.seed,
                {v: v for v in lx.attribute_values},
                template="adj",
                relations=prior.relations(word.key, senses, "a") if prior else None,
            )
        elif kind == "REL":
            t = lex_features.sense_table(word.key, "rel", RELATIONS, word.seed, template="rel")
        elif kind in FRAMES:
            frames = FRAMES[kind]
            t = lex_features.sense_table(
                word.key,
                "verb",
                frames,
                word.seed,
                FRAME_NAMES,
                template=kind,
                relations=self._verb_relations(prior, word.key, frames) if prior else None,
            )
        else:
            raise ValueError(f"no senses for category {cat!r}")
        self._tables[key] = t
        return t

    def _verb_relations(self, prior: LexicalPrior, key: str, frames: Sequence[str]) -> np.ndarray:
        """``(K, 4)`` WordNet relations of an unknown verb with each frame's seed verbs.

        A frame that takes a particle is also compared as a phrasal verb (``switch`` + *on* with
        ``turn_on``: WordNet lists *switch on* and *turn on* as one synset).
        """
        plain = prior.relations(key, [self._frame_verbs.get(f, "") for f in frames], "v")
        out = plain.copy()
        for prt, with_particle in PARTICLE_FRAMES.items():
            names = [
                "|".join(f"{v}_{prt}" for v in self._frame_verbs.get(f, "").split("|") if v)
                if f in with_particle
                else ""
                for f in frames
            ]
            if any(names):
                out = np.maximum(out, prior.relations(f"{key}_{prt}", names, "v"))
        out.setflags(write=False)
        return out

    def scene_features(self, scene: Scene) -> SceneFeatures:
        """Per-scene features (built once per scene object)."""
        sf = self._scenes.get(scene.id)
        if sf is None or sf.scene is not scene:
            sf = SceneFeatures(scene, self.lexicon)
            self._scenes[scene.id] = sf
        return sf

    def score_cache(self, sf: SceneFeatures) -> dict:
        """The noun-phrase score memo of ``sf`` under the current θ (see :data:`_SCORES`).

        A new dict whenever caching is off.
        """
        return _SCORES.get_or_compute((id(sf), self.content_key()), sf, dict)

    # ------------------------------------------------------------ lexical
    def _lex(self, text: str) -> Parsed:
        """The lexical analysis of ``text`` (:func:`~.lexical.analyse`), cached per text."""
        cached = self._lexical.get(text)
        if cached is not None:
            return cached
        parsed = analyse(self.lexicon, text, prior=self.prior_knowledge, denominal=self.denominal)
        if len(self._lexical) > ANALYSES:
            self._lexical.clear()
        self._lexical[text] = parsed
        return parsed

    def _with_bonus(self, items: list[LexItem], theta: np.ndarray) -> list[LexItem]:
        """Lexical items with the optimistic best-sense score of verbs and relations."""
        out = []
        for lx in items:
            if lx.cat in FRAMES or lx.cat == "PP/NP":
                idx, val = self.sense_table(lx.word, lx.cat)
                bonus = float(sense_scores((theta[idx] * val).sum(-1)).max())
                lx = LexItem(lx.start, lx.end, lx.cat, lx.word, lx.feats, bonus)
            out.append(lx)
        return out

    # ------------------------------------------------------------ core
    def _parse(
        self,
        parsed: Parsed,
        sf: SceneFeatures,
        theta: np.ndarray,
        cache: dict,
        config: ParseConfig | None = None,
    ) -> list[Item]:
        if not parsed.tokens:
            return []

        def bonus(ref: Ref) -> float:
            # The chart asks again for every derivation of a phrase.
            key = ("<bonus>", ref)
            v = cache.get(key)
            if v is None:
                v = cache[key] = (
                    0.0
                    if ref.pronoun or sf.n == 0
                    else float(self.refs.scores(ref, sf, theta, NUMPY_OPS, cache).max())
                )
            return v

        lexical = self._with_bonus(parsed.lexical, theta)

        def chart(starts: frozenset[int], ends: frozenset[int]) -> list[Item]:
            return self.parser.parse(
                len(parsed.tokens),
                lexical,
                parsed.skips,
                theta,
                bonus,
                clause_starts=starts,
                sentence_ends=ends,
                config=config,
            )

        c = parsed.construction
        if c is not None:
            # The subject and the request are parsed as sentences of their own (the condition's
            # other words in neither); a reading must have both (see conditions.py).
            starts = {s[0] for s in (c.subject, c.request) if s is not None}
            found = conditional_roots(
                chart(parsed.clause_starts | starts, c.hidden), c, parsed.tokens
            )
            if found:
                return found
        return chart(parsed.clause_starts, parsed.sentence_ends)

    def _empty(self, theta: np.ndarray) -> Candidate:
        rec = Recipe([lex_features.g("empty_plan")], [1.0])
        return Candidate((), (), float(theta[lex_features.g("empty_plan")]), None, (), [], 0, rec)

    def _candidates(
        self, task: Task, ctx: SceneContext
    ) -> tuple[Parsed, SceneFeatures, list[Candidate]]:
        theta = self._weights_np()
        parsed = self._lex(task.text)
        sf = self.scene_features(ctx.scene)
        cache = self.score_cache(sf)
        roots = self._parse(parsed, sf, theta, cache)
        cands = (
            self.decoder.decode(roots, sf, ctx.domain, theta, cache=cache) if roots and sf.n else []
        )
        cands.append(self._empty(theta))
        cands.sort(key=lambda c: -c.score)
        return parsed, sf, cands

    # ------------------------------------------------------------ API
    def ground(self, task: Task, ctx: SceneContext, *, k: int = 5) -> GroundingResult:
        """The k-best domain-completed action sequences for ``task`` in ``ctx``'s scene.

        Never raises on bad text: an empty instruction, one without known words or one
        naming an object the scene lacks gives a ranked result with a ``reason``.

        The result is memoised by the grounder's content (see :meth:`content_key`): grounding
        is a function of the text, the scene, the weights, the vocabulary and the beams alone,
        and training re-grounds the same instructions many times between updates.
        """
        key = (task.text, id(ctx.scene), k, self.content_key())
        return _GROUNDINGS.get_or_compute(key, ctx.scene, lambda: self._ground(task, ctx, k=k))

    def clear_memo(self) -> None:
        """Forget remembered groundings, in every grounder of the process.

        Benchmarks time the parse, not the memo.
        """
        _GROUNDINGS.clear()

    def _ground(self, task: Task, ctx: SceneContext, *, k: int) -> GroundingResult:
        with self.no_grad():
            parsed, sf, cands = self._candidates(task, ctx)
        lemmas = tuple(t.lemma for t in parsed.tokens)
        # A reading that breaks a precondition is never acted on. When the best reading does,
        # the next one that does not is acted on only if it is understood (a guess at a word
        # is no answer to "the fridge is already closed"); else the robot abstains.
        by_score = cands
        if self.abstain:
            cands = sorted(cands, key=lambda c: bool(c.violations))  # stable: by score within
        unknown = explanations.unknown_words(self, parsed, sf, cands[0])
        # A condition that does not hold is understood: the empty plan is the answer.
        understood = (bool(cands[0].sequence) or cands[0].note is not None) and not (
            unknown or cands[0].violations
        )
        broken = None
        if not understood and self.abstain:
            cands = sorted(cands, key=lambda c: bool(c.sequence))  # the empty plan first
            # Say why, if some understood reading was refused for a precondition.
            broken = next(
                (
                    c
                    for c in by_score
                    if c.violations and not explanations.unknown_words(self, parsed, sf, c)
                ),
                None,
            )
            if broken is not None:
                unknown = ()  # the words were understood; what they ask for cannot be done here
        top = cands[: max(1, k)]
        scores = np.array([c.score for c in top])
        probs = np.exp(scores - scores.max())
        probs /= probs.sum()
        out = tuple(
            Grounding(
                c.sequence,
                float(c.score),
                float(p),
                tuple(v.reason for v in c.violations),
                c.root.tree([t.surface for t in parsed.tokens]) if c.root is not None else "",
                c,
            )
            for c, p in zip(top, probs, strict=True)
        )
        return GroundingResult(
            out,
            explanations.reason(self, parsed, sf, top[0], unknown, broken),
            lemmas,
            understood,
            tuple(w for w, _ in unknown),
        )

    def _forced_many(
        self, task: Task, ctx: SceneContext, targets: Sequence[tuple[Action, ...]]
    ) -> tuple[list[tuple[Candidate, float]], SceneFeatures]:
        """Per target: the best candidate yielding it and 0 (:func:`~.forced.forced_many`)."""
        return forcing.forced_many(self, task, ctx, targets)

    def _forced(
        self, task: Task, ctx: SceneContext, target: tuple[Action, ...]
    ) -> tuple[Candidate, float, SceneFeatures]:
        """The best candidate yielding ``target`` (or the best partial match) and its offset."""
        return forcing.forced(self, task, ctx, target)

    def completion(
        self, task: Task, ctx: SceneContext, prefix: Sequence[Action]
    ) -> tuple[Action, ...] | None:
        """The best reading that begins with ``prefix`` (see :func:`~.forced.completion`)."""
        return forcing.completion(self, task, ctx, tuple(prefix))

    def derivable(self, task: Task, ctx: SceneContext, sequence: Sequence[Action]) -> bool:
        """Whether some derivation in the widened beam yields ``sequence`` exactly (no fallback)."""
        return forcing.derivable(self, task, ctx, sequence)

    def explain(
        self, task: Task, ctx: SceneContext, sequence: Sequence[Action] | None = None
    ) -> dict:
        """What produced the best grounding (or ``sequence``): entries, rules, referents.

        Returns:
            A JSON-able dict: tokens, unknown words, derivation, lexical entries with their
            chosen senses and weights, rules, clauses, noun-phrase groundings with
            probabilities, inserted steps, violations, score and reason (see
            :func:`~.explain.explain`).
        """
        return explanations.explain(self, task, ctx, sequence)


class SeedGrounder(GroundingCore):
    """The seed grammar's grounder, on numpy alone: what an untrained ``LanguageGrounder`` does.

    Its weights are those a :class:`~coactive_torch.language.model.LanguageGrounder` starts with
    (θ_lang = 0); it imports no torch, so a shell command that only grounds starts quickly.

    Args:
        vocab: The category vocabulary (default: ``coactive_torch/scenes/categories.yaml``).
        parse: Chart beam sizes for ``ground``.
        decode: Decoder beam sizes for ``ground``.
        lexical_prior: ``"wordnet"`` or ``None`` (as for ``LanguageGrounder``).
        wordnet_dir: The WordNet 3.0 database (default: Debian's ``/usr/share/wordnet``).
        abstain: Act on nothing that is not understood or breaks a precondition.
        denominal: Read a noun in a verb's place as *put the object in/on what it names*.
        noun_template: Give unknown nouns the learned template weights ``T|noun|category``
            (as for ``LanguageGrounder``).
    """

    def __init__(
        self,
        vocab: Vocabulary | None = None,
        *,
        parse: ParseConfig | None = None,
        decode: DecodeConfig | None = None,
        lexical_prior: str | None = "wordnet",
        wordnet_dir: str | None = None,
        abstain: bool = True,
        denominal: bool = True,
        noun_template: bool = True,
    ) -> None:
        self._init_core(
            vocab,
            parse=parse,
            decode=decode,
            lexical_prior=lexical_prior,
            wordnet_dir=wordnet_dir,
            abstain=abstain,
            denominal=denominal,
            noun_template=noun_template,
        )
        w = seed_weights()
        w.setflags(write=False)
        self._w = w
        h = self._config_digest()
        h.update(w.tobytes())
        self._content = h.digest()

    def _weights_np(self) -> np.ndarray:
        """The seed weights (read-only)."""
        return self._w

    def content_key(self) -> bytes:
        """The digest of the configuration and the seed weights (computed once)."""
        return self._content


def seed_weights() -> np.ndarray:
    """``w: (P,)`` — the effective weights at θ_lang = 0: the globals' priors, word weights 0."""
    w = np.zeros(lex_features.G + lex_features.HASH_SIZE)
    w[: lex_features.G] = lex_features.initial_theta()[: lex_features.G]
    return w
