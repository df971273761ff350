"""Instructions: what the learner sees (:class:`Task`) and what only metrics and experts see.

A :class:`Task` is an instruction's id, scene and text — nothing else. Gold labels live
in :class:`LabeledInstruction`, which wraps a task; the learner's API accepts only
tasks, so gold sequences cannot reach it by accident (``tests/test_no_leak.py``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from coactive_torch.world.domain import Action, parse_action
from coactive_torch.yaml_io import FieldReader, read_yaml

TAGS = frozenset(
    {
        "navigation",  # a single NAVIGATE
        "multi_step",  # several actions
        "synonym",  # uses words outside the seed lexicon (couch, refrigerator, grab)
        "paraphrase",  # an unusual way to phrase a known request
        "attribute",  # a reference resolved by colour/size/material
        "spatial_relation",  # a reference resolved by a spatial relation
        "missing_step",  # the domain must insert a step (OPEN before PLACE in a closed fridge)
        "sequencing",  # explicit then / after that / first ... then
        "chatty",  # polite filler, hedges, sloppy spelling
    }
)
INSTRUCTION_FIELDS = {"id", "scene", "text", "gold", "tags", "note"}


@dataclass(frozen=True)
class Task:
    """An instruction as the robot receives it.

    Attributes:
        id: Unique instruction id.
        scene_id: The scene it is given in.
        text: The words, as typed.
    """

    id: str
    scene_id: str
    text: str


@dataclass(frozen=True)
class GoldStep:
    """One step of a gold action sequence with its intended goal position.

    Attributes:
        action: The symbolic action.
        goal: (x, y) base goal for NAVIGATE, (x, y, z) gripper goal otherwise.
    """

    action: Action
    goal: tuple[float, ...]


@dataclass(frozen=True)
class LabeledInstruction:
    """A task with its gold labels (for metrics, simulated users and the expert only).

    Attributes:
        task: What the learner sees.
        gold: The gold steps, in order, already completed by the domain.
        split: ``train`` or ``test``.
        tags: Phenomena the instruction exercises (see :data:`TAGS`).
        source: File the instruction was read from.
        where: Its field path in that file (``instructions[3]``).
    """

    task: Task
    gold: tuple[GoldStep, ...]
    split: str
    tags: frozenset[str] = frozenset()
    source: str = "<memory>"
    where: str = ""

    @property
    def id(self) -> str:
        """The task id."""
        return self.task.id

    @property
    def gold_sequence(self) -> tuple[Action, ...]:
        """The gold actions."""
        return tuple(s.action for s in self.gold)

    @property
    def final_goal(self) -> GoldStep:
        """The last gold step (END measures against its goal)."""
        return self.gold[-1]


def parse_instruction(
    raw: Any, file: str, field: str, split: str, *, require_goals: bool = True
) -> LabeledInstruction:
    """Validate one instruction entry (structure only; scene checks come later).

    Args:
        raw: The parsed YAML mapping.
        file: File name for errors.
        field: Field path of this entry (``instructions[3]``).
        split: The split the file declares.
        require_goals: If false, gold steps may be bare action strings without goals.
    """
    r = FieldReader(file)
    raw = r.mapping(raw, field)
    r.no_unknown(raw, INSTRUCTION_FIELDS, field)
    iid, scene_id, text, gold_raw = (
        r.require(raw, key, field) for key in ("id", "scene", "text", "gold")
    )
    if not isinstance(iid, str) or not iid.strip():
        raise r.fail(f"{field}.id", f"expected a non-empty string, got {iid!r}")
    if not isinstance(scene_id, str):
        raise r.fail(f"{field}.scene", f"expected a scene id, got {scene_id!r}")
    if not isinstance(text, str) or not text.strip():
        raise r.fail(f"{field}.text", "expected non-empty text")
    if not isinstance(gold_raw, Sequence) or isinstance(gold_raw, str) or not gold_raw:
        raise r.fail(f"{field}.gold", "expected a non-empty list of steps")
    steps: list[GoldStep] = []
    for k, step in enumerate(gold_raw):
        sf = f"{field}.gold[{k}]"
        if isinstance(step, str) and not require_goals:
            action_text, goal_raw = step, None
        elif isinstance(step, Mapping):
            if "action" not in step:
                raise r.fail(f"{sf}.action", "missing required field")
            action_text, goal_raw = step["action"], step.get("goal")
        else:
            raise r.fail(sf, "expected {action: NAME(args), goal: [x, y(, z)]}")
        try:
            action = parse_action(str(action_text))
        except ValueError as exc:
            raise r.fail(f"{sf}.action", str(exc)) from None
        goal: tuple[float, ...] = ()
        if goal_raw is None:
            if require_goals:
                raise r.fail(f"{sf}.goal", "missing required field")
        else:
            want = 2 if action.name == "NAVIGATE" else 3
            if (
                not isinstance(goal_raw, Sequence)
                or isinstance(goal_raw, str)
                or len(goal_raw) != want
                or not all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                    for v in goal_raw
                )
            ):
                kind = "(x, y) base goal" if want == 2 else "(x, y, z) gripper goal"
                raise r.fail(
                    f"{sf}.goal",
                    f"{action.name} needs a {kind} of {want} finite numbers, got {goal_raw!r}",
                )
            goal = tuple(float(v) for v in goal_raw)
        steps.append(GoldStep(action, goal))
    tags_raw = raw.get("tags") or []
    if not isinstance(tags_raw, Sequence) or isinstance(tags_raw, str):
        raise r.fail(f"{field}.tags", "expected a list of tags")
    bad = sorted(set(tags_raw) - TAGS)
    if bad:
        raise r.fail(f"{field}.tags", f"unknown tag {bad[0]!r} (known: {', '.join(sorted(TAGS))})")
    return LabeledInstruction(
        task=Task(iid.strip(), scene_id, text),
        gold=tuple(steps),
        split=split,
        tags=frozenset(tags_raw),
        source=file,
        where=field,
    )


def load_instruction_file(
    path: str | Path, *, require_goals: bool = True
) -> list[LabeledInstruction]:
    """Read one instruction file (``split:`` and ``instructions:``).

    Raises:
        DataError: naming the file, the field and the problem.
    """
    path = Path(path)
    file = str(path)
    doc = read_yaml(path)
    r = FieldReader(file)
    if not isinstance(doc, Mapping):
        raise r.fail("<file>", "expected a mapping with 'split' and 'instructions'")
    unknown = sorted(set(doc) - {"split", "instructions", "description"})
    if unknown:
        raise r.fail(unknown[0], "unknown field (allowed: split, instructions, description)")
    split = doc.get("split")
    if split not in ("train", "test"):
        raise r.fail("split", f"expected 'train' or 'test', got {split!r}")
    items = doc.get("instructions")
    if not isinstance(items, Sequence) or isinstance(items, str) or not items:
        raise r.fail("instructions", "expected a non-empty list")
    out = [
        parse_instruction(item, file, f"instructions[{i}]", split, require_goals=require_goals)
        for i, item in enumerate(items)
    ]
    seen: dict[str, int] = {}
    for i, ins in enumerate(out):
        if ins.id in seen:
            raise r.fail(
                f"instructions[{i}].id",
                f"duplicate id {ins.id!r} (first at instructions[{seen[ins.id]}])",
            )
        seen[ins.id] = i
    return out
