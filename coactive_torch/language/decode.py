"""From a sentence meaning to ranked, domain-completed action sequences.

A root derivation's :class:`~coactive_torch.language.semantics.Plan` is a list of
clauses whose verb frames, relation senses and referents are still open. The decoder
fills them left to right with a beam: per clause it enumerates frames × candidate
objects × relation senses, resolves pronouns and ellipsis gaps to earlier mentions (or
the held object, or a whole coordinated group for ``them``), and keeps the best partial
sequences. Finished sequences are interleaved for a one-armed robot (a PLACE of the held
object moves before the next PICK), get the implicit ``PICK`` before ``PLACE``/``POUR``
of an object not in the gripper, and are completed by the STRIPS-like domain
(``Domain.complete`` inserts NAVIGATE / OPEN) and checked (``Domain.check``); every
remaining violation costs ``dom_violation``.

Every choice records the θ features it used (:class:`Recipe`), so a sequence's score can
be recomputed exactly — on numpy for ranking, on torch for the differentiable utility.
In *forced* mode (``target`` given) only choices whose actions occur in the target and
whose referents are objects of the target are kept, and only completed sequences equal
to the target are returned: the constrained decoding behind ``utility(task, ctx, y)``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from coactive_torch.language import features as lex_features
from coactive_torch.language.anaphora import resolve_one_anaphora
from coactive_torch.language.chart import Item
from coactive_torch.language.conditions import STATE_ACTIONS, STATE_AFFORDANCE, state_word
from coactive_torch.language.grounding import NUMPY_OPS, Ops, ReferenceModel, SceneFeatures
from coactive_torch.language.rewrites import interleave, redundant_steps, with_implicit_picks
from coactive_torch.language.semantics import (
    FRAME_ACTION,
    FRAMES,
    PARTICLE_FRAMES,
    PLACE_RELATION,
    PP,
    RELATIONS,
    Clause,
    Condition,
    Prt,
    Ref,
)
from coactive_torch.world.domain import Action, Domain, Violation

SenseTables = Callable[[object, str], tuple[np.ndarray, np.ndarray]]
# Affordance a frame's theme / goal needs (candidate referents are drawn among those first).
THEME_NEEDS = {
    "pick": "pickable",
    "place": "pickable",
    "pour": "pourable",
    "open": "openable",
    "close": "openable",
    "turn_on": "switchable",
    "turn_off": "switchable",
}
GOAL_NEEDS = {"place": "receptacle_or_support", "pour": "receptacle"}
FRAME_STATE = {
    "turn_on": ("on", True),
    "turn_off": ("on", False),
    "open": ("open", True),
    "close": ("open", False),
}
"""The state a frame's action brings about."""
EVERY_MARGIN = 2.0
"""A plural phrase means every object scoring within this of its best referent (log terms)."""
PRONOUN_SLACK = 5.0
"""Allowance for pronoun features (not in the chart's optimistic bound) when skipping roots."""


def _best_first(entry: tuple) -> float:
    """Sort key of a beam entry ``(score, state, choice)``: best first."""
    return -entry[0]


@dataclass
class DecodeConfig:
    """Beam sizes of the decoder.

    Attributes:
        objects: Candidate objects per noun phrase.
        options: Choices kept per clause and beam state.
        beam: Partial sequences kept after each clause.
        complete: Raw sequences passed to the domain for completion.
    """

    objects: int = 3
    options: int = 6
    beam: int = 6
    complete: int = 10


