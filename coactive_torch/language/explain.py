"""Explanations of a grounding: what produced it, and why a result is degenerate.

The functions take the :class:`~coactive_torch.language.model.LanguageGrounder` as their first
argument; the grounder's methods delegate to them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from coactive_torch.data.instructions import Task
from coactive_torch.language.decode import Candidate
from coactive_torch.language.forced import forced
from coactive_torch.language.grounding import NUMPY_OPS, SceneFeatures
from coactive_torch.language.lexical import Parsed
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action


def explain(
    grounder: Any, task: Task, ctx: SceneContext, sequence: Sequence[Action] | None = None
) -> dict:
    """What produced the best grounding (or ``sequence``): entries, rules, referents.

    Returns:
        A JSON-able dict: tokens, unknown words, derivation, lexical entries with their
        chosen senses and weights, rules, clauses, noun-phrase groundings with
        probabilities, inserted steps, violations, score and reason.
    """
    result = grounder.ground(task, ctx, k=2)
    if sequence is None:
        cand = result.best.candidate
        offset = 0.0
        sf = grounder.scene_features(ctx.scene)
    else:
        cand, offset, sf = forced(grounder, task, ctx, tuple(sequence))
    assert cand is not None
    theta = grounder._weights_np()
    parsed = grounder._lex(task.text)
    surfaces = [t.surface for t in parsed.tokens]
    cache: dict = {}
    entries = []
    if cand.root is not None:
        for lx in cand.root.lexical():
            entries.append(
                {
                    "words": " ".join(surfaces[lx.start : lx.end]),
                    "category": lx.cat,
                    "class": lx.word.cls,
                    "seed": not lx.word.induced,
                    "weight": float(sum(theta[f] for f in lx.feats)),
                }
            )
    clauses = []
    for ch in cand.choices:
        clauses.append(
            {
                "verb": ch.clause.verb.key,
                "syntax": ch.clause.syntax,
                "frame": ch.frame,
                "objects": [sf.ids[o] for o in ch.objects],
                "relation": ch.rel,
                "actions": [str(a) for a in ch.actions],
                "score": ch.score,
            }
        )
    groundings = []
    for ref, o in cand.recipe.refs:
        s = grounder.refs.scores(ref, sf, theta, NUMPY_OPS, cache)
        p = np.exp(s - s.max())
        p /= p.sum()
        order = np.argsort(-p, kind="stable")[:3]
        groundings.append(
            {
                "phrase": " ".join(surfaces[ref.span[0] : ref.span[1]]),
                "object": sf.ids[o],
                "p": float(p[o]),
                "alternatives": [{"object": sf.ids[int(a)], "p": float(p[a])} for a in order],
                "senses": grounder.refs.explain(ref, sf, theta, o, cache),
            }
        )
    return {
        "text": task.text,
        "scene": ctx.scene.id,
        "tokens": [{"surface": t.surface, "lemma": t.lemma} for t in parsed.tokens],
        "unknown_words": sorted({lx.word.key for lx in parsed.lexical if lx.word.induced}),
        "derivation": cand.root.tree(surfaces) if cand.root is not None else "",
        "rules": cand.root.rules() if cand.root is not None else [],
        "lexical_entries": entries,
        "clauses": clauses,
        "groundings": groundings,
        "raw": [str(a) for a in cand.raw],
        "sequence": [str(a) for a in cand.sequence],
        "inserted": cand.inserted,
        "violations": [v.reason for v in cand.violations],
        "score": float(cand.score) + offset,
        "fallback": offset != 0.0,
        "reason": result.reason if sequence is None else None,
    }


def reason(grounder: Any, parsed: Parsed, sf: SceneFeatures, best: Candidate) -> str | None:
    """Why the best candidate is degenerate, or ``None``.

    An empty instruction, no known words, no parse, a noun no scene object is known to match,
    violated preconditions.
    """
    if not parsed.tokens:
        return "empty instruction"
    if not parsed.known:
        words = " ".join(t.surface for t in parsed.tokens)
        return "no known words: " + (words if len(words) <= 80 else words[:77] + "...")
    if best.root is None:
        return (
            "no interpretation beats the empty sequence (no parse, or every reading is "
            "impossible here)"
        )
    theta = grounder._weights_np()
    uniform = 1.0 / max(len(grounder._categories), 1)
    for ref, o in best.recipe.refs:
        for w in ref.nouns:
            if w.cls == "any":
                continue
            p = float(np.exp(grounder.refs.noun(w, sf, theta, NUMPY_OPS)[o])) * uniform
            if p < 2.0 * uniform:  # nothing (seed or learned) ties the word to this object
                name = w.key.replace("_", " ")
                return (
                    f"no object in scene {sf.scene.id!r} is known to match {name!r} (guessed "
                    f"{sf.ids[o]})"
                )
    if best.violations:
        return "best sequence violates preconditions: " + "; ".join(
            v.reason for v in best.violations
        )
    return None
