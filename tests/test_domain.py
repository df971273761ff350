"""The STRIPS-like domain: preconditions, effects, and completion of missing steps."""

from __future__ import annotations

import pytest

from coactive_torch.world.domain import Action, Domain, SymbolicState, format_sequence, parse_action
from coactive_torch.world.scene_io import parse_scene


def seq(*texts):
    return [parse_action(t) for t in texts]


@pytest.fixture()
def kitchen(vocab):
    raw = {
        "id": "k",
        "room_type": "kitchen",
        "bounds": {"x": [0, 5], "y": [0, 4]},
        "objects": [
            {
                "id": "counter_1",
                "category": "counter",
                "pose": [2.5, 0.3, 90],
                "extents": [0.6, 2.0, 0.9],
            },
            {
                "id": "fridge_1",
                "category": "fridge",
                "pose": [0.4, 2.0, 0],
                "extents": [0.7, 0.8, 1.8],
                "state": {"open": False},
            },
            {
                "id": "milk_1",
                "category": "milk",
                "in": "fridge_1",
                "pose": [0.4, 2.0],
                "extents": [0.1, 0.1, 0.25],
                "elevation": 0.9,
            },
            {
                "id": "mug_1",
                "category": "mug",
                "on": "counter_1",
                "pose": [2.2, 0.3],
                "extents": [0.09, 0.09, 0.1],
            },
            {
                "id": "cup_1",
                "category": "cup",
                "on": "counter_1",
                "pose": [2.8, 0.3],
                "extents": [0.08, 0.08, 0.09],
            },
            {
                "id": "lamp_1",
                "category": "lamp",
                "pose": [4.7, 3.7, 0],
                "extents": [0.3, 0.3, 1.5],
                "state": {"on": False},
            },
        ],
        "people": [
            {"id": "p", "pose": [4.0, 2.0, 180], "activity": "cooking", "posture": "standing"}
        ],
        "robot": {"pose": [2.5, 2.0, 0]},
    }
    return parse_scene(raw, "k.yaml", vocab)


def test_action_parsing_and_tokens():
    a = parse_action(" PLACE( mug_1 , in , sink_1 ) ")
    assert a == Action("PLACE", ("mug_1", "in", "sink_1")) and str(a) == "PLACE(mug_1,in,sink_1)"
    assert a.target == "sink_1" and a.objects == ("mug_1", "sink_1")
    for bad in ["PLACE(mug_1,under,sink_1)", "JUMP(x)", "PICK(a,b)", "PICK mug"]:
        with pytest.raises(ValueError):
            parse_action(bad)


def test_missing_steps_are_inserted(kitchen):
    d = Domain(kitchen)
    done = d.complete(seq("PICK(milk_1)", "PLACE(milk_1,on,counter_1)"))
    assert format_sequence(done) == (
        "NAVIGATE(milk_1) OPEN(fridge_1) PICK(milk_1) NAVIGATE(counter_1) "
        "PLACE(milk_1,on,counter_1)"
    )
    assert d.is_executable(done)
    back = d.complete(seq("PICK(mug_1)", "PLACE(mug_1,in,fridge_1)"))
    assert (
        format_sequence(back)
        == "NAVIGATE(mug_1) PICK(mug_1) NAVIGATE(fridge_1) OPEN(fridge_1) PLACE(mug_1,in,fridge_1)"
    )


def test_precondition_violations_are_reported(kitchen):
    d = Domain(kitchen)
    v = d.check(seq("NAVIGATE(fridge_1)", "PLACE(mug_1,in,fridge_1)"))
    reasons = " | ".join(x.reason for x in v)
    assert "needs mug_1 in the gripper" in reasons and "fridge_1 is closed" in reasons
    assert d.check(seq("NAVIGATE(counter_1)", "PICK(counter_1)"))[0].reason.endswith(
        "cannot be picked up"
    )
    assert "already off" in d.check(seq("NAVIGATE(lamp_1)", "TURN_OFF(lamp_1)"))[0].reason
    assert "no object 'piano_1'" in d.check(seq("NAVIGATE(piano_1)"))[0].reason
    assert d.check(seq("NAVIGATE(mug_1)", "PICK(mug_1)", "NAVIGATE(cup_1)", "POUR(mug_1,lamp_1)"))


def test_nearness_through_supports(kitchen):
    d = Domain(kitchen)
    s = SymbolicState.initial(kitchen)
    at_counter = d.apply(s, parse_action("NAVIGATE(counter_1)"))
    assert d.near(at_counter, "mug_1") and d.near(at_counter, "cup_1")
    at_mug = d.apply(s, parse_action("NAVIGATE(mug_1)"))
    assert d.near(at_mug, "cup_1"), "items sharing a support are within reach of each other"
    assert not d.near(at_mug, "fridge_1")


def test_effects_track_holding_and_state(kitchen):
    d = Domain(kitchen)
    final = d.final_state(
        d.complete(
            seq("PICK(milk_1)", "PLACE(milk_1,in,fridge_1)", "CLOSE(fridge_1)", "TURN_ON(lamp_1)")
        )
    )
    assert final.holding is None
    assert final.location["milk_1"] == ("in", "fridge_1")
    assert "fridge_1" not in final.open and "lamp_1" in final.on


def test_remembered_completions_and_checks_equal_fresh_ones_in_any_order(kitchen):
    import random

    from coactive_torch.memo import caching

    ids = [o.id for o in kitchen.objects]
    rng = random.Random(0)

    def random_action() -> Action:
        name = rng.choice(["NAVIGATE", "PICK", "PLACE", "OPEN", "CLOSE", "TURN_ON", "TURN_OFF"])
        if name == "PLACE":
            return Action(
                name, (rng.choice(ids), rng.choice(["on", "in", "near"]), rng.choice(ids))
            )
        return Action(name, (rng.choice(ids),))

    sequences = [tuple(random_action() for _ in range(rng.randint(0, 4))) for _ in range(60)]
    sequences += sequences[::3]  # asked again, after others
    with caching(False):
        fresh = [(Domain(kitchen).complete(s), Domain(kitchen).check(s)) for s in sequences]
    shared = Domain(kitchen)
    for order in (range(len(sequences)), reversed(range(len(sequences)))):
        for i in order:
            done, violations = shared.complete(sequences[i]), shared.check(sequences[i])
            assert done == fresh[i][0] and violations == fresh[i][1], sequences[i]
            violations.clear()  # a caller may change the list it gets; the memo is unaffected
    assert len(shared._checked) > 0  # the memo was used
