r"""Requests that depend on an object's state: ``if the lamp is off, switch it on``.

Two constructions, recognised in the token sequence of a one-sentence instruction:

* **A condition** ``if NP (be) (still|already|…) (not) STATE`` before the request it guards
  (``if the tv's on, turn it off``) or after it (``close the fridge if it's open``);
* **An achievement** ``make sure`` / ``ensure`` + ``NP (be) STATE`` (``make sure the fridge is
  closed``): act so that the state holds.

``STATE`` is a word for a switch or a door (:data:`STATES`) that does not begin a phrase of its
own (``if the mug is on the table`` is no condition). The subject is a noun phrase parsed by the
chart as it parses any other (or a pronoun, resolved like any other); the request is parsed on
its own. Both become one root whose plan starts (or ends) with a :class:`Condition`, which the
decoder grounds against the scene's state: the guarded clauses act only if it holds, and a
request whose condition does not hold is the empty plan with the reason (*tv_1 is off, so
nothing is to be done*; for ``make sure``: *lamp_1 is already on*).

Not handled: several sentences, more than one ``if``, and an ``otherwise`` branch (those are read
as plain requests).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from coactive_torch.language import semantics as sm
from coactive_torch.language.chart import Item
from coactive_torch.language.tokens import Token

STATES: dict[str, tuple[str, bool]] = {
    "on": ("on", True),
    "running": ("on", True),
    "off": ("on", False),
    "open": ("open", True),
    "opened": ("open", True),
    "closed": ("open", False),
    "shut": ("open", False),
}
"""A state word (as typed) → (the state it names, whether it holds)."""
STATE_ACTIONS = {
    ("on", True): "TURN_ON",
    ("on", False): "TURN_OFF",
    ("open", True): "OPEN",
    ("open", False): "CLOSE",
}
"""The action that makes a state hold (for ``make sure``)."""
STATE_AFFORDANCE = {"on": "switchable", "open": "openable"}
"""Which objects can be in the state."""
_COPULA = frozenset({"be"})
_ADVERBS = frozenset({"still", "already", "currently", "now", "really", "definitely"})
_NEGATIONS = frozenset({"not", "n't", "never"})
_PHRASE_STARTS = frozenset(
    {"the", "a", "an", "my", "your", "his", "her", "our", "their", "this", "that", "these"}
)
_PRONOUNS = frozenset({"it", "that", "this", "they", "them"})
_ACHIEVE = (("make", "sure"), ("ensure",))


def state_word(state: str, holds: bool) -> str:
    """``on``/``off``, ``open``/``closed``."""
    return {("on", True): "on", ("on", False): "off", ("open", True): "open"}.get(
        (state, holds), "closed"
    )


@dataclass(frozen=True)
class Construction:
    """Where the parts of a conditional request lie.

    Attributes:
        subject: Token span of the condition's noun phrase.
        state, value: The state and whether the condition asks it to hold.
        request: Token span of the guarded request (``None`` for ``make sure``).
        before: Whether the condition comes before the request.
        hidden: Token positions that belong to neither phrase (``if``, the copula, the state,
            a comma), kept out of the chart's sentences.
    """

    subject: tuple[int, int]
    state: str
    value: bool
    request: tuple[int, int] | None
    before: bool
    hidden: frozenset[int]

    @property
    def achieve(self) -> bool:
        """Whether this is ``make sure`` (act to make the state hold)."""
        return self.request is None


def _state_clause(
    tokens: Sequence[Token], start: int
) -> tuple[tuple[int, int], str, bool, int] | None:
    """``(subject span, state, value, end)`` of ``NP (be) (adverbs) (not) STATE`` at ``start``."""
    n = len(tokens)
    for j in range(start + 1, n):
        word = tokens[j].surface
        if word not in STATES:
            continue
        if j + 1 < n and tokens[j + 1].lemma in _PHRASE_STARTS:
            continue  # "is on the table": a relation, not a state
        k, negated = j, False
        while k - 1 > start and (
            tokens[k - 1].lemma in _ADVERBS or tokens[k - 1].lemma in _NEGATIONS
        ):
            k -= 1
            negated ^= tokens[k].lemma in _NEGATIONS
        if k - 1 > start and tokens[k - 1].lemma in _COPULA:
            k -= 1
        if k <= start or any(t.is_punct for t in tokens[start:k]):
            return None
        state, value = STATES[word]
        return (start, k), state, value != negated, j + 1
    return None


def find_construction(
    tokens: Sequence[Token], sentence_ends: frozenset[int]
) -> Construction | None:
    """The conditional construction of a one-sentence instruction, if it has one."""
    if sentence_ends or not tokens:
        return None
    lemmas = [t.lemma for t in tokens]
    n = len(tokens)
    for phrase in _ACHIEVE:
        m = len(phrase)
        if tuple(lemmas[:m]) == phrase:
            found = _state_clause(tokens, m)
            if found is not None and found[3] >= n - 1:
                (s0, s1), state, value, end = found
                if is_pronoun(tokens, (s0, s1)):
                    return None  # "make sure it is off": nothing to resolve "it" against
                hidden = frozenset(range(m)) | frozenset(range(s1, n))
                return Construction((s0, s1), state, value, None, True, hidden)
    ifs = [i for i, lemma in enumerate(lemmas) if lemma == "if"]
    if len(ifs) != 1 or "otherwise" in lemmas or "else" in lemmas:
        return None
    i = ifs[0]
    found = _state_clause(tokens, i + 1)
    if found is None:
        return None
    (s0, s1), state, value, end = found
    content_before = [t for t in tokens[:i] if not t.is_punct]
    # A pronoun subject is resolved by the decoder; it is no sentence of its own.
    subject = frozenset(range(s0, s1)) if is_pronoun(tokens, (s0, s1)) else frozenset()
    if content_before:  # "close the fridge if it's open"
        if end < n and any(not t.is_punct for t in tokens[end:]):
            return None
        request = (0, i)
        hidden = frozenset({i}) | frozenset(range(s1, n)) | subject
        return Construction((s0, s1), state, value, request, False, hidden)
    r0 = end + 1 if end < n and tokens[end].is_punct else end
    if r0 >= n:
        return None
    hidden = frozenset(range(0, s0)) | frozenset(range(s1, r0)) | subject
    return Construction((s0, s1), state, value, (r0, n), True, hidden)


def is_pronoun(tokens: Sequence[Token], span: tuple[int, int]) -> bool:
    """Whether the subject is a lone pronoun (resolved by the decoder, not parsed)."""
    return span[1] - span[0] == 1 and tokens[span[0]].lemma in _PRONOUNS


def conditional_roots(
    roots: Sequence[Item], c: Construction, tokens: Sequence[Token]
) -> list[Item]:
    """The chart's readings of ``c``'s sentences, each with its :class:`~.semantics.Condition`.

    ``roots`` parse the request and (unless it is a pronoun) the subject as separate sentences;
    a reading that skipped one of them is no reading of the construction.
    """
    pronoun = is_pronoun(tokens, c.subject)

    def inside(k: Item, span: tuple[int, int]) -> bool:
        return span[0] <= k.start and k.end <= span[1]

    out: list[Item] = []
    for root in roots:
        kids = root.kids if root.rule == "discourse" else (root,)
        subjects = [k for k in kids if not pronoun and inside(k, c.subject)]
        request = [k for k in kids if c.request is not None and inside(k, c.request)]
        if len(subjects) != (0 if pronoun else 1) or len(request) != (0 if c.achieve else 1):
            continue
        if pronoun:
            ref = sm.Ref(pronoun=True, det=tokens[c.subject[0]].lemma, span=c.subject)
        else:
            clauses = subjects[0].sem.clauses
            if len(clauses) != 1 or clauses[0].syntax != "TOPIC":
                continue  # the subject must be read as a noun phrase
            ref = clauses[0].args[0]
        body = tuple(cl for k in request for cl in k.sem.clauses)
        scope = 0 if c.achieve else len(body) if c.before else -len(body)
        cond = sm.Condition(ref, c.state, c.value, scope)
        plan = sm.Plan((cond, *body) if c.before else (*body, cond))
        out.append(
            Item(root.cat, plan, 0, len(tokens), root.own, root.lin, root.bonus, "condition", kids)
        )
    return out
