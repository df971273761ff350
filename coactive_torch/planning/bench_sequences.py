"""Typical action sequences of a scene, for benchmarks, tests and the CLI's examples.

"Bring X to Y" is the dataset's most common multi-step task; domain-completed it is
NAVIGATE(X), PICK(X), NAVIGATE(Y), PLACE(X, on, Y). Sequences are drawn with a seeded
generator, so a benchmark always plans the same instructions.
"""

from __future__ import annotations

import numpy as np

from coactive_torch.world.domain import Action, Domain
from coactive_torch.world.scene import Scene


def fetch_and_place(scene: Scene, n: int, *, seed: int = 0) -> list[tuple[Action, ...]]:
    """Up to ``n`` distinct completed "put item on surface" sequences of ``scene``."""
    domain = Domain(scene)
    items = [
        o
        for o in scene.objects
        if o.is_("pickable") and o.support is not None and o.support[0] == "on"
    ]
    surfaces = [o for o in scene.objects if o.is_("surface") and o.category.kind != "item"]
    pairs = [(i, s) for i in items for s in surfaces if s.id != i.support[1]]
    rng = np.random.default_rng(seed)
    rng.shuffle(pairs)
    out: list[tuple[Action, ...]] = []
    for item, surface in pairs[:n]:
        seq = domain.complete(
            [Action("PICK", (item.id,)), Action("PLACE", (item.id, "on", surface.id))]
        )
        if domain.is_executable(seq):
            out.append(seq)
    return out


def single_actions(scene: Scene) -> list[tuple[Action, ...]]:
    """One completed sequence per kind of action the scene affords.

    For example NAVIGATE, OPEN, TURN_ON, ...
    """
    domain = Domain(scene)
    out: list[tuple[Action, ...]] = []
    furniture = [o for o in scene.objects if o.category.kind != "item" and o.category.collides]
    if furniture:
        out.append((Action("NAVIGATE", (furniture[0].id,)),))
    for o in scene.objects:
        if o.is_("openable"):
            name = "CLOSE" if o.state.get("open") else "OPEN"
            out.append(domain.complete([Action(name, (o.id,))]))
            break
    for o in scene.objects:
        if o.is_("switchable"):
            name = "TURN_OFF" if o.state.get("on") else "TURN_ON"
            out.append(domain.complete([Action(name, (o.id,))]))
            break
    return [s for s in out if domain.is_executable(s)]
