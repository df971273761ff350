"""The scene held in pybullet (DIRECT): a body per item, robot collision queries, rays.

Every wall, piece of furniture, small item and person becomes a pybullet body (boxes
for objects and walls, cylinders for people); the robot is loaded from its URDF.
Collision queries are pybullet's own closest-point queries; the occupancy grid used
by the planner is built from pybullet ray casts (see :mod:`.occupancy`).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
import pybullet as pb
import torch

from coactive_torch.world.robot import CHAIN_DOF, GRIPPER, N_DOF, Q_NAMES, URDF_PATH
from coactive_torch.world.scene import Scene

_KIND_COLOURS = {
    "wall": (0.80, 0.78, 0.74, 1.0),
    "furniture": (0.62, 0.48, 0.34, 1.0),
    "appliance": (0.55, 0.60, 0.66, 1.0),
    "item": (0.90, 0.30, 0.25, 1.0),
    "person": (0.95, 0.80, 0.60, 1.0),
}


@dataclass(frozen=True)
class Contact:
    """A robot link within ``distance`` of a scene body (negative = penetration).

    Attributes:
        body: Name of the scene body (object id, person id or ``wall_N``).
        robot_link: Name of the robot link.
        distance: Signed distance (m).
    """

    body: str
    robot_link: str
    distance: float


class PhysicsWorld:
    """A pybullet DIRECT client holding one scene and the robot.

    Args:
        scene: The scene to build.

    Use as a context manager or call :meth:`close`; each instance owns its own
    physics client, so several scenes can be open at once.

    The robot's pose in pybullet is shared by every query on this world. Every move goes
    through :meth:`move_joints`, which bumps :attr:`pose_version`: a checker that keeps the
    robot where it last put it (see ``planning.validity.arm.make_arm_validity``) compares the
    version it saw after its own move with the current one, so it notices any move made
    by anyone else since (a collision query, a ray cast, another checker).
    """

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.client = pb.connect(pb.DIRECT)
        self.body_names: dict[int, str] = {}
        self.body_ids: dict[str, int] = {}
        self._build_scene()
        self.robot = pb.loadURDF(
            str(URDF_PATH),
            useFixedBase=True,
            flags=pb.URDF_USE_INERTIA_FROM_FILE,
            physicsClientId=self.client,
        )
        self._joint_index: dict[str, int] = {}
        self.link_names: dict[int, str] = {-1: "world"}
        for j in range(pb.getNumJoints(self.robot, physicsClientId=self.client)):
            info = pb.getJointInfo(self.robot, j, physicsClientId=self.client)
            self._joint_index[info[1].decode()] = j
            self.link_names[j] = info[12].decode()
        self.link_index = {v: k for k, v in self.link_names.items()}
        self._q_joints = [self._joint_index[n] for n in Q_NAMES[:CHAIN_DOF]]
        self._fingers = [self._joint_index["finger_left"], self._joint_index["finger_right"]]
        self._reset_joints = self._q_joints + self._fingers
        self.pose_version = 0
        """Bumped by every move of the robot (:meth:`move_joints`)."""
        self.set_configuration(np.zeros(N_DOF))

    # ----------------------------------------------------------------- building
    def _add_box(self, name: str, center, half, yaw: float, rgba) -> int:
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=self.client)
        vis = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=self.client
        )
        return self._register(name, col, vis, center, yaw)

    def _register(self, name: str, col: int, vis: int, center, yaw: float) -> int:
        body = pb.createMultiBody(
            baseMass=0,
            baseCollisionShapeIndex=col,
            baseVisualShapeIndex=vis,
            basePosition=list(center),
            baseOrientation=pb.getQuaternionFromEuler([0, 0, yaw]),
            physicsClientId=self.client,
        )
        self.body_names[body] = name
        self.body_ids[name] = body
        return body

    def _build_scene(self) -> None:
        for i, w in enumerate(self.scene.all_walls()):
            half = [w.length / 2, w.thickness / 2, w.height / 2]
            self._add_box(
                f"wall_{i}", [*w.center, w.height / 2], half, w.yaw, _KIND_COLOURS["wall"]
            )
        for o in self.scene.objects:
            if not o.category.collides:
                continue
            half = [e / 2 for e in o.extents]
            self._add_box(o.id, o.center, half, o.yaw, _KIND_COLOURS[o.category.kind])
        for p in self.scene.people:
            col = pb.createCollisionShape(
                pb.GEOM_CYLINDER, radius=p.radius, height=p.height, physicsClientId=self.client
            )
            vis = pb.createVisualShape(
                pb.GEOM_CYLINDER,
                radius=p.radius,
                length=p.height,
                rgbaColor=_KIND_COLOURS["person"],
                physicsClientId=self.client,
            )
            self._register(p.id, col, vis, [*p.xy, p.elevation + p.height / 2], p.yaw)

    # ------------------------------------------------------------------ robot
    def move_joints(self, joints: Sequence[int], values: Sequence[Sequence[float]]) -> int:
        """Set pybullet joint positions (``values``: one ``[angle]`` per joint index).

        Returns the new :attr:`pose_version`.

        The one place the robot moves: nothing else in the package resets a joint.
        """
        pb.resetJointStatesMultiDof(self.robot, joints, values, physicsClientId=self.client)
        self.pose_version += 1
        return self.pose_version

    def set_configuration(self, q: Sequence[float] | np.ndarray | torch.Tensor) -> None:
        """Put the robot at whole configuration ``q`` (9,) (see ``robot.Q_NAMES``)."""
        q = np.asarray(q.detach().cpu() if isinstance(q, torch.Tensor) else q, dtype=float)
        finger = float(np.clip(q[GRIPPER], 0.0, 0.09)) / 2
        # One call for all joints (positions set, velocities zeroed, forward kinematics run
        # once): the same link poses and boxes as a resetJointState per joint, ~3x faster.
        values = [[v] for v in q[:CHAIN_DOF].tolist()]
        values += [[finger]] * len(self._fingers)
        self.move_joints(self._reset_joints, values)

    def contacts(
        self,
        q,
        *,
        margin: float = 0.0,
        ignore: Iterable[str] = (),
        links: Iterable[str] | None = None,
    ) -> list[Contact]:
        """Scene bodies within ``margin`` of the robot at configuration ``q``.

        Args:
            q: (9,) whole configuration.
            margin: Report bodies closer than this (m); 0 reports touching/penetrating ones.
            ignore: Body names exempt from the check (e.g. the object being grasped).
            links: Restrict the check to these robot links (default: all).
        """
        self.set_configuration(q)
        ignore = set(ignore)
        link_ids = None if links is None else {self.link_index[name] for name in links}
        out: list[Contact] = []
        for body, name in self.body_names.items():
            if name in ignore:
                continue
            for pt in pb.getClosestPoints(self.robot, body, margin, physicsClientId=self.client):
                if link_ids is not None and pt[3] not in link_ids:
                    continue
                out.append(Contact(name, self.link_names.get(pt[3], str(pt[3])), float(pt[8])))
        return out

    def in_collision(self, q, *, margin: float = 0.0, ignore: Iterable[str] = ()) -> bool:
        """Whether the robot at ``q`` touches or penetrates a scene body (within ``margin``)."""
        self.set_configuration(q)
        ignore = set(ignore)
        for body, name in self.body_names.items():
            if name in ignore:
                continue
            if pb.getClosestPoints(self.robot, body, margin, physicsClientId=self.client):
                return True
        return False

    def base_clearance(self, q, *, max_distance: float = 3.0, ignore: Iterable[str] = ()) -> float:
        """Distance (m) from the base drum to the nearest scene body (negative if inside)."""
        self.set_configuration(q)
        base = self.link_index["base_link"]
        ignore = set(ignore)
        best = max_distance
        for body, name in self.body_names.items():
            if name in ignore:
                continue
            pts = pb.getClosestPoints(
                self.robot, body, max_distance, linkIndexA=base, physicsClientId=self.client
            )
            for pt in pts:
                best = min(best, float(pt[8]))
        return best

    # ------------------------------------------------------------------- rays
    def ray_down(
        self, xy: np.ndarray, *, z_top: float = 2.6, z_bottom: float = 0.005
    ) -> tuple[np.ndarray, np.ndarray]:
        """Cast vertical rays at (N, 2) points from ``z_top`` down to ``z_bottom``.

        The robot is moved out of the way first so it never shadows the scene.

        Returns:
            (hit height (N,) with 0 where nothing was hit, hit body name index (N,) with -1).
        """
        self.set_configuration(np.array([1e3, 1e3, 0, 0, 0, 0, 0, 0, 0]))
        xy = np.asarray(xy, dtype=float)
        n = len(xy)
        heights = np.zeros(n)
        bodies = np.full(n, -1, dtype=int)
        batch = pb.MAX_RAY_INTERSECTION_BATCH_SIZE - 1
        for s in range(0, n, batch):
            chunk = xy[s : s + batch]
            # Arrays, not lists: pybullet reads them directly, while .tolist() allocates
            # three floats a ray and, with a large heap, sets off full garbage collections.
            frm = np.column_stack([chunk, np.full(len(chunk), z_top)])
            to = np.column_stack([chunk, np.full(len(chunk), z_bottom)])
            hits = pb.rayTestBatch(frm, to, physicsClientId=self.client)
            for k, h in enumerate(hits):
                if h[0] >= 0:
                    heights[s + k] = h[3][2]
                    bodies[s + k] = h[0]
        return heights, bodies

    # -------------------------------------------------------------- lifecycle
    def close(self) -> None:
        """Disconnect the physics client."""
        if self.client is not None and pb.isConnected(self.client):
            pb.disconnect(self.client)
        self.client = None

    def __enter__(self) -> PhysicsWorld:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self) -> None:
        try:  # noqa: SIM105 - plain try: contextlib may be gone at interpreter shutdown
            self.close()
        except Exception:  # interpreter shutdown
            pass
