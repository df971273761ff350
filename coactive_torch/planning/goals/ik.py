"""Batched multi-solution arm IK (pytorch-kinematics) for reach goals.

``RobotModel.solve_arm_ik`` returns the single best solution per target; a planner
wants *several* distinct arm configurations per target (elbow up/down, wrist flips) so
that one can be chosen that is collision-free and so that candidates differ. This runs
the same position-only ``PseudoInverseIK`` over many targets at once and keeps every
converged retry.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytorch_kinematics as pk
import torch

from coactive_torch.world.robot import RobotModel, world_to_base

IK_TOLERANCE = 0.01
"""Gripper position error (m) counted as reaching the interaction point."""
DISTINCT = 0.25
"""Joint-space distance (rad) below which two IK solutions count as the same."""


@dataclass(frozen=True)
class IKBatch:
    """All retries of a batch of IK problems.

    Attributes:
        arm: (B, R, 5) joint angles.
        error: (B, R) gripper position error (m), measured by forward kinematics.
    """

    arm: np.ndarray
    error: np.ndarray


def solve_ik_batch(
    robot: RobotModel,
    base: np.ndarray,
    target: np.ndarray,
    *,
    retries: int = 12,
    seed: int = 0,
    max_iterations: int = 60,
) -> IKBatch:
    """Position-only IK for every (base, target) pair, keeping every retry.

    Args:
        robot: Kinematics.
        base: (B, 3) base poses.
        target: (B, 3) gripper targets in the world.
        retries: Initial configurations per problem: stow, carry, then seeded random.
        seed: Seed of the random initial configurations (reproducible answers).
        max_iterations: Damped least-squares iterations.
    """
    dtype = robot.dtype
    if len(base) == 0:
        return IKBatch(np.zeros((0, retries, 5)), np.zeros((0, retries)))
    b = torch.as_tensor(np.asarray(base, dtype=float), dtype=dtype).reshape(-1, 3)
    t = torch.as_tensor(np.asarray(target, dtype=float), dtype=dtype).reshape(-1, 3)
    local = world_to_base(b, t)
    solver = pk.PseudoInverseIK(
        robot.arm_chain,
        retry_configs=robot.ik_starts(retries, seed),
        joint_limits=robot.arm_limits,
        max_iterations=max_iterations,
        pos_tolerance=IK_TOLERANCE / 2,
        rot_tolerance=1e3,
        orientation_weight=0.0,
        early_stopping_any_converged=False,
    )
    sol = solver.solve(pk.Transform3d(pos=local, dtype=dtype))
    arm = sol.solutions.detach()  # (B, R, 5)
    err = (robot.arm_fk(arm) - local[:, None, :]).norm(dim=-1)
    return IKBatch(arm.double().numpy(), err.detach().double().numpy())


def distinct_solutions(
    arm: np.ndarray, error: np.ndarray, *, keep: int = 4
) -> list[tuple[np.ndarray, float]]:
    """Up to ``keep`` mutually distinct retries, most accurate first.

    Converged retries (error within :data:`IK_TOLERANCE`) come first; if none converged,
    the single most accurate one is returned (the nearest reachable gripper point).
    """
    order = np.argsort(error, kind="stable")
    out: list[tuple[np.ndarray, float]] = []
    for r in order:
        if error[r] > IK_TOLERANCE and out:
            break
        if all(np.linalg.norm(arm[r] - a) > DISTINCT for a, _ in out):
            out.append((arm[r].copy(), float(error[r])))
        if len(out) >= keep or error[r] > IK_TOLERANCE:
            break
    return out
