"""Which bodies a configuration may touch while the robot performs an action.

Exemptions, from :func:`exemptions`:

* the held object, always (pybullet keeps its body where it was picked up);
* the acted-on object of PICK / OPEN / CLOSE / TURN_ON / TURN_OFF (the gripper closes
  around it or presses its handle or switch) and the target of POUR;
* for PLACE(o, in, t): the container ``t`` and the items already inside it; for PICK(o)
  of an item inside a container: that container and the items inside it;
* leaving a stop, the exemptions of the action performed there (the arm starts where
  it acted).
"""

from __future__ import annotations

from coactive_torch.world.domain import Action, SymbolicState
from coactive_torch.world.scene import Scene


def exemptions(scene: Scene, state: SymbolicState, action: Action | None) -> frozenset[str]:
    """Bodies the robot may touch while performing ``action`` from ``state`` (see module doc)."""
    out: set[str] = set()
    if state.holding is not None:
        out.add(state.holding)
    if action is None:
        return frozenset(out)

    def container_and_contents(c: str) -> set[str]:
        return {c} | {o for o, (rel, sup) in state.location.items() if rel == "in" and sup == c}

    n, a = action.name, action.args
    if n in ("PICK", "OPEN", "CLOSE", "TURN_ON", "TURN_OFF"):
        out.add(a[0])
    if n == "PICK":
        loc = state.location.get(a[0])
        if loc is not None and loc[0] == "in":
            out |= container_and_contents(loc[1])
    elif n == "PLACE":
        out.add(a[0])
        if a[1] == "in":
            out |= container_and_contents(a[2])
    elif n == "POUR":
        out |= {a[0], a[1]}
    return frozenset(o for o in out if scene.has(o))
