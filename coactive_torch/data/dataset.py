"""The dataset: scenes plus train/test instructions, validated against each other."""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from coactive_torch.data.ambiguity import AMBIGUITY_RADIUS, AMBIGUOUS_TAG, is_ambiguous, twins
from coactive_torch.data.instructions import LabeledInstruction, load_instruction_file
from coactive_torch.errors import DataError
from coactive_torch.world.action_sites import footprint_owner
from coactive_torch.world.categories import Vocabulary, load_vocabulary
from coactive_torch.world.context import SceneContext
from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR
from coactive_torch.world.robot import FOOTPRINT_RADIUS
from coactive_torch.world.scene import Scene
from coactive_torch.world.scene_io import load_scene, scene_files

MANIPULATION_GOAL_TOLERANCE = 0.40
"""A gripper goal must lie within this distance (m) of the box of the object it acts on."""
NAVIGATION_GOAL_RANGE = 1.8
"""A base goal must lie within this distance (m) of the footprint it approaches."""


def files_fingerprint(files: Iterable[str | Path]) -> str:
    """SHA-256 (hex) over the names and bytes of ``files``, in name order.

    Raises:
        OSError: if a file cannot be read.
    """
    h = hashlib.sha256()
    for p in sorted(map(Path, files), key=lambda p: p.name):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()


def default_instruction_files() -> list[Path]:
    """``coactive_torch/scenes/instructions/train.yaml`` and ``test.yaml``."""
    return [INSTRUCTIONS_DIR / "train.yaml", INSTRUCTIONS_DIR / "test.yaml"]


@dataclass
class Dataset:
    """Scenes and instructions.

    Attributes:
        scenes: Scene id → scene.
        train: Training instructions, in file order.
        test: Test instructions, in file order.
        vocab: The category vocabulary the scenes use.
        files: Every file read (for the fingerprint).
    """

    scenes: dict[str, Scene]
    train: list[LabeledInstruction]
    test: list[LabeledInstruction]
    vocab: Vocabulary
    files: list[Path] = field(default_factory=list)
    _contexts: dict[str, SceneContext] = field(default_factory=dict, repr=False)

    def split(self, name: str) -> list[LabeledInstruction]:
        """``train`` or ``test``."""
        if name not in ("train", "test"):
            raise ValueError(f"unknown split {name!r} (train or test)")
        return self.train if name == "train" else self.test

    def context(self, scene_id: str) -> SceneContext:
        """The shared :class:`SceneContext` of a scene (built on first use)."""
        if scene_id not in self._contexts:
            self._contexts[scene_id] = SceneContext(self.scenes[scene_id])
        return self._contexts[scene_id]

    def fingerprint(self) -> str:
        """SHA-256 over the contents of every data file (names and bytes), hex."""
        return files_fingerprint(self.files)

    def close(self) -> None:
        """Release every physics client."""
        for c in self._contexts.values():
            c.close()


def validate_instruction(ins: LabeledInstruction, ctx: SceneContext) -> None:
    """Check an instruction against its scene.

    Every named object exists; the gold sequence is executable under the domain's
    preconditions; an ``ambiguous`` one acts on an object with a twin close by
    (``data.ambiguity``); every goal is where the action happens.

    Raises:
        DataError: naming the instruction's file, field and the problem.
    """
    scene = ctx.scene
    file, where = ins.source, ins.where or ins.id
    for k, step in enumerate(ins.gold):
        for oid in step.action.objects:
            if not scene.has(oid):
                raise DataError(
                    file,
                    f"{where}.gold[{k}].action",
                    f"scene {scene.id!r} has no object {oid!r} (in {step.action})",
                )
    for v in ctx.domain.check(ins.gold_sequence):
        fix = f"; insert {', '.join(map(str, v.missing))} before it" if v.missing else ""
        raise DataError(
            file,
            f"{where}.gold[{v.step}].action",
            f"{v.action} violates a precondition: {v.reason}{fix}",
        )
    if is_ambiguous(ins) and not twins(ins, scene):
        named = sorted({o for step in ins.gold for o in step.action.objects})
        raise DataError(
            file,
            f"{where}.tags",
            f"tagged {AMBIGUOUS_TAG!r} but no object it acts on ({', '.join(named) or 'none'}) has "
            f"another of its category within {AMBIGUITY_RADIUS} m in scene {scene.id!r}",
        )
    x0, x1, y0, y1 = scene.bounds
    for k, step in enumerate(ins.gold):
        if not step.goal:
            continue
        gf = f"{where}.gold[{k}].goal"
        g = np.array(step.goal)
        if not (x0 <= g[0] <= x1 and y0 <= g[1] <= y1):
            raise DataError(
                file, gf, f"goal {step.goal} lies outside the room bounds {scene.bounds}"
            )
        if step.action.name == "NAVIGATE":
            owner = footprint_owner(scene, scene.object(step.action.args[0]))
            d = float(owner.distance_xy(g[:2]))
            if d > NAVIGATION_GOAL_RANGE:
                raise DataError(
                    file,
                    gf,
                    f"base goal is {d:.2f} m from {owner.id}, more than {NAVIGATION_GOAL_RANGE} m",
                )
            if not ctx.grid.is_free(float(g[0]), float(g[1]), FOOTPRINT_RADIUS):
                raise DataError(
                    file, gf, f"base goal {step.goal} is not collision-free for the robot"
                )
        else:
            oid = step.action.args[2] if step.action.name == "PLACE" else step.action.target
            d = float(scene.object(oid).distance_3d(g))
            if d > MANIPULATION_GOAL_TOLERANCE:
                raise DataError(
                    file,
                    gf,
                    f"gripper goal is {d:.2f} m from {oid}, more than "
                    f"{MANIPULATION_GOAL_TOLERANCE} m",
                )


