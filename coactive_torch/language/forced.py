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
from typing import Any

from coactive_torch.data.instructions import Task
from coactive_torch.language.chart import ParseConfig
from coactive_torch.language.decode import Candidate, DecodeConfig
from coactive_torch.language.grounding import SceneFeatures
from coactive_torch.metrics.sequence import edit_distance
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action

FALLBACK_PENALTY = 10.0
"""Score offset per edit of the fallback (best partial match) utility."""
FORCED_PARSE = ParseConfig(cell_beam=32, cat_beam=8, s_beam=16, roots=24)
FORCED_DECODE = DecodeConfig(objects=3, options=64, beam=64, complete=128)


def _widened_parse(grounder: Any, task: Task, ctx: SceneContext):
    """θ (effective weights), scene features, the widened parse's roots and its decode cache."""
    theta = grounder._weights_np()
    parsed = grounder._lex(task.text)
    sf = grounder.scene_features(ctx.scene)
    cache: dict = {}
    roots = grounder._parse(parsed, sf, theta, cache, FORCED_PARSE)
    return theta, sf, roots, cache


def forced_many(
    grounder: Any, task: Task, ctx: SceneContext, targets: Sequence[tuple[Action, ...]]
) -> tuple[list[tuple[Candidate, float]], SceneFeatures]:
    """Per target: the best candidate yielding it and 0.

    Otherwise the best partial match and its (constant) penalty. One widened parse is shared by
    all targets.
    """
    with grounder.no_grad():
        theta, sf, roots, cache = _widened_parse(grounder, task, ctx)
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
                free = (
                    grounder.decoder.decode(
                        roots, sf, ctx.domain, theta, cache=cache, config=FORCED_DECODE
                    )
                    if roots and sf.n
                    else []
                )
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
        theta, sf, roots, cache = _widened_parse(grounder, task, ctx)
        if not roots or not sf.n:
            return None
        n = len(prefix)
        found = [
            c
            for c in grounder.decoder.decode(
                roots, sf, ctx.domain, theta, cache=cache, config=FORCED_DECODE
            )
            if c.sequence[:n] == prefix
        ]
    if not found:
        return None
    return min(found, key=lambda c: (bool(c.violations), -c.score)).sequence


def derivable(grounder: Any, task: Task, ctx: SceneContext, sequence: Sequence[Action]) -> bool:
    """Whether some derivation in the widened beam yields ``sequence`` exactly (no fallback)."""
    _, offset, _ = forced(grounder, task, ctx, tuple(sequence))
    return offset == 0.0
