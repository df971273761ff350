"""Semantic values built by the CCG derivation and how combinators combine them.

The logical forms follow the CCG semantic-parsing tradition (Zettlemoyer & Collins,
UAI 2005): every lexical entry pairs a syntactic category with a meaning, and the
combinators apply or compose meanings alongside the categories. Meanings here are
small typed structures rather than raw lambda terms, because the grounding model
(:mod:`coactive_torch.language.grounding`) must read them:

* :class:`Ref` — a noun phrase: nouns, adjectives, post-nominal spatial modifiers
  (``the cup next to the sink``), determiner, pronoun flag. Type ``N`` / ``NP``.
* :class:`PP` — a relation word applied to a noun phrase (``in the sink``). Type ``PP``.
* :class:`Plan` — an ordered tuple of :class:`Clause` s, one per verb application
  (``go to the fridge then open it``). Type ``S``.
* Function values (:class:`Det`, :class:`Adj`, :class:`ModFn`, :class:`PostMod`,
  :class:`Prep`, :class:`Verb`, :class:`Seq`, :class:`Order`, :class:`Compose`) —
  the meanings of functor categories; ``apply`` returns the result's meaning.

Lexical *senses* (which category a noun denotes, which frame a verb evokes, which
relation a preposition means) are not fixed in the chart: a :class:`Word` names the
lexical entry, and the grounding/decoding step chooses its sense jointly with the
objects, weighting each choice by θ_lang. This packs the many one-sense entries of an
induced word (``couch`` ⊢ N : sofa | armchair | …) into one chart item per syntactic
category (the lexeme/template factorisation of Kwiatkowski et al., EMNLP 2011).
"""

from __future__ import annotations

import operator
from abc import ABC, abstractmethod
from dataclasses import dataclass, field, fields, replace

# Spatial relation senses a relation word can take (see spatial.py for the geometry).
RELATIONS: tuple[str, ...] = ("on", "in", "near", "left", "right", "front", "behind", "with")
# The PLACE relation a spatial sense turns into when it is a verb's goal.
PLACE_RELATION = {
    "on": "on",
    "in": "in",
    "near": "near",
    "left": "near",
    "right": "near",
    "front": "near",
    "behind": "near",
    "with": "near",
}
# Verb frames per syntactic category of the verb. The frame is the verb's sense.
FRAMES: dict[str, tuple[str, ...]] = {
    "S/NP": ("nav", "pick", "open", "close", "turn_on", "turn_off"),
    "S/PP": ("nav",),
    "(S/PP)/NP": ("place", "pour"),
    "(S/PRT)/NP": ("turn_on", "turn_off", "pick"),
    "(S/NP)/PRT": ("turn_on", "turn_off", "pick"),
    "(S\\NP)/PP": ("place", "pour"),
    # a lone noun phrase (``wardrobe pls``; ``the phone keeps buzzing, move it ...``):
    # go there, or just introduce the object for a later pronoun
    "TOPIC": ("nav", "mention"),
}
# Particle verbs: which particle each frame needs (``turn the tv on``, ``pick it up``).
PARTICLE_FRAMES = {"on": ("turn_on",), "off": ("turn_off",), "up": ("pick",), "out": ("pick",)}
# The action a frame produces.
FRAME_ACTION = {
    "nav": "NAVIGATE",
    "pick": "PICK",
    "open": "OPEN",
    "close": "CLOSE",
    "turn_on": "TURN_ON",
    "turn_off": "TURN_OFF",
    "place": "PLACE",
    "pour": "POUR",
    "mention": None,
}


def _cached_hash(self) -> int:
    try:
        return self.__dict__["_hash"]
    except KeyError:
        v = hash(type(self)._compared(self))
        object.__setattr__(self, "_hash", v)
        return v


def meaning(cls):
    """``@dataclass(frozen=True)`` with a cached structural hash.

    Meanings are dictionary keys in every chart cell, and hashing nested dataclasses field by field
    is slow.
    """
    cls = dataclass(frozen=True)(cls)
    names = [f.name for f in fields(cls) if f.compare]
    getter = operator.attrgetter(*names) if names else (lambda self: ())
    cls._compared = staticmethod(
        getter if len(names) != 1 else (lambda self, _g=getter: (_g(self),))
    )
    cls.__hash__ = _cached_hash
    return cls


