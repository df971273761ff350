"""Gripper positions of whole-robot configurations for the features.

They come from pytorch-kinematics FK, memoised per arm pose.
"""

from __future__ import annotations

import torch

from coactive_torch.memo import OwnedMemo, pure_lru
from coactive_torch.world.robot import ARM, RobotModel, default_robot


@pure_lru(4, key="a dtype: one shared robot model per dtype")
def robot_for(dtype: torch.dtype) -> RobotModel:
    """A shared :class:`RobotModel` computing in ``dtype`` (the default robot for float32)."""
    return default_robot() if dtype == torch.float32 else RobotModel(dtype=dtype)


def gripper_positions(q: torch.Tensor, *, arm_gradient: bool | None = None) -> torch.Tensor:
    """World gripper positions (..., 3) of configurations ``q: (..., 9)`` (pytorch-kinematics FK).

    Without a gradient through the arm (ranking candidates, or ``arm_gradient=False``:
    a gradient in the base pose only), the arm chain's FK runs once per *distinct* arm
    configuration (along a base motion the arm holds still, so a candidate has a dozen
    distinct arm poses among its T waypoints) and the base transform is applied in torch;
    with it (default when ``q`` requires grad), the whole chain runs on every configuration.
    """
    robot = robot_for(q.dtype)
    if arm_gradient is None:
        arm_gradient = q.requires_grad and torch.is_grad_enabled()
    if arm_gradient:
        return robot.fk(q).gripper
    lead = q.shape[:-1]
    flat = q.reshape(-1, q.shape[-1])
    arm = flat[:, ARM]
    (
        _,
        inverse,
    ) = torch.unique(arm.detach(), dim=0, return_inverse=True)[:2]
    first = torch.zeros(int(inverse.max()) + 1, dtype=torch.long).scatter_(
        0, inverse.flip(0), torch.arange(len(inverse) - 1, -1, -1)
    )
    local = _arm_positions(robot, arm[first])[inverse]  # (N, 3) in the base frame
    c, s = torch.cos(flat[:, 2]), torch.sin(flat[:, 2])
    x = flat[:, 0] + c * local[:, 0] - s * local[:, 1]
    y = flat[:, 1] + s * local[:, 0] + c * local[:, 1]
    return torch.stack([x, y, local[:, 2]], dim=-1).reshape(*lead, 3)


_ARM_POSITIONS = OwnedMemo(
    100_000, name=f"{__name__}._ARM_POSITIONS", key="one arm configuration (content) and the robot"
)
"""Base-frame gripper positions by arm configuration.

A dragged stop or base waypoint keeps the arm's poses, and the stowed and carry poses recur in every
segment.
"""


def _arm_positions(robot: RobotModel, arm: torch.Tensor) -> torch.Tensor:
    """``(N, 3)`` base-frame gripper positions of arm angles ``arm: (N, 5)`` (no gradient).

    Rows come from the memo or from one FK batch of the rows not seen before; a row's FK
    does not depend on the batch it is computed in (pytorch-kinematics batches row by row).
    """
    rows: list[torch.Tensor | None] = []
    missing: list[int] = []
    keys = [(id(robot), r.tobytes()) for r in arm.detach().numpy()]
    for i, key in enumerate(keys):
        found, row = _ARM_POSITIONS.get(key, robot)
        rows.append(row)
        if not found:
            missing.append(i)
    if missing:
        fresh = robot.arm_fk(arm[missing])
        for j, i in enumerate(missing):
            rows[i] = fresh[j]
            _ARM_POSITIONS.put(keys[i], robot, fresh[j])
    return torch.stack(rows) if rows else robot.arm_fk(arm)
