r"""CCG categories and combinators: what combines with what, and into which meaning.

Categories are atoms (``S``, ``NP``, ``N``, ``PP``, ``PRT``, ``CONJ``) or functors
``X/Y`` (wants a ``Y`` on its right) and ``X\Y`` (on its left). The combinators are
those of Steedman's CCG as used for semantic parsing by Zettlemoyer & Collins
(UAI 2005):

* forward / backward application ``X/Y Y → X``, ``Y X\Y → X``;
* forward / backward composition ``X/Y Y/Z → X/Z``, ``Y\Z X\Y → X\Z``;
* coordination ``CONJ X → X[conj]``, ``X X[conj] → X`` for ``S`` (sequencing:
  *and*, *then*, commas, *after that*) and ``NP``.

The unary type changes and word skipping are rules of the chart
(:mod:`coactive_torch.language.chart`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import ClassVar

from coactive_torch.language import semantics as sm
from coactive_torch.memo import pure_lru

ATOMS = frozenset({"S", "NP", "N", "PP", "PRT", "CONJ"})
COORDINABLE = frozenset({"S", "NP"})
# Composition is licensed only through S (S/S ∘ S/NP = "then pick up", "first open"):
# composing noun modifiers would only add spurious derivations of the same meanings.
COMPOSABLE = frozenset({"S"})


class Cat:
    r"""A CCG category: an atom, or ``res slash arg``; ``conj`` marks X[conj].

    Categories are interned (build them with :meth:`make` or :func:`parse_cat`), so
    equality is identity and hashing is cheap.

    Attributes:
        atom: Atom name, or ``None`` for a functor.
        res: Result category of a functor.
        slash: ``/`` (argument on the right) or ``\`` (on the left).
        arg: Argument category of a functor.
        conj: Whether this is a right conjunct awaiting its left partner.
    """

    __slots__ = ("_text", "arg", "atom", "conj", "res", "slash")
    _interned: ClassVar[dict[tuple, Cat]] = {}

    def __init__(
        self, atom: str | None, res: Cat | None, slash: str | None, arg: Cat | None, conj: bool
    ) -> None:
        self.atom, self.res, self.slash, self.arg, self.conj = atom, res, slash, arg, conj
        text = atom if atom is not None else f"{_wrap(res)}{slash}{_wrap(arg)}"
        self._text = text + ("[conj]" if conj else "")

    @classmethod
    def make(
        cls,
        atom: str | None = None,
        res: Cat | None = None,
        slash: str | None = None,
        arg: Cat | None = None,
        conj: bool = False,
    ) -> Cat:
        """The interned category with these parts."""
        key = (atom, id(res), slash, id(arg), conj)
        c = cls._interned.get(key)
        if c is None:
            c = cls._interned[key] = cls(atom, res, slash, arg, conj)
        return c

    def __str__(self) -> str:
        return self._text

    def __repr__(self) -> str:
        return f"Cat({self._text})"

    def __reduce__(self):
        return (Cat.make, (self.atom, self.res, self.slash, self.arg, self.conj))

    @property
    def is_functor(self) -> bool:
        """Whether the category takes an argument."""
        return self.atom is None

    def plain(self) -> Cat:
        """The category without the [conj] mark."""
        return Cat.make(self.atom, self.res, self.slash, self.arg) if self.conj else self


def _wrap(c: Cat | None) -> str:
    assert c is not None
    return f"({c})" if c.is_functor else str(c)


@pure_lru(512, key="a category's text")
def parse_cat(text: str) -> Cat:
    """Parse ``"(S/PP)/NP"`` into a :class:`Cat`.

    Raises:
        ValueError: for malformed text or an unknown atom.
    """
    pos = 0

    def expr() -> Cat:
        nonlocal pos
        left = term()
        while pos < len(text) and text[pos] in "/\\":
            slash = text[pos]
            pos += 1
            right = term()
            left = Cat.make(None, left, slash, right)
        return left

    def term() -> Cat:
        nonlocal pos
        if pos < len(text) and text[pos] == "(":
            pos += 1
            c = expr()
            if pos >= len(text) or text[pos] != ")":
                raise ValueError(f"unbalanced parentheses in category {text!r}")
            pos += 1
            return c
        start = pos
        while pos < len(text) and text[pos].isalpha():
            pos += 1
        name = text[start:pos]
        if name not in ATOMS:
            raise ValueError(f"unknown atomic category {name!r} in {text!r}")
        return Cat.make(name)

    c = expr()
    if pos != len(text):
        raise ValueError(f"trailing characters in category {text!r}")
    return c


S, NP, N = parse_cat("S"), parse_cat("NP"), parse_cat("N")
S_PP = parse_cat("S/PP")
ELLIPSIS_FROM, ELLIPSIS_TO = parse_cat("(S/PP)/NP"), parse_cat("S/PP")


@pure_lru(4096, key="two categories")
def combinations(left: Cat, right: Cat) -> tuple[tuple[str, Cat], ...]:
    """Binary rules that apply to ``left right``: (rule name, result category) pairs."""
    out: list[tuple[str, Cat]] = []
    if right.conj:
        if not left.conj and left == right.plain():
            out.append(("coord", left))
        return tuple(out)
    if left.conj:
        return ()
    if left.atom == "CONJ":
        if right.atom in COORDINABLE:
            out.append(("conj", Cat.make(right.atom, conj=True)))
        return tuple(out)
    if left.slash == "/" and left.arg == right:
        out.append(("fapp", left.res))  # type: ignore[arg-type]
    if right.slash == "\\" and right.arg == left:
        out.append(("bapp", right.res))  # type: ignore[arg-type]
    if (
        left.slash == "/"
        and right.slash == "/"
        and left.arg == right.res
        and left.arg is not None
        and left.arg.atom in COMPOSABLE
    ):
        out.append(("fcomp", Cat.make(None, left.res, "/", right.arg)))
    if (
        left.slash == "\\"
        and right.slash == "\\"
        and right.arg == left.res
        and right.arg is not None
        and right.arg.atom in COMPOSABLE
    ):
        out.append(("bcomp", Cat.make(None, right.res, "\\", left.arg)))
    return tuple(out)


def _fapp(left: object, right: object) -> object | None:
    return left.apply(right) if isinstance(left, sm.Fn) else None


def _bapp(left: object, right: object) -> object | None:
    return right.apply(left) if isinstance(right, sm.Fn) else None


def _fcomp(left: object, right: object) -> object | None:
    return sm.Compose(left, right) if isinstance(left, sm.Fn) and isinstance(right, sm.Fn) else None


def _bcomp(left: object, right: object) -> object | None:
    return sm.Compose(right, left) if isinstance(left, sm.Fn) and isinstance(right, sm.Fn) else None


def _conj(left: object, right: object) -> object | None:
    return sm.Conjoined(left.word, right) if isinstance(left, sm.Conj) else None


def _coord(left: object, right: object) -> object | None:
    return sm.coordinate(left, right) if isinstance(right, sm.Conjoined) else None


SEMANTICS: dict[str, Callable[[object, object], object | None]] = {
    "fapp": _fapp,
    "bapp": _bapp,
    "fcomp": _fcomp,
    "bcomp": _bcomp,
    "conj": _conj,
    "coord": _coord,
}
"""Binary rule → how it combines the meanings of its left and right children."""


def combine_semantics(rule: str, left: object, right: object) -> object | None:
    """The meaning of a binary rule's result, or ``None`` if the meanings do not fit."""
    fn = SEMANTICS.get(rule)
    if fn is None:
        raise ValueError(f"unknown rule {rule!r}")
    return fn(left, right)
