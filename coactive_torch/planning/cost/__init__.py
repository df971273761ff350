"""What the planner ranks by.

ψ features (:mod:`.features`) of scene tensors (:mod:`.scene_tensors`), the gripper kinematics they
use (:mod:`.kinematics`), θ_plan (:mod:`.plan_cost`) and the cost gradient along a trajectory
(:mod:`.gradient`).
"""
