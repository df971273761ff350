"""The co-active user: hands back the shown trajectory, slightly improved.

Shivaswamy & Joachims 2012.

The user looks at the shown trajectory, considers the single edits a person would make
in a top-down view (:mod:`.edits`) and returns the one that helps most under their
hidden utility — not the optimum:

* drag a stop part of the way (``informativeness``) toward where the step should have
  happened (wrong object, wrong spot, wrong side);
* add a stop the robot skipped, remove one it should not have made, or make a stop that
  did the wrong kind of thing do the right one (the hand put on the handle);
* drag one waypoint part of the way away from what they dislike about the path
  (down the gradient of their hidden path cost θ*·ψ).

Candidate edits that do not improve U* are discarded; if none does, the user is
satisfied and returns ``None``. The returned :class:`Correction` holds a trajectory and
nothing else.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from coactive_torch.feedback.base import Query, SimulatedUser
from coactive_torch.feedback.edits import (
    delete_stop,
    drag_stop,
    drag_waypoint,
    insert_stop,
    replace_stop,
)
from coactive_torch.feedback.types import Correction, Feedback
from coactive_torch.memo import OwnedMemo
from coactive_torch.world.domain import Action
from coactive_torch.world.robot import GRIPPER_CLOSED, GRIPPER_OPEN, RobotModel
from coactive_torch.world.stops import ACTION_KIND, POUR_ROLL, read_stops
from coactive_torch.world.trajectory import Trajectory

STOP_TOLERANCE = {"stop": 0.25, "reach": 0.08}
"""A stop closer than this to its goal (m) is left alone: base stops / gripper stops."""
ANSWER_MEMO = 512
"""Answers remembered per user (shown trajectory → correction; cleared when full)."""


@dataclass(frozen=True)
class Edit:
    """A candidate correction and what it is worth to the user.

    Attributes:
        kind: ``drag_stop``, ``insert_stop``, ``delete_stop`` or ``drag_waypoint``.
        trajectory: The edited trajectory.
        gain: U*(edited) − U*(shown).
    """

    kind: str
    trajectory: Trajectory
    gain: float


def _free_base(goal_xy: torch.Tensor, start_xy: torch.Tensor, free) -> torch.Tensor:
    """A base position 0.5-0.8 m from ``goal_xy`` that ``free(x, y)`` accepts.

    The one nearest the robot's side.
    """
    d = goal_xy - start_xy
    ang0 = math.atan2(float(-d[1]), float(-d[0])) if float(d.norm()) > 1e-6 else 0.0
    for r in (0.6, 0.7, 0.5, 0.8):
        for k in range(13):
            ang = ang0 + (k + 1) // 2 * (0.4 if k % 2 else -0.4)
            xy = goal_xy + r * torch.tensor([math.cos(ang), math.sin(ang)], dtype=goal_xy.dtype)
            if free(float(xy[0]), float(xy[1])):
                return xy
    return goal_xy - 0.6 * d / max(float(d.norm()), 1e-6)


def stop_configs(
    robot: RobotModel,
    step_action: Action,
    goal: tuple[float, ...],
    prev: torch.Tensor,
    scene_object_xy: np.ndarray,
    holding: bool,
    free=None,
) -> torch.Tensor:
    """Waypoints (n, 9) that perform a gold step a user adds by hand.

    A base stop stands at the goal facing the object with the arm tucked. A reach keeps
    the previous base if the goal is within reach of it (and ``free(x, y)`` accepts it),
    else stands on free floor 0.5-0.8 m from the goal, and finds the arm pose by IK; the
    gripper then closes (grasp), opens (release) or the wrist rolls (pour).
    """
    dtype = prev.dtype
    kind = ACTION_KIND[step_action.name]
    grip = GRIPPER_CLOSED if holding else GRIPPER_OPEN
    if kind == "stop":
        yaw = math.atan2(scene_object_xy[1] - goal[1], scene_object_xy[0] - goal[0])
        base = torch.tensor([goal[0], goal[1], yaw], dtype=dtype)
        q = robot.carry(base, grip) if holding else robot.stow(base, grip)
        return q.to(dtype)[None]
    g = torch.tensor(goal, dtype=dtype)
    base = prev[0:3].clone()
    d = g[:2] - base[:2]
    dist = float(d.norm())
    if dist > 0.75 or dist < 0.3 or (free is not None and not free(float(base[0]), float(base[1]))):
        # Stand 0.5-0.8 m from the goal where the floor is free, on the side the robot came from.
        if free is not None:
            base[:2] = _free_base(g[:2], base[:2], free)
        else:
            direction = (
                d / max(dist, 1e-6) if dist > 1e-6 else torch.tensor([1.0, 0.0], dtype=dtype)
            )
            base[:2] = g[:2] - 0.6 * direction
    base[2] = math.atan2(float(g[1] - base[1]), float(g[0] - base[0]))
    ik = robot.solve_arm_ik(base[None].to(robot.dtype), g[None].to(robot.dtype))
    arm = ik.arm[0].to(dtype)
    if kind == "grasp":
        return torch.stack(
            [robot.compose(base, arm, GRIPPER_OPEN), robot.compose(base, arm, GRIPPER_CLOSED)]
        ).to(dtype)
    if kind == "release":
        return torch.stack(
            [robot.compose(base, arm, GRIPPER_CLOSED), robot.compose(base, arm, GRIPPER_OPEN)]
        ).to(dtype)
    if kind == "pour":
        poured = arm.clone()
        poured[4] = POUR_ROLL + 0.6
        return torch.stack(
            [robot.compose(base, arm, GRIPPER_CLOSED), robot.compose(base, poured, GRIPPER_CLOSED)]
        ).to(dtype)
    return robot.compose(base, arm, grip).to(dtype)[None]


class CoactiveUser(SimulatedUser):
    """Returns a slightly better trajectory.

    Args:
        informativeness: Fraction (0, 1] of the way a drag goes toward what the user wants.
        waypoint_step: Largest waypoint drag (m) at informativeness 1.
        min_gain: Smallest improvement in U* worth the user's effort.
    """

    name = "coactive"

    def __init__(
        self, *, informativeness: float = 0.8, waypoint_step: float = 0.6, min_gain: float = 0.05
    ) -> None:
        if not 0.0 < informativeness <= 1.0:
            raise ValueError(f"informativeness must lie in (0, 1], got {informativeness}")
        self.informativeness = informativeness
        self.waypoint_step = waypoint_step
        self.min_gain = min_gain
        self._answers = OwnedMemo(ANSWER_MEMO)

    # --------------------------------------------------------------- options
    def candidate_edits(self, query: Query) -> list[Edit]:
        """Every single edit this user would consider, with its gain (unsorted)."""
        u = query.utility
        shown = query.shown
        base_u = u(shown)
        stops = read_stops(shown.q, shown.keyframes, query.robot)
        al = u.alignment(shown)
        gold = query.instruction.gold
        considered: list[tuple[str, Trajectory]] = []

        def consider(kind: str, traj: Trajectory) -> None:
            considered.append((kind, traj))

        from coactive_torch.world.robot import FOOTPRINT_RADIUS

        def free(x: float, y: float) -> bool:
            return query.ctx.grid.is_free(x, y, FOOTPRINT_RADIUS)

        # 1. Drag a stop toward where its step should happen (or, if it does the wrong kind
        #    of thing, put the hand where the step should happen). Dragging a hand moves the
        #    hand: the robot's base follows onto free floor from where the hand is reachable.
        for s_idx, g_idx in al.pairs:
            step, stop = gold[g_idx], stops[s_idx]
            if stop.kind != ACTION_KIND[step.action.name]:
                prev_q = shown.q[shown.keyframes[s_idx - 1]] if s_idx > 0 else shown.q[0]
                holding = bool(stops[s_idx - 1].holding) if s_idx > 0 else False
                try:
                    obj_xy = query.ctx.scene.object(step.action.target).xy
                    cfgs = stop_configs(
                        query.robot,
                        step.action,
                        step.goal,
                        shown.q[shown.keyframes[s_idx]]
                        if ACTION_KIND[step.action.name] != "stop"
                        else prev_q,
                        obj_xy,
                        holding,
                        free,
                    )
                    consider("replace_stop", replace_stop(shown, s_idx, cfgs))
                except (ValueError, KeyError):
                    pass
                continue
            goal = np.asarray(step.goal)
            point = stop.base[:2] if ACTION_KIND[step.action.name] == "stop" else stop.gripper
            tol = STOP_TOLERANCE["stop" if ACTION_KIND[step.action.name] == "stop" else "reach"]
            delta = goal[:2] - point[:2]
            if (
                float(np.linalg.norm(goal - point[: len(goal)])) <= tol
                or float(np.linalg.norm(delta)) <= 1e-3
            ):
                continue
            if ACTION_KIND[step.action.name] == "stop":
                # Part of the way; if that drops the robot inside furniture (the wrong side of
                # a bed or table), the user drops it where it belongs: the goal is free floor.
                for fraction in dict.fromkeys((self.informativeness, 1.0)):
                    moved = drag_stop(shown, s_idx, torch.as_tensor(fraction * delta))
                    end = moved.q[moved.keyframes[s_idx], 0:2]
                    if free(float(end[0]), float(end[1])):
                        consider("drag_stop", moved)
                        break
                continue
            target = point + self.informativeness * (goal - point)
            here = shown.q[shown.keyframes[s_idx]]
            try:
                obj_xy = query.ctx.scene.object(step.action.target).xy
                cfgs = stop_configs(
                    query.robot,
                    step.action,
                    tuple(target),
                    here,
                    obj_xy,
                    stop.holding or stop.kind == "grasp",
                    free,
                )
            except (ValueError, KeyError):
                continue
            # Keep the kind of stop it was: the hand is moved, what it does stays.
            cfgs = cfgs.clone()
            cfgs[:, 8] = shown.q[
                shown.keyframes[s_idx] - len(cfgs) + 1 : shown.keyframes[s_idx] + 1, 8
            ][-len(cfgs) :]
            consider("drag_stop", replace_stop(shown, s_idx, cfgs))
        # 2. Add a stop the robot skipped.
        matched_gold = dict((g, s) for s, g in al.pairs)
        for g_idx in al.missing:
            prev_stop = max((s for g, s in matched_gold.items() if g < g_idx), default=-1)
            prev_q = shown.q[shown.keyframes[prev_stop]] if prev_stop >= 0 else shown.q[0]
            step = gold[g_idx]
            holding = bool(stops[prev_stop].holding) if prev_stop >= 0 else False
            if ACTION_KIND[step.action.name] == "grasp":
                holding = False
            try:
                obj_xy = query.ctx.scene.object(step.action.target).xy
                cfgs = stop_configs(
                    query.robot, step.action, step.goal, prev_q, obj_xy, holding, free
                )
                consider("insert_stop", insert_stop(shown, prev_stop, cfgs))
            except (ValueError, KeyError):
                continue
        # 3. Remove a stop nobody asked for (the last one first: people undo from the end).
        for s_idx in reversed(al.extra):
            consider("delete_stop", delete_stop(shown, s_idx))
        # 4. Drag the waypoint the path preference objects to most: a person drags until it
        #    looks better (a few lengths; the best that helps at all).
        drags = self._waypoint_drags(query)
        # Every candidate scored at once: their new segments are one batch of features.
        gains = [v - base_u for v in u.values([t for _, t in considered] + drags)]
        out = [Edit(kind, traj, g) for (kind, traj), g in zip(considered, gains, strict=False)]
        best, best_gain = None, 0.0
        for traj, gain in zip(drags, gains[len(considered) :], strict=True):
            if gain > best_gain:
                best, best_gain = traj, gain
        if best is not None:
            out.append(Edit("drag_waypoint", best, best_gain))
        return out

    def _waypoint_drags(self, query: Query) -> list[Trajectory]:
        """The shown trajectory with its most objectionable inner waypoint dragged downhill.

        The waypoint moves down the path-cost gradient by a few lengths (those that stay on free
        floor).
        """
        shown = query.shown
        inner = [i for i in range(1, shown.num_waypoints) if i not in shown.keyframes]
        if not inner:
            return []
        g_xy = query.utility.path_cost_gradient(shown)
        norms = g_xy.norm(dim=-1)
        mask = torch.zeros_like(norms, dtype=torch.bool)
        mask[inner] = True
        norms = torch.where(mask, norms, torch.zeros_like(norms))
        t = int(norms.argmax())
        if float(norms[t]) < 1e-6:
            return []
        direction = -g_xy[t] / norms[t]
        out = []
        for frac in (1.0, 0.5, 0.25):
            step = frac * self.informativeness * self.waypoint_step
            cand = drag_waypoint(shown, t, (direction * step).to(shown.q.dtype))
            if query.ctx.grid.is_free(float(cand.q[t, 0]), float(cand.q[t, 1]), 0.2):
                out.append(cand)
        return out

    def respond(self, query: Query, rng: np.random.Generator) -> Feedback:
        # The answer is a function of the hidden utility and the shown trajectory alone (no
        # randomness), and a learner often shows the same trajectory again on a later pass.
        """Return the improved trajectory (remembered per utility and shown trajectory)."""
        key = (id(query.utility), query.shown.content_key())
        return self._answers.get_or_compute(key, query.utility, lambda: self._respond(query))

    def _respond(self, query: Query) -> Feedback:
        edits = [e for e in self.candidate_edits(query) if e.gain > self.min_gain]
        if not edits:
            return None
        # Ties go to the edit considered first (max keeps the first maximum).
        best = max(edits, key=lambda e: e.gain)
        return Correction(trajectory=best.trajectory.detach())
