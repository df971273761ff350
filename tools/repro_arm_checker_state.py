"""Reproduces an open bug: the fast arm checker's verdict depends on what pybullet did before.

Plans NAVIGATE, PICK(mug_1), NAVIGATE, PLACE in living_room_01 with a pool store in DIR.
Run it twice with the same DIR. The first run generates every pool; the second reads them
all, so it generates nothing before the PICK's tuck check. At the PICK's best stop the
script prints three verdicts: ``PhysicsWorld.in_collision``, a fresh ``make_arm_validity``
checker, and the same checker after ``pybullet.performCollisionDetection``.

Seen on 2026-12-12:
* first run: reference free, checker valid, and valid again;
* second run: reference free, checker *invalid*, then valid after the detection pass.

Without this script's detection pass, the second run would tuck from another stop
(candidate 1 instead of 0). Adding one detection pass when the world is built does not
change this.

    python tools/repro_arm_checker_state.py /tmp/pools && python tools/repro_arm_checker_state.py /tmp/pools
"""

from __future__ import annotations

import sys

import numpy as np
import pybullet as pb

import coactive_torch.planning.planner as planner_module
from coactive_torch.planning import PlannerConfig, TrajectoryPlanner
from coactive_torch.planning.collision import ARM_MARGIN, exemptions, make_arm_validity
from coactive_torch.planning.pool_store import PoolStore
from coactive_torch.world.categories import load_vocabulary
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import parse_action
from coactive_torch.world.paths import SCENES_DIR
from coactive_torch.world.scene_io import load_scenes

SEQ = ["NAVIGATE(coffee_table_1)", "PICK(mug_1)", "NAVIGATE(side_table_1)", "PLACE(mug_1,on,side_table_1)"]


def main(store_dir: str) -> None:
    original = planner_module.TrajectoryPlanner._first_that_tucks

    def first_that_tucks(self, ws, cand, reached, goal, after, nxt):
        if goal.action.name == "PICK":
            end = cand[0, -1].double().numpy()
            exempt = exemptions(ws.scene, after, nxt) | goal.exempt
            ph = ws.ctx.physics
            ref = not ph.in_collision(np.concatenate([end[:8], [0.0]]), ignore=exempt)
            checker = make_arm_validity(ws, end[:3], gripper=float(end[8]), exempt=exempt, carrying=True,
                                        margin=ARM_MARGIN, anchors=(end[3:8],))
            fresh = checker(end[3:8])
            pb.performCollisionDetection(physicsClientId=ph.client)
            again = make_arm_validity(ws, end[:3], gripper=float(end[8]), exempt=exempt, carrying=True,
                                      margin=ARM_MARGIN, anchors=(end[3:8],))(end[3:8])
            print(f"reference free: {ref}; fresh checker valid: {fresh}; after a detection pass: {again}")
        return original(self, ws, cand, reached, goal, after, nxt)

    planner_module.TrajectoryPlanner._first_that_tucks = first_that_tucks
    ctx = SceneContext(load_scenes(SCENES_DIR, load_vocabulary())["living_room_01"])
    store = PoolStore(store_dir)
    plan = TrajectoryPlanner(config=PlannerConfig(seed=0), pool_store=store).plan([parse_action(a) for a in SEQ], ctx)
    print(f"pools read {store.hits}, generated {store.misses}; PICK chose candidate {plan.segments[1].chosen}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "/tmp/pools")
