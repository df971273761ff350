"""From a symbolic action to where a segment may end: base goal poses and arm goal poses.

* NAVIGATE(o): the collision-free ``approach_poses`` around o's footprint, facing o's
  centre - or, if the next action acts on o's furniture from there, facing that
  action's interaction point (the dataset's goal convention, ``data/annotation.py``)
  and restricted to the poses from which that action can reach.
* A manipulation: if an arm pose from the current base puts the gripper at the
  ``interaction_point`` (IK) without collision, the base stays; otherwise the segment
  first drives to an approach pose of the target from which it can. Only if the reach
  table has no such pose at all, its harder-solved extension is asked
  (``ReachTable.extended``: more IK restarts, stands a little closer).
* After a PICK the arm tucks into the carry posture: stops where that posture does not
  fit (``carry_fits``) are avoided wherever another stop reaches (a NAVIGATE followed by
  a PICK prefers stops where it fits too).

Goals the robot cannot get to (another free-space component, or nothing reachable)
become the *nearest reachable* alternative with ``fallback`` set (a pose valid for the
base, carrying or not, facing the goal).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from coactive_torch.memo import quantized
from coactive_torch.planning.angles import heading_to
from coactive_torch.planning.goals.ik import IK_TOLERANCE
from coactive_torch.planning.goals.reach import ReachOption
from coactive_torch.planning.validity.arm import (
    GRIPPER_HEIGHT_TOLERANCE,
    make_arm_validity,
    surface_above,
)
from coactive_torch.planning.validity.base import make_base_validity
from coactive_torch.planning.validity.exemptions import exemptions
from coactive_torch.planning.workspace import PlanningWorkspace
from coactive_torch.world.action_sites import approach_poses, interaction_point
from coactive_torch.world.domain import MANIPULATION, Action, SymbolicState
from coactive_torch.world.robot import ARM, BASE, CARRY_ARM, GRIPPER_CLOSED, GRIPPER_OPEN, STOW_ARM
from coactive_torch.world.stops import POUR_ROLL

POUR_ANGLE = POUR_ROLL + 0.6
"""Wrist roll (rad) at a POUR stop (``world.stops`` reads |roll| > POUR_ROLL as pouring)."""


@dataclass(frozen=True)
class GoalOption:
    """One way to end the segment.

    Attributes:
        base: (3,) base pose at the stop.
        face: Side of the target it stands at (``here`` = stays where it was).
        arms: Collision-free arm poses (5,) reaching the goal from ``base`` (manipulation), best
            first.
        reached: Whether this option attains the goal (else it is the nearest reachable substitute).
    """

    base: np.ndarray
    face: str
    arms: tuple[np.ndarray, ...]
    reached: bool


@dataclass(frozen=True)
class SegmentGoal:
    """Everything candidate generation needs to know about one action.

    Attributes:
        action: The action.
        stay: Manipulation from the current base (no base motion).
        options: Goal options, in a θ-independent order.
        focus: (3,) point the final pose serves (NAVIGATE followed by a reach from there), or None.
        target_point: (3,) interaction point (manipulation) or the object's centre (NAVIGATE).
        exempt: Bodies the robot may touch during this action (see
            ``validity.exemptions.exemptions``).
        holding: Whether the gripper holds something during the segment's motion.
        held: Id of the held object (or None).
        grip_travel: Gripper opening while moving.
        grip_final: Gripper opening at the stop.
        pour: Roll the wrist at the stop.
        fallback: No option attains the goal.
        reason: Why, if ``fallback``.
    """

    action: Action
    stay: bool
    options: tuple[GoalOption, ...]
    focus: np.ndarray | None
    target_point: np.ndarray
    exempt: frozenset[str]
    holding: bool
    held: str | None
    grip_travel: float
    grip_final: float
    pour: bool
    fallback: bool
    reason: str | None = None

    @property
    def travel_arm(self) -> np.ndarray:
        """(5,) arm posture while the base moves: carry if holding, else stowed."""
        return np.asarray(CARRY_ARM if self.holding else STOW_ARM, dtype=float)


def next_focus(
    ws: PlanningWorkspace, state: SymbolicState, action: Action, nxt: Action | None
) -> np.ndarray | None:
    """The interaction point of ``nxt`` if it will be performed from where ``action`` stops."""
    if action.name != "NAVIGATE" or nxt is None or nxt.name not in MANIPULATION:
        return None
    after = ws.ctx.domain.apply(state, action)
    if not all(ws.scene.has(o) for o in nxt.objects) or not ws.ctx.domain.near(after, nxt.target):
        return None
    return interaction_point(ws.scene, nxt)


def resolve_goal(
    ws: PlanningWorkspace,
    action: Action,
    state: SymbolicState,
    start: np.ndarray,
    *,
    next_action: Action | None = None,
) -> SegmentGoal:
    """The goal options of ``action`` performed from configuration ``start`` (9,) in ``state``.

    Raises:
        ValueError: if the action names an object the scene lacks.
    """
    scene = ws.scene
    for o in action.objects:
        if not scene.has(o):
            raise ValueError(f"scene {scene.id!r} has no object {o!r} (action {action})")
    holding = state.holding is not None
    exempt = exemptions(scene, state, action)
    grip = GRIPPER_CLOSED if holding else GRIPPER_OPEN
    final = {"PICK": GRIPPER_CLOSED, "PLACE": GRIPPER_OPEN}.get(action.name, grip)
    common = dict(
        action=action,
        exempt=exempt,
        holding=holding,
        held=state.holding,
        grip_travel=grip,
        grip_final=final,
        pour=action.name == "POUR",
    )
    if action.name == "NAVIGATE":
        return _navigate_goal(ws, action, state, start, next_action, holding, common)
    return _reach_goal(ws, action, state, start, holding, common)


def _reachable(
    ws: PlanningWorkspace, start: np.ndarray, options: list[GoalOption], held: str | None
) -> tuple[list[GoalOption], int]:
    """Options in the start's free-space component whose pose is valid; and that component.

    While carrying, the carry posture at the pose is also checked in pybullet directly:
    the grid test of the protruding gripper link is exact only to a cell.
    """
    carry_exempt = frozenset({held}) if held else frozenset()
    valid = make_base_validity(ws.geometry, carrying=held is not None, exempt=carry_exempt)
    label = ws.component_at(float(start[0]), float(start[1]))
    if label == 0:  # the start itself is not free: use the component it escapes into
        esc = ws.nearest_in_component_any(start[:2])
        label = ws.component_at(float(esc[0]), float(esc[1])) if esc is not None else 0
    ok = []
    for o in options:
        if (
            not valid(*map(float, o.base))
            or ws.component_at(float(o.base[0]), float(o.base[1])) != label
        ):
            continue
        if held is not None:
            q = np.concatenate([o.base, CARRY_ARM, [GRIPPER_CLOSED]])
            if ws.in_collision(q, ignore=carry_exempt):
                continue
        ok.append(o)
    return ok, label


def _fallback_option(
    ws: PlanningWorkspace,
    label: int,
    near: np.ndarray,
    face_point: np.ndarray,
    arms=(),
    held: str | None = None,
) -> GoalOption | None:
    """The free pose of component ``label`` nearest ``near``, facing ``face_point``.

    Valid while carrying ``held``.
    """
    valid = make_base_validity(
        ws.geometry, carrying=held is not None, exempt=frozenset({held}) if held else frozenset()
    )
    xy = (
        ws.nearest_in_component(
            label, near, accept=lambda x, y: valid(x, y, heading_to(np.array([x, y]), face_point))
        )
        if label
        else None
    )
    if xy is None:
        return None
    return GoalOption(
        np.array([xy[0], xy[1], heading_to(xy, face_point)]), "nearest", tuple(arms), False
    )


def _navigate_goal(ws, action, state, start, next_action, holding, common) -> SegmentGoal:
    scene = ws.scene
    obj = scene.object(action.args[0])
    focus = next_focus(ws, state, action, next_action)
    poses = approach_poses(scene, obj, ws.grid, focus=focus)
    options = [GoalOption(np.asarray(p.pose, dtype=float), p.face, (), True) for p in poses]
    if focus is not None:
        # Keep the poses from which the next action can reach (the reach table has them).
        after = ws.ctx.domain.apply(state, action)
        nx_exempt = exemptions(scene, after, next_action)
        prefer = np.asarray(CARRY_ARM if holding else STOW_ARM)
        good = {
            tuple(np.round(o.base, 3))
            for o in ws.reach.options(next_action)
            if _arm_options(ws, o, nx_exempt, prefer, after.holding)
        }
        reach_ok = [o for o in options if tuple(np.round(o.base, 3)) in good]
        if not reach_ok:
            # The table cannot serve the next action from any of these stops: solve harder, stand
            # closer.
            reach_ok = [
                GoalOption(np.asarray(o.base, dtype=float), o.face, (), True)
                for o in ws.reach.extended(next_action)
                if _arm_options(ws, o, nx_exempt, prefer, after.holding)
            ]
        picked = ws.ctx.domain.apply(after, next_action).holding
        if picked is not None and after.holding is None:
            # The next action picks something up: prefer stops where the arm can then tuck into the
            # carry posture.
            reach_ok = [
                o for o in reach_ok if carry_fits(ws, o.base, nx_exempt | {picked})
            ] or reach_ok
        options = reach_ok or options
    target_point = np.array([*obj.xy, obj.center[2]])
    ok, label = _reachable(ws, start, options, state.holding)
    if ok:
        return SegmentGoal(
            stay=False,
            options=tuple(ok),
            focus=focus,
            target_point=target_point,
            fallback=False,
            **common,
        )
    face_point = focus if focus is not None else target_point
    near = options[0].base[:2] if options else obj.xy
    fb = _fallback_option(ws, label, near, face_point, held=state.holding)
    why = (
        "no collision-free place to stand near it"
        if not options
        else "every place to stand near it is unreachable from the start"
    )
    return SegmentGoal(
        stay=False,
        options=(fb,) if fb else (),
        focus=focus,
        target_point=target_point,
        fallback=True,
        reason=f"{action}: {why}",
        **common,
    )


def _arm_options(
    ws, opt: ReachOption, exempt, prefer, held: str | None, reached_only: bool = True
) -> tuple[np.ndarray, ...]:
    """Collision-free arm poses of ``opt``.

    Checked against the table's contacts; while holding, also the held-object check.
    """
    tol = IK_TOLERANCE if reached_only else float("inf")
    arms = [s.arm for s in opt.arms(exempt, prefer=prefer, tolerance=tol)]
    if held is not None and arms:
        valid = make_arm_validity(
            ws.geometry,
            ws.fixed_hits,
            opt.base,
            gripper=GRIPPER_CLOSED,
            exempt=exempt,
            carrying=True,
        )
        arms = [a for a in arms if valid(a)]
    return tuple(arms)


def carry_fits(ws: PlanningWorkspace, base: np.ndarray, exempt: frozenset[str]) -> bool:
    """Whether the carry posture at ``base`` (3,) is collision-free.

    The gripper must not be over anything higher.

    The arm tucks into it after a PICK; a stop where it cannot is a dead end for the rest of
    the instruction. The verdict of ``make_arm_validity(..., carrying=True)`` on the carry
    posture (pybullet contacts, then the gripper-height test), cached per (base, exemptions).
    """
    base = quantized(base)  # judged at the key's pose, whoever asks first
    return ws.carry_fit.get_or_compute(
        (tuple(base.tolist()), exempt), lambda: _carry_fits(ws, base, exempt)
    )


def _carry_fits(ws: PlanningWorkspace, base: np.ndarray, exempt: frozenset[str]) -> bool:
    q = np.concatenate([base, CARRY_ARM, [GRIPPER_CLOSED]])
    if ws.in_collision(q, ignore=exempt):
        return False
    off = ws.robot.carry_offset.double().numpy()
    c, s = math.cos(float(base[2])), math.sin(float(base[2]))
    x, y = base[0] + c * off[0] - s * off[1], base[1] + s * off[0] + c * off[1]
    return not surface_above(
        ws.geometry,
        ws.geometry.masked_height(exempt),
        float(x),
        float(y),
        float(off[2]) + GRIPPER_HEIGHT_TOLERANCE,
    )


def _reach_goal(ws, action, state, start, holding, common) -> SegmentGoal:
    scene = ws.scene
    ip = interaction_point(scene, action)
    exempt = common["exempt"]
    base0 = np.asarray(start[BASE], dtype=float)
    arm0 = np.asarray(start[ARM], dtype=float)
    held = state.holding
    after = ws.ctx.domain.apply(state, action)
    picks = after.holding is not None and held is None

    def tucks(base) -> bool:
        return not picks or carry_fits(ws, base, exempt | {after.holding})

    prefer = np.asarray(CARRY_ARM if holding else STOW_ARM)
    dead_end: SegmentGoal | None = None
    # The table first; only if it cannot serve the goal at all, its harder-solved extension
    # (``ReachTable.extended``).
    for extended in (False, True):
        here = (
            ws.reach.extended_from_base(base0, action)
            if extended
            else ws.reach.from_base(base0, action)
        )
        arms = _arm_options(ws, here, exempt, arm0, held) if here is not None else ()
        if arms:
            opt = GoalOption(base0, here.face, arms, True)
            stay = SegmentGoal(
                stay=True, options=(opt,), focus=None, target_point=ip, fallback=False, **common
            )
            if tucks(base0):
                return stay
            dead_end = dead_end or stay
        table = ws.reach.extended(action) if extended else ws.reach.options(action)
        options = [
            GoalOption(o.base, o.face, _arm_options(ws, o, exempt, prefer, held), True)
            for o in table
        ]
        ok, label = _reachable(ws, start, [o for o in options if o.arms], state.holding)
        if ok:
            moving = SegmentGoal(
                stay=False,
                options=tuple(o for o in ok if tucks(o.base)) or tuple(ok),
                focus=None,
                target_point=ip,
                fallback=False,
                **common,
            )
            if tucks(moving.options[0].base):
                return moving
            dead_end = dead_end or moving
        if dead_end is not None:
            # Reaches, but the arm cannot tuck into the carry posture afterwards anywhere it reaches
            # from.
            return dead_end
    here = ws.reach.from_base(base0, action)
    table = [*ws.reach.options(action), *ws.reach.extended(action)]
    # Nothing attains the goal: take the most accurate collision-free reach we can get to.
    cands = [(o, _arm_options(ws, o, exempt, prefer, held, reached_only=False)) for o in table]
    cands = [
        GoalOption(o.base, o.face, a, False)
        for o, a in sorted(cands, key=lambda c: c[0].error)
        if a
    ]
    approx, _ = _reachable(ws, start, cands, state.holding)
    here_any = _arm_options(ws, here, exempt, arm0, held, reached_only=False)
    why = "the gripper cannot reach the interaction point from any reachable place to stand"
    if approx:
        return SegmentGoal(
            stay=False,
            options=(approx[0],),
            focus=None,
            target_point=ip,
            fallback=True,
            reason=f"{action}: {why}",
            **common,
        )
    if here_any:
        opt = GoalOption(base0, "here", here_any[:1], False)
        return SegmentGoal(
            stay=True,
            options=(opt,),
            focus=None,
            target_point=ip,
            fallback=True,
            reason=f"{action}: {why}",
            **common,
        )
    fb = _fallback_option(ws, label, ip[:2], ip, held=held)
    return SegmentGoal(
        stay=False,
        options=(fb,) if fb else (),
        focus=None,
        target_point=ip,
        fallback=True,
        reason=f"{action}: {why}",
        **common,
    )
