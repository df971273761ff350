"""The drag's geometry among the scene's objects (the attribution network's geometry inputs)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from handmade import handmade_trajectory

from coactive_torch.attribution.edit_geometry import GEOMETRY_FEATURE_NAMES, edit_geometry
from coactive_torch.attribution.inverse import infer_sequence
from coactive_torch.attribution.network import FEATURE_NAMES, AttributionNetwork, feature_names
from coactive_torch.feedback.edits import drag_stop
from coactive_torch.world.action_sites import interaction_point
from coactive_torch.world.context import SceneContext
from coactive_torch.world.domain import parse_action
from coactive_torch.world.stops import read_stops


@pytest.fixture(scope="module")
def kitchen(scenes):
    ctx = SceneContext(scenes["kitchen_01"])
    yield ctx
    ctx.close()


def geometry(ctx, robot, seq, shown, corrected) -> dict[str, float]:
    inf = infer_sequence(shown_sequence=seq, shown=shown, corrected=corrected, ctx=ctx, robot=robot)
    vals = edit_geometry(
        inf, shown_sequence=seq, shown=shown, corrected=corrected, ctx=ctx, robot=robot
    )
    return dict(zip(GEOMETRY_FEATURE_NAMES, vals, strict=True))


def test_a_drag_onto_the_other_mug_points_at_another_object_of_the_category(kitchen, robot):
    seq = [parse_action("NAVIGATE(mug_1)"), parse_action("PICK(mug_1)")]
    shown = handmade_trajectory(kitchen, robot, seq)
    have = read_stops(shown.q, shown.keyframes, robot)[1].gripper
    want = interaction_point(kitchen.scene, parse_action("PICK(mug_2)"))
    corrected = drag_stop(shown, 1, torch.as_tensor(0.9 * (want[:2] - have[:2])))
    g = geometry(kitchen, robot, seq, shown, corrected)
    moved = float(np.linalg.norm(0.9 * (want[:2] - have[:2])))
    assert g["nearest_is_other"] == 1.0 and g["same_category_neighbour"] == 1.0
    assert g["own_object_approach"] < 0 < g["other_object_approach"] <= moved + 1e-6
    assert g["own_site_residual"] == pytest.approx(
        min(
            float(
                np.linalg.norm(
                    read_stops(corrected.q, corrected.keyframes, robot)[1].gripper
                    - interaction_point(kitchen.scene, seq[1])
                )
            ),
            2.0,
        ),
        abs=1e-9,
    )


def test_a_small_drag_at_its_own_object_stays_with_it(kitchen, robot):
    seq = [parse_action("NAVIGATE(mug_1)"), parse_action("PICK(mug_1)")]
    shown = handmade_trajectory(kitchen, robot, seq)
    mug = kitchen.scene.object("mug_1")
    have = read_stops(shown.q, shown.keyframes, robot)[0].base[:2]
    # The base stop 5 cm nearer the mug: a stand-side edit, no other object nearer.
    toward = np.asarray(mug.center[:2]) - have
    step = 0.05 * toward / float(np.linalg.norm(toward))
    corrected = drag_stop(shown, 0, torch.as_tensor(step, dtype=shown.q.dtype))
    g = geometry(kitchen, robot, seq, shown, corrected)
    assert g["nearest_is_other"] == 0.0
    assert g["own_object_approach"] == pytest.approx(0.05, abs=0.01)
    assert g["other_object_approach"] < g["own_object_approach"]


def test_no_moved_stop_gives_zeros(kitchen, robot):
    seq = [parse_action("NAVIGATE(mug_1)"), parse_action("PICK(mug_1)")]
    shown = handmade_trajectory(kitchen, robot, seq)
    assert set(geometry(kitchen, robot, seq, shown, shown).values()) == {0.0}


def test_the_network_takes_the_geometry_inputs_when_asked():
    assert feature_names("deviation") == FEATURE_NAMES
    assert feature_names("geometry") == FEATURE_NAMES + GEOMETRY_FEATURE_NAMES
    net = AttributionNetwork(inputs="geometry")
    assert net.net[0].in_features == len(FEATURE_NAMES) + len(GEOMETRY_FEATURE_NAMES)
    with pytest.raises(ValueError, match=r"network_inputs.*'pixels'"):
        AttributionNetwork(inputs="pixels")
