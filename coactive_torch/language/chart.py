r"""A CKY chart parser over CCG categories with a beam.

The categories and binary combinators are those of
:mod:`coactive_torch.language.categories`. On top of them the chart applies

* unary type changes: a bare noun ``N → NP``; ellipsis ``(S/PP)/NP → S/PP`` with an
  implicit pronoun (``pick up the mug and put _ in the sink``); a lone noun phrase as a
  clause ``NP → S`` (``wardrobe pls``: go there; or a topic a later pronoun refers to:
  ``the phone keeps buzzing, move it``); and a verbless goal clause ``NP → S/PP``
  (``blanket onto the bed``) with an implicit put — the type-changing rules of
  Zettlemoyer & Collins (EMNLP 2007) for elided words;
* word skipping ``X ∅ → X`` for semantically empty words, each skip weighted (the
  relaxed parsing of Zettlemoyer & Collins, EMNLP 2007).

Every rule application adds its rule feature, every lexical entry its entry features;
the chart keeps, per span, the best-scoring items under θ_lang (Viterbi over items with
the same category and meaning) and prunes to a beam.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from operator import attrgetter

import numpy as np

from coactive_torch.language import semantics as sm
from coactive_torch.language.categories import (
    ELLIPSIS_FROM,
    ELLIPSIS_TO,
    NP,
    S_PP,
    SEMANTICS,
    Cat,
    N,
    S,
    combinations,
    parse_cat,
)
from coactive_torch.memo import caching_enabled

Ref = sm.Ref  # module-level name: the parser's hot loop tests ``type(sem) is Ref``
MEANING_MEMO = 200_000
"""Combined meanings a parser keeps before starting afresh."""
_MISS = object()
_SCORE = attrgetter("score")


@dataclass(frozen=True)
class LexItem:
    """A lexical entry placed on a span of the sentence.

    Attributes:
        start: First token.
        end: One past the last token.
        cat: Category text (``(S/PP)/NP``).
        word: The entry occurrence (key, class, seed senses).
        feats: Indices into θ of the entry's (syntactic) features, each counted once.
        bonus: Optimistic score of the entry's best sense (pruning heuristic only).
    """

    start: int
    end: int
    cat: str
    word: sm.Word
    feats: tuple[int, ...]
    bonus: float = 0.0


class Item:
    """A chart item: a category and meaning over a span, with its derivation.

    Attributes:
        cat: The category.
        sem: The meaning.
        start, end: The span.
        own: θ indices of the features this step adds (entry, rule or skip features).
        lin: θ · (all features of the derivation) under the θ the chart was built with.
        bonus: Optimistic grounding score of the meaning (pruning heuristic).
        score: ``lin + bonus``, the pruning score.
        rule: The rule that built it (``lex`` for a lexical item).
        kids: Child items.
        lex: The lexical entry for a ``lex`` item.
    """

    __slots__ = (
        "bonus",
        "cat",
        "end",
        "kids",
        "lex",
        "lin",
        "own",
        "rule",
        "score",
        "sem",
        "start",
    )

    def __init__(
        self,
        cat: Cat,
        sem: object,
        start: int,
        end: int,
        own: tuple[int, ...],
        lin: float,
        bonus: float,
        rule: str,
        kids: tuple[Item, ...] = (),
        lex: LexItem | None = None,
    ) -> None:
        self.cat, self.sem, self.start, self.end = cat, sem, start, end
        self.own, self.lin, self.bonus, self.rule, self.kids, self.lex = (
            own,
            lin,
            bonus,
            rule,
            kids,
            lex,
        )
        self.score = lin + bonus
        """The pruning score: linear syntactic score plus the grounding bonus."""

    @property
    def feats(self) -> list[int]:
        """θ indices of every syntactic feature of the derivation (with multiplicity)."""
        out: list[int] = []
        stack = [self]
        while stack:
            it = stack.pop()
            out.extend(it.own)
            stack.extend(it.kids)
        return out

    def lexical(self) -> list[LexItem]:
        """The lexical entries at the leaves, left to right."""
        if self.lex is not None:
            return [self.lex]
        return [x for k in self.kids for x in k.lexical()]

    def rules(self) -> list[str]:
        """Every rule used in the derivation (pre-order)."""
        if self.rule == "lex":
            return []
        return [self.rule] + [r for k in self.kids for r in k.rules()]

    def tree(self, tokens: Sequence[str]) -> str:
        """A bracketed rendering of the derivation."""
        if self.lex is not None:
            return f"[{' '.join(tokens[self.start : self.end])} ⊢ {self.cat}]"
        inner = " ".join(k.tree(tokens) for k in self.kids)
        return f"({self.rule}→{self.cat} {inner})"


@dataclass
class ParseConfig:
    """Beam sizes of the chart.

    Attributes:
        cell_beam: Items kept per span.
        cat_beam: Items kept per span and category.
        s_beam: Items kept per span of category S (sentence readings differ the most).
        roots: Root derivations returned.
        margin: Items scoring this far below a span's best are dropped.
    """

    cell_beam: int = 10
    cat_beam: int = 3
    s_beam: int = 6
    roots: int = 6
    margin: float = 10.0


class ChartParser:
    """CKY over CCG categories with per-cell beams and Viterbi merging.

    Args:
        rule_feature: Rule name → index into θ of its weight.
        config: Beam sizes.
    """

    def __init__(self, rule_feature: dict[str, int], config: ParseConfig | None = None) -> None:
        self.rule_feature = rule_feature
        self.config = config or ParseConfig()
        # Meanings are pure functions of the words and of the meanings they combine: each is
        # built once per parser and shared by every later parse (a training run parses each
        # instruction again after every update). Combinations are keyed by the identity of the
        # two meanings (the entry holds them, so their ids cannot be reused): equality would
        # merge meanings that differ in fields it ignores (a Ref's determiner). Bounded; owned
        # by the parser; off, like every memo, under ``COACTIVE_TORCH_CACHES=off``.
        self._lexical_meanings: dict[tuple, object] = {}
        self._combined: dict[tuple, tuple] = {}

    def parse(
        self,
        n: int,
        lexical: Sequence[LexItem],
        skip_feats: Sequence[tuple[int, ...]],
        theta: np.ndarray,
        ref_bonus: Callable[[sm.Ref], float],
        *,
        clause_starts: frozenset[int] = frozenset({0}),
        sentence_ends: frozenset[int] = frozenset(),
        config: ParseConfig | None = None,
    ) -> list[Item]:
        """Parse ``n`` tokens into root items of category ``S``, best first.

        Args:
            n: Number of tokens.
            lexical: Every lexical entry on every span.
            skip_feats: Per token, the θ indices of skipping it.
            theta: (P,) current weights (numpy view; read only).
            ref_bonus: Best grounding score of a noun phrase meaning (pruning only).
            clause_starts: Token positions where a clause may begin (the topic and
                verbless rules apply only to noun phrases starting there).
            sentence_ends: Positions of sentence-final punctuation (``.``, ``?``, ``!``,
                ``;``): each sentence is parsed on its own and the readings are sequenced
                (a sentence with no reading is skipped).
            config: Beam sizes for this call (default: the parser's).

        Returns:
            Up to ``config.roots`` distinct root meanings with their best derivation.
        """
        cfg = config or self.config
        rf = self.rule_feature
        rule_w = {r: float(theta[i]) for r, i in rf.items()}
        skip_w = [float(sum(theta[i] for i in fs)) for fs in skip_feats]
        weight = theta.item
        w_skip_rule = rule_w["skip"]
        skip_own = [(*fs, rf["skip"]) for fs in skip_feats]
        chart: dict[tuple[int, int], list[Item]] = {}
        by_span: dict[tuple[int, int], list[LexItem]] = {}
        for lx in lexical:
            by_span.setdefault((lx.start, lx.end), []).append(lx)

        def add(cell: dict, item: Item) -> None:
            key = (item.cat, item.sem)
            old = cell.get(key)
            if old is None or item.score > old.score:
                cell[key] = item

        def make(rule: str, cat: Cat, sem: object, i: int, j: int, kids: tuple[Item, ...]) -> Item:
            if len(kids) == 2:
                a, b = kids
                lin = a.lin + b.lin + rule_w[rule]
                bonus = ref_bonus(sem) if type(sem) is sm.Ref else a.bonus + b.bonus
            else:
                a = kids[0]
                lin = a.lin + rule_w[rule]
                bonus = ref_bonus(sem) if type(sem) is sm.Ref else a.bonus
            return Item(cat, sem, i, j, (rf[rule],), lin, bonus, rule, kids)

        groups: dict[tuple[int, int], dict[Cat, list[Item]]] = {}
        segments = _segments(n, sentence_ends)
        if caching_enabled():
            lexical_meanings, combined = self._lexical_meanings, self._combined
            if len(combined) > MEANING_MEMO:
                combined.clear()
                lexical_meanings.clear()
        else:
            lexical_meanings, combined = {}, {}
        miss = _MISS
        for length in range(1, n + 1):
            for i, j in (
                (a, a + length) for s0, s1 in segments for a in range(s0, s1 - length + 1)
            ):
                cell: dict[tuple[Cat, object], Item] = {}
                for lx in by_span.get((i, j), ()):
                    cat = parse_cat(lx.cat)
                    sem = lexical_meanings.get((lx.cat, lx.word), miss)
                    if sem is miss:
                        sem = lexical_meanings[(lx.cat, lx.word)] = sm.lexical_semantics(
                            lx.cat, lx.word
                        )
                    # Python floats added in order: the same sum as numpy scalars', bit for bit.
                    lin = float(sum(map(weight, lx.feats)))
                    bonus = ref_bonus(sem) if isinstance(sem, sm.Ref) else lx.bonus
                    add(cell, Item(cat, sem, i, j, lx.feats, lin, bonus, "lex", (), lx))
                for k in range(i + 1, j):
                    lg, rg = groups.get((i, k)), groups.get((k, j))
                    if not lg or not rg:
                        continue
                    # The hot loop of the parser: ``add(cell, make(rule, ...))`` inlined, items
                    # built only when they enter the cell (same scores, same insertion order).
                    for lc, litems in lg.items():
                        for rc, ritems in rg.items():
                            for rule, rcat in combinations(lc, rc):
                                combine, rw, own = SEMANTICS[rule], rule_w[rule], (rf[rule],)
                                for L in litems:
                                    lsem, llin, lbonus = L.sem, L.lin, L.bonus
                                    for R in ritems:
                                        rsem = R.sem
                                        ck = (rule, id(lsem), id(rsem))
                                        hit = combined.get(ck)
                                        if hit is not None and hit[0] is lsem and hit[1] is rsem:
                                            sem = hit[2]
                                        else:
                                            sem = combine(lsem, rsem)
                                            combined[ck] = (lsem, rsem, sem)
                                        if sem is None:
                                            continue
                                        lin = llin + R.lin + rw
                                        bonus = (
                                            ref_bonus(sem) if type(sem) is Ref else lbonus + R.bonus
                                        )
                                        key = (rcat, sem)
                                        old = cell.get(key)
                                        if old is None or lin + bonus > old.score:
                                            cell[key] = Item(
                                                rcat, sem, i, j, own, lin, bonus, rule, (L, R)
                                            )
                # X ∅ → X: skip token j-1 after a constituent over (i, j-1).
                if length > 1:
                    own_skip, w_skip = skip_own[j - 1], skip_w[j - 1]
                    for L in chart.get((i, j - 1), ()):
                        # ``add(cell, Item(...))`` inlined: the item is built only if it enters.
                        lin = L.lin + w_skip + w_skip_rule
                        key = (L.cat, L.sem)
                        old = cell.get(key)
                        if old is None or lin + L.bonus > old.score:
                            cell[key] = Item(
                                L.cat, L.sem, i, j, own_skip, lin, L.bonus, "skip", (L,)
                            )
                # Unary rules.
                for it in list(cell.values()):
                    if it.cat == N and isinstance(it.sem, sm.Ref):
                        add(cell, make("bare_np", NP, it.sem, i, j, (it,)))
                    elif (
                        it.cat == ELLIPSIS_FROM and isinstance(it.sem, sm.Verb) and not it.sem.args
                    ):
                        sem = it.sem.apply(sm.implicit_pronoun(j))
                        if sem is not None:
                            add(cell, make("ellipsis", ELLIPSIS_TO, sem, i, j, (it,)))
                # Clause-level type changes, only where a clause can begin.
                for it in list(cell.values()) if i in clause_starts else ():
                    if it.cat == NP and isinstance(it.sem, sm.Ref) and not it.sem.pronoun:
                        add(cell, make("topic", S, sm.topic(it.sem), i, j, (it,)))
                        add(cell, make("verbless", S_PP, sm.verbless(it.sem), i, j, (it,)))
                    elif it.cat == NP and isinstance(it.sem, sm.Group):
                        # "the mug and the cup into the sink": the implicit put distributes
                        add(cell, make("verbless", S_PP, sm.verbless(it.sem), i, j, (it,)))
                kept = self._prune(cell, cfg)
                chart[(i, j)] = kept
                grouped: dict[Cat, list[Item]] = {}
                for it in kept:
                    grouped.setdefault(it.cat, []).append(it)
                groups[(i, j)] = grouped
        per_segment = [
            self._roots(chart, s0, s1, skip_feats, skip_w, rule_w, cfg) for s0, s1 in segments
        ]
        return self._discourse(per_segment, segments, n, skip_feats, skip_w, rule_w, cfg)

    @staticmethod
    def _prune(cell: dict[tuple[Cat, object], Item], cfg: ParseConfig) -> list[Item]:
        items = sorted(cell.values(), key=_SCORE, reverse=True)  # stable: ties keep insertion order
        per_cat: dict[Cat, int] = {}
        out: list[Item] = []
        floor = items[0].score - cfg.margin if items else 0.0
        for it in items:
            if it.score < floor:
                break
            c = per_cat.get(it.cat, 0)
            if c >= (cfg.s_beam if it.cat == S else cfg.cat_beam):
                continue
            per_cat[it.cat] = c + 1
            out.append(it)
            if len(out) >= cfg.cell_beam:
                break
        return out

    def _roots(
        self,
        chart: dict,
        s0: int,
        s1: int,
        skip_feats: Sequence[tuple[int, ...]],
        skip_w: list[float],
        rule_w: dict[str, float],
        cfg: ParseConfig,
    ) -> list[Item]:
        """Distinct S readings of the sentence ``[s0, s1)``, leading words skipped as needed."""
        rf = self.rule_feature
        best: dict[object, Item] = {}
        lead_feats: tuple[int, ...] = ()
        lead_w = 0.0
        for i in range(s0, s1):
            for it in chart.get((i, s1), ()):
                if it.cat != S or not isinstance(it.sem, sm.Plan):
                    continue
                root = it
                if lead_feats:
                    root = Item(
                        root.cat,
                        root.sem,
                        s0,
                        s1,
                        lead_feats,
                        lead_w + root.lin,
                        root.bonus,
                        "skip",
                        (root,),
                    )
                old = best.get(root.sem)
                if old is None or root.score > old.score:
                    best[root.sem] = root
            # leading skip of token i before the next start position
            lead_feats = lead_feats + skip_feats[i] + (rf["skip"],)
            lead_w += skip_w[i] + rule_w["skip"]
        return sorted(best.values(), key=lambda it: -it.score)[: cfg.roots]

    def _discourse(
        self,
        per_segment: list[list[Item]],
        segments: list[tuple[int, int]],
        n: int,
        skip_feats: Sequence[tuple[int, ...]],
        skip_w: list[float],
        rule_w: dict[str, float],
        cfg: ParseConfig,
    ) -> list[Item]:
        """Sequence the sentences' readings into root items.

        A sentence may be skipped whole, at the cost of ``skip_sentence``.
        """
        if len(segments) == 1:
            return per_segment[0]
        rf = self.rule_feature
        # beam of (lin, bonus, kids, own features of skipped sentences)
        beam: list[tuple[float, float, tuple[Item, ...], tuple[int, ...]]] = [(0.0, 0.0, (), ())]
        skip_own = (rf["skip_sentence"],)
        skip_cost = rule_w["skip_sentence"]
        for roots in per_segment:
            nxt = []
            for lin, bonus, kids, own in beam:
                nxt.append((lin + skip_cost, bonus, kids, own + skip_own))
                for r in roots:
                    nxt.append((lin + r.lin, bonus + r.bonus, (*kids, r), own))
            nxt.sort(key=lambda t: -(t[0] + t[1]))
            beam = nxt[: cfg.roots]
        out: dict[object, Item] = {}
        for lin, bonus, kids, own in beam:
            if not kids:
                continue
            sem = sm.Plan(tuple(c for k in kids for c in k.sem.clauses))
            root = Item(S, sem, 0, n, own, lin, bonus, "discourse", kids)
            if sem not in out or root.score > out[sem].score:
                out[sem] = root
        return sorted(out.values(), key=lambda it: -it.score)


def _segments(n: int, ends: frozenset[int]) -> list[tuple[int, int]]:
    """Maximal runs of tokens between sentence-final punctuation (the punctuation excluded)."""
    out, start = [], 0
    for t in range(n + 1):
        if t == n or t in ends:
            if t > start:
                out.append((start, t))
            start = t + 1
    return out