@meaning
class Word:
    """A lexical entry occurrence: the word(s), where they are, what the seed says.

    Attributes:
        key: The lemma(s) joined by ``_`` (``coffee_table``, ``couch``).
        cls: Entry class (``noun``, ``adj``, ``rel``, ``verb``, ``det``, ...).
        span: (start, end) token span.
        seed: Seed senses (category key, attribute value, relations, frames); empty
            for an induced entry, whose senses are all candidates of its class.
        plural: A noun typed in the plural (``pillows``).
    """

    key: str
    cls: str
    span: tuple[int, int]
    seed: tuple[str, ...] = ()
    plural: bool = False

    @property
    def induced(self) -> bool:
        """Whether this is an induced (non-seed) entry."""
        return not self.seed


@meaning
class Mod:
    """A post-nominal spatial modifier: ``next to`` + landmark ``the sink``."""

    rel: Word
    landmark: Ref


@meaning
class Ref:
    """A noun phrase's meaning: a description of one scene object.

    Attributes:
        nouns: Noun entries (usually one; ``one`` gives none and ``any_noun``).
        adjs: Adjective entries (attributes or left/right).
        mods: Spatial modifiers with their landmark descriptions.
        det: Determiner lemma, ``None`` for a bare noun.
        pronoun: An anaphor (``it``) or an ellipsis gap; resolved to an earlier object.
        plural: A plural anaphor (``them``): may refer to a whole coordinated group.
        count: How many objects the phrase denotes (``the two mugs``).
        origin: The place the theme came from (``put the milk back``).
        span: Token span of the phrase.
        implicit: A container the words leave out (``drop them inside``): one mentioned
            earlier, else one at hand (see ``Decoder._implicit_objects``).
        every: Every object the description fits (``the pillows``, ``every mug``), not one.
        addressee: The robot itself (``yourself``, ``your way``), no scene object: a placing
            verb's object that is the robot moves the robot to the goal (``position yourself
            by the bed``). Always a ``pronoun`` too, so nothing grounds its words.
    """

    nouns: tuple[Word, ...] = ()
    adjs: tuple[Word, ...] = ()
    mods: tuple[Mod, ...] = ()
    det: str | None = field(default=None, compare=False)  # grounding ignores it: "the cup" ≡ "cup"
    pronoun: bool = False
    plural: bool = False
    count: int = 1
    origin: bool = False
    span: tuple[int, int] = (0, 0)
    implicit: bool = False
    every: bool = False
    addressee: bool = False

    def words(self) -> list[Word]:
        """Every entry inside the phrase, landmarks included."""
        out = [*self.nouns, *self.adjs]
        for m in self.mods:
            out.append(m.rel)
            out.extend(m.landmark.words())
        return out


@meaning
class Group:
    """Coordinated noun phrases (``the mug and the cup``); verbs distribute over them."""

    members: tuple[Ref, ...]


@meaning
class PP:
    """A relation word applied to a noun phrase: the goal of ``put`` / ``go``."""

    rel: Word
    ref: Ref


@meaning
class Prt:
    """A verb particle (``on`` / ``off`` / ``up``)."""

    value: str
    word: Word


Arg = Ref | PP | Prt


@meaning
class Clause:
    """One verb with its arguments; decoding picks the frame and the objects.

    Attributes:
        verb: The verb's entry (its senses are frames of ``syntax``).
        syntax: The verb's category (a key of :data:`FRAMES`); ``TOPIC`` for a lone noun
            phrase read as a clause.
        args: ``(NP,)``, ``(PP,)``, ``(NP, PP)`` or ``(NP, PRT)`` in that order.
        group: The coordinated noun phrase this clause was distributed from (``take the
            mug and the cup``), so a plural pronoun (``them``) can refer to all of it.
    """

    verb: Word
    syntax: str
    args: tuple[Arg, ...]
    group: Group | None = None


@meaning
class Condition:
    """A clause about an object's state (:mod:`~coactive_torch.language.conditions`).

    Attributes:
        ref: The object whose state it names.
        state: ``on`` or ``open``.
        value: Whether the state should hold.
        scope: The clauses it guards: the next ``scope`` (> 0) or the previous ``-scope`` (< 0);
            0 for ``make sure``, which acts to make the state hold.
    """

    ref: Ref
    state: str
    value: bool
    scope: int

    @property
    def args(self) -> tuple[Ref]:
        """Its only argument (as a clause's), for pronoun bookkeeping."""
        return (self.ref,)

    group = None  # never distributed over a coordination


