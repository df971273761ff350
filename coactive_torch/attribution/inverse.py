"""φ_lang: what a corrected trajectory says about the symbolic sequence.

The paper's inverse mapping.

Given the learner's own sequence y_lang, the trajectory it showed (one stop per action)
and the user's corrected trajectory, infer the sequence the user meant, using only the
scene graph, the domain and the geometry of the stops:

* a stop dragged toward another object's interaction point → **target substitution**
  (applied to every action naming the old object: the parser grounded one noun phrase);
* a release point dragged onto/into/beside the target → **relation change** (on/in/near);
* a stop the user added → a **missing step** (what the stop's kind and place imply:
  a touch at a closed fridge's handle is OPEN, a grasp is PICK of the nearest pickable…);
* a stop the user removed → an **extra step** dropped.

The result is completed and checked by the domain; inference that leaves the sequence
unexecutable is discarded; optionally (``reread_rejected``) a discarded reading that only
re-targeted stops is read the other way a drag can be meant: the stops moved at the same
targets (a planning edit).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from coactive_torch.attribution.distance import align_stops
from coactive_torch.world.action_sites import APPROACH_GAP, footprint_owner, interaction_point
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import RELATIONS, Action, SymbolicState
from coactive_torch.world.robot import FOOTPRINT_RADIUS, RobotModel
from coactive_torch.world.scene import Scene, SceneObject
from coactive_torch.world.stops import Stop, read_stops
from coactive_torch.world.trajectory import Trajectory

MOVED = 0.12
"""A stop displaced less than this (m) did not move."""
TOWARD = 0.3
"""A drag counts as toward an object if it closes at least this fraction of its own length."""
STANDOFF = FOOTPRINT_RADIUS + APPROACH_GAP

# Which argument of an action a dragged stop re-targets, and what the new target must afford.
_RETARGET = {
    "NAVIGATE": (0, None),
    "PICK": (0, "pickable"),
    "OPEN": (0, "openable"),
    "CLOSE": (0, "openable"),
    "TURN_ON": (0, "switchable"),
    "TURN_OFF": (0, "switchable"),
    "PLACE": (2, None),
    "POUR": (1, "receptacle"),
}


@dataclass(frozen=True)
class InferredEdit:
    """One thing φ read from the correction.

    Attributes:
        kind: ``substitute``, ``relation``, ``insert``, ``delete``, ``replace`` (a stop now does
            something else), ``move`` (same target, moved stop) or ``reject``.
        step: Index into y_lang the edit is about (for ``insert``: the index it is inserted at).
        detail: Human-readable description.
    """

    kind: str
    step: int
    detail: str


@dataclass
class Inference:
    """φ_lang's reading of a correction.

    Attributes:
        sequence: The inferred corrected sequence ȳ_lang (domain-completed), or ``None``
            if the correction implies no symbolic change or an unexecutable one.
        edits: What was inferred, step by step.
        stop_pairs: (stop in y, stop in ȳ) matches.
        moved: Displacement (m) of each matched stop pair, aligned with ``stop_pairs``.
        same_target: For each stop of y, whether its action keeps its target in ȳ_lang.
    """

    sequence: tuple[Action, ...] | None
    edits: list[InferredEdit] = field(default_factory=list)
    stop_pairs: list[tuple[int, int]] = field(default_factory=list)
    moved: list[float] = field(default_factory=list)
    same_target: list[bool] = field(default_factory=list)

    @property
    def changes_language(self) -> bool:
        """Whether any symbolic edit (not just a moved stop) was inferred."""
        return any(e.kind not in ("move", "reject") for e in self.edits)


def _point(stop: Stop) -> np.ndarray:
    return stop.base[:2] if stop.kind == "stop" else stop.gripper


def _with_arg(action: Action, index: int, value: str) -> Action:
    args = list(action.args)
    args[index] = value
    return Action(action.name, tuple(args))


def _navigate_residual(scene: Scene, obj: SceneObject, xy: np.ndarray) -> float:
    owner = footprint_owner(scene, obj)
    return abs(float(owner.distance_xy(xy)) - STANDOFF)


def _candidates(scene: Scene, affordance: str | None, exclude: set[str]) -> list[SceneObject]:
    return [
        o
        for o in scene.objects
        if o.id not in exclude and (affordance is None or o.is_(affordance))
    ]


KEEP_TARGET_BONUS = 0.1
"""Metres of residual the current target is forgiven before a drag re-targets a release.

