"""Ambiguous instructions: the object acted on has a twin of its category close by.

An instruction tagged ``ambiguous`` names an object (what it navigates to, picks, switches, or
places at) that has another object of the same category within :data:`AMBIGUITY_RADIUS`. A
correction that moves the robot toward the twin then has two explanations: the grounder
picked the wrong one of the two (a grounding fault), or the planner stood or placed
somewhere the person did not like (a planning fault), because the twin's standing spots and
the object's own overlap. Credit assignment is hardest there, so the loop measures its
accuracy on these corrections separately (``attribution_accuracy_ambiguous``).

Only the harness and the data check read this; the learner never sees a tag.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from coactive_torch.data.instructions import LabeledInstruction
from coactive_torch.world.scene import Scene

AMBIGUOUS_TAG = "ambiguous"
"""The tag of :data:`coactive_torch.data.instructions.TAGS` these instructions carry."""
AMBIGUITY_RADIUS = 0.6
"""Most distance (m, between footprint centres) from an acted-on object to its twin.

Objects this close stand on one side of one support, so the robot's standing spots for the two
are at most this far apart: the drag from one to the other is about as long as a drag to
another spot at the same object, and φ_lang's reading of it (new referent or new spot,
``attribution.inverse``) can go either way.
"""
_EPS = 1e-9  # footprint centres are written with two decimals: 3.3 - 2.7 must count as 0.6


@dataclass(frozen=True)
class Twin:
    """An object the gold acts on and another object of its category close by.

    Attributes:
        object_id: The object the gold names.
        twin_id: The other object of the same category.
        distance: Distance between their footprint centres (m).
    """

    object_id: str
    twin_id: str
    distance: float


def twins(ins: LabeledInstruction, scene: Scene, radius: float = AMBIGUITY_RADIUS) -> list[Twin]:
    """Every (gold object, same-category object within ``radius``) pair, nearest first.

    Args:
        ins: The instruction (its gold actions name the objects acted on).
        scene: Its scene.
        radius: Most centre-to-centre distance (m) that counts as side by side.
    """
    named = {oid for step in ins.gold for oid in step.action.objects if scene.has(oid)}
    out = []
    for oid in sorted(named):
        obj = scene.object(oid)
        for other in scene.objects:
            if other.id == oid or other.category.key != obj.category.key:
                continue
            d = float(np.linalg.norm(other.xy - obj.xy))
            if d <= radius + _EPS:
                out.append(Twin(oid, other.id, d))
    return sorted(out, key=lambda t: (t.distance, t.object_id, t.twin_id))


def is_ambiguous(ins: LabeledInstruction) -> bool:
    """Whether ``ins`` is tagged :data:`AMBIGUOUS_TAG` (read by the harness only)."""
    return AMBIGUOUS_TAG in ins.tags