@meaning
class Plan:
    """A sentence meaning: clauses (and conditions) in execution order."""

    clauses: tuple[Clause | Condition, ...]


class Fn(ABC):
    """A functor meaning; :meth:`apply` gives the meaning of the result (or ``None``)."""

    @abstractmethod
    def apply(self, arg: object) -> object | None:
        """The meaning of this functor applied to ``arg`` (``None`` if it does not combine)."""


@meaning
class Det(Fn):
    """``the`` ⊢ NP/N (``every``, ``each``, ``both``: every object the phrase fits).

    ``your`` (seed ``self``) makes the phrase the addressee: *your way* is the robot's own path,
    not a scene object the noun might be guessed to name.
    """

    word: Word

    def apply(self, arg: object) -> object | None:
        """Give a bare noun phrase this determiner (None if it does not apply)."""
        if isinstance(arg, Ref) and arg.det is None and not arg.pronoun:
            if self.word.seed == ("self",):
                return Ref(
                    pronoun=True,
                    addressee=True,
                    det=self.word.key,
                    span=(self.word.span[0], arg.span[1]),
                )
            return replace(
                arg,
                det=self.word.key,
                every=arg.every or self.word.seed == ("every",),
                span=(self.word.span[0], arg.span[1]),
            )
        return None


@meaning
class Adj(Fn):
    """``blue`` ⊢ N/N."""

    word: Word

    def apply(self, arg: object) -> object | None:
        """Add this adjective (a count, for a number word) to a bare noun phrase; else None."""
        if isinstance(arg, Ref) and arg.det is None and not arg.pronoun:
            span = (self.word.span[0], arg.span[1])
            if self.word.cls == "num":  # "two": a count, not an attribute
                return replace(
                    arg, plural=True, count=int(self.word.seed[0]), every=False, span=span
                )
            return replace(arg, adjs=(self.word, *arg.adjs), span=span)
        return None


@meaning
class PostAdj(Fn):
    r"""``on the left`` ⊢ N\N: an adjective after its noun."""

    word: Word

    def apply(self, arg: object) -> object | None:
        """Add this adjective to a bare noun phrase (None if it does not apply)."""
        if isinstance(arg, Ref) and arg.det is None and not arg.pronoun:
            return replace(arg, adjs=(*arg.adjs, self.word), span=(arg.span[0], self.word.span[1]))
        return None


@meaning
class PostMod(Fn):
    r"""``next to the sink`` ⊢ N\N."""

    mod: Mod

    def apply(self, arg: object) -> object | None:
        """Add this modifier to a bare noun phrase (None if it does not apply)."""
        if isinstance(arg, Ref) and arg.det is None and not arg.pronoun:
            return replace(
                arg, mods=(*arg.mods, self.mod), span=(arg.span[0], self.mod.landmark.span[1])
            )
        return None


@meaning
class ModFn(Fn):
    r"""``next to`` ⊢ (N\N)/NP."""

    word: Word

    def apply(self, arg: object) -> object | None:
        """Make a modifier with the landmark ``arg`` (None for a pronoun or a non-phrase)."""
        if isinstance(arg, Ref) and not arg.pronoun:
            return PostMod(Mod(self.word, arg))
        return None


@meaning
class Prep(Fn):
    """``in`` ⊢ PP/NP."""

    word: Word

    def apply(self, arg: object) -> object | None:
        """Make a prepositional phrase with the noun phrase ``arg`` (None otherwise)."""
        if isinstance(arg, Ref):
            return PP(self.word, arg)
        return None


@meaning
class Verb(Fn):
    """A verb, partially applied: ``put`` ⊢ (S/PP)/NP, ``put the mug`` ⊢ S/PP.

    Attributes:
        word: The verb's entry.
        syntax: Its full category (a key of :data:`FRAMES`).
        args: Arguments taken so far, in the order they were taken.
    """

    word: Word
    syntax: str
    args: tuple[object, ...] = ()

    @property
    def arity(self) -> int:
        """How many arguments the full category takes."""
        return 1 if self.syntax == "TOPIC" else self.syntax.count("/") + self.syntax.count("\\")

    def apply(self, arg: object) -> object | None:
        """Take the next argument; the verb's meaning once saturated (None on a type mismatch)."""
        want = _ARG_TYPES[self.syntax][len(self.args)]
        if not isinstance(arg, want):
            return None
        args = (*self.args, arg)
        if len(args) < self.arity:
            return Verb(self.word, self.syntax, args)
        return saturate(self.word, self.syntax, args)


