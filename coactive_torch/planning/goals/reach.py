"""The reach table of the manipulation goals.

For each goal, where the base can stand and which arm poses reach it.

For a manipulation action the gripper target is its ``interaction_point``; the base
stands at one of ``approach_poses`` around the target's footprint facing that point.
The (approach pose × interaction point) IK problems of a goal are solved in one
batched pytorch-kinematics call (:meth:`ReachTable.precompute`) and each distinct
solution's pybullet contacts are recorded once, so at query time "is this arm pose
collision-free given these exemptions?" is a set inclusion.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from coactive_torch.memo import BoundedCache, quantized
from coactive_torch.planning.angles import wrap_angles
from coactive_torch.planning.goals.ik import IK_TOLERANCE, distinct_solutions, solve_ik_batch
from coactive_torch.planning.validity.exemptions import exemptions
from coactive_torch.planning.validity.geometry import SceneGeometry
from coactive_torch.world.action_sites import approach_poses, footprint_owner, interaction_point
from coactive_torch.world.domain import Action, SymbolicState
from coactive_torch.world.robot import FOOTPRINT_RADIUS, GRIPPER_OPEN, RobotModel

BASE_MATCH = (0.02, 0.03)
"""(m, rad) within which a base pose counts as a table pose."""
DEEP_RETRIES = 32
"""IK initial configurations per problem of the extended table (the table's own: 16)."""
DEEP_KEEP = 24
"""Distinct solutions kept per problem of the extended table (the table's own: 8)."""
CLOSE_IN = (0.04, 0.08)
"""How much closer (m) than an approach pose the extended table also stands.

It does so where that pose is out of reach.
"""
CLOSE_IN_SLACK = 0.03
"""A pose out of reach by more than ``CLOSE_IN[-1]`` plus this (m) gets no closer stands."""
QUERY_CACHE_SIZE = 20000
"""Query-time solves kept (least recently used dropped first)."""
CLOSE_IN_CLEARANCE = 0.02
"""Grid clearance (m) beyond the footprint a closer stand must keep.

This is ``approach_poses``' own margin.
"""


@dataclass(frozen=True)
class ReachSolution:
    """One IK solution.

    Attributes:
        arm: (5,) joint angles.
        error: Gripper position error (m).
        contacts: Scene bodies the robot touches in this configuration (pybullet).
    """

    arm: np.ndarray
    error: float
    contacts: frozenset[str]


@dataclass(frozen=True)
class ReachOption:
    """A base pose and the arm poses that reach the goal from it.

    Attributes:
        base: (3,) base pose (x, y, yaw).
        face: Side of the target's footprint (front/back/left/right; ``here`` = where the robot
            stood).
        solutions: Distinct IK solutions, most accurate first.
    """

    base: np.ndarray
    face: str
    solutions: tuple[ReachSolution, ...]

    @property
    def error(self) -> float:
        """Smallest gripper error (m) from this base (inf without any solution)."""
        return min((s.error for s in self.solutions), default=float("inf"))

    def arms(
        self, exempt: frozenset[str], *, prefer: np.ndarray, tolerance: float
    ) -> list[ReachSolution]:
        """Collision-free solutions within ``tolerance``, nearest to ``prefer`` (5,) first."""
        ok = [s for s in self.solutions if s.error <= tolerance and s.contacts <= exempt]
        return sorted(ok, key=lambda s: float(np.linalg.norm(s.arm - prefer)))


def goal_key(scene, action: Action) -> tuple:
    """Table key of a manipulation action: its footprint owner and (exact) interaction point."""
    ip = interaction_point(scene, action)
    owner = footprint_owner(scene, scene.object(action.target)).id
    return (owner, tuple(float(v) for v in ip))


class ReachTable:
    """Lazily filled, batched IK table of a scene (see module doc).

    Args:
        geometry: The scene's grid and pybullet tables (approach poses, contacts).
        robot: Kinematics for the IK.
        retries: IK initial configurations per problem.
        keep: Distinct solutions kept per (pose, point).
    """

    def __init__(
        self, geometry: SceneGeometry, robot: RobotModel, *, retries: int = 16, keep: int = 8
    ) -> None:
        self.geometry = geometry
        self.robot = robot
        self.retries = retries
        self.keep = keep
        self._options: dict[tuple, list[ReachOption]] = {}
        self._extended: dict[tuple, list[ReachOption]] = {}
        self.here = BoundedCache(QUERY_CACHE_SIZE)
        """Query-time solves at bases that are not table poses, by goal and rounded base.

        See :meth:`from_base`.
        """

    # ------------------------------------------------------------- building
    def _problems(self, action: Action) -> tuple[tuple, list, np.ndarray]:
        scene = self.geometry.scene
        ip = interaction_point(scene, action)
        poses = approach_poses(scene, scene.object(action.target), self.geometry.grid, focus=ip)
        return goal_key(scene, action), poses, ip

    def _solve(
        self,
        bases: np.ndarray,
        targets: np.ndarray,
        *,
        retries: int | None = None,
        iterations: int = 60,
        keep: int | None = None,
    ) -> list[tuple[ReachSolution, ...]]:
        batch = solve_ik_batch(
            self.robot,
            bases,
            targets,
            retries=retries or self.retries,
            seed=0,
            max_iterations=iterations,
        )
        keep = keep or self.keep
        ph = self.geometry.physics
        out = []
        for b in range(len(bases)):
            far = self.geometry.far_bodies(bases[b])
            sols = []
            for arm, err in distinct_solutions(batch.arm[b], batch.error[b], keep=keep):
                q = np.concatenate([bases[b], arm, [GRIPPER_OPEN]])
                touched = frozenset(c.body for c in ph.contacts(q, ignore=far))
                sols.append(ReachSolution(arm, err, touched))
            out.append(tuple(sols))
        return out

    def precompute(self, actions: list[Action], *, extend: bool = False) -> None:
        """Solve every not-yet-known goal of ``actions`` (one batched IK call per goal).

        With ``extend``, also :meth:`extend` the goals the table does not
        :meth:`serve <served>`; otherwise that happens on demand, per goal.
        """
        self._precompute(actions)
        if extend:
            self.extend([a for a in actions if not self.served(a)])

    def _precompute(self, actions: list[Action]) -> None:
        todo: dict[tuple, tuple[list, np.ndarray]] = {}
        for a in actions:
            key, poses, ip = self._problems(a)
            if key not in self._options and key not in todo:
                todo[key] = (poses, ip)
        # One IK batch per goal: a goal's solutions never depend on which other goals were
        # asked for with it (batched float arithmetic may round differently at other sizes).
        for key, (poses, ip) in todo.items():
            bases = np.asarray([p.pose for p in poses], dtype=float).reshape(-1, 3)
            sols = self._solve(
                bases, np.repeat(np.asarray(ip, dtype=float)[None], len(bases), axis=0)
            )
            self._options[key] = [
                ReachOption(b, p.face, s) for p, b, s in zip(poses, bases, sols, strict=True)
            ]

    # -------------------------------------------------------------- queries
    def options(self, action: Action) -> list[ReachOption]:
        """Approach poses of ``action``'s goal with their IK solutions (table order)."""
        key = goal_key(self.geometry.scene, action)
        if key not in self._options:
            self.precompute([action])
        return self._options[key]

    def extended(self, action: Action) -> list[ReachOption]:
        """The table's options solved harder, for goals the table cannot serve.

        See :meth:`extend`.
        """
        key = goal_key(self.geometry.scene, action)
        if key not in self._extended:
            self.extend([action])
        return self._extended[key]

    def extend(self, actions: list[Action]) -> None:
        """Solve the goals of ``actions`` harder, all in one batched IK call (once per goal).

        A 5-joint arm reaching a point has a 2-D family of solutions; 16 restarts kept to 8
        distinct ones can all touch something where a collision-free one exists (a spot
        behind the books on a shelf). Here every approach pose that reaches is solved again
        with :data:`DEEP_RETRIES` restarts keeping :data:`DEEP_KEEP` solutions; a pose out of
        reach (by at most ``CLOSE_IN[-1] + CLOSE_IN_SLACK``) is replaced by stands
        :data:`CLOSE_IN` closer to the point (facing it) where the footprint still keeps
        :data:`CLOSE_IN_CLEARANCE` of grid clearance (face ``"<face> close"``).
        Each goal is solved in its own IK batch (see :meth:`_precompute`).
        """
        for action in actions:
            key = goal_key(self.geometry.scene, action)
            if key not in self._extended:
                self._extended[key] = self._extend_one(action)

    def _extend_one(self, action: Action) -> list[ReachOption]:
        grid = self.geometry.grid
        ip = interaction_point(self.geometry.scene, action)
        bases, faces = [], []
        for opt in self.options(action):
            if opt.error <= IK_TOLERANCE:
                bases.append(np.asarray(opt.base, dtype=float))
                faces.append(opt.face)
                continue
            if opt.error > CLOSE_IN[-1] + CLOSE_IN_SLACK:
                continue  # out of reach by more than standing closer can make up
            for d in CLOSE_IN:
                xy = opt.base[:2] + d * np.array([np.cos(opt.base[2]), np.sin(opt.base[2])])
                if (
                    grid.clearance_at(float(xy[0]), float(xy[1]))
                    > FOOTPRINT_RADIUS + CLOSE_IN_CLEARANCE
                ):
                    yaw = float(np.arctan2(ip[1] - xy[1], ip[0] - xy[0]))
                    bases.append(np.array([xy[0], xy[1], yaw]))
                    faces.append(f"{opt.face} close")
        if not bases:
            return []
        b = np.asarray(bases)
        sols = self._solve(
            b,
            np.repeat(np.asarray(ip, dtype=float)[None], len(b), axis=0),
            retries=DEEP_RETRIES,
            iterations=60,
            keep=DEEP_KEEP,
        )
        return [
            ReachOption(base, face, sol) for base, face, sol in zip(b, faces, sols, strict=True)
        ]

    def served(self, action: Action) -> bool:
        """Whether some table solution reaches ``action``'s goal.

        It may touch only what the action itself may touch.

        "May touch": its exemptions from the scene's initial state
        (``validity.exemptions.exemptions``).
        """
        natural = exemptions(
            self.geometry.scene, SymbolicState.initial(self.geometry.scene), action
        )
        return any(
            s.error <= IK_TOLERANCE and s.contacts <= natural
            for o in self.options(action)
            for s in o.solutions
        )

    def extended_from_base(self, base: np.ndarray, action: Action) -> ReachOption | None:
        """The :meth:`extended` option standing at ``base`` (3,), if there is one."""
        for opt in self.extended(action):
            d = np.abs(opt.base - base)
            dyaw = abs(wrap_angles(d[2]))
            if d[0] <= BASE_MATCH[0] and d[1] <= BASE_MATCH[0] and dyaw <= BASE_MATCH[1]:
                return opt
        return None

    def from_base(self, base: np.ndarray, action: Action) -> ReachOption:
        """IK solutions reaching ``action``'s goal without moving the base from ``base`` (3,)."""
        for opt in self.options(action):
            d = np.abs(opt.base - base)
            dyaw = abs(wrap_angles(d[2]))
            if d[0] <= BASE_MATCH[0] and d[1] <= BASE_MATCH[0] and dyaw <= BASE_MATCH[1]:
                return opt
        base = quantized(base)  # solved at the key's pose, whoever asks first
        return self.here.get_or_compute(
            (goal_key(self.geometry.scene, action), tuple(base.tolist())),
            lambda: self._solve_here(base, action),
        )

    def _solve_here(self, base: np.ndarray, action: Action) -> ReachOption:
        ip = interaction_point(self.geometry.scene, action)
        # Beyond the arm's span IK cannot succeed: skip the solver call.
        if np.hypot(*(ip[:2] - base[:2])) > 1.0:
            return ReachOption(base, "here", ())
        # A query-time solve (the base is not a table pose): fewer, shorter retries.
        (sols,) = self._solve(base[None], np.asarray([ip], dtype=float), retries=6, iterations=40)
        return ReachOption(base, "here", sols)
