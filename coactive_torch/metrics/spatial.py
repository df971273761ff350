"""END: how far the robot ends from where the instruction wanted it."""

from __future__ import annotations

import math
from collections.abc import Mapping

import torch

from coactive_torch.data.instructions import GoldStep
from coactive_torch.world.robot import RobotModel
from coactive_torch.world.trajectory import Trajectory

END_TOLERANCE: Mapping[str, float] = {"base": 0.35, "gripper": 0.15}
"""Success radius (m) by goal kind: a base goal (NAVIGATE) or a gripper goal (everything else)."""


def _goal_kind(step: GoldStep) -> str:
    return "base" if step.action.name == "NAVIGATE" else "gripper"


def end_distance(trajectory: Trajectory, final_gold: GoldStep, robot: RobotModel) -> float:
    """Distance (m) from the trajectory's final robot position to the final gold goal.

    The base position is compared for a NAVIGATE goal, the gripper position otherwise.
    """
    q = trajectory.q[-1]
    goal = torch.tensor(final_gold.goal, dtype=q.dtype)
    if _goal_kind(final_gold) == "base":
        return float(torch.linalg.vector_norm(q[:2] - goal[:2]))
    grip = robot.fk(q.to(robot.dtype)).gripper.to(q.dtype)
    return float(torch.linalg.vector_norm(grip - goal))


def end_success(distance: float, final_gold: GoldStep) -> bool:
    """Whether ``distance`` is within :data:`END_TOLERANCE` for the gold goal's kind."""
    return math.isfinite(distance) and distance <= END_TOLERANCE[_goal_kind(final_gold)]
