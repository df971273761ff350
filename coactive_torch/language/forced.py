"""Forced decoding: the best derivation of an instruction that yields a given sequence.

``U_lang(x, y) = max_{d, g : out(d, g) = y} S_θ(x, d, g)``: the instruction is parsed once
with widened beams (:data:`FORCED_PARSE`, :data:`FORCED_DECODE`) and decoded keeping only
choices that can lead to ``y``. If no derivation yields ``y`` exactly, the fallback is the
best partial match (smallest token edit distance to ``y``, ties: higher score), offset by
:data:`FALLBACK_PENALTY` per edit (a constant, so the gradient is that candidate's).

The functions take the :class:`~coactive_torch.language.model.LanguageGrounder` as their first
argument; the grounder's methods delegate to them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from coactive_torch.data.instructions import Task
from coactive_torch.language.chart import ParseConfig
from coactive_torch.language.decode import Candidate, DecodeConfig
from coactive_torch.language.grounding import SceneFeatures
from coactive_torch.memo import OwnedMemo
from coactive_torch.metrics.sequence import edit_distance
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action

FALLBACK_PENALTY = 10.0
"""Score offset per edit of the fallback (best partial match) utility."""
FORCED_PARSE = ParseConfig(cell_beam=32, cat_beam=8, s_beam=16, roots=24)
FORCED_DECODE = DecodeConfig(objects=3, options=64, beam=64, complete=128)
WIDENED_MEMO = 64
"""Widened parses remembered per process (cleared when full)."""
_WIDENED = OwnedMemo(
    WIDENED_MEMO,
    name=f"{__name__}._WIDENED",
    key="text, scene and the grounder's content digest (θ_lang, priors, vocabulary, beams)",
)
"""Widened parses (and the decodes made from them) by text, scene and the grounder's content.

A correction asks for a completion and then for the utilities of two sequences of the same
instruction under the same θ, and the runs of a sweep worker that repeat each other's updates
(the attribution variants) ask the same questions under the same θ: each is answered from one
parse. Everything an entry holds is a function of its key.
"""


@dataclass
class _Widened:
    """One instruction's widened parse under one θ, and the decodes made from it.

    Attributes:
        theta: (P,) the effective weights the parse used.
        sf: The scene's features.
        roots: The widened parse's root items.
        cache: The decoder's per-θ memo of noun-phrase scores.
        free: The unconstrained widened decode (without the empty plan), or ``None`` before it
            is needed.
        exact: Target sequence → the forced decode's candidates that yield it exactly.
    """

    theta: np.ndarray
    sf: SceneFeatures
    roots: list
    cache: dict
    free: list[Candidate] | None = None
    exact: dict[tuple[Action, ...], list[Candidate]] = field(default_factory=dict)


def _widened_parse(grounder: Any, task: Task, ctx: SceneContext) -> _Widened:
    """The widened parse of ``task`` under the grounder's current θ (memoised in :data:`_WIDENED`).

    The key holds the grounder's content digest, which changes with every write to θ. Off under
    ``COACTIVE_TORCH_CACHES=off``.
    """
    content = getattr(grounder, "content_key", None)

    def parse() -> _Widened:
        theta = grounder._weights_np()
        parsed = grounder._lex(task.text)
        sf = grounder.scene_features(ctx.scene)
        cache = grounder.score_cache(sf)
        roots = grounder._parse(parsed, sf, theta, cache, FORCED_PARSE)
        return _Widened(theta, sf, roots, cache)

    if content is None:
        return parse()
    # The entry is owned by the scene, so the id in the key cannot be reused while it lives.
    key = (task.text, id(ctx.scene), content())
    return _WIDENED.get_or_compute(key, ctx.scene, parse)


def _free_decode(grounder: Any, w: _Widened, ctx: SceneContext) -> list[Candidate]:
    """The unconstrained widened decode of ``w`` (a new list; candidates shared)."""
    if w.free is None:
        w.free = (
            grounder.decoder.decode(
                w.roots, w.sf, ctx.domain, w.theta, cache=w.cache, config=FORCED_DECODE
            )
            if w.roots and w.sf.n
            else []
        )
    return list(w.free)


def _exact_decode(
    grounder: Any, w: _Widened, ctx: SceneContext, target: tuple[Action, ...]
) -> list[Candidate]:
    """The forced widened decode's candidates that yield ``target`` exactly, best first."""
    found = w.exact.get(target)
    if found is None:
        found = w.exact[target] = (
            [
                c
                for c in grounder.decoder.decode(
                    w.roots,
                    w.sf,
                    ctx.domain,
                    w.theta,
                    target=target,
                    cache=w.cache,
                    config=FORCED_DECODE,
                )
                if c.sequence == target
            ]
            if w.roots and w.sf.n
            else []
        )
    return found


def forced_many(
    grounder: Any, task: Task, ctx: SceneContext, targets: Sequence[tuple[Action, ...]]
) -> tuple[list[tuple[Candidate, float]], SceneFeatures]:
    """Per target: the best candidate yielding it and 0.

    Otherwise the best partial match and its (constant) penalty. One widened parse is shared by
    all targets.
    """
    with grounder.no_grad():
        w = _widened_parse(grounder, task, ctx)
        free: list[Candidate] | None = None
        out: list[tuple[Candidate, float]] = []
        for target in targets:
            if not target:
                out.append((grounder._empty(w.theta), 0.0))
                continue
            exact = _exact_decode(grounder, w, ctx, target)
            if exact:
                out.append((exact[0], 0.0))
                continue
            if free is None:
                free = _free_decode(grounder, w, ctx)
                free.append(grounder._empty(w.theta))
            best = min(free, key=lambda c: (edit_distance(c.sequence, target), -c.score))
            out.append((best, -FALLBACK_PENALTY * edit_distance(best.sequence, target)))
    return out, w.sf


def forced(
    grounder: Any, task: Task, ctx: SceneContext, target: tuple[Action, ...]
) -> tuple[Candidate, float, SceneFeatures]:
    """The best candidate yielding ``target`` (or the best partial match) and its offset."""
    (res,), sf = forced_many(grounder, task, ctx, [target])
    return res[0], res[1], sf


def completion(
    grounder: Any, task: Task, ctx: SceneContext, prefix: tuple[Action, ...]
) -> tuple[Action, ...] | None:
    """The best reading of the instruction that begins with ``prefix`` (or ``None``).

    Among the widened decode's candidates (:data:`FORCED_PARSE`, :data:`FORCED_DECODE`), the
    highest-scoring one whose sequence starts with ``prefix``, preferring readings that break
    no precondition; ``prefix`` itself competes when some derivation yields it exactly.
    """
    if not prefix:
        return None
    with grounder.no_grad():
        w = _widened_parse(grounder, task, ctx)
        if not w.roots or not w.sf.n:
            return None
        n = len(prefix)
        found = [c for c in _free_decode(grounder, w, ctx) if c.sequence[:n] == prefix]
    if not found:
        return None
    return min(found, key=lambda c: (bool(c.violations), -c.score)).sequence


def derivable(grounder: Any, task: Task, ctx: SceneContext, sequence: Sequence[Action]) -> bool:
    """Whether some derivation in the widened beam yields ``sequence`` exactly (no fallback)."""
    _, offset, _ = forced(grounder, task, ctx, tuple(sequence))
    return offset == 0.0
