"""The robot: URDF kinematics through pytorch-kinematics against pybullet and finite differences."""

from __future__ import annotations

import numpy as np
import pybullet as pb
import pytest
import torch

from coactive_torch.world.robot import (
    CARRY_ARM,
    FOOTPRINT_RADIUS,
    N_DOF,
    Q_NAMES,
    STOW_ARM,
    URDF_PATH,
    RobotModel,
)


def random_configs(n: int, seed: int = 0) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    q = torch.empty(n, N_DOF, dtype=torch.float64)
    q[:, 0:2] = torch.rand(n, 2, generator=g, dtype=torch.float64) * 8 - 4
    q[:, 2] = torch.rand(n, generator=g, dtype=torch.float64) * 2 * np.pi - np.pi
    q[:, 3:8] = torch.rand(n, 5, generator=g, dtype=torch.float64) * 3 - 1.5
    q[:, 8] = torch.rand(n, generator=g, dtype=torch.float64) * 0.08
    return q


@pytest.fixture(scope="module")
def bullet_robot():
    cid = pb.connect(pb.DIRECT)
    body = pb.loadURDF(str(URDF_PATH), useFixedBase=True, physicsClientId=cid)
    joints = {}
    links = {}
    for j in range(pb.getNumJoints(body, physicsClientId=cid)):
        info = pb.getJointInfo(body, j, physicsClientId=cid)
        joints[info[1].decode()] = j
        links[info[12].decode()] = j
    yield cid, body, joints, links
    pb.disconnect(cid)


def test_urdf_has_planar_base_and_arm(robot):
    names = robot.chain.get_joint_parameter_names()
    assert names[:3] == ["base_x", "base_y", "base_yaw"]
    assert len(names) - 3 >= 3, "an arm of at least 3 revolute joints"
    assert Q_NAMES[-1] == "gripper"


def test_fk_matches_pybullet_link_states(robot, bullet_robot):
    cid, body, joints, links = bullet_robot
    q = random_configs(25, seed=1)
    fk = robot.fk(q)
    for i in range(q.shape[0]):
        for name, value in zip(Q_NAMES[:8], q[i, :8].tolist(), strict=True):
            pb.resetJointState(body, joints[name], value, physicsClientId=cid)
        grip = pb.getLinkState(
            body, links["gripper_frame"], computeForwardKinematics=True, physicsClientId=cid
        )
        base = pb.getLinkState(
            body, links["base_link"], computeForwardKinematics=True, physicsClientId=cid
        )
        np.testing.assert_allclose(fk.gripper[i].numpy(), grip[4], atol=1e-6)
        np.testing.assert_allclose(fk.base_xy[i].numpy(), base[4][:2], atol=1e-6)
        # Orientation too: pybullet's quaternion → matrix against ours.
        rot = np.array(pb.getMatrixFromQuaternion(grip[5])).reshape(3, 3)
        np.testing.assert_allclose(fk.gripper_rot[i].numpy(), rot, atol=1e-6)


def test_fk_gradient_matches_finite_differences(robot):
    q = random_configs(3, seed=2).requires_grad_(True)
    w = torch.tensor([0.3, -0.7, 1.1], dtype=torch.float64)
    f = lambda qq: (robot.fk(qq).gripper * w).sum()  # noqa: E731
    (grad,) = torch.autograd.grad(f(q), q)
    eps = 1e-6
    num = torch.zeros_like(q)
    with torch.no_grad():
        for i in range(q.shape[0]):
            for j in range(8):
                d = torch.zeros_like(q)
                d[i, j] = eps
                num[i, j] = (f(q + d) - f(q - d)) / (2 * eps)
    torch.testing.assert_close(grad, num, atol=1e-6, rtol=1e-5)


def test_jacobian_matches_autograd(robot):
    q = random_configs(4, seed=3)
    jac = robot.gripper_jacobian(q)
    for i in range(4):
        auto = torch.autograd.functional.jacobian(
            lambda x: robot.fk(x.unsqueeze(0)).gripper[0], q[i]
        )
        torch.testing.assert_close(jac[i], auto[:, :8], atol=1e-8, rtol=1e-6)


def test_batched_fk_equals_looped(robot):
    q = random_configs(16, seed=4)
    batched = robot.fk(q).gripper
    looped = torch.stack([robot.fk(q[i]).gripper for i in range(16)])
    torch.testing.assert_close(batched, looped)
    # Leading dimensions are preserved.
    assert robot.fk(q.reshape(4, 4, N_DOF)).gripper.shape == (4, 4, 3)


def test_ik_reaches_targets(robot):
    base = torch.tensor([[0.0, 0.0, 0.0], [2.0, 1.0, 1.2], [-1.0, 3.0, -2.0]], dtype=torch.float64)
    local = torch.tensor([[0.6, 0.1, 0.8], [0.5, -0.2, 0.5], [0.7, 0.0, 1.1]], dtype=torch.float64)
    c, s = torch.cos(base[:, 2]), torch.sin(base[:, 2])
    world = torch.stack(
        [
            base[:, 0] + c * local[:, 0] - s * local[:, 1],
            base[:, 1] + s * local[:, 0] + c * local[:, 1],
            local[:, 2],
        ],
        -1,
    )
    sol = robot.solve_arm_ik(base, world)
    assert sol.reached.all()
    q = robot.compose(base, sol.arm, 0.0)
    torch.testing.assert_close(robot.fk(q).gripper, world, atol=0.01, rtol=0)
    lo, hi = robot.arm_limits[:, 0], robot.arm_limits[:, 1]
    assert ((sol.arm >= lo - 1e-9) & (sol.arm <= hi + 1e-9)).all()


def test_ik_reports_unreachable_target(robot):
    base = torch.zeros(1, 3, dtype=torch.float64)
    sol = robot.solve_arm_ik(base, torch.tensor([[3.0, 0.0, 0.9]], dtype=torch.float64))
    assert not sol.reached.item()
    assert sol.error.item() > 1.5


def test_stow_and_carry_postures_fit_their_footprint():
    robot = RobotModel(dtype=torch.float64)
    for arm in (STOW_ARM,):
        pts = robot.link_positions(
            robot.compose(
                torch.zeros(3, dtype=torch.float64), torch.tensor(arm, dtype=torch.float64), 0.08
            )
        )
        radial = max(float(v[:2].norm()) for v in pts.values())
        assert radial < FOOTPRINT_RADIUS
    carry = robot.compose(
        torch.zeros(3, dtype=torch.float64), torch.tensor(CARRY_ARM, dtype=torch.float64), 0.0
    )
    g = robot.fk(carry).gripper
    assert 0.35 < float(g[0]) < 0.5 and abs(float(g[2]) - 0.9) < 0.02
