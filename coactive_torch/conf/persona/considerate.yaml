# The simulated user's hidden path preferences θ* (weights over planning feature names).
# A considerate household member: like the default on efficiency and clearance, but
# minds people - keeps a distance, does not cross between someone and what they watch,
# does not come up behind them, does not carry things over them or over fragile things,
# and wants the robot to stop on the front side of furniture, out of people's way.
defaults:
  - persona_schema
  - _self_
_target_: coactive_torch.feedback.persona.persona_weights
name: considerate
theta:
  length: 1.0
  rotation: 0.05
  smoothness: 0.1
  arm_motion: 0.05
  obstacle_proximity: 2.0
  person_proximity: 3.0
  view_crossing: 4.0
  behind_person: 3.0
  carry_over_person: 5.0
  carry_over_fragile: 3.0
  carry_height: 0.0
  goal_not_front: 3.0
  goal_reach: 1.0
  goal_near_person: 3.0
  goal_blocks_view: 6.0
  goal_behind_person: 3.0
