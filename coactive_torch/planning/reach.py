"""The reach table: for each manipulation goal, where the base can stand and which arm poses reach it.

For a manipulation action the gripper target is its ``interaction_point``; the base
stands at one of ``approach_poses`` around the target's footprint facing that point.
All (approach pose × interaction point) IK problems of a scene are solved in one
batched pytorch-kinematics call (:meth:`ReachTable.precompute`) and each distinct
solution's pybullet contacts are recorded once, so at query time "is this arm pose
collision-free given these exemptions?" is a set inclusion.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from coactive_torch.planning.ik import distinct_solutions, solve_ik_batch
from coactive_torch.world.domain import Action
from coactive_torch.world.interaction import approach_poses, footprint_owner, interaction_point
from coactive_torch.world.robot import GRIPPER_OPEN

if TYPE_CHECKING:
    from coactive_torch.planning.workspace import PlanningWorkspace

BASE_MATCH = (0.02, 0.03)
"""(m, rad) within which a base pose counts as a table pose."""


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
        face: Side of the target's footprint (front/back/left/right; ``here`` = where the robot stood).
        solutions: Distinct IK solutions, most accurate first.
    """

    base: np.ndarray
    face: str
    solutions: tuple[ReachSolution, ...]

    @property
    def error(self) -> float:
        """Smallest gripper error (m) from this base (inf without any solution)."""
        return min((s.error for s in self.solutions), default=float("inf"))

    def arms(self, exempt: frozenset[str], *, prefer: np.ndarray, tolerance: float) -> list[ReachSolution]:
        """Collision-free solutions within ``tolerance``, nearest to ``prefer`` (5,) first."""
        ok = [s for s in self.solutions if s.error <= tolerance and s.contacts <= exempt]
        return sorted(ok, key=lambda s: float(np.linalg.norm(s.arm - prefer)))


def goal_key(scene, action: Action) -> tuple:
    """Table key of a manipulation action: its footprint owner and interaction point."""
    ip = interaction_point(scene, action)
    owner = footprint_owner(scene, scene.object(action.target)).id
    return (owner, tuple(round(float(v), 4) for v in ip))


class ReachTable:
    """Lazily filled, batched IK table of a scene (see module doc).

    Args:
        ws: The scene's planning workspace.
        retries: IK initial configurations per problem.
        keep: Distinct solutions kept per (pose, point).
    """

    def __init__(self, ws: PlanningWorkspace, *, retries: int = 16, keep: int = 8) -> None:
        self.ws = ws
        self.retries = retries
        self.keep = keep
        self._options: dict[tuple, list[ReachOption]] = {}
        self._here: dict[tuple, ReachOption] = {}
        self.ik_calls = 0

    # ------------------------------------------------------------- building
    def _problems(self, action: Action) -> tuple[tuple, list, np.ndarray]:
        scene = self.ws.scene
        ip = interaction_point(scene, action)
        poses = approach_poses(scene, scene.object(action.target), self.ws.grid, focus=ip)
        return goal_key(scene, action), poses, ip

    def _solve(self, bases: np.ndarray, targets: np.ndarray, *, retries: int | None = None,
               iterations: int = 60) -> list[tuple[ReachSolution, ...]]:
        self.ik_calls += 1
        batch = solve_ik_batch(self.ws.robot, bases, targets, retries=retries or self.retries, seed=0,
                               max_iterations=iterations)
        ph = self.ws.ctx.physics
        self.ws.pb_owner = None  # contacts() moves the pybullet robot
        out = []
        for b in range(len(bases)):
            far = self.ws.far_bodies(bases[b])
            sols = []
            for arm, err in distinct_solutions(batch.arm[b], batch.error[b], keep=self.keep):
                q = np.concatenate([bases[b], arm, [GRIPPER_OPEN]])
                touched = frozenset(c.body for c in ph.contacts(q, ignore=far))
                sols.append(ReachSolution(arm, err, touched))
            out.append(tuple(sols))
        return out

    def precompute(self, actions: list[Action]) -> None:
        """Solve every not-yet-known goal of ``actions`` in one batched IK call."""
        todo: dict[tuple, tuple[list, np.ndarray]] = {}
        for a in actions:
            key, poses, ip = self._problems(a)
            if key not in self._options and key not in todo:
                todo[key] = (poses, ip)
        if not todo:
            return
        bases, targets, owners = [], [], []
        for key, (poses, ip) in todo.items():
            for p in poses:
                bases.append(p.pose)
                targets.append(ip)
                owners.append((key, p.face))
        sols = self._solve(np.asarray(bases, dtype=float).reshape(-1, 3), np.asarray(targets, dtype=float).reshape(-1, 3))
        for key in todo:
            self._options[key] = []
        for (key, face), base, s in zip(owners, bases, sols, strict=True):
            self._options[key].append(ReachOption(np.asarray(base, dtype=float), face, s))

    # -------------------------------------------------------------- queries
    def options(self, action: Action) -> list[ReachOption]:
        """Approach poses of ``action``'s goal with their IK solutions (table order)."""
        key = goal_key(self.ws.scene, action)
        if key not in self._options:
            self.precompute([action])
        return self._options[key]

    def from_base(self, base: np.ndarray, action: Action) -> ReachOption:
        """IK solutions reaching ``action``'s goal without moving the base from ``base`` (3,)."""
        for opt in self.options(action):
            d = np.abs(opt.base - base)
            dyaw = abs(np.arctan2(np.sin(d[2]), np.cos(d[2])))
            if d[0] <= BASE_MATCH[0] and d[1] <= BASE_MATCH[0] and dyaw <= BASE_MATCH[1]:
                return opt
        key = (goal_key(self.ws.scene, action), tuple(np.round(base, 3)))
        if key not in self._here:
            ip = interaction_point(self.ws.scene, action)
            # Beyond the arm's span IK cannot succeed: skip the solver call.
            if np.hypot(*(ip[:2] - base[:2])) > 1.0:
                self._here[key] = ReachOption(np.asarray(base, dtype=float), "here", ())
            else:
                # A query-time solve (the base is not a table pose): fewer, shorter retries.
                (sols,) = self._solve(np.asarray([base], dtype=float), np.asarray([ip], dtype=float),
                                      retries=6, iterations=40)
                self._here[key] = ReachOption(np.asarray(base, dtype=float), "here", sols)
        return self._here[key]