@meaning
class Denominal(Fn):
    """A noun used as a verb: ``microwave the bowl``, ``bin the wrapper`` ⊢ S/NP.

    The thing the noun names is where the object goes (Clark & Clark, "When nouns surface as
    verbs", Language 1979: the *locatum* / *location* verbs). Applied to the object, it means
    *put the object in or on the noun's referent*; the decoder picks in or on by the
    referent's affordances, and grounds the noun like any other (its WordNet relations too).

    Attributes:
        word: The noun as typed (class ``denominal``).
        goal: The noun's entry as a noun (seed senses: its category; none if induced).
    """

    word: Word
    goal: Word

    def apply(self, arg: object) -> object | None:
        """``put arg in/on (the goal)`` (None unless ``arg`` is a noun phrase)."""
        if not isinstance(arg, Ref | Group):
            return None
        span = self.word.span
        verb = Word(self.word.key, "verb", span, ("place",))
        rel = Word("in_on", "rel", span, ("in", "on"))
        return saturate(verb, "(S/PP)/NP", (arg, PP(rel, Ref(nouns=(self.goal,), span=span))))


_ARG_TYPES: dict[str, tuple[tuple[type, ...], ...]] = {
    "S/NP": ((Ref, Group),),
    "S/PP": ((PP,),),
    "(S/PP)/NP": ((Ref, Group), (PP,)),
    "(S/PRT)/NP": ((Ref, Group), (Prt,)),
    "(S/NP)/PRT": ((Prt,), (Ref, Group)),
    "(S\\NP)/PP": ((PP,), (Ref, Group)),
    "TOPIC": ((Ref, Group),),
}


def saturate(word: Word, syntax: str, args: tuple[object, ...]) -> Plan:
    """The clause(s) of a fully applied verb; a coordinated NP gives one clause each."""
    if syntax in ("(S/NP)/PRT", "(S\\NP)/PP"):
        args = (args[1], args[0])  # normalise to (NP, PRT) / (NP, PP)
    first = args[0]
    if isinstance(first, Group):
        return Plan(tuple(Clause(word, syntax, (m, *args[1:]), first) for m in first.members))
    return Plan((Clause(word, syntax, args),))  # type: ignore[arg-type]


@meaning
class Seq(Fn):
    """A sequencing adverb with no content of its own: ``first`` / ``then`` ⊢ S/S."""

    word: Word

    def apply(self, arg: object) -> object | None:
        """Pass a plan through unchanged (None for anything else)."""
        return arg if isinstance(arg, Plan) else None


@meaning
class Order(Fn):
    r"""``after`` / ``before`` ⊢ (S/S)/S or (S\S)/S: orders two clauses explicitly.

    Attributes:
        word: The entry (``after`` or ``before``).
        forward: True for (S/S)/S (``after X, Y``), False for (S\S)/S (``Y after X``).
        first: The clause taken first (the one inside the ``after`` phrase).
    """

    word: Word
    forward: bool
    first: Plan | None = None

    def apply(self, arg: object) -> object | None:
        """Take the next clause; once both are given, the two in the order the word says."""
        if not isinstance(arg, Plan):
            return None
        if self.first is None:
            return Order(self.word, self.forward, arg)
        inner, outer = self.first, arg
        kind = self.word.seed[0] if self.word.seed else "after"
        if kind == "after":  # after / once X, Y: X first
            return Plan(inner.clauses + outer.clauses)
        return Plan(outer.clauses + inner.clauses)  # before X, Y: Y first


@meaning
class Compose(Fn):
    """Functional composition B: ``(f ∘ g)(x) = f(g(x))``."""

    f: Fn
    g: Fn

    def apply(self, arg: object) -> object | None:
        """Apply ``g``, then ``f`` (None if either does not apply)."""
        inner = self.g.apply(arg)
        return None if inner is None else self.f.apply(inner)


@meaning
class Conj:
    """A coordinator (``and`` / ``then`` / ``,`` / ``after that``) ⊢ CONJ."""

    word: Word


@meaning
class Conjoined:
    """The right conjunct with its coordinator (category X[conj])."""

    conj: Word
    sem: object


