"""PlanIt-style trajectory planning: OMPL candidates in the pybullet world, ranked by θ_plan·ψ.

Main entry points: :class:`TrajectoryPlanner` (``plan``, ``utility``, ``features``),
:class:`PlanCost` (θ_plan), :data:`FEATURE_NAMES` and :func:`trajectory_features`
(ψ per segment, shared with the simulated users). See ``docs/planning.md``.
"""

from coactive_torch.planning.config import PlannerConfig
from coactive_torch.planning.cost.features import FEATURE_NAMES, segment_features
from coactive_torch.planning.cost.plan_cost import DEFAULT_WEIGHTS, PlanCost
from coactive_torch.planning.planner import (
    PlanResult,
    SegmentPlan,
    TrajectoryPlanner,
    trajectory_features,
)
from coactive_torch.planning.workspace import PlanningWorkspace, workspace_for
from coactive_torch.world.trajectory import Trajectory

__all__ = [
    "DEFAULT_WEIGHTS",
    "FEATURE_NAMES",
    "PlanCost",
    "PlanResult",
    "PlannerConfig",
    "PlanningWorkspace",
    "SegmentPlan",
    "Trajectory",
    "TrajectoryPlanner",
    "segment_features",
    "trajectory_features",
    "workspace_for",
]