@dataclass
class CheckReport:
    """What :func:`check_dataset` found.

    Attributes:
        dataset: The dataset as far as it loaded (``None`` if scenes failed wholesale).
        errors: Every problem, as ``DataError`` messages.
    """

    dataset: Dataset | None
    errors: list[str]

    def summary(self) -> dict:
        """The JSON-able summary printed by ``python -m coactive_torch.data check``."""
        ds = self.dataset
        scenes = ds.scenes if ds else {}
        room_types: dict[str, int] = {}
        for s in scenes.values():
            room_types[s.room_type] = room_types.get(s.room_type, 0) + 1
        train, test = (ds.train, ds.test) if ds else ([], [])
        train_scenes = {i.task.scene_id for i in train}
        tags: dict[str, int] = {}
        for i in train + test:
            for t in i.tags:
                tags[t] = tags.get(t, 0) + 1
        return {
            "scenes": len(scenes),
            "room_types": dict(sorted(room_types.items())),
            "instructions": {"train": len(train), "test": len(test)},
            "test_only_scenes": sorted({i.task.scene_id for i in test} - train_scenes),
            "tags": dict(sorted(tags.items())),
            "errors": len(self.errors),
        }


def check_dataset(
    scenes_dir: str | Path = SCENES_DIR,
    instruction_files: Sequence[str | Path] | None = None,
) -> CheckReport:
    """Validate every scene and instruction file, collecting all problems.

    Scenes are validated one file at a time (a broken scene does not hide the others);
    instructions are validated against the scenes that loaded.
    """
    scenes_dir = Path(scenes_dir)
    errors: list[str] = []
    vocab_path = scenes_dir / "categories.yaml"
    try:
        vocab = load_vocabulary(vocab_path if vocab_path.exists() else None)
    except DataError as exc:
        return CheckReport(None, [str(exc)])
    files: list[Path] = [Path(vocab.source)]
    scenes: dict[str, Scene] = {}
    for p in scene_files(scenes_dir):
        try:
            s = load_scene(p, vocab)
        except DataError as exc:
            errors.append(str(exc))
            continue
        scenes[s.id] = s
        files.append(p)
    if not scenes:
        errors.append(str(DataError(scenes_dir, "<folder>", "no loadable scene files (*.yaml)")))
    ds = Dataset(scenes=scenes, train=[], test=[], vocab=vocab, files=files)
    # Robot start poses must be collision-free in pybullet itself.
    from coactive_torch.world.robot import default_robot

    robot = default_robot()
    for s in scenes.values():
        if ds.context(s.id).physics.in_collision(robot.stow(s.robot_start)):
            errors.append(
                str(
                    DataError(
                        s.source,
                        "robot.pose",
                        "the robot's start configuration collides in pybullet",
                    )
                )
            )
    files_in = [
        Path(f)
        for f in (
            instruction_files if instruction_files is not None else default_instruction_files()
        )
    ]
    seen_ids: dict[str, str] = {}
    for f in files_in:
        try:
            items = load_instruction_file(f)
        except DataError as exc:
            errors.append(str(exc))
            continue
        files.append(f)
        for ins in items:
            if ins.id in seen_ids:
                errors.append(
                    str(
                        DataError(
                            f, f"{ins.where}.id", f"id {ins.id!r} also used in {seen_ids[ins.id]}"
                        )
                    )
                )
                continue
            seen_ids[ins.id] = str(f)
            if ins.task.scene_id not in scenes:
                errors.append(
                    str(
                        DataError(
                            f,
                            f"{ins.where}.scene",
                            f"unknown scene {ins.task.scene_id!r} (known: "
                            f"{', '.join(sorted(scenes))})",
                        )
                    )
                )
                continue
            try:
                validate_instruction(ins, ds.context(ins.task.scene_id))
            except DataError as exc:
                errors.append(str(exc))
                continue
            ds.split(ins.split).append(ins)
    return CheckReport(ds, errors)


def load_dataset(
    scenes_dir: str | Path = SCENES_DIR,
    instruction_files: Iterable[str | Path] | None = None,
) -> Dataset:
    """Load and validate the dataset; raise on the first problem.

    Raises:
        DataError: the first problem found (run ``python -m coactive_torch.data check``
            to list them all).
    """
    report = check_dataset(
        scenes_dir, list(instruction_files) if instruction_files is not None else None
    )
    if report.errors:
        more = (
            f" (and {len(report.errors) - 1} more; run `python -m coactive_torch.data check`)"
            if len(report.errors) > 1
            else ""
        )
        first = report.errors[0]
        file, _, rest = first.partition(": ")
        field_, _, problem = rest.partition(": ")
        raise DataError(file, field_, problem + more)
    assert report.dataset is not None
    return report.dataset
