"""One-anaphora: ``the white one`` means a white thing of the kind just mentioned.

``one`` (``N``, class ``any``) has no category of its own; in *turn off the red lamp, then
turn on the white one* or *put the red mug in the sink and the white one on the table* it stands
for the head noun of an earlier noun phrase, and only its own adjectives and modifiers
(*white*) tell the two apart. The antecedent is the latest noun phrase in the same role — a
theme's ``one`` takes the last theme's nouns, a goal's the last goal's (coordinated clauses
are parallel: the white one of *... the red mug in the sink and the white one on the table* is
a mug, not a sink) — else the latest of the other role. With no antecedent ``one`` stays a
noun of any kind.

The resolution is a pure function of a root's plan, applied by the decoder before it grounds
the plan, so sentences joined by discourse (``take the red cup to the sink. put the blue one on
the table.``) are resolved like coordinated clauses.
"""

from __future__ import annotations

from dataclasses import replace

from coactive_torch.language.semantics import PP, Clause, Plan, Ref, Word


def _is_one(ref: Ref) -> bool:
    """Whether the phrase is headed by ``one``: a description without a noun or a pronoun."""
    return not (ref.nouns or ref.pronoun or ref.implicit or ref.origin)


def _names_kind(ref: Ref) -> bool:
    """Whether the phrase has nouns of its own that ``one`` can borrow."""
    return not ref.pronoun and bool(ref.nouns)


def _one_at(ref: Ref) -> tuple[int, int]:
    """The span of the word ``one`` in the phrase: the first token its other words leave."""
    covered = {i for w in ref.words() for i in range(*w.span)}
    for m in ref.mods:
        covered.update(range(*m.landmark.span))
    start = ref.span[0] + (ref.det is not None)
    at = next((i for i in range(start, ref.span[1]) if i not in covered), ref.span[1] - 1)
    return (at, at + 1)


def _borrow(ref: Ref, antecedent: Ref) -> Ref:
    """``ref`` with the antecedent's nouns, placed where ``one`` was typed."""
    at = _one_at(ref)
    nouns = tuple(Word(w.key, w.cls, at, w.seed) for w in antecedent.nouns)
    return replace(ref, nouns=nouns)


def resolve_one_anaphora(plan: Plan) -> Plan:
    """The plan with every ``one`` given the nouns of its antecedent (see the module).

    Returns the plan itself when it has no ``one`` to resolve (the common case).
    """
    if not any(
        (isinstance(a, Ref) and _is_one(a)) or (isinstance(a, PP) and _is_one(a.ref))
        for c in plan.clauses
        if isinstance(c, Clause)
        for a in c.args
    ):
        return plan
    last: dict[str, Ref] = {}  # role ("theme" / "goal") -> latest phrase naming a kind
    out = []
    changed = False
    for c in plan.clauses:
        if not isinstance(c, Clause):
            out.append(c)
            continue
        args = []
        for a in c.args:
            role, ref = ("goal", a.ref) if isinstance(a, PP) else ("theme", a)
            if not isinstance(ref, Ref):
                args.append(a)
                continue
            if _is_one(ref):
                other = "theme" if role == "goal" else "goal"
                ante = last.get(role) or last.get(other)
                if ante is not None:
                    ref = _borrow(ref, ante)
                    a = PP(a.rel, ref) if isinstance(a, PP) else ref
                    changed = True
            if _names_kind(ref):
                last[role] = ref
            args.append(a)
        out.append(c if tuple(args) == c.args else replace(c, args=tuple(args)))
    return Plan(tuple(out)) if changed else plan
