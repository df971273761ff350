"""Hand-built trajectories for tests that must not depend on the planner.

Each action becomes a short segment: NAVIGATE moves the base in a straight line to the
object's first approach pose with the arm tucked; a manipulation reaches by IK to the
action's interaction point and opens/closes the gripper at the stop as the planner does.
"""

from __future__ import annotations

import math

import numpy as np
import torch

from coactive_torch.world.action_sites import approach_poses, interaction_point
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import Action
from coactive_torch.world.robot import GRIPPER_CLOSED, GRIPPER_OPEN, RobotModel
from coactive_torch.world.stops import POUR_ROLL
from coactive_torch.world.trajectory import Trajectory

STEPS = 8


def _lerp(a: torch.Tensor, b: torch.Tensor, n: int) -> torch.Tensor:
    t = torch.linspace(0, 1, n + 1, dtype=a.dtype)[:, None]
    return a[None] + t * (b - a)[None]


def handmade_trajectory(
    ctx: SceneContext,
    robot: RobotModel,
    actions: list[Action],
    stand: dict[str, tuple[float, float]] | None = None,
) -> Trajectory:
    """A trajectory performing ``actions`` (tests only; straight lines, no collision checking).

    Args:
        stand: Optional base position to use for NAVIGATE(object id).
    """
    scene = ctx.scene
    dtype = robot.dtype
    q = robot.stow(scene.robot_start).to(dtype)
    holding = False
    segments = []
    for a in actions:
        if a.name == "NAVIGATE":
            obj = scene.object(a.args[0])
            if stand and a.args[0] in stand:
                xy = np.array(stand[a.args[0]])
            else:
                xy = np.array(approach_poses(scene, obj, ctx.grid)[0].xy)
            yaw = math.atan2(obj.xy[1] - xy[1], obj.xy[0] - xy[0])
            base = torch.tensor([xy[0], xy[1], yaw], dtype=dtype)
            end = (
                robot.carry(base, GRIPPER_CLOSED) if holding else robot.stow(base, GRIPPER_OPEN)
            ).to(dtype)
            segments.append(_lerp(q, end, STEPS))
            q = end
            continue
        p = torch.tensor(interaction_point(scene, a), dtype=dtype)
        base = q[0:3].clone()
        base[2] = math.atan2(float(p[1] - base[1]), float(p[0] - base[0]))
        arm = robot.solve_arm_ik(base[None], p[None]).arm[0]
        grip = GRIPPER_CLOSED if holding else GRIPPER_OPEN
        reach = robot.compose(base, arm, grip).to(dtype)
        seg = [_lerp(q, reach, STEPS)]
        if a.name == "PICK":
            holding = True
            end = robot.compose(base, arm, GRIPPER_CLOSED).to(dtype)
        elif a.name == "PLACE":
            holding = False
            end = robot.compose(base, arm, GRIPPER_OPEN).to(dtype)
        elif a.name == "POUR":
            rolled = arm.clone()
            rolled[4] = POUR_ROLL + 0.6
            end = robot.compose(base, rolled, GRIPPER_CLOSED).to(dtype)
        else:
            end = None
        body = seg[0]
        if end is not None:
            body = torch.cat([body, end[None]], dim=0)
        segments.append(body)
        q = body[-1]
    if not segments:
        return Trajectory(q[None], (0,))
    return Trajectory.from_segments(segments)
