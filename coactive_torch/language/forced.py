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
from dataclasses import dataclass
from typing import Any

import numpy as np

from coactive_torch.data.instructions import Task
from coactive_torch.language.chart import ParseConfig
from coactive_torch.language.decode import Candidate, DecodeConfig
from coactive_torch.language.grounding import SceneFeatures
from coactive_torch.memo import caching_enabled
from coactive_torch.metrics.sequence import edit_distance
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action

FALLBACK_PENALTY = 10.0
"""Score offset per edit of the fallback (best partial match) utility."""
FORCED_PARSE = ParseConfig(cell_beam=32, cat_beam=8, s_beam=16, roots=24)
FORCED_DECODE = DecodeConfig(objects=3, options=64, beam=64, complete=128)


@dataclass
class _Widened:
    """One instruction's widened parse under one θ, and its unconstrained decode once made.

    Attributes:
        key: ``(text, id(scene), grounder content key)``; the entry holds the scene, so the id
            cannot be reused while it lives.
        scene: The scene parsed against.
        theta: (P,) the effective weights the parse used.
        sf: The scene's features.
        roots: The widened parse's root items.
        cache: The decoder's per-θ memo of noun-phrase scores.
        free: The unconstrained widened decode (without the empty plan), or ``None`` before it
            is needed.
    """

    key: tuple
    scene: object
    theta: np.ndarray
    sf: SceneFeatures
    roots: list
    cache: dict
    free: list[Candidate] | None = None


def _widened_parse(grounder: Any, task: Task, ctx: SceneContext) -> _Widened:
    """The widened parse of ``task`` under the grounder's current θ.

    A correction asks for a completion and then for the utilities of two sequences of the same
    instruction under the same θ: the grounder keeps its latest widened parse (an owned,
    one-entry memo keyed by the text, the scene and its content digest, which changes with
    every write to θ), so the two share one parse and one unconstrained decode. Off under
    ``COACTIVE_TORCH_CACHES=off``.
    """
    content = getattr(grounder, "content_key", None)
    key = (task.text, id(ctx.scene), content()) if content is not None else None
    last = getattr(grounder, "_last_widened", None)
    if key is not None and caching_enabled() and last is not None and last.key == key:
        return last
    theta = grounder._weights_np()
    parsed = grounder._lex(task.text)
    sf = grounder.scene_features(ctx.scene)
    cache: dict = {}
    roots = grounder._parse(parsed, sf, theta, cache, FORCED_PARSE)
    widened = _Widened(key, ctx.scene, theta, sf, roots, cache)
    if key is not None and caching_enabled():
        grounder._last_widened = widened
    return widened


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


def forced_many(
    grounder: Any, task: Task, ctx: SceneContext, targets: Sequence[tuple[Action, ...]]
) -> tuple[list[tuple[Candidate, float]], SceneFeatures]:
    """Per target: the best candidate yielding it and 0.

    Otherwise the best partial match and its (constant) penalty. One widened parse is shared by
    all targets.
    """
    with grounder.no_grad():
        w = _widened_parse(grounder, task, ctx)
        theta, sf, roots, cache = w.theta, w.sf, w.roots, w.cache
        free: list[Candidate] | None = None
        out: list[tuple[Candidate, float]] = []
        for target in targets:
            if not target:
                out.append((grounder._empty(theta), 0.0))
                continue
            exact = []
            if roots and sf.n:
                exact = [
                    c
                    for c in grounder.decoder.decode(
                        roots,
                        sf,
                        ctx.domain,
                        theta,
                        target=target,
                        cache=cache,
                        config=FORCED_DECODE,
                    )
                    if c.sequence == target
                ]
            if exact:
                out.append((exact[0], 0.0))
                continue
            if free is None:
                free = _free_decode(grounder, w, ctx)
                free.append(grounder._empty(theta))
            best = min(free, key=lambda c: (edit_distance(c.sequence, target), -c.score))
            out.append((best, -FALLBACK_PENALTY * edit_distance(best.sequence, target)))
    return out, sf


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
