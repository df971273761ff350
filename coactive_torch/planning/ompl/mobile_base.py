"""Base motion planning in SE(2) with OMPL against the occupancy grid.

The base is holonomic (prismatic x, y and a yaw joint), so its configuration space is
SE(2) with straight-line (geodesic) motions. Validity comes from a caller-supplied
``valid(x, y, yaw)`` (see :mod:`coactive_torch.planning.validity`: the grid precomputed from
pybullet, plus the protruding arm while carrying), checked by OMPL's discrete motion validator every
``resolution`` metres.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og

from coactive_torch.planning.angles import wrap_angle
from coactive_torch.planning.ompl.common import reseed, solve_within_budget

Validity2D = Callable[[float, float, float], bool]


class GridMotionValidator(ob.MotionValidator):
    """OMPL motion checker that tests a whole SE(2) motion in one Python call.

    Equivalent to OMPL's discrete motion validator with the same state test (states
    every ``step`` metres, heading interpolated the short way round as OMPL's SE(2)
    interpolation does), but one call into Python per motion instead of one per state.

    Args:
        si: The space information.
        motion: ``motion(x1, y1, yaw1, x2, y2, yaw2, step) -> bool`` (see ``BaseValidity.motion``).
        step: Check step (m).
    """

    def __init__(self, si: ob.SpaceInformation, motion: Callable[..., bool], step: float) -> None:
        super().__init__(si)
        self._motion = motion
        self._step = step

    def checkMotion(self, s1, s2, *rest) -> bool:  # OMPL's name
        """Whether the straight motion between two SE(2) states is valid on the grid."""
        if rest:  # the (state, state, lastValid) overload: not used by the planners here
            return False
        return self._motion(
            s1.getX(), s1.getY(), s1.getYaw(), s2.getX(), s2.getY(), s2.getYaw(), self._step
        )


@dataclass(frozen=True)
class PathResult:
    """A planned path, copied out of OMPL.

    Attributes:
        states: (N, D) path vertices, start first (SE(2): x, y, yaw; arm: 5 joints).
        exact: Whether the path ends at the goal (else it ends at the state nearest to it).
        planner: Planner name.
        seed: OMPL seed of the solve.
        iterations: Termination-condition polls used.
        timed_out: Whether the wall-clock safety cap stopped the solve.
    """

    states: np.ndarray
    exact: bool
    planner: str
    seed: int
    iterations: int = 0
    timed_out: bool = False


def wrap_yaw(yaw: float) -> float:
    """Heading in [-π, π) (OMPL's SO(2) bounds reject +π)."""
    y = wrap_angle(yaw)
    return -math.pi if y >= math.pi else y


def se2_distance(a: np.ndarray, b: np.ndarray, yaw_weight: float = 0.5) -> float:
    """OMPL's SE(2) distance: Euclidean in (x, y) plus ``yaw_weight`` times the angle."""
    d = wrap_angle(b[2] - a[2])
    return math.hypot(b[0] - a[0], b[1] - a[1]) + yaw_weight * abs(d)


def plan_base_path(
    valid: Validity2D,
    bounds: tuple[float, float, float, float],
    start: np.ndarray,
    goal: np.ndarray,
    *,
    planner: str,
    seed: int,
    iterations: int = 4000,
    time_cap: float = 0.05,
    resolution: float = 0.02,
    range_: float = 0.6,
    cost_slack: float = 1.2,
    simplify: bool = True,
) -> PathResult:
    """Plan a collision-free SE(2) path from ``start`` to ``goal`` (each (3,) x, y, yaw).

    Args:
        valid: State validity ``(x, y, yaw) -> bool``; if it also has
            ``motion(x1, y1, yaw1, x2, y2, yaw2, step) -> bool``, motions are checked
            through it (see :class:`GridMotionValidator`).
        bounds: (xmin, xmax, ymin, ymax) of the sampled region.
        start: (3,) start pose; must be valid.
        goal: (3,) goal pose; must be valid.
        planner: A name from :data:`.common.PLANNERS`.
        seed: OMPL seed (see :func:`.common.stable_seed`).
        iterations: Iteration budget.
        time_cap: Wall-clock safety cap (s).
        resolution: Motion-check step (m).
        range_: RRT extension length (m); short steps pass the narrow gaps between furniture.
        cost_slack: Asymptotically optimal planners stop once the path is shorter than
            ``cost_slack`` times the start-goal distance, or (BIT*, which searches
            best-first) at their first solution, or when the budget runs out.
        simplify: Shortcut and prune the path (OMPL ``PathSimplifier``).

    Returns:
        The path (inexact, ending nearest the goal, if none was found in the budget).
    """
    if not (
        valid(float(start[0]), float(start[1]), float(start[2]))
        and valid(float(goal[0]), float(goal[1]), float(goal[2]))
    ):
        return PathResult(np.asarray([start], dtype=float), False, planner, seed)
    reseed(seed)
    space = ob.SE2StateSpace()
    b = ob.RealVectorBounds(2)
    b.setLow(0, bounds[0])
    b.setHigh(0, bounds[1])
    b.setLow(1, bounds[2])
    b.setHigh(1, bounds[3])
    space.setBounds(b)
    ss = og.SimpleSetup(space)
    ss.setStateValidityChecker(lambda s: valid(s.getX(), s.getY(), s.getYaw()))
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(resolution / space.getMaximumExtent())
    motion = getattr(valid, "motion", None)
    if motion is not None:
        si.setMotionValidator(GridMotionValidator(si, motion, resolution))
    s0 = space.allocState()
    s0.setX(float(start[0]))
    s0.setY(float(start[1]))
    s0.setYaw(wrap_yaw(float(start[2])))
    g0 = space.allocState()
    g0.setX(float(goal[0]))
    g0.setY(float(goal[1]))
    g0.setYaw(wrap_yaw(float(goal[2])))
    ss.setStartAndGoalStates(s0, g0, 1e-3)
    budget = solve_within_budget(
        ss,
        si,
        planner,
        range_=range_,
        cost_threshold=cost_slack * se2_distance(start, goal) + 1e-3,
        iterations=iterations,
        time_cap=time_cap,
    )
    if not ss.haveSolutionPath():
        return PathResult(
            np.asarray([start], dtype=float), False, planner, seed, budget.calls, budget.timed_out
        )
    exact = bool(ss.haveExactSolutionPath())
    path = ss.getSolutionPath()
    if simplify and exact and path.getStateCount() > 2:
        simp = og.PathSimplifier(si)
        simp.reduceVertices(path, 0, 0, 0.33)
        simp.ropeShortcutPath(path)
        simp.reduceVertices(path, 0, 0, 0.33)
    n = path.getStateCount()
    states = np.empty((n, 3))
    for i in range(n):  # the path is a live reference: copy now
        st = path.getState(i)
        states[i] = (st.getX(), st.getY(), st.getYaw())
    return PathResult(states, exact, planner, seed, budget.calls, budget.timed_out)
