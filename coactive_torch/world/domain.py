"""The symbolic task domain: actions, a STRIPS-like state, preconditions and effects.

The action vocabulary is small and fixed: ``NAVIGATE(o)``, ``PICK(o)``,
``PLACE(o, rel, target)`` with ``rel`` in {on, in, near}, ``OPEN(o)``, ``CLOSE(o)``,
``TURN_ON(o)``, ``TURN_OFF(o)`` and ``POUR(o, target)``. The domain reads the scene's
state (fridge closed, lamp off) so it can reject impossible sequences and insert the
steps a person leaves out ("put the milk in the fridge" needs the fridge opened first).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace

from coactive_torch.memo import BoundedCache
from coactive_torch.world.scene import Scene

SEQUENCE_MEMO = 4096
"""Completed and checked sequences a domain remembers."""

ARITY: Mapping[str, int] = {
    "NAVIGATE": 1,
    "PICK": 1,
    "PLACE": 3,
    "OPEN": 1,
    "CLOSE": 1,
    "TURN_ON": 1,
    "TURN_OFF": 1,
    "POUR": 2,
}
ACTIONS: tuple[str, ...] = tuple(ARITY)
RELATIONS: tuple[str, ...] = ("on", "in", "near")
MANIPULATION = frozenset(ACTIONS) - {"NAVIGATE"}

_ACTION_RE = re.compile(r"^\s*([A-Z_]+)\s*\(\s*([^()]*)\s*\)\s*$")


@dataclass(frozen=True, order=True)
class Action:
    """One symbolic action, e.g. ``PLACE(mug_1,in,sink_1)``.

    Attributes:
        name: One of :data:`ACTIONS`.
        args: Object ids, with the relation as ``args[1]`` for ``PLACE``.
    """

    name: str
    args: tuple[str, ...]

    def __post_init__(self) -> None:
        if self.name not in ARITY:
            raise ValueError(f"unknown action {self.name!r} (known: {', '.join(ACTIONS)})")
        if len(self.args) != ARITY[self.name]:
            raise ValueError(
                f"{self.name} takes {ARITY[self.name]} argument(s), got {len(self.args)}"
            )
        if self.name == "PLACE" and self.args[1] not in RELATIONS:
            raise ValueError(f"PLACE relation must be one of {RELATIONS}, got {self.args[1]!r}")

    def __str__(self) -> str:
        return f"{self.name}({','.join(self.args)})"

    @property
    def target(self) -> str:
        """The object the robot must be next to for this action."""
        if self.name == "PLACE":
            return self.args[2]
        if self.name == "POUR":
            return self.args[1]
        return self.args[0]

    @property
    def objects(self) -> tuple[str, ...]:
        """Every object id the action names (the relation excluded)."""
        if self.name == "PLACE":
            return (self.args[0], self.args[2])
        return self.args

    def substitute(self, mapping: Mapping[str, str]) -> Action:
        """A copy with object ids replaced by ``mapping`` (relations untouched)."""
        args = tuple(
            a if (self.name == "PLACE" and i == 1) else mapping.get(a, a)
            for i, a in enumerate(self.args)
        )
        return Action(self.name, args)


def parse_action(text: str) -> Action:
    """Parse ``"PLACE(mug_1, in, sink_1)"`` into an :class:`Action`.

    Raises:
        ValueError: naming what is wrong with ``text``.
    """
    m = _ACTION_RE.match(text)
    if not m:
        raise ValueError(f"{text!r} is not of the form NAME(arg, ...)")
    args = tuple(a.strip() for a in m.group(2).split(",")) if m.group(2).strip() else ()
    return Action(m.group(1), args)


def format_sequence(seq: Iterable[Action]) -> str:
    """``NAVIGATE(mug_1) PICK(mug_1) ...``."""
    return " ".join(str(a) for a in seq)


@dataclass(frozen=True)
class SymbolicState:
    """What the domain tracks while executing a sequence.

    Attributes:
        at: The object the robot stands next to (``None`` at the start).
        holding: The object in the gripper, if any.
        open: Ids of openable objects that are open.
        on: Ids of switchable objects that are on.
        location: Item id → (relation, support id) for items not in the gripper.
    """

    at: str | None
    holding: str | None
    open: frozenset[str]
    on: frozenset[str]
    location: Mapping[str, tuple[str, str]] = field(default_factory=dict)

    @classmethod
    def initial(cls, scene: Scene) -> SymbolicState:
        """The scene's state before the robot does anything."""
        return cls(
            at=None,
            holding=None,
            open=frozenset(o.id for o in scene.objects if o.state.get("open")),
            on=frozenset(o.id for o in scene.objects if o.state.get("on")),
            location={o.id: o.support for o in scene.objects if o.support is not None},
        )


