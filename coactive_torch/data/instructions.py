"""Instructions: what the learner sees (:class:`Task`) and what only metrics and experts see.

A :class:`Task` is an instruction's id, scene and text — nothing else. Gold labels live
in :class:`LabeledInstruction`, which wraps a task; the learner's API accepts only
tasks, so gold sequences cannot reach it by accident (``tests/test_no_leak.py``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from coactive_torch.errors import DataError
from coactive_torch.world.domain import Action, parse_action
from coactive_torch.yaml_io import FieldReader, brief, read_yaml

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
        "ambiguous",  # the object acted on has a twin of its category within 0.6 m (data/ambiguity)
        # The wild set's classes (scenes/instructions/wild.yaml: held-out crowd phrasing)
        "typo",  # misspelt, doubled or dropped letters (swich of the lamp)
        "unknown_synonym",  # a word other than a known category's name (telly, hob)
        "relation",  # by / beside / next to / take X to the sink (PLACE near, not in)
        "conditional",  # acts only if a stated object state holds (else an empty gold)
        "plural",  # plurals and quantifiers: the gold covers every object meant
        "noun_as_verb",  # noun used as a verb or an implied action/destination (bin the banana)
        "negation",  # negation and contrast (the white bowl, not the green one)
        "landmark_less",  # a destination left out (put it inside): the obvious one, or nothing
        "verb_as_noun",  # verbs a parser may read as objects (set, walk, make sure, stand)
        "terse",  # a few words, no grammar (lamp off)
        "out_of_vocabulary",  # an object or action the scene lacks: the gold is empty
    }
)
INSTRUCTION_FIELDS = {"id", "scene", "text", "gold", "tags", "note"}
FILE_FIELDS = {"split", "instructions", "description"}
STEP_FIELDS = {"action", "goal"}
MAX_INSTRUCTIONS = 10_000
"""Most instructions one file may hold (the shipped files hold 60 and 30)."""
MAX_STEPS = 100
"""Most gold steps an instruction may have (the shipped ones have at most 9)."""
MAX_TEXT_LENGTH = 1000
"""Longest instruction text (characters)."""
MAX_ACTION_LENGTH = 200
"""Longest action string (``PLACE(mug_1,in,sink_1)``), in characters."""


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
        gold: The gold steps, in order, already completed by the domain; empty when the right
            answer is to do nothing (an object or action the scene lacks, a condition that
            does not hold).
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
        """The last gold step (END measures against its goal).

        Raises:
            IndexError: if the gold is empty (nothing should be done: there is no goal).
        """
        return self.gold[-1]


def _action(r: FieldReader, value: object, field: str) -> Action:
    """``value`` parsed as an action (text such as ``PLACE(mug_1,in,sink_1)``)."""
    if not isinstance(value, str):
        raise r.fail(field, f"expected an action such as NAVIGATE(mug_1), got {brief(value)}")
    if len(value) > MAX_ACTION_LENGTH:
        # Also keeps the action pattern's backtracking short.
        raise r.fail(field, f"{len(value)} characters, more than the {MAX_ACTION_LENGTH} allowed")
    try:
        return parse_action(value)
    except ValueError as exc:
        raise r.fail(field, str(exc)) from None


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
        raise r.fail(f"{field}.id", f"expected a non-empty string, got {brief(iid)}")
    if not isinstance(scene_id, str):
        raise r.fail(f"{field}.scene", f"expected a scene id, got {brief(scene_id)}")
    if not isinstance(text, str) or not text.strip():
        raise r.fail(f"{field}.text", "expected non-empty text")
    if len(text) > MAX_TEXT_LENGTH:
        raise r.fail(
            f"{field}.text", f"{len(text)} characters, more than the {MAX_TEXT_LENGTH} allowed"
        )
    # An empty list is a gold of its own: nothing should be done (the scene lacks what is asked).
    if not isinstance(gold_raw, (list, tuple)):
        raise r.fail(f"{field}.gold", "expected a list of steps ([] if nothing should be done)")
    r.sequence(gold_raw, f"{field}.gold", max_len=MAX_STEPS)
    steps: list[GoldStep] = []
    for k, step in enumerate(gold_raw):
        sf = f"{field}.gold[{k}]"
        if isinstance(step, str) and not require_goals:
            action_text, goal_raw = step, None
        elif isinstance(step, Mapping):
            if "action" not in step:
                raise r.fail(f"{sf}.action", "missing required field")
            r.no_unknown(step, STEP_FIELDS, sf)
            action_text, goal_raw = step["action"], step.get("goal")
        else:
            raise r.fail(sf, "expected {action: NAME(args), goal: [x, y(, z)]}")
        action = _action(r, action_text, f"{sf}.action")
        goal: tuple[float, ...] = ()
        if goal_raw is None:
            if require_goals:
                raise r.fail(f"{sf}.goal", "missing required field")
        else:
            want = 2 if action.name == "NAVIGATE" else 3
            try:
                goal = tuple(r.numbers(goal_raw, f"{sf}.goal", [want]))
            except DataError:
                kind = "(x, y) base goal" if want == 2 else "(x, y, z) gripper goal"
                raise r.fail(
                    f"{sf}.goal",
                    f"{action.name} needs a {kind} of {want} finite numbers, got {brief(goal_raw)}",
                ) from None
        steps.append(GoldStep(action, goal))
    tags_raw = raw.get("tags")
    if tags_raw is None:
        tags_raw = []
    if not isinstance(tags_raw, (list, tuple)) or not all(isinstance(t, str) for t in tags_raw):
        raise r.fail(f"{field}.tags", "expected a list of tags")
    bad = sorted(set(tags_raw) - TAGS)
    if bad:
        raise r.fail(
            f"{field}.tags", f"unknown tag {brief(bad[0])} (known: {', '.join(sorted(TAGS))})"
        )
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
    r.no_unknown(doc, FILE_FIELDS, "")
    split = doc.get("split")
    if not isinstance(split, str) or split not in ("train", "test"):
        raise r.fail("split", f"expected 'train' or 'test', got {brief(split)}")
    if doc.get("description") is not None:
        r.text(doc["description"], "description")
    items = r.sequence(
        doc.get("instructions"), "instructions", non_empty=True, max_len=MAX_INSTRUCTIONS
    )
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
