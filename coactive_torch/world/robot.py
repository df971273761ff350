"""The mobile manipulator: its URDF, configuration layout and kinematics (pytorch-kinematics).

A whole-robot configuration is a vector ``q: (..., 9)`` laid out as :data:`Q_NAMES`:
the planar base (x, y, yaw), five arm joints, and the gripper opening in metres
(0 = closed, :data:`GRIPPER_OPEN` = open). Forward kinematics, Jacobians and inverse
kinematics come from a ``pytorch_kinematics`` chain built from the URDF's contents;
everything is batched over leading dimensions and differentiable.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import pytorch_kinematics as pk
import torch

from coactive_torch.memo import pure_lru

URDF_PATH = Path(__file__).resolve().parent / "assets" / "mobile_manipulator.urdf"

Q_NAMES: tuple[str, ...] = (
    "base_x",
    "base_y",
    "base_yaw",
    "shoulder_yaw",
    "shoulder_pitch",
    "elbow",
    "wrist_pitch",
    "wrist_roll",
    "gripper",
)
N_DOF = len(Q_NAMES)
BASE = slice(0, 3)
ARM = slice(3, 8)
GRIPPER = 8
CHAIN_DOF = 8  # base + arm: the joints of the chain to ``gripper_frame``

GRIPPER_OPEN = 0.08
GRIPPER_CLOSED = 0.0
BASE_RADIUS = 0.25
"""Radius of the base drum (m)."""
FOOTPRINT_RADIUS = 0.30
"""Radius of the disc the robot occupies with its arm stowed or carrying (m)."""

STOW_ARM = (0.0, 1.35, -2.6, 2.6, 0.0)
"""Arm folded over the base: every arm link within :data:`FOOTPRINT_RADIUS`."""
CARRY_ARM = (0.0, 1.23, -2.43, 1.20, 0.0)
"""Arm holding the gripper level, 0.42 m ahead of the base at 0.90 m height."""


@dataclass(frozen=True)
class RobotFK:
    """Forward kinematics of a batch of configurations.

    Attributes:
        base_xy: (..., 2) base position.
        base_yaw: (...,) base heading.
        gripper: (..., 3) gripper-frame position in the world.
        gripper_rot: (..., 3, 3) gripper-frame orientation in the world.
    """

    base_xy: torch.Tensor
    base_yaw: torch.Tensor
    gripper: torch.Tensor
    gripper_rot: torch.Tensor


@dataclass(frozen=True)
class ArmIK:
    """Result of arm inverse kinematics for a batch of targets.

    Attributes:
        arm: (B, 5) arm joint angles (the best of the retries).
        error: (B,) remaining gripper position error (m).
        reached: (B,) whether ``error`` is within the tolerance.
    """

    arm: torch.Tensor
    error: torch.Tensor
    reached: torch.Tensor


@pure_lru(1, key="nothing: the package's URDF file")
def urdf_bytes() -> bytes:
    """The robot's URDF contents (pytorch-kinematics builds from contents, not paths)."""
    return URDF_PATH.read_bytes()


def world_to_base(base: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """World points ``target`` (B, 3) in the frames of base poses ``base`` (B, 3) (x, y, yaw)."""
    c, s = torch.cos(base[:, 2]), torch.sin(base[:, 2])
    d = target[:, :2] - base[:, :2]
    return torch.stack(
        [c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1], target[:, 2]], dim=-1
    )