A base stop dragged to within this of the standing distance of its own target keeps the target.
"""


def _retarget(
    scene: Scene, action: Action, before: np.ndarray, after: np.ndarray
) -> tuple[Action, str] | None:
    """The action with the argument the drag points at.

    Returns ``None`` if it points at the same target.
    """
    arg, aff = _RETARGET[action.name]
    current = action.args[arg]
    drag = float(np.linalg.norm(after - before))
    if drag < MOVED:
        return None
    if action.name == "PLACE":
        return _retarget_release(scene, action, before, after)
    if (
        action.name == "NAVIGATE"
        and scene.has(current)
        and _navigate_residual(scene, scene.object(current), after) <= KEEP_TARGET_BONUS
    ):
        # Dragged to another place to stand at the same target (the other side of the bed,
        # away from someone): which spot is the planner's business, not a new referent.
        return None
    best: tuple[float, Action] | None = None
    current_owner = footprint_owner(scene, scene.object(current)).id if scene.has(current) else None
    for o in _candidates(scene, aff, exclude={a for i, a in enumerate(action.args) if i != arg}):
        if (
            action.name == "NAVIGATE"
            and o.id != current
            and footprint_owner(scene, o).id == current_owner
        ):
            continue  # a base stop cannot tell apart things on the same piece of furniture
        trial = _with_arg(action, arg, o.id)
        if action.name == "PLACE" and not (o.is_("surface") or o.is_("container")):
            continue
        if action.name == "NAVIGATE":
            d_before = _navigate_residual(scene, o, before)
            d_after = _navigate_residual(scene, o, after)
        else:
            p = interaction_point(scene, trial)
            d_before = float(np.linalg.norm(before - p[: len(before)]))
            d_after = float(np.linalg.norm(after - p[: len(after)]))
        gain = d_before - d_after
        if gain < TOWARD * drag and o.id != current:
            continue
        score = d_after - 0.5 * gain
        if best is None or score < best[0]:
            best = (score, trial)
    if best is None or best[1].args[arg] == current:
        return None
    return best[1], f"{current} -> {best[1].args[arg]}"


def _retarget_release(
    scene: Scene, action: Action, before: np.ndarray, after: np.ndarray
) -> tuple[Action, str] | None:
    """Re-target a release: the (target, relation) whose placing point best explains ``after``.

    The current target keeps a small bonus, so a release dragged from "in the sink" to
    "beside the sink" reads as a relation change rather than "on the counter next to it".
    """
    held, current = action.args[0], action.args[2]
    drag = float(np.linalg.norm(after - before))
    best: tuple[float, Action] | None = None
    for o in scene.objects:
        if o.id == held or not (o.is_("surface") or o.is_("container")):
            continue
        for rel in RELATIONS:
            if (rel == "on" and not o.is_("surface")) or (rel == "in" and not o.is_("container")):
                continue
            trial = Action("PLACE", (held, rel, o.id))
            p = interaction_point(scene, trial)
            d_after = float(np.linalg.norm(after - p))
            if o.id != current and float(np.linalg.norm(before - p)) - d_after < TOWARD * drag:
                continue
            score = d_after - (KEEP_TARGET_BONUS if o.id == current else 0.0)
            if best is None or score < best[0]:
                best = (score, trial)
    if best is None or best[1].args[2] == current:
        return None
    return best[1], f"{current} -> {best[1].args[2]}"


def _best_relation(scene: Scene, action: Action, point: np.ndarray) -> str:
    target = scene.object(action.args[2])
    best_rel, best_d = action.args[1], np.inf
    for rel in RELATIONS:
        if rel == "on" and not target.is_("surface"):
            continue
        if rel == "in" and not target.is_("container"):
            continue
        p = interaction_point(scene, Action("PLACE", (action.args[0], rel, target.id)))
        d = float(np.linalg.norm(point - p))
        if d < best_d - 1e-6:
            best_rel, best_d = rel, d
    return best_rel


def _action_for_new_stop(ctx: SceneContext, stop: Stop, state: SymbolicState) -> Action | None:
    """What an added stop performs, read from its kind, its place and the symbolic state."""
    scene, p = ctx.scene, _point(stop)
    if stop.kind == "stop":
        objs = scene.stop_objects
        if not objs:
            return None
        # A stop someone adds faces what it is for: weigh how squarely it faces each object.
        heading = np.array([np.cos(stop.base[2]), np.sin(stop.base[2])])

        def score(o: SceneObject) -> float:
            d = o.xy - p
            n = float(np.linalg.norm(d))
            facing = 1.0 - float(np.dot(d / n, heading)) if n > 1e-6 else 0.0
            return _navigate_residual(scene, o, p) + 0.5 * facing + 0.1 * n

        o = min(objs, key=score)
        return Action("NAVIGATE", (o.id,))
    if stop.kind == "grasp":
        objs = [o for o in scene.objects if o.is_("pickable")]
        make = lambda o: Action("PICK", (o.id,))  # noqa: E731
    elif stop.kind == "release" and state.holding:
        objs = [
            o
            for o in scene.objects
            if (o.is_("surface") or o.is_("container")) and o.id != state.holding
        ]
        make = lambda o: Action("PLACE", (state.holding, "on" if o.is_("surface") else "in", o.id))  # noqa: E731
    elif stop.kind == "pour" and state.holding:
        objs = [o for o in scene.objects if o.is_("receptacle") and o.id != state.holding]
        make = lambda o: Action("POUR", (state.holding, o.id))  # noqa: E731
    elif stop.kind == "touch":
        options = []
        for o in scene.objects:
            if o.is_("openable"):
                options.append(Action("CLOSE" if o.id in state.open else "OPEN", (o.id,)))
            if o.is_("switchable"):
                options.append(Action("TURN_OFF" if o.id in state.on else "TURN_ON", (o.id,)))
        if not options:
            return None
        return min(options, key=lambda a: float(np.linalg.norm(p - interaction_point(scene, a))))
    else:
        return None
    if not objs:
        return None
    best = min(objs, key=lambda o: float(np.linalg.norm(p - interaction_point(scene, make(o)))))
    action = make(best)
    if action.name == "PLACE":
        action = Action("PLACE", (action.args[0], _best_relation(scene, action, p), action.args[2]))
    return action


def infer_sequence(
    *,
    shown_sequence: Sequence[Action],
    shown: Trajectory,
    corrected: Trajectory,
    ctx: SceneContext,
    robot: RobotModel,
    reread_rejected: bool = False,
) -> Inference:
    """Infer ȳ_lang from (y_lang, y_N, ȳ_N) through the scene graph and the domain.

    Args:
        shown_sequence: y_lang, the sequence the learner planned (one action per stop of ``shown``).
        shown: y_N.
        corrected: ȳ_N.
        ctx: The scene.
        robot: Kinematics (to read the gripper's position at each stop).
        reread_rejected: Read a re-targeting the domain rejects as moved stops of the same
            targets (:func:`_read_as_moved_stops`); off = such a correction has no reading.
    """
    scene, domain = ctx.scene, ctx.domain
    seq = list(shown_sequence)
    sy = read_stops(shown.q, shown.keyframes, robot)
    sc = read_stops(corrected.q, corrected.keyframes, robot)
    if len(seq) != len(sy):
        # Defensive: a learner trajectory has one stop per action (the empty sequence has one
        # stop at the start); without that correspondence φ cannot read the correction.
        if not seq and len(sy) == 1:
            sy = []
        else:
            return Inference(None, same_target=[True] * len(sy))
    pairs, only_shown, only_corr, _ = align_stops(sy, sc)
    inf = Inference(None, stop_pairs=pairs)
    same_target = [True] * len(seq)
    new_seq: list[Action | None] = list(seq)
    substitution: dict[str, str] = {}
    converted: dict[int, int] = {}  # stop of y → stop of ȳ that now does something else
    for i, j in pairs:
        before, after = _point(sy[i]), _point(sc[j])
        moved = (
            float(np.linalg.norm(after - before))
            if sy[i].kind == sc[j].kind
            else float(np.linalg.norm(sy[i].gripper - sc[j].gripper))
        )
        inf.moved.append(moved)
        if sy[i].kind != sc[j].kind:
            converted[i] = j  # the user made this stop do something else: replace its action
            continue
        if moved < MOVED:
            continue
        a = seq[i]
        res = _retarget(scene, a, before, after)
        if res is not None:
            retargeted, detail = res
            arg = _RETARGET[a.name][0]
            substitution[a.args[arg]] = retargeted.args[arg]
            new_seq[i] = retargeted
            same_target[i] = False
            inf.edits.append(InferredEdit("substitute", i, f"{a} -> {retargeted} ({detail})"))
            a = retargeted
        if a.name == "PLACE":
            rel = _best_relation(scene, a, after)
            if rel != a.args[1]:
                changed = Action("PLACE", (a.args[0], rel, a.args[2]))
                new_seq[i] = changed
                same_target[i] = False
                inf.edits.append(InferredEdit("relation", i, f"{a} -> {changed}"))
        if same_target[i]:
            inf.edits.append(InferredEdit("move", i, f"{a}: stop moved {moved:.2f} m"))
    for i in only_shown:
        inf.edits.append(InferredEdit("delete", i, f"drop {seq[i]}"))
        for k in _dependents(seq, i):
            new_seq[k] = None
            same_target[k] = False
    # Substitute everywhere the old referent appears (one noun phrase, one object).
    for i, a in enumerate(new_seq):
        if a is not None and any(o in substitution for o in a.objects):
            sub = a.substitute(substitution)
            if sub != a:
                new_seq[i] = sub
                same_target[i] = False
    # Re-read converted stops and added stops in order, with the symbolic state at that point.
    insert_after: dict[int, list[int]] = {}
    for j in only_corr:
        prev = max((i for i, jj in pairs if jj < j), default=-1)
        insert_after.setdefault(prev, []).append(j)
    result: list[Action] = []
    state = SymbolicState.initial(scene)

    def emit(a: Action) -> None:
        nonlocal state
        result.append(a)
        if all(scene.has(o) for o in a.objects):
            state = domain.apply(state, a)

    def add_new(j: int, at: int) -> None:
        added = _action_for_new_stop(ctx, sc[j], state)
        if added is not None:
            inf.edits.append(InferredEdit("insert", at, f"add {added}"))
            emit(added)

    for j in insert_after.get(-1, []):
        add_new(j, 0)
    for i, a in enumerate(new_seq):
        if i in converted:
            same_target[i] = False
            replacement = _action_for_new_stop(ctx, sc[converted[i]], state)
            if replacement is not None and replacement != a:
                inf.edits.append(InferredEdit("replace", i, f"{a} -> {replacement}"))
                emit(replacement)
            elif a is not None:
                emit(a)
        elif a is not None:
            emit(a)
        for j in insert_after.get(i, []):
            add_new(j, i + 1)
    inf.same_target = same_target
    if not inf.changes_language:
        return inf
    completed = domain.complete(result)
    if domain.check(completed):
        inf.edits.append(InferredEdit("reject", -1, "inferred sequence is not executable"))
        if (
            reread_rejected
            and not converted
            and all(e.kind in _RETARGETING for e in inf.edits[:-1])
        ):
            _read_as_moved_stops(inf)
        return inf
    inf.sequence = tuple(completed)
    return inf


_RETARGETING = ("substitute", "relation", "move")
"""Edits that keep every stop's step: only where a stop's action points."""


def _read_as_moved_stops(inf: Inference) -> None:
    """Read a rejected re-targeting as moved stops of the same targets (a planning edit).

    A stop dragged toward another object whose substitution the task cannot execute (the
    other object cannot be opened, or is not reachable in that state) names no other
    referent; the other reading of the same drag is a stop moved at the same target —
    another stand, another placement — which is the planner's business. The stops keep
    their steps (no insertion, deletion or replacement was read), so every matched stop
    keeps its target.
    """
    inf.edits = [
        InferredEdit("move", e.step, f"{e.detail}: not executable, read as a moved stop")
        if e.kind in ("substitute", "relation")
        else e
        for e in inf.edits
    ]
    inf.same_target = [True] * len(inf.same_target)


def _dependents(seq: Sequence[Action], i: int) -> list[int]:
    """Indices to drop with action ``i``: it, the NAVIGATE that only served it, and what needs it.

    Removing a stop removes the step; a NAVIGATE right before a manipulation of the same
    target existed for it, a manipulation right after a dropped NAVIGATE to its target is
    what that NAVIGATE was for, and dropping a PICK drops the later PLACE/POUR of what it picked.
    """
    drop = {i}
    a = seq[i]
    if (
        a.name == "NAVIGATE"
        and i + 1 < len(seq)
        and seq[i + 1].name != "NAVIGATE"
        and (
            seq[i + 1].target == a.args[0]
            or (seq[i + 1].name == "PICK" and seq[i + 1].args[0] == a.args[0])
        )
    ):
        drop |= set(_dependents(seq, i + 1))
    if (
        a.name != "NAVIGATE"
        and i > 0
        and seq[i - 1].name == "NAVIGATE"
        and seq[i - 1].args[0] in a.objects
    ):
        drop.add(i - 1)
    if a.name == "PICK":
        held = a.args[0]
        for k in range(i + 1, len(seq)):
            b = seq[k]
            if b.name in ("PLACE", "POUR") and b.args[0] == held:
                drop.add(k)
                if k > 0 and seq[k - 1].name == "NAVIGATE" and seq[k - 1].args[0] == b.target:
                    drop.add(k - 1)
                if b.name == "PLACE":
                    break
    return sorted(drop)