@dataclass
class Recipe:
    """How a candidate's score is made (every term a function of θ).

    ``S_θ = Σ θ[idx]·val + Σ log(K · Σ_{k∈ks} softmax(θ[sidx]·sval)_k) + Σ s_ref(obj)``

    Attributes:
        idx, val: Linear terms (derivation features, pronoun features, domain penalties).
        senses: (sense table idx (K, C), val (K, C), chosen senses) — the log-odds (against
            the uniform 1/K) of a verb frame or relation sense under its entry's sense
            distribution.
        refs: (noun phrase, object index) grounding terms.
    """

    idx: list[int] = field(default_factory=list)
    val: list[float] = field(default_factory=list)
    senses: list[tuple[np.ndarray, np.ndarray, tuple[int, ...]]] = field(default_factory=list)
    refs: list[tuple[Ref, int]] = field(default_factory=list)

    def evaluate(
        self,
        theta,
        sf: SceneFeatures,
        model: ReferenceModel,
        ops: Ops = NUMPY_OPS,
        cache: dict | None = None,
    ):
        """The score under ``theta`` (a float for numpy, a 0-dim tensor for torch)."""
        idx = np.asarray(self.idx, dtype=np.int64)
        val = np.asarray(self.val, dtype=np.float64)
        total = ops.dot_rows(theta, idx, val) if len(idx) else theta[0] * 0.0
        for sidx, sval, ks in self.senses:
            lp = ops.log_softmax(ops.dot_rows(theta, sidx, sval))
            total = (
                total
                + ops.logsumexp(ops.gather(lp, np.asarray(ks, dtype=np.int64)), axis=0)
                + np.log(len(sidx))
            )
        for ref, o in self.refs:
            total = total + model.scores(ref, sf, theta, ops, cache)[o]
        return total


def log_softmax(x: np.ndarray) -> np.ndarray:
    """Numerically stable log-softmax of a 1-D array."""
    m = x.max()
    return x - m - np.log(np.exp(x - m).sum())


def sense_scores(x: np.ndarray) -> np.ndarray:
    """``log(K · p(sense | word))`` for K senses with weights ``x``.

    0 for an entry that has learned nothing (uniform), ``log K`` at most — a sense's log-odds
    against chance.
    """
    return log_softmax(x) + np.log(len(x))


@dataclass(frozen=True)
class Choice:
    """One clause filled in.

    Attributes:
        clause: The clause.
        frame: The verb sense chosen (a frame of the clause's category).
        objects: Object indices it mentions (theme / group members, then goal).
        rel: The relation sense of its goal phrase, if any.
        actions: The actions it names (before implicit PICKs and domain completion).
        idx, val: Its linear θ features (pronoun, clause).
        senses: Its sense terms (see :class:`Recipe`).
        refs: Its (noun phrase, object) grounding terms.
        score: Its score under the θ it was built with (static affordance estimate included).
        afford: Static affordance violations counted in ``score``.
    """

    clause: Clause
    frame: str
    objects: tuple[int, ...]
    rel: str | None
    actions: tuple[Action, ...]
    idx: tuple[int, ...]
    val: tuple[float, ...]
    senses: tuple[tuple[np.ndarray, np.ndarray, tuple[int, ...]], ...]
    refs: tuple[tuple[Ref, int], ...]
    score: float
    afford: int
    note: str | None = None
    """For a condition: why it does not hold (``None`` if it holds)."""
    members: tuple[int, ...] | None = None
    """The objects a group, counted or plural theme stands for (``them`` may refer to them)."""


@dataclass
class Candidate:
    """A finished, completed sequence with its derivation and choices.

    Attributes:
        sequence: The domain-completed actions.
        raw: The actions the instruction names (before interleaving, implicit PICKs and
            domain completion).
        score: Total score under the θ it was decoded with.
        root: The root derivation item (``None`` for the empty plan).
        choices: Per-clause choices.
        violations: What ``Domain.check`` still reports.
        inserted: Steps inserted by the domain or as implicit PICK.
        recipe: The score's features.
    """

    sequence: tuple[Action, ...]
    raw: tuple[Action, ...]
    score: float
    root: Item | None
    choices: tuple[Choice, ...]
    violations: list[Violation]
    inserted: int
    recipe: Recipe
    note: str | None = None
    """Why a conditional request does nothing (its condition does not hold), else ``None``."""


@dataclass
class _State:
    score: float
    choices: tuple[Choice, ...] = ()
    raw: tuple[Action, ...] = ()
    mentions: tuple[int, ...] = ()
    holding: int | None = None
    afford: int = 0
    group: tuple[int, ...] = ()  # objects of the latest coordinated group (for "them")
    group_of: object = None
    suppressed: int = 0  # clauses ahead whose actions a failed condition cancels
    note: str | None = None  # why a condition cancelled its clauses


