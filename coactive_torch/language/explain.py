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
from coactive_torch.language.lexicon import EMPTY_WORDS
from coactive_torch.language.semantics import FRAMES, Condition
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
    read = (
        parsed.construction.hidden
        if cand.root is not None and cand.root.rule == "condition" and parsed.construction
        else frozenset()
    )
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
        if isinstance(ch.clause, Condition):
            c = ch.clause
            clauses.append(
                {
                    "condition": f"{c.state} is {c.value}",
                    "object": sf.ids[ch.objects[0]],
                    "holds": ch.note is None,
                    "actions": [str(a) for a in ch.actions],
                    "score": ch.score,
                }
            )
            continue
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
        # Words outside the lexicon, but for those a construction reads (``if``, ``make sure``).
        "unknown_words": sorted(
            {lx.word.key for lx in parsed.lexical if lx.word.induced and lx.start not in read}
        ),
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


def _guessed(p: float, senses: int) -> bool:
    """Whether a sense probability is no better than a guess among ``senses`` (not 2× chance)."""
    return senses > 1 and p < min(2.0 / senses, 0.5)


def _names_a_thing(grounder: Any, key: str) -> bool:
    prior = grounder.prior_knowledge
    return prior is not None and prior.names_a_thing(key)


def _names_a_compound_head(grounder: Any, lemma: str) -> bool:
    """Whether ``lemma`` names a thing and is no adverb (*box*, *fan*; not *down*, *still*)."""
    prior = grounder.prior_knowledge
    return prior is not None and prior.names_a_thing(lemma) and not prior.is_adverb(lemma)


def unknown_words(
    grounder: Any, parsed: Parsed, sf: SceneFeatures, best: Candidate
) -> tuple[tuple[str, bool], ...]:
    """The words of ``best``'s reading whose meaning is a guess: ``(as typed, is a seed noun)``.

    A noun naming a thing (a seed category, or a word whose WordNet sense is a physical object)
    whose chosen object's category is not at least twice as likely as chance: nothing seed,
    learned or in the lexical prior ties it to that object (a seed noun so flagged names
    something the scene lacks); an attribute the chosen object has another value of (``green
    pillow`` for a white one: the scene lacks it); and a seed verb read in a sense its entry does
    not give it. Verbs
    outside the lexicon are not judged: syntax, particles and the domain constrain their frames
    far more than their words do. For the empty plan: the words outside the lexicon that name
    things.
    """
    surfaces = [t.surface for t in parsed.tokens]

    def typed(w) -> str:
        return " ".join(surfaces[w.span[0] : w.span[1]])

    out: dict[str, bool] = {}
    known = {i for lx in parsed.lexical if lx.word.seed for i in range(lx.start, lx.end)}
    if best.root is None:
        for t in parsed.tokens:
            if (
                t.index not in known
                and not t.is_punct
                and t.lemma not in EMPTY_WORDS
                and _names_a_thing(grounder, t.lemma)
            ):
                out.setdefault(t.surface, False)
        return tuple(out.items())
    theta = grounder._weights_np()
    n_categories = max(len(grounder._categories), 1)
    read = {i for lx in best.root.lexical() for i in range(lx.start, lx.end)}
    seed_nouns = {lx.start for lx in parsed.lexical if lx.word.seed and lx.word.cls == "noun"}
    tokens = parsed.tokens
    for ref, o in best.recipe.refs:
        for w in ref.nouns:
            # "the toy box" read as "the toy" with "box" skipped: a noun compound's head is its
            # last noun, so a thing-naming word skipped right after the head is the real head.
            after = w.span[1]
            if (
                after < len(tokens)
                and after not in read
                and (
                    after in seed_nouns
                    or (
                        after not in known
                        and not tokens[after].is_punct
                        and tokens[after].lemma not in EMPTY_WORDS
                        and _names_a_compound_head(grounder, tokens[after].lemma)
                    )
                )
            ):
                # A seed head names a category the scene lacks ("no 'toy box' in scene").
                out.setdefault(f"{typed(w)} {tokens[after].surface}", after in seed_nouns)
                continue  # the phrase's head is the skipped word, not this one
            if w.cls == "any":
                continue
            p = float(np.exp(grounder.refs.noun(w, sf, theta, NUMPY_OPS)[o])) / n_categories
            if _guessed(p, n_categories) and (w.seed or _names_a_thing(grounder, w.key)):
                out.setdefault(typed(w), bool(w.seed))
        # "the green pillow" where the pillow is white: a colour (or material, size) the chosen
        # object has another value of names something the scene lacks, unless learning has
        # taught the word another meaning.
        for w in ref.adjs:
            if not w.seed or w.seed[0] not in sf.adj_senses:
                continue
            a = sf.adj_senses.index(w.seed[0])
            if not sf.attr_conflict[o, a]:
                continue
            idx, val = grounder.sense_table(w, "N/N")
            if float(NUMPY_OPS.softmax((theta[idx] * val).sum(-1))[a]) >= 0.5:
                head = " ".join(typed(n) for n in ref.nouns)
                out.setdefault(f"{typed(w)} {head}".strip(), True)
    # A seed verb read in a sense the lexicon does not give it ("close" as go-to) is a guess;
    # verbs outside the lexicon are left to syntax, particles and the domain.
    for ch in best.choices:
        if isinstance(ch.clause, Condition):
            continue  # its noun phrase is judged with the others above
        verb = ch.clause.verb
        frames = FRAMES.get(ch.clause.syntax, ())
        if not verb.seed or ch.frame in verb.seed or ch.frame not in frames:
            continue
        idx, val = grounder.sense_table(verb, ch.clause.syntax)
        p = NUMPY_OPS.softmax((theta[idx] * val).sum(-1))
        if float(p[frames.index(ch.frame)]) < 0.5:  # unless learning gave it this sense
            out.setdefault(typed(verb), False)
    return tuple(out.items())


def reason(
    grounder: Any,
    parsed: Parsed,
    sf: SceneFeatures,
    best: Candidate,
    unknown: Sequence[tuple[str, bool]] = (),
    broken: Candidate | None = None,
) -> str | None:
    """Why the best candidate is degenerate, or ``None``.

    An empty instruction, no known words, an understood reading refused because it breaks a
    precondition (``broken``), words not understood (named: an object the scene lacks, or a
    word nothing ties to a meaning), no parse, a condition that does not hold.
    """
    if not parsed.tokens:
        return "empty instruction"
    if not parsed.known:
        words = " ".join(t.surface for t in parsed.tokens)
        return "no known words: " + (words if len(words) <= 80 else words[:77] + "...")
    if broken is not None:
        return "cannot be done here: " + "; ".join(v.reason for v in broken.violations)
    missing = [w for w, seed in unknown if seed]
    if missing:
        return f"no {', '.join(repr(w) for w in missing)} in scene {sf.scene.id!r}"
    if unknown:
        return "not understood: " + ", ".join(repr(w) for w, _ in unknown)
    if best.root is None:
        return (
            "no interpretation beats the empty sequence (no parse, or every reading is "
            "impossible here)"
        )
    return best.note  # a condition that does not hold (None otherwise)
