# A hurried user: wants short paths above all, cares a little about people.
defaults:
  - persona_schema
  - _self_
_target_: coactive_torch.feedback.persona.persona_weights
name: hurried
theta:
  length: 3.0
  rotation: 0.2
  smoothness: 0.1
  arm_motion: 0.1
  obstacle_proximity: 1.0
  person_proximity: 1.0
  view_crossing: 1.0
  behind_person: 0.5
  carry_over_person: 2.0
  carry_over_fragile: 1.0
  carry_height: 0.0
  goal_not_front: 1.0
  goal_reach: 1.0
  goal_near_person: 1.0
  goal_blocks_view: 2.0
  goal_behind_person: 0.5