class Decoder:
    """Fills clause frames and referents with a beam and completes the sequences.

    Args:
        refs: The reference model (noun phrase → object scores).
        tables: Sense table of a word under a category.
        config: Beam sizes.
    """

    def __init__(
        self, refs: ReferenceModel, tables: SenseTables, config: DecodeConfig | None = None
    ) -> None:
        self.refs = refs
        self.tables = tables
        self.config = config or DecodeConfig()

    # ------------------------------------------------------------------ objects
    def _ref_objects(
        self,
        ref: Ref,
        sf: SceneFeatures,
        theta: np.ndarray,
        cache: dict,
        m: int,
        forced: Sequence[int] | None,
        need: np.ndarray | None = None,
    ) -> list[tuple[int, float]]:
        """Candidate referents of a slot.

        The ``m`` best objects the slot's affordance admits (``need``, (N,) bool) plus the best
        object overall; all ``forced`` objects in forced mode.
        """
        key = ("<objects>", ref, None if need is None else id(need), m)
        hit = cache.get(key) if forced is None else None
        if hit is not None:
            return hit
        s = self.refs.scores(ref, sf, theta, NUMPY_OPS, cache)
        if forced is not None:
            return [(o, float(s[o])) for o in forced]
        order = np.argsort(-s, kind="stable")
        if need is None or not need.any():
            picked = order[:m]
        else:
            ok = order[need[order]][:m]
            picked = ok if order[0] in ok else np.concatenate([ok, order[:1]])
        out = [(int(o), float(s[o])) for o in picked]
        cache[key] = out
        return out

    def _every(
        self,
        ref: Ref,
        sf: SceneFeatures,
        theta: np.ndarray,
        cache: dict,
        need: np.ndarray | None,
        result: tuple[str, bool] | None = None,
    ) -> list[tuple[int, float]]:
        """Every object a plural or quantified phrase fits: ``(object, score)``, best first.

        The objects the slot's affordance admits that score within :data:`EVERY_MARGIN` of the
        best (in log terms); a single one reads as the singular phrase (``the keys``). With
        ``result`` (the state the verb brings about, ``("on", False)`` for turning off), those
        already in it are left out: *turn off all the lamps* means the ones that are on.
        """
        s = self.refs.scores(ref, sf, theta, NUMPY_OPS, cache)
        admitted = [
            o
            for o in range(sf.n)
            if (need is None or need[o])
            and (
                result is None or bool(sf.scene.objects[o].state.get(result[0], False)) != result[1]
            )
        ]
        if not admitted:
            return []
        top = max(float(s[o]) for o in admitted)
        fit = [(o, float(s[o])) for o in admitted if float(s[o]) >= top - EVERY_MARGIN]
        return sorted(fit, key=lambda t: -t[1])

    def _pronoun_objects(
        self,
        mentions: Sequence[int],
        holding: int | None,
        used: Sequence[int],
        sf: SceneFeatures,
        theta: np.ndarray,
        forced: Sequence[int] | None,
    ) -> list[tuple[int, float, tuple[int, ...]]]:
        feats: dict[int, list[int]] = {}
        distinct: list[int] = []
        for o in reversed(mentions):
            if o not in distinct and o not in used:
                distinct.append(o)
        for o, name in zip(distinct[:2], ("pron_recent", "pron_second"), strict=False):
            feats.setdefault(o, []).append(lex_features.g(name))
        if holding is not None and holding not in used:
            feats.setdefault(holding, []).append(lex_features.g("pron_held"))
        if not feats:
            pool = forced if forced is not None else range(sf.n)
            for o in pool:
                feats[o] = [lex_features.g("pron_none")]
        elif forced is not None:
            for o in forced:
                feats.setdefault(o, [lex_features.g("pron_other")])
        out = []
        for o, fs in feats.items():
            out.append((o, float(sum(theta[f] for f in fs)), tuple(fs)))
        return out

    def _implicit_objects(
        self,
        mentions: Sequence[int],
        used: Sequence[int],
        sf: SceneFeatures,
        theta: np.ndarray,
        forced: Sequence[int] | None,
    ) -> list[tuple[int, float, tuple[int, ...]]]:
        """The containers a left-out goal (``put it inside``) may be, with their features.

        Every container but the theme and those that throw away what they hold (an unnamed
        "inside" never means the trash): one of the last three mentioned scores
        ``implicit_mentioned``, the one nearest the theme ``implicit_nearest``. A scene without
        such a container gives none, so the reading fails and the request is refused.
        """
        recent = _recent(mentions)
        cands = [
            o
            for o in range(sf.n)
            if sf.afford["container"][o] and not sf.disposal[o] and o not in used
        ]
        nearest = None
        if used and cands:
            nearest = min(cands, key=lambda o: (float(sf.distances[used[0], o]), o))
        out = []
        for o in cands if forced is None else [o for o in cands if o in forced]:
            fs = [lex_features.g("implicit_place")]
            if o in recent:
                fs.append(lex_features.g("implicit_mentioned"))
            if o == nearest:
                fs.append(lex_features.g("implicit_nearest"))
            out.append((o, float(sum(theta[f] for f in fs)), tuple(fs)))
        return out

    # ------------------------------------------------------------------ conditions
    def _condition_options(
        self,
        cond: Condition,
        st: _State,
        sf: SceneFeatures,
        theta: np.ndarray,
        cache: dict,
        forced: Sequence[int] | None,
        allowed_actions: frozenset[Action] | None,
    ) -> list[Choice]:
        """Each object the condition may be about, with whether its state is as asked.

        Only objects that can be in the state (a switch for on/off, a door for open/closed) are
        considered. For ``make sure`` the choice acts to make the state hold, unless it does.
        """
        need = sf.afford[STATE_AFFORDANCE[cond.state]]
        ref = cond.ref
        if ref.pronoun:
            cands = self._pronoun_objects(st.mentions, st.holding, (), sf, theta, forced)
        else:
            cands = [
                (o, sc, ())
                for o, sc in self._ref_objects(
                    ref, sf, theta, cache, self.config.objects, forced, need
                )
            ]
        out: list[Choice] = []
        for o, sc, fs in cands:
            if not need[o]:
                continue  # a mug is neither on nor off
            now = bool(sf.scene.objects[o].state.get(cond.state, False))
            actions: tuple[Action, ...] = ()
            note = None
            if cond.scope == 0:
                if now == cond.value:
                    note = f"{sf.ids[o]} is already {state_word(cond.state, now)}"
                else:
                    actions = (Action(STATE_ACTIONS[(cond.state, cond.value)], (sf.ids[o],)),)
                    if allowed_actions is not None and actions[0] not in allowed_actions:
                        continue
            elif now != cond.value:
                note = f"{sf.ids[o]} is {state_word(cond.state, now)}, so nothing is to be done"
            refs = () if ref.pronoun else ((ref, o),)
            out.append(
                Choice(
                    cond,
                    "condition",
                    (o,),
                    None,
                    actions,
                    tuple(fs),
                    (1.0,) * len(fs),
                    (),
                    refs,
                    float(sc),
                    0,
                    note,
                )
            )
        return out

    # ------------------------------------------------------------------ clauses
    def _options(
        self,
        clause: Clause,
        st: _State,
        sf: SceneFeatures,
        theta: np.ndarray,
        cache: dict,
        forced: Sequence[int] | None,
        allowed_actions: frozenset[Action] | None,
        limit: int,
        frame: str | None = None,
    ) -> list[Choice]:
        """The ``limit`` best ways to fill ``clause`` in state ``st``.

        Frames × objects × relations; only ``frame`` if given (see :func:`_shared_frame`).
        """
        syntax = clause.syntax
        fidx, fval = self.tables(clause.verb, syntax)
        fscore = sense_scores((theta[fidx] * fval).sum(-1))  # log K·p(frame | verb)
        frames = FRAMES[syntax]
        allowed = set(frames) if frame is None else {frame} & set(frames)
        prt = next((a for a in clause.args if isinstance(a, Prt)), None)
        if prt is not None:
            allowed &= set(PARTICLE_FRAMES.get(prt.value, ()))
        if not allowed:
            return []
        np_arg = next((a for a in clause.args if isinstance(a, Ref)), None)
        pp_arg = next((a for a in clause.args if isinstance(a, PP)), None)
        m = self.config.objects

        def objects_for(ref: Ref, used: tuple[int, ...], need: np.ndarray | None) -> list[tuple]:
            """(object, score, pronoun features, is-pronoun, members-or-None) candidates."""
            if ref.addressee:  # the robot is no goal ("put the cup on yourself")
                return []
            if ref.implicit:
                return [
                    (o, sc, fs, True, None)
                    for o, sc, fs in self._implicit_objects(st.mentions, used, sf, theta, forced)
                ]
            if ref.pronoun:
                return [
                    (o, sc, fs, True, None)
                    for o, sc, fs in self._pronoun_objects(
                        st.mentions, st.holding, used, sf, theta, forced
                    )
                ]
            return [
                (o, sc, (), False, None)
                for o, sc in self._ref_objects(ref, sf, theta, cache, m, forced, need)
            ]

        ids = sf.ids
        af = sf.afford
        viol_w = float(theta[lex_features.g("dom_violation")])
        clause_w = float(theta[lex_features.g("clause")])
        theme_cache: dict[str | None, list] = {}

        group = st.group if (np_arg is not None and np_arg.plural and len(st.group) > 1) else None
        group_w = float(theta[lex_features.g("pron_group")])

        def theme_for(frame: str) -> list[tuple]:
            if np_arg is None or np_arg.addressee:  # the robot itself: no object to act on
                return [(-1, 0.0, (), False, None)]
            key = THEME_NEEDS.get(frame)
            if key not in theme_cache:
                need = af[key] if key else None
                every = (
                    self._every(np_arg, sf, theta, cache, need, FRAME_STATE.get(frame))
                    if np_arg.every and np_arg.count == 1 and not np_arg.pronoun
                    else []
                )
                if (
                    np_arg.count > 1 and not np_arg.pronoun
                ):  # "the two mugs": the best `count` objects
                    best = self._ref_objects(
                        np_arg, sf, theta, cache, max(m, np_arg.count), forced, need
                    )
                    best = sorted(best, key=lambda t: -t[1])[: np_arg.count]
                    cands = (
                        [
                            (
                                best[0][0],
                                sum(sc for _, sc in best),
                                (),
                                False,
                                tuple(o for o, _ in best),
                            )
                        ]
                        if len(best) == np_arg.count
                        else []
                    )
                elif len(every) > 1:  # "the pillows", "every mug": all it fits
                    cands = [
                        (
                            every[0][0],
                            sum(sc for _, sc in every),
                            (),
                            False,
                            tuple(o for o, _ in every),
                        )
                    ]
                else:
                    cands = objects_for(np_arg, (), need)
                if group is not None:  # "them" = the whole group; stands for its first member here
                    cands = [
                        (group[0], group_w, (lex_features.g("pron_group"),), True, group),
                        *cands,
                    ]
                theme_cache[key] = cands
            return theme_cache[key]

        rel_opts: list[tuple[str, float, tuple[int, ...]]] = []
        ridx = rval = None
        if pp_arg is not None:
            ridx, rval = self.tables(pp_arg.rel, "PP/NP")
            lp_rel = sense_scores((theta[ridx] * rval).sum(-1))  # log K·p(relation sense | word)
            best: dict[str, int] = {}
            for k, r in enumerate(RELATIONS):  # the best sense behind each PLACE relation
                pr = PLACE_RELATION[r]
                if pr not in best or lp_rel[k] > lp_rel[best[pr]]:
                    best[pr] = k
            rel_opts = [(pr, float(lp_rel[k]), (k,)) for pr, k in best.items()]
            into = next(o for o in rel_opts if o[0] == "in")  # pouring reads the relation as "into"
        goal_cache: dict[tuple, list] = {}
        # combos: (score, frame index, x, x-pronoun-features, y, y-pronoun-features, rel senses,
        #          action, static affordance violations, members of a group / counted phrase
        #          or None)
        combos: list[tuple] = []
        for fk, frame in enumerate(frames):
            if frame not in allowed:
                continue
            base = float(fscore[fk])
            name = FRAME_ACTION[frame]
            for x, xs, xf, _xp, members in theme_for(frame):
                if pp_arg is None:
                    if x < 0:
                        continue
                    act = (
                        Action(name, (ids[x],)) if name is not None else None
                    )  # "mention": no action
                    if (
                        act is not None
                        and allowed_actions is not None
                        and act not in allowed_actions
                    ):
                        continue
                    bad = self._afford(frame, x, None, None, af)
                    combos.append(
                        (base + xs + viol_w * bad, fk, x, xf, -1, (), (), act, bad, members)
                    )
                    continue
                if pp_arg.ref.origin:  # "put it back": where the theme stood at the start
                    sup = sf.scene.objects[x].support if x >= 0 else None
                    if frame != "place" or sup is None or sup[1] not in sf.index:
                        continue
                    y = sf.index[sup[1]]
                    act = Action("PLACE", (ids[x], sup[0], ids[y]))
                    if allowed_actions is None or act in allowed_actions:
                        bad = self._afford(frame, x, y, sup[0], af)
                        combos.append(
                            (base + xs + viol_w * bad, fk, x, xf, y, (), (), act, bad, members)
                        )
                    continue
                used = (x,) if x >= 0 else ()
                gneed = GOAL_NEEDS.get(frame)
                goals = goal_cache.get((used, gneed))
                if goals is None:
                    goals = goal_cache[(used, gneed)] = objects_for(
                        pp_arg.ref, used, af[gneed] if gneed else None
                    )
                for y, ys, yf, _yp, _ym in goals:
                    if y == x:
                        continue
                    if name is None:  # mention: no action
                        combos.append((base + xs + ys, fk, x, xf, y, yf, (), None, 0, members))
                        continue
                    if frame == "nav":
                        if x >= 0:
                            continue
                        act = Action("NAVIGATE", (ids[y],))
                        if allowed_actions is None or act in allowed_actions:
                            combos.append((base + ys, fk, -1, (), y, yf, (), act, 0, None))
                        continue
                    if x < 0 and frame == "place" and np_arg is not None and np_arg.addressee:
                        # "position yourself by the bed", "make your way to the door": placing
                        # the robot is going there
                        act = Action("NAVIGATE", (ids[y],))
                        if allowed_actions is None or act in allowed_actions:
                            combos.append((base + ys, fk, -1, (), y, yf, (), act, 0, None))
                        continue
                    if x < 0:
                        continue
                    if frame == "pour":
                        act = Action("POUR", (ids[x], ids[y]))
                        if allowed_actions is None or act in allowed_actions:
                            bad = self._afford(frame, x, y, None, af)
                            combos.append(
                                (
                                    base + xs + ys + into[1] + viol_w * bad,
                                    fk,
                                    x,
                                    xf,
                                    y,
                                    yf,
                                    into[2],
                                    act,
                                    bad,
                                    members,
                                )
                            )
                        continue
                    for pr, rs, rk in rel_opts:  # rk: the relation senses behind pr
                        act = Action("PLACE", (ids[x], pr, ids[y]))
                        if allowed_actions is not None and act not in allowed_actions:
                            continue
                        bad = self._afford(frame, x, y, pr, af)
                        combos.append(
                            (
                                base + xs + ys + rs + viol_w * bad,
                                fk,
                                x,
                                xf,
                                y,
                                yf,
                                rk,
                                act,
                                bad,
                                members,
                            )
                        )
        combos.sort(key=lambda c: -c[0])
        out: list[Choice] = []
        for score, fk, x, xf, y, yf, rk, act, bad, members in combos[:limit]:
            score += clause_w
            senses = [(fidx, fval, (fk,))]
            if rk:
                senses.append((ridx, rval, rk))
            pron = xf + yf + (lex_features.g("clause"),)
            refs = []
            if x >= 0 and not xf and np_arg is not None and not np_arg.pronoun:
                refs.extend((np_arg, mm) for mm in (members or (x,)))
            if y >= 0 and not yf and pp_arg is not None and not pp_arg.ref.pronoun:
                refs.append((pp_arg.ref, y))
            objects = tuple(o for o in (x, y) if o >= 0)
            rel = RELATIONS[rk[0]] if rk else None
            actions: tuple[Action, ...] = (act,) if act is not None else ()
            if members is not None and act is not None:  # a group or a counted phrase
                actions = tuple(act.substitute({ids[x]: ids[mm]}) for mm in members)
                objects = (*members, y) if y >= 0 else members
            out.append(
                Choice(
                    clause,
                    frames[fk],
                    objects,
                    rel,
                    actions,
                    tuple(pron),
                    (1.0,) * len(pron),
                    tuple(senses),
                    tuple(refs),
                    score,
                    bad,
                    members=members,
                )
            )
        return out

    @staticmethod
    def _afford(
        frame: str, x: int, y: int | None, rel: str | None, af: dict[str, np.ndarray]
    ) -> int:
        """Static affordance violations of a choice (a cheap estimate of ``Domain.check``)."""
        bad = 0
        if frame in ("pick", "place", "pour") and not af["pickable"][x]:
            bad += 1
        if frame in ("open", "close") and not af["openable"][x]:
            bad += 1
        if frame in ("turn_on", "turn_off") and not af["switchable"][x]:
            bad += 1
        if frame == "place" and y is not None:
            if rel == "on" and not af["surface"][y]:
                bad += 1
            if rel == "in" and not af["container"][y]:
                bad += 1
        if frame == "pour" and y is not None:
            bad += int(not af["pourable"][x]) + int(not af["receptacle"][y])
        return bad

    # ------------------------------------------------------------------ decode
    def decode(
        self,
        roots: Sequence[Item],
        sf: SceneFeatures,
        domain: Domain,
        theta: np.ndarray,
        *,
        target: Sequence[Action] | None = None,
        cache: dict | None = None,
        config: DecodeConfig | None = None,
    ) -> list[Candidate]:
        """Ranked candidates (best first, one per distinct completed sequence).

        Args:
            roots: Root derivations (category S, meaning Plan).
            sf: Scene features.
            domain: The scene's STRIPS-like domain.
            theta: (P,) weights (numpy).
            target: Forced mode: keep only derivations of this exact sequence.
            cache: Per-call memo of noun-phrase scores.
            config: Beam sizes for this call.
        """
        cfg = config or self.config
        cache = {} if cache is None else cache
        forced = None
        if target is not None:
            ids = {o for a in target for o in a.objects}
            forced = [sf.index[o] for o in sorted(ids) if o in sf.index]
        viol_w = float(theta[lex_features.g("dom_violation")])
        ins_w = float(theta[lex_features.g("dom_inserted")])
        red_w = float(theta[lex_features.g("dom_redundant")])
        allowed_actions: frozenset[Action] | None = None
        if target is not None:
            allowed_actions = frozenset(target)
        finished: dict[tuple[Action, ...], tuple[float, Item, _State]] = {}
        options: dict[object, list[Choice]] = {}
        kth = -np.inf
        for root in roots:
            if (
                len(finished) >= cfg.beam
                and root.score + PRONOUN_SLACK * len(root.sem.clauses) < kth
            ):
                continue  # optimistic bound below the beam's worst: cannot enter the k-best
            beam = [_State(0.0)]
            for clause in resolve_one_anaphora(root.sem).clauses:
                has_pron = any(
                    (isinstance(a, Ref) and a.pronoun) or (isinstance(a, PP) and a.ref.pronoun)
                    for a in clause.args
                )
                # (score, state, choice): only the states that enter the beam are built
                nxt: list[tuple[float, _State, Choice]] = []
                for st in beam:
                    # a clause's options depend on the state only through its pronouns' context
                    # and the sense its verb already took for an earlier conjunct
                    shared = _shared_frame(st, clause)
                    key = (clause, _pronoun_context(st)) if has_pron else clause
                    if shared is not None:
                        key = (key, shared)
                    opts = options.get(key)
                    if opts is None:
                        fill = self._condition_options if isinstance(clause, Condition) else None
                        opts = options[key] = (
                            fill(clause, st, sf, theta, cache, forced, allowed_actions)
                            if fill is not None
                            else self._options(
                                clause,
                                st,
                                sf,
                                theta,
                                cache,
                                forced,
                                allowed_actions,
                                cfg.options,
                                shared,
                            )
                        )
                    base = st.score
                    nxt.extend((base + ch.score, st, ch) for ch in opts)
                nxt.sort(key=_best_first)  # stable: ties keep the order of states and choices
                beam = [self._advance(st, ch, sf) for _, st, ch in nxt[: cfg.beam]]
                if not beam:
                    break
            for st in beam:
                total = root.lin + st.score
                old = finished.get(st.raw)
                if old is None or total > old[0]:
                    finished[st.raw] = (total, root, st)
            if len(finished) >= cfg.beam:
                kth = sorted((t[0] for t in finished.values()), reverse=True)[cfg.beam - 1]
        ranked = sorted(finished.values(), key=lambda t: -t[0])[: cfg.complete]
        out: dict[tuple[Action, ...], Candidate] = {}
        for total, root, st in ranked:
            named, _ = with_implicit_picks(interleave(st.raw))
            seq = tuple(domain.complete(named))
            if target is not None and seq != tuple(target):
                continue
            viol = domain.check(seq)
            inserted = len(seq) - len(st.raw)
            redundant = redundant_steps(seq, domain)
            # replace the static affordance estimate by the domain's verdict
            score = (
                total
                - viol_w * st.afford
                + viol_w * len(viol)
                + ins_w * inserted
                + red_w * redundant
            )
            root_feats = root.feats
            rec = Recipe(root_feats, [1.0] * len(root_feats))
            for ch in st.choices:
                rec.idx.extend(ch.idx)
                rec.val.extend(ch.val)
                rec.senses.extend(ch.senses)
                rec.refs.extend(ch.refs)
            if viol:
                rec.idx.append(lex_features.g("dom_violation"))
                rec.val.append(float(len(viol)))
            if inserted:
                rec.idx.append(lex_features.g("dom_inserted"))
                rec.val.append(float(inserted))
            if redundant:
                rec.idx.append(lex_features.g("dom_redundant"))
                rec.val.append(float(redundant))
            cand = Candidate(seq, st.raw, score, root, st.choices, viol, inserted, rec, st.note)
            if seq not in out or score > out[seq].score:
                out[seq] = cand
        return sorted(out.values(), key=lambda c: -c.score)

    def _advance(self, st: _State, ch: Choice, sf: SceneFeatures) -> _State:
        raw, suppressed, note = st.raw, st.suppressed, st.note
        acted = ch.actions
        if isinstance(ch.clause, Condition):
            if ch.note is not None:
                note = ch.note
                if ch.clause.scope > 0:
                    suppressed = ch.clause.scope
                elif ch.clause.scope < 0:  # the request came first: cancel what it named
                    kept = st.choices[: len(st.choices) + ch.clause.scope]
                    raw = tuple(a for c in kept for a in c.actions)
        elif suppressed:
            suppressed -= 1
            acted = ()
        holding = st.holding
        for a in acted:
            if a.name in ("PICK", "POUR"):
                holding = sf.index[a.args[0]]
            elif a.name == "PLACE":
                holding = None
        group, group_of = st.group, st.group_of
        g = ch.clause.group
        if g is not None and ch.objects:
            group = (*group, ch.objects[0]) if g == group_of else (ch.objects[0],)
            group_of = g
        elif ch.members is not None and len(ch.members) > 1:  # "take the pillows ... them"
            group, group_of = ch.members, ch.clause
        return _State(
            score=st.score + ch.score,
            choices=(*st.choices, ch),
            raw=raw + acted,
            mentions=st.mentions + tuple(o for o in ch.objects if o >= 0),
            holding=holding,
            afford=st.afford + ch.afford,
            group=group,
            group_of=group_of,
            suppressed=suppressed,
            note=note,
        )


def _recent(mentions: Sequence[int], k: int = 3) -> tuple[int, ...]:
    """The last ``k`` distinct objects mentioned, latest first."""
    recent: list[int] = []
    for o in reversed(mentions):
        if o not in recent:
            recent.append(o)
            if len(recent) == k:
                break
    return tuple(recent)


def _shared_frame(st: _State, clause: Clause | Condition) -> str | None:
    """The frame ``clause``'s verb took for the previous conjunct of its coordinated theme.

    One verb occurrence has one sense: *grab the mug and the cup* picks up both, it does not
    go to the mug and pick up the cup. The clauses a verb distributes over a group are
    consecutive (:func:`~coactive_torch.language.semantics.saturate`), so the previous choice
    tells. ``None`` for the first conjunct and for any other clause.
    """
    if clause.group is None or not st.choices:
        return None
    prev = st.choices[-1]
    if prev.clause.group == clause.group and prev.clause.verb == clause.verb:
        return prev.frame
    return None


def _pronoun_context(st: _State) -> tuple:
    """What pronoun (and left-out goal) resolution reads from a state.

    The recent mentions, the held object, the group.
    """
    return (_recent(st.mentions), st.holding, st.group)
