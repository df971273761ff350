"""What the page and the API receive: scenes, interactions and decompositions as JSON."""

from __future__ import annotations

import math
from typing import Any

from coactive_torch.learning.learner import Interaction, UpdateReport
from coactive_torch.world.robot import FOOTPRINT_RADIUS, RobotModel
from coactive_torch.world.scene import Scene
from coactive_torch.world.trajectory import Trajectory


def _finite(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None


def scene_view(scene: Scene, instructions: list[str]) -> dict[str, Any]:
    """A scene for the top-down page: bounds, walls, object footprints, people, robot start."""
    return {
        "id": scene.id,
        "room_type": scene.room_type,
        "bounds": list(scene.bounds),
        "walls": [
            {"start": list(w.start), "end": list(w.end), "thickness": w.thickness}
            for w in scene.all_walls()
        ],
        "objects": [
            {
                "id": o.id,
                "category": o.category.name,
                "footprint": o.footprint().tolist(),
                "collides": bool(o.category.collides),
            }
            for o in scene.objects
        ],
        "people": [
            {
                "id": p.id,
                "xy": list(p.xy),
                "yaw": p.yaw,
                "radius": p.radius,
                "activity": p.activity,
            }
            for p in scene.people
        ],
        "robot_start": list(scene.robot_start),
        "instructions": instructions,
    }


def trajectory_view(trajectory: Trajectory, robot: RobotModel) -> dict[str, Any]:
    """The paths seen from above.

    Every waypoint's base (x, y) and gripper (x, y, z) (forward kinematics), and each stop's
    base (x, y), heading and waypoint index.
    """
    q = trajectory.q.detach()
    xy = q[:, 0:2].double().tolist()
    gripper = robot.fk(q).gripper.detach().double().tolist()
    return {
        "waypoints": xy,
        "gripper": gripper,
        "stops": [xy[k] for k in trajectory.keyframes],
        "stop_yaws": [float(q[k, 2]) for k in trajectory.keyframes],
        "stop_indices": list(trajectory.keyframes),
        "robot_radius": FOOTPRINT_RADIUS,
    }


def interaction_view(
    iid: str, inter: Interaction, theta_version: int, robot: RobotModel
) -> dict[str, Any]:
    """An interaction as the API returns it."""
    return {
        "id": iid,
        "scene": inter.task.scene_id,
        "text": inter.task.text,
        "sequence": [str(a) for a in inter.sequence],
        **trajectory_view(inter.trajectory, robot),
        "theta_version": theta_version,
    }


def _module_words(name: str) -> str:
    return {"lang": "the language module", "plan": "the planner"}.get(name, name)


def decomposition_view(report: UpdateReport) -> dict[str, Any]:
    """F's reading of a correction and the update, with a plain-words summary."""
    dec = report.decomposition
    weights = {m: float(w) for m, w in report.weights.items()}
    out: dict[str, Any] = {
        "weights": weights,
        "applied": bool(report.applied),
        "step_norms": {m: float(v) for m, v in report.step_norms.items()},
    }
    if dec is None:
        out["summary"] = ["No decomposition: the learner did not read this as a correction."]
        return out
    lang = [str(a) for a in dec.lang_target] if dec.lang_target is not None else None
    out.update(
        {
            "lang_target": lang,
            "inferred": [
                {"kind": e.kind, "step": int(e.step), "detail": e.detail}
                for e in dec.inference.edits
            ],
            "consistent": {m: bool(v) for m, v in dec.consistent.items()},
            "heuristic": {m: float(v) for m, v in dec.heuristic.items()},
            "learned": {m: float(v) for m, v in dec.learned.items()},
            "distances": {k: _finite(v) for k, v in dec.distances.items()},
            "plan_segments": [int(p.segment) for p in dec.plan_pairs],
        }
    )
    out["summary"] = summary(weights, lang, out["consistent"], report.applied)
    return out


def summary(
    weights: dict[str, float], lang: list[str] | None, consistent: dict[str, bool], applied: bool
) -> list[str]:
    """The decomposition in words, one sentence each."""
    blamed = [(m, w) for m, w in weights.items() if w > 0]
    words = []
    if blamed:
        parts = [f"{_module_words(m)} (weight {w:.2f})" for m, w in blamed]
        words.append("Blamed " + " and ".join(parts) + ".")
    else:
        words.append("Blamed neither module: nothing was updated.")
    if lang is not None:
        words.append("Read your correction as the sequence: " + ", ".join(lang) + ".")
    else:
        words.append("Read no change of the action sequence in your correction.")
    for m, ok in consistent.items():
        verdict = (
            "passed the consistency check (applying it alone moves the behaviour toward your edit)"
            if ok
            else "failed the consistency check (applying it alone does not move the behaviour "
            "toward your edit), so it was not used"
        )
        words.append(f"The target for {_module_words(m)} {verdict}.")
    words.append("θ changed." if applied else "θ did not change.")
    return words