def coordinate(left: object, right: Conjoined) -> object | None:
    """X CONJ X → X: clause sequences concatenate, noun phrases form a :class:`Group`."""
    r = right.sem
    if isinstance(left, Plan) and isinstance(r, Plan):
        return Plan(left.clauses + _ungapped(left, r).clauses)
    if isinstance(left, (Ref, Group)) and isinstance(r, (Ref, Group)):
        lm = left.members if isinstance(left, Group) else (left,)
        rm = r.members if isinstance(r, Group) else (r,)
        if any(m.pronoun for m in lm + rm):
            return None
        return Group(lm + rm)
    return None


TOPIC_VERB = "<np>"
VERBLESS_VERB = "<put>"
GAPPABLE = frozenset({"(S/PP)/NP", "(S\\NP)/PP"})
"""Verb categories whose verb a verbless conjunct (``and the white one on the table``) reuses."""


def _ungapped(left: Plan, right: Plan) -> Plan:
    """The right conjunct with a leading verbless clause given the verb before it (gapping).

    In *put the red mug in the sink and the white one on the table* the second conjunct is an
    object and a goal whose verb is left out: it is the first conjunct's verb
    (Steedman 1990, "Gapping as constituent coordination"), so *pour the milk into the mug and
    the juice into the glass* pours twice. The chart reads such a conjunct with the verbless
    rule (``NP → S/PP``, an implicit put); coordinating it with a clause of a verb taking an
    object and a goal puts that verb, its category and its senses in the implicit put's place.
    """
    first = right.clauses[0] if right.clauses else None
    prev = left.clauses[-1] if left.clauses else None
    if (
        isinstance(first, Clause)
        and first.verb.key == VERBLESS_VERB
        and isinstance(prev, Clause)
        and prev.syntax in GAPPABLE
        and prev.verb.key != VERBLESS_VERB
    ):
        return Plan((replace(first, verb=prev.verb, syntax=prev.syntax), *right.clauses[1:]))
    return right


def topic(ref: Ref) -> Plan:
    """A noun phrase read as a clause (rule NP → S): go to it, or just mention it."""
    return Plan(
        (
            Clause(
                Word(TOPIC_VERB, "verb", (ref.span[0], ref.span[0]), ("nav", "mention")),
                "TOPIC",
                (ref,),
            ),
        )
    )


def verbless(ref: Ref | Group) -> Verb:
    """A noun phrase awaiting a goal (rule NP → S/PP): ``blanket onto the bed``.

    A coordinated phrase (``the mug and the cup into the sink``) gives one clause per conjunct
    once the goal is taken, as a verb's object does.
    """
    at = (ref.members[0] if isinstance(ref, Group) else ref).span[0]
    return Verb(
        Word(VERBLESS_VERB, "verb", (at, at), ("place", "pour")),
        "(S/PP)/NP",
        (ref,),
    )


def implicit_pronoun(at: int) -> Ref:
    """The gap an ellipsis rule fills (``pick up the mug and put _ in the sink``)."""
    return Ref(pronoun=True, det="<gap>", span=(at, at))


def lexical_semantics(cat: str, word: Word) -> object:
    """The meaning a lexical entry of category ``cat`` contributes to the chart.

    Raises:
        ValueError: for a category the grammar does not know.
    """
    cls = word.cls
    if cat == "N":
        if cls == "any":
            return Ref(span=word.span)
        return Ref(nouns=(word,), span=word.span, every=word.plural)
    if cat == "NP":
        return Ref(
            pronoun=True,
            det=word.key,
            plural=word.seed == ("them",),
            span=word.span,
            addressee=word.seed == ("self",),
        )
    if cat == "PP":
        if word.seed == ("back",):  # to where the theme came from
            return PP(word, Ref(pronoun=True, origin=True, span=word.span))
        return PP(word, Ref(pronoun=True, implicit=True, span=word.span))  # "inside": of what?
    if cat == "NP/N":
        return Det(word)
    if cat == "N/N":
        return Adj(word)
    if cat == "N\\N":
        return PostAdj(word)
    if cat == "(N\\N)/NP":
        return ModFn(word)
    if cat == "PP/NP":
        return Prep(word)
    if cat == "PRT":
        return Prt(word.seed[0] if word.seed else word.key, word)
    if cat == "S/NP" and cls == "denominal":
        return Denominal(word, Word(word.key, "noun", word.span, word.seed))
    if cat in FRAMES:
        return Verb(word, cat)
    if cat == "S/S":
        return Seq(word)
    if cat == "(S/S)/S":
        return Order(word, True)
    if cat == "(S\\S)/S":
        return Order(word, False)
    if cat == "CONJ":
        return Conj(word)
    raise ValueError(f"no semantics for category {cat!r}")