@dataclass(frozen=True)
class Violation:
    """A precondition a sequence breaks.

    Attributes:
        step: Index of the offending action.
        action: The action.
        reason: Plain-words explanation.
        missing: Actions that, inserted before ``step``, would satisfy it (if any).
    """

    step: int
    action: Action
    reason: str
    missing: tuple[Action, ...] = ()


class Domain:
    """STRIPS-like preconditions and effects over a scene's objects.

    Args:
        scene: The scene whose objects and state the actions refer to.
    """

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        # Completions and checks from the scene's initial state, by the action sequence: pure
        # functions of the (frozen) scene and the sequence, which the decoder asks for again
        # for every candidate of every grounding. Owned by the domain (its scene context's).
        self._completed = BoundedCache(SEQUENCE_MEMO)
        self._checked = BoundedCache(SEQUENCE_MEMO)

    # ------------------------------------------------------------ relations
    def _support_chain(self, state: SymbolicState, oid: str) -> list[str]:
        chain, seen = [], {oid}
        cur = oid
        while cur in state.location:
            cur = state.location[cur][1]
            if cur in seen:
                break
            seen.add(cur)
            chain.append(cur)
        return chain

    def near(self, state: SymbolicState, oid: str) -> bool:
        """Whether the robot, standing at ``state.at``, can act on ``oid``.

        True if it stands at ``oid``, at what supports it (the table under the mug),
        at something ``oid`` supports, or at an item sharing ``oid``'s direct support.
        """
        at = state.at
        if at is None:
            return False
        if at == oid:
            return True
        chain_o = self._support_chain(state, oid)
        chain_at = self._support_chain(state, at)
        if at in chain_o or oid in chain_at:
            return True
        return bool(chain_o and chain_at and chain_o[0] == chain_at[0])

    def container_of(self, state: SymbolicState, oid: str) -> str | None:
        """The closed-able container ``oid`` is directly inside, if any."""
        loc = state.location.get(oid)
        if (
            loc
            and loc[0] == "in"
            and self.scene.has(loc[1])
            and self.scene.object(loc[1]).is_("openable")
        ):
            return loc[1]
        return None

    # ------------------------------------------------------------- checking
    def violations(
        self, state: SymbolicState, action: Action
    ) -> list[tuple[str, tuple[Action, ...]]]:
        """Preconditions ``action`` breaks in ``state``: (reason, fixing actions) pairs."""
        out: list[tuple[str, tuple[Action, ...]]] = []
        for oid in action.objects:
            if not self.scene.has(oid):
                return [(f"scene {self.scene.id!r} has no object {oid!r}", ())]
        n = action.name
        obj = self.scene.object(action.args[0])
        if n == "NAVIGATE":
            if state.holding == obj.id:
                out.append((f"cannot navigate to {obj.id}: it is in the gripper", ()))
            return out
        target = self.scene.object(action.target)
        if (n != "PLACE" or action.args[1] != "near") and not self.near(state, target.id):
            out.append((f"robot is not next to {target.id}", (Action("NAVIGATE", (target.id,)),)))
        if n == "PICK":
            if not obj.is_("pickable"):
                out.append((f"{obj.id} ({obj.category.key}) cannot be picked up", ()))
            if state.holding is not None:
                out.append((f"the gripper already holds {state.holding}", ()))
            c = self.container_of(state, obj.id)
            if c is not None and c not in state.open:
                out.append((f"{obj.id} is inside {c}, which is closed", (Action("OPEN", (c,)),)))
        elif n == "PLACE":
            rel = action.args[1]
            if state.holding != obj.id:
                out.append((f"PLACE needs {obj.id} in the gripper (holding {state.holding})", ()))
            if target.id == obj.id:
                out.append(("an object cannot be placed relative to itself", ()))
            if rel == "near" and not self.near(state, target.id):
                out.append(
                    (f"robot is not next to {target.id}", (Action("NAVIGATE", (target.id,)),))
                )
            if rel == "on" and not target.is_("surface"):
                out.append((f"{target.id} ({target.category.key}) has no surface to place on", ()))
            if rel == "in":
                if not target.is_("container"):
                    out.append((f"{target.id} ({target.category.key}) is not a container", ()))
                elif target.is_("openable") and target.id not in state.open:
                    out.append((f"{target.id} is closed", (Action("OPEN", (target.id,)),)))
        elif n in ("OPEN", "CLOSE"):
            if not obj.is_("openable"):
                out.append((f"{obj.id} ({obj.category.key}) cannot be opened or closed", ()))
            elif n == "OPEN" and obj.id in state.open:
                out.append((f"{obj.id} is already open", ()))
            elif n == "CLOSE" and obj.id not in state.open:
                out.append((f"{obj.id} is already closed", ()))
        elif n in ("TURN_ON", "TURN_OFF"):
            if not obj.is_("switchable"):
                out.append((f"{obj.id} ({obj.category.key}) has no switch", ()))
            elif n == "TURN_ON" and obj.id in state.on:
                out.append((f"{obj.id} is already on", ()))
            elif n == "TURN_OFF" and obj.id not in state.on:
                out.append((f"{obj.id} is already off", ()))
        elif n == "POUR":
            if state.holding != obj.id:
                out.append((f"POUR needs {obj.id} in the gripper (holding {state.holding})", ()))
            if not obj.is_("pourable"):
                out.append((f"{obj.id} ({obj.category.key}) cannot be poured from", ()))
            if not target.is_("receptacle"):
                out.append((f"{target.id} ({target.category.key}) cannot be poured into", ()))
        return out

    def apply(self, state: SymbolicState, action: Action) -> SymbolicState:
        """The state after ``action`` (effects only; preconditions are not checked)."""
        n, a = action.name, action.args
        if n == "NAVIGATE":
            return replace(state, at=a[0])
        if n == "PICK":
            loc = dict(state.location)
            loc.pop(a[0], None)
            return replace(state, holding=a[0], location=loc)
        if n == "PLACE":
            loc = dict(state.location)
            loc[a[0]] = (a[1], a[2])
            return replace(state, holding=None, location=loc)
        if n == "OPEN":
            return replace(state, open=state.open | {a[0]})
        if n == "CLOSE":
            return replace(state, open=state.open - {a[0]})
        if n == "TURN_ON":
            return replace(state, on=state.on | {a[0]})
        if n == "TURN_OFF":
            return replace(state, on=state.on - {a[0]})
        return state  # POUR changes nothing the domain tracks

    def check(
        self, sequence: Sequence[Action], state: SymbolicState | None = None
    ) -> list[Violation]:
        """Every precondition violation along ``sequence`` (empty = executable)."""
        if state is None:
            key = tuple(sequence)
            return list(self._checked.get_or_compute(key, lambda: tuple(self._check(key, None))))
        return self._check(sequence, state)

    def _check(self, sequence: Sequence[Action], state: SymbolicState | None) -> list[Violation]:
        state = state or SymbolicState.initial(self.scene)
        out: list[Violation] = []
        for i, action in enumerate(sequence):
            for reason, missing in self.violations(state, action):
                out.append(Violation(i, action, reason, missing))
            if any(not self.scene.has(o) for o in action.objects):
                continue
            state = self.apply(state, action)
        return out

    def is_executable(self, sequence: Sequence[Action]) -> bool:
        """Whether ``sequence`` breaks no precondition."""
        return not self.check(sequence)

    def complete(
        self, sequence: Sequence[Action], state: SymbolicState | None = None
    ) -> tuple[Action, ...]:
        """Insert the steps a person leaves out (NAVIGATE before acting, OPEN before PLACE in).

        Fixable violations are repaired by inserting their ``missing`` actions (themselves
        completed recursively, e.g. NAVIGATE before OPEN); actions whose violations cannot
        be fixed are kept unchanged so :meth:`check` still reports them.
        """
        if state is None:
            key = tuple(sequence)
            return self._completed.get_or_compute(key, lambda: self._complete(key, None))
        return self._complete(sequence, state)

    def _complete(
        self, sequence: Sequence[Action], state: SymbolicState | None
    ) -> tuple[Action, ...]:
        state = state or SymbolicState.initial(self.scene)
        out: list[Action] = []
        for action in sequence:
            state = self._complete_one(action, state, out, depth=0)
        return tuple(out)

    def _complete_one(
        self, action: Action, state: SymbolicState, out: list[Action], depth: int
    ) -> SymbolicState:
        if depth < 4:  # a fix may need fixes of its own (NAVIGATE before OPEN), never more
            for _reason, missing in self.violations(state, action):
                for fix in missing:
                    state = self._complete_one(fix, state, out, depth + 1)
        out.append(action)
        if all(self.scene.has(o) for o in action.objects):
            state = self.apply(state, action)
        return state

    def final_state(self, sequence: Sequence[Action]) -> SymbolicState:
        """The state after executing ``sequence`` from the scene's initial state."""
        state = SymbolicState.initial(self.scene)
        for a in sequence:
            if all(self.scene.has(o) for o in a.objects):
                state = self.apply(state, a)
        return state
