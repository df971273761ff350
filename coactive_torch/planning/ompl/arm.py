"""Arm motion planning in the 5-D joint space with OMPL, checked in pybullet.

The base stands still while the arm moves (the robot either drives with its arm tucked
or reaches from where it stands), so an arm motion is a path in the joint box of the
URDF's limits. Validity is a caller-supplied ``valid(arm)`` (see
:mod:`coactive_torch.planning.validity`: ``PhysicsWorld.in_collision`` with the documented
exemptions).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from ompl import base as ob
from ompl import geometric as og

from coactive_torch.planning.ompl.common import reseed, solve_within_budget
from coactive_torch.planning.ompl.mobile_base import PathResult

ArmValidity = Callable[[Sequence[float]], bool]


def plan_arm_path(
    valid: ArmValidity,
    limits: np.ndarray,
    start: np.ndarray,
    goal: np.ndarray,
    *,
    planner: str,
    seed: int,
    iterations: int = 1500,
    time_cap: float = 0.05,
    resolution: float = 0.06,
    range_: float | None = None,
    cost_slack: float = 1.3,
    simplify: bool = True,
) -> PathResult:
    """Plan a collision-free joint-space path from ``start`` to ``goal`` (each (5,)).

    Args:
        valid: ``arm (5,) -> bool``.
        limits: (5, 2) joint limits (lower, upper).
        start: (5,) start joint angles; must be valid.
        goal: (5,) goal joint angles; must be valid.
        planner: A name from :data:`.common.PLANNERS`.
        seed: OMPL seed.
        iterations: Iteration budget.
        time_cap: Wall-clock safety cap (s).
        resolution: Motion-check step in joint space (rad).
        range_: RRT extension length (rad); default OMPL's.
        cost_slack: Threshold factor of the path-length objective for AO planners (which
            also stop at their first solution: arm checks are the expensive ones).
        simplify: Shortcut the path.
    """
    reseed(seed)
    space = ob.RealVectorStateSpace(5)
    b = ob.RealVectorBounds(5)
    for j in range(5):
        # Widen by a hair: postures sit exactly on limits that float32 rounds inward.
        b.setLow(j, float(limits[j, 0]) - 1e-4)
        b.setHigh(j, float(limits[j, 1]) + 1e-4)
    space.setBounds(b)
    ss = og.SimpleSetup(space)
    ss.setStateValidityChecker(lambda s: valid((s[0], s[1], s[2], s[3], s[4])))
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(resolution / space.getMaximumExtent())
    s0 = space.allocState()
    g0 = space.allocState()
    for j in range(5):
        s0[j] = float(start[j])
        g0[j] = float(goal[j])
    ss.setStartAndGoalStates(s0, g0, 1e-4)
    budget = solve_within_budget(
        ss,
        si,
        planner,
        range_=range_,
        cost_threshold=cost_slack * float(np.linalg.norm(goal - start)) + 1e-3,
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
        # Vertex pruning only: a full shortcut pass costs ~2x the solve in pybullet checks.
        og.PathSimplifier(si).reduceVertices(path, 0, 0, 0.33)
    n = path.getStateCount()
    states = np.empty((n, 5))
    for i in range(n):
        st = path.getState(i)
        states[i] = [st[j] for j in range(5)]
    return PathResult(states, exact, planner, seed, budget.calls, budget.timed_out)