class RobotModel:
    """Kinematics of the mobile manipulator.

    Args:
        dtype: Floating point type of every tensor this model returns.
    """

    def __init__(self, dtype: torch.dtype = torch.float32) -> None:
        self.dtype = dtype
        self.chain = pk.build_serial_chain_from_urdf(urdf_bytes(), "gripper_frame").to(dtype=dtype)
        self.arm_chain = pk.build_serial_chain_from_urdf(
            urdf_bytes(), "gripper_frame", "base_link"
        ).to(dtype=dtype)
        names = tuple(self.chain.get_joint_parameter_names())
        if names != Q_NAMES[:CHAIN_DOF]:
            raise RuntimeError(
                f"URDF joint order {names} differs from Q_NAMES {Q_NAMES[:CHAIN_DOF]}"
            )
        lo, hi = self.arm_chain.get_joint_limits()
        self.arm_limits = torch.tensor([lo, hi], dtype=dtype).T  # (5, 2)

    # ------------------------------------------------------------------ layout
    def stow(
        self, base: torch.Tensor | tuple[float, float, float], gripper: float = GRIPPER_OPEN
    ) -> torch.Tensor:
        """A whole configuration (9,) with the arm stowed at ``base`` = (x, y, yaw)."""
        return self.compose(base, torch.tensor(STOW_ARM, dtype=self.dtype), gripper)

    def carry(
        self, base: torch.Tensor | tuple[float, float, float], gripper: float = GRIPPER_CLOSED
    ) -> torch.Tensor:
        """A whole configuration (9,) holding the carry posture at ``base``."""
        return self.compose(base, torch.tensor(CARRY_ARM, dtype=self.dtype), gripper)

    def compose(self, base, arm, gripper: float | torch.Tensor) -> torch.Tensor:
        """Join base (..., 3), arm (..., 5) and gripper (...,) into q (..., 9)."""
        base = torch.as_tensor(base, dtype=self.dtype)
        arm = torch.as_tensor(arm, dtype=self.dtype)
        g = torch.as_tensor(gripper, dtype=self.dtype)
        # numpy's shape broadcasting: torch.broadcast_shapes imports sympy on first use (~0.5 s).
        lead = tuple(
            np.broadcast_shapes(tuple(base.shape[:-1]), tuple(arm.shape[:-1]), tuple(g.shape))
        )
        return torch.cat(
            [base.expand(*lead, 3), arm.expand(*lead, 5), g.expand(lead).unsqueeze(-1)], dim=-1
        )

    # -------------------------------------------------------------- kinematics
    def fk(self, q: torch.Tensor) -> RobotFK:
        """Forward kinematics.

        Args:
            q: (..., 9) or (..., 8) configurations.

        Returns:
            :class:`RobotFK` with the base pose and gripper frame, shaped like ``q``'s lead.
        """
        q = torch.as_tensor(q, dtype=self.dtype)
        lead = q.shape[:-1]
        flat = q.reshape(-1, q.shape[-1])[:, :CHAIN_DOF]
        m = self.chain.forward_kinematics(flat).get_matrix()  # (N, 4, 4)
        return RobotFK(
            base_xy=q[..., 0:2],
            base_yaw=q[..., 2],
            gripper=m[:, :3, 3].reshape(*lead, 3),
            gripper_rot=m[:, :3, :3].reshape(*lead, 3, 3),
        )

    def link_positions(self, q: torch.Tensor) -> dict[str, torch.Tensor]:
        """World positions (..., 3) of every link frame of the chain, keyed by link name."""
        q = torch.as_tensor(q, dtype=self.dtype)
        lead = q.shape[:-1]
        flat = q.reshape(-1, q.shape[-1])[:, :CHAIN_DOF]
        frames = self.chain.forward_kinematics(flat, end_only=False)
        return {k: v.get_matrix()[:, :3, 3].reshape(*lead, 3) for k, v in frames.items()}

    def gripper_jacobian(self, q: torch.Tensor) -> torch.Tensor:
        """Jacobian of the gripper frame's position w.r.t. the chain joints.

        Args:
            q: (B, 9) configurations.

        Returns:
            (B, 3, 8): d(gripper position)/d(base x, y, yaw, arm joints).
        """
        q = torch.as_tensor(q, dtype=self.dtype)
        return self.chain.jacobian(q[:, :CHAIN_DOF])[:, :3, :]

    @cached_property
    def carry_offset(self) -> torch.Tensor:
        """(3,) gripper position in the base frame in the carry posture."""
        return self._arm_offset(torch.tensor(CARRY_ARM, dtype=self.dtype))

    def _arm_offset(self, arm: torch.Tensor) -> torch.Tensor:
        return self.arm_chain.forward_kinematics(arm.unsqueeze(0)).get_matrix()[0, :3, 3]

    def arm_fk(self, arm: torch.Tensor) -> torch.Tensor:
        """Gripper position (..., 3) in the base frame for arm angles (..., 5)."""
        arm = torch.as_tensor(arm, dtype=self.dtype)
        lead = arm.shape[:-1]
        m = self.arm_chain.forward_kinematics(arm.reshape(-1, 5)).get_matrix()
        return m[:, :3, 3].reshape(*lead, 3)

    def ik_starts(self, retries: int, seed: int) -> torch.Tensor:
        """(max(retries, 2), 5) IK initial configurations.

        Stowed, carry, then seeded random ones.
        """
        gen = torch.Generator().manual_seed(seed)
        lo, hi = self.arm_limits[:, 0], self.arm_limits[:, 1]
        starts = torch.tensor([STOW_ARM, CARRY_ARM], dtype=self.dtype)
        rand = lo + (hi - lo) * torch.rand(max(retries - 2, 0), 5, generator=gen, dtype=self.dtype)
        return torch.cat([starts, rand])

    def solve_arm_ik(
        self,
        base: torch.Tensor,
        target: torch.Tensor,
        *,
        tolerance: float = 0.01,
        retries: int = 12,
        seed: int = 0,
    ) -> ArmIK:
        """Arm angles that put the gripper at ``target`` with the base held at ``base``.

        Position-only damped least squares (pytorch-kinematics ``PseudoInverseIK``),
        restarted from the stowed and carry postures plus seeded random configurations
        so that the answer is reproducible.

        Args:
            base: (B, 3) base poses (x, y, yaw).
            target: (B, 3) gripper targets in the world frame.
            tolerance: Position error (m) counted as reached.
            retries: Number of initial configurations per target.
            seed: Seed of the random initial configurations.
        """
        base = torch.as_tensor(base, dtype=self.dtype).reshape(-1, 3)
        target = torch.as_tensor(target, dtype=self.dtype).reshape(-1, 3)
        local = world_to_base(base, target)
        solver = pk.PseudoInverseIK(
            self.arm_chain,
            retry_configs=self.ik_starts(retries, seed),
            joint_limits=self.arm_limits,
            max_iterations=60,
            pos_tolerance=tolerance / 2,
            rot_tolerance=1e3,
            orientation_weight=0.0,
            early_stopping_any_converged=True,
        )
        sol = solver.solve(pk.Transform3d(pos=local, dtype=self.dtype))
        best = sol.err_pos.argmin(dim=1)
        idx = torch.arange(local.shape[0])
        arm = sol.solutions[idx, best]
        # Measure the error ourselves (independent of the solver's bookkeeping).
        err = (self.arm_fk(arm) - local).norm(dim=-1)
        return ArmIK(arm=arm.detach(), error=err.detach(), reached=(err <= tolerance).detach())


@pure_lru(1, key="nothing: one shared float32 robot model")
def default_robot() -> RobotModel:
    """A shared float32 :class:`RobotModel` (building the chain costs ~50 ms)."""
    return RobotModel()
