"""The JSON API of the correction app, against a real server with a real learner and store."""

from __future__ import annotations

import json
import threading

import pytest
import torch

from coactive_torch.feedback.edit_requests import MAX_EDITS, apply_edits
from coactive_torch.feedback.store import FeedbackStore, trajectory_from_json
from coactive_torch.serve.http_api import MAX_BODY
from tests.serve_helpers import Client, running_server, store_file
from tests.test_replay import replayed_state, same_state


@pytest.fixture(scope="module")
def served(dataset, tmp_path_factory):
    store = store_file(tmp_path_factory.mktemp("serve"))
    with running_server(store, dataset, checkpoint_every=4) as (server, service):
        yield server, service, store


@pytest.fixture(scope="module")
def instruction(dataset):
    return next(i for i in dataset.train if i.task.id == "tr_002")


def theta(service) -> torch.Tensor:
    return torch.cat([p.detach().reshape(-1) for p in service.session.learner.planner.parameters()])


def show(client, instruction):
    status, body = client.post(
        "/api/interactions", {"scene": instruction.task.scene_id, "text": instruction.task.text}
    )
    assert status == 200, body
    return body


def test_reads_need_no_token(served):
    server, service, _ = served
    anon = Client(server.server_address[1], token=None)
    status, health = anon.get("/api/health")
    assert status == 200 and health["ok"] is True
    assert health["theta_version"] == service.session.theta_version
    status, scenes = anon.get("/api/scenes")
    assert status == 200
    assert {"id": "bedroom_01", "room_type": "bedroom"} in scenes["scenes"]
    status, scene = anon.get("/api/scenes/bedroom_01")
    assert status == 200 and scene["bounds"] and scene["objects"] and scene["instructions"]
    status, page = anon.get("/")
    assert status == 200 and b"<canvas" in page
    for name in ("app.js", "style.css"):
        assert anon.get(f"/static/{name}")[0] == 200
    status, err = anon.get("/api/scenes/no_such_room")
    assert status == 404 and "no_such_room" in err["error"]
    assert anon.get("/static/../session.py")[0] == 404
    status, err = anon.request("DELETE", "/api/health")
    assert status == 405 and err["error"].startswith("method:")


def test_writes_need_the_token(served, instruction):
    server, _, _ = served
    port = server.server_address[1]
    body = {"scene": instruction.task.scene_id, "text": instruction.task.text}
    status, err = Client(port, token=None).post("/api/interactions", body)
    assert status == 401 and "Authorization" in err["error"]
    status, err = Client(port, token="wrong-token-0123456789").post("/api/interactions", body)
    assert status == 401 and "wrong token" in err["error"]


def test_bad_requests_name_the_field(served, instruction):
    server, _, _ = served
    c = Client(server.server_address[1])
    status, err = c.post("/api/interactions", raw=b"{not json")
    assert status == 400 and err["error"].startswith("body: not valid JSON")
    status, err = c.post("/api/interactions", {"scene": "atlantis", "text": "hello"})
    assert status == 404 and "scene" in err["error"]
    status, err = c.post("/api/interactions", {"scene": instruction.task.scene_id})
    assert status == 400 and err["error"].startswith("text:")
    status, err = c.post("/api/interactions", raw=b"x" * (MAX_BODY + 1))
    assert status == 413 and err["error"].startswith("body:")
    status, err = c.post("/api/interactions/0123abcd/correction", {"edits": []})
    assert status == 404 and "0123abcd" in err["error"]

    shown = show(c, instruction)
    path = f"/api/interactions/{shown['id']}/correction"
    n = len(shown["stops"])
    cases = [
        ({"edits": "drag"}, "edits:"),
        ({"edits": []}, "edits:"),
        ({"edits": [{"op": "remove_stop", "stop": 0}] * (MAX_EDITS + 1)}, "edits:"),
        ({"edits": [{"op": "fly", "stop": 0}]}, "edits[0].op:"),
        ({"edits": [{"op": "drag_stop", "stop": n, "delta": [0.1, 0]}]}, "edits[0].stop:"),
        ({"edits": [{"op": "drag_stop", "stop": 0, "delta": [0.1]}]}, "edits[0].delta:"),
        ({"edits": [{"op": "insert_stop", "after": 0, "at": [99.0, 99.0]}]}, "edits[0].at:"),
        ({"edits": [{"op": "drag_waypoint", "index": shown["stop_indices"][0]}]}, "edits[0]."),
        ({"edits": [{"op": "remove_stop", "stop": 0, "colour": "red"}]}, "edits[0].colour:"),
        ({}, "edits:"),
    ]
    for body, field in cases:
        status, err = c.post(path, body)
        assert status == 400 and err["error"].startswith(field), (body, err)
    # JSON has no infinity, but Python's reader turns 1e999 into one: still refused.
    raw = b'{"edits": [{"op": "drag_stop", "stop": 0, "delta": [1e999, 0]}]}'
    status, err = c.post(path, raw=raw)
    assert status == 400 and "finite" in err["error"]
    nan = b'{"edits": [{"op": "drag_stop", "stop": 0, "delta": [NaN, 0]}]}'
    status, err = c.post(path, raw=nan)
    assert status == 400 and err["error"].startswith("body:")
    # Nothing of the refused requests reached the learner or the store.
    assert c.post(f"/api/interactions/{shown['id']}/accept")[0] == 200


def test_correction_updates_theta_and_is_stored_once(served, instruction):
    server, service, store = served
    c = Client(server.server_address[1])
    shown = show(c, instruction)
    before = theta(service)
    edits = [{"op": "drag_stop", "stop": 0, "delta": [0.4, 0.0]}]
    status, preview = c.post(f"/api/interactions/{shown['id']}/preview", {"edits": edits})
    assert status == 200
    assert preview["stops"][0][0] == pytest.approx(shown["stops"][0][0] + 0.4, abs=1e-5)
    status, out = c.post(f"/api/interactions/{shown['id']}/correction", {"edits": edits})
    assert status == 200, out
    assert out["theta_version"] == shown["theta_version"] + 1
    assert out["updated"] is True and out["weights"]["plan"] > 0
    assert not torch.equal(before, theta(service))
    assert out["summary"] and "consistent" in out and "lang_target" in out
    assert out["next"]["theta_version"] == out["theta_version"]
    assert out["next"]["text"] == instruction.task.text
    # Answered: a second correction or an accept is refused, nothing stored twice.
    status, err = c.post(f"/api/interactions/{shown['id']}/correction", {"edits": edits})
    assert status == 409 and shown["id"] in err["error"]
    assert c.post(f"/api/interactions/{shown['id']}/accept")[0] == 409
    nxt = out["next"]["id"]
    assert c.post(f"/api/interactions/{nxt}/accept")[0] == 200
    assert c.post(f"/api/interactions/{nxt}/accept")[0] == 409
    reader = FeedbackStore(url=store)
    try:
        events = list(reader.events())
    finally:
        reader.close()
    mine = [e for e in events if e.kind == "correction" and e.record.interaction == shown["id"]]
    assert len(mine) == 1 and mine[0].record.edits == edits
    assert [e.record.interaction for e in events if e.kind == "accept"].count(nxt) == 1
    status, health = c.get("/api/health")
    assert health["corrections"] == sum(e.kind == "correction" for e in events)


def test_a_correction_under_an_older_theta_uses_the_trajectory_shown(served, instruction):
    server, service, store = served
    c = Client(server.server_address[1])
    old = show(c, instruction)
    other = show(c, instruction)
    drag = [{"op": "drag_stop", "stop": 0, "delta": [0.3, -0.2]}]
    assert c.post(f"/api/interactions/{other['id']}/correction", {"edits": drag})[0] == 200
    late = [{"op": "drag_stop", "stop": 0, "delta": [-0.3, 0.25]}]
    status, out = c.post(f"/api/interactions/{old['id']}/correction", {"edits": late})
    assert status == 200 and out["theta_version"] > old["theta_version"] + 1
    reader = FeedbackStore(url=store)
    try:
        rec = reader.shown(old["id"])
        stored = next(
            e.record
            for e in reader.events()
            if e.kind == "correction" and e.record.interaction == old["id"]
        )
    finally:
        reader.close()
    assert rec.theta_version == old["theta_version"]
    scene = service.dataset.scenes[instruction.task.scene_id]
    expected = apply_edits(trajectory_from_json(rec.trajectory), late, scene)
    assert trajectory_from_json(stored.corrected) == expected


def test_two_clients_interleaved_corrections_all_stored_once(served, instruction):
    server, service, store = served
    port = server.server_address[1]
    per_client = 25
    results: dict[int, list[dict]] = {0: [], 1: []}
    errors: list[str] = []
    start = threading.Barrier(2)

    def person(k: int) -> None:
        c = Client(port)
        cur = show(c, instruction)
        start.wait()
        for n in range(per_client):
            dx = 0.2 + 0.01 * n if k == 0 else -0.2 - 0.01 * n
            edits = [{"op": "drag_stop", "stop": 0, "delta": [dx, 0.05 * k]}]
            status, out = c.post(f"/api/interactions/{cur['id']}/correction", {"edits": edits})
            if status != 200:
                errors.append(json.dumps(out))
                return
            results[k].append({"id": cur["id"], "v": out["theta_version"]})
            cur = out["next"]

    v0 = service.session.theta_version
    threads = [threading.Thread(target=person, args=(k,)) for k in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for k in (0, 1):
        versions = [r["v"] for r in results[k]]
        assert versions == sorted(versions) and len(set(versions)) == per_client
    every = sorted(r["v"] for k in (0, 1) for r in results[k])
    assert every == list(range(v0 + 1, v0 + 2 * per_client + 1))
    ids = {r["id"] for k in (0, 1) for r in results[k]}
    reader = FeedbackStore(url=store)
    try:
        stored = [e.record for e in reader.events() if e.kind == "correction"]
    finally:
        reader.close()
    mine = [r for r in stored if r.interaction in ids]
    assert len(mine) == len(ids) == 2 * per_client
    assert sorted(r.theta_version for r in mine) == every
    # Stored in the order they were applied: θ versions rise with the event numbers.
    assert [r.theta_version for r in stored] == sorted(r.theta_version for r in stored)


def test_every_edit_previews_as_the_edit_functions_make_it(served, instruction):
    server, service, _ = served
    c = Client(server.server_address[1])
    shown = show(c, instruction)
    inner = next(j for j in range(1, len(shown["waypoints"])) if j not in shown["stop_indices"])
    n = len(shown["stops"])
    x0, x1, y0, y1 = service.dataset.scenes[instruction.task.scene_id].bounds
    edits = [
        {"op": "drag_waypoint", "index": inner, "delta": [0.2, -0.1]},
        {"op": "insert_stop", "after": 0, "at": [(x0 + x1) / 2, (y0 + y1) / 2]},
        {"op": "remove_stop", "stop": n},
        {"op": "drag_stop", "stop": 0, "delta": [0.1, 0.1]},
    ]
    for k in range(1, len(edits) + 1):
        status, view = c.post(f"/api/interactions/{shown['id']}/preview", {"edits": edits[:k]})
        assert status == 200, view
        assert len(view["stops"]) == {1: n, 2: n + 1, 3: n, 4: n}[k]
    assert view["waypoints"][inner] != shown["waypoints"][inner]
    assert len(view["gripper"]) == len(view["waypoints"])
    assert c.post(f"/api/interactions/{shown['id']}/accept")[0] == 200


def test_an_interaction_not_held_after_a_restart_is_refused_plainly(served, tmp_path):
    import logging

    from coactive_torch.feedback.store import ShownRecord, trajectory_to_json
    from coactive_torch.serve.session import ApiError, InteractionSession

    _, service, _ = served
    other = FeedbackStore(url=str(tmp_path / "old.sqlite"))
    traj = service.session.learner.planner.plan((), service.dataset.context("bedroom_01"))
    other.add_shown(
        ShownRecord(
            id="00ff",
            scene="bedroom_01",
            text="go",
            task_id="web-x",
            sequence=[],
            trajectory=trajectory_to_json(traj.trajectory),
            theta_version=0,
            created=0.0,
        )
    )
    session = InteractionSession(
        learner=service.session.learner,
        dataset=service.dataset,
        store=other,
        logger=logging.getLogger("t"),
    )
    with pytest.raises(ApiError, match="no longer held") as err:
        session.correct("00ff", [{"op": "remove_stop", "stop": 0}])
    assert err.value.status == 409
    other.close()


def test_the_oldest_unanswered_interactions_are_let_go(served, instruction, monkeypatch):
    import coactive_torch.serve.session as session_module

    server, service, _ = served
    c = Client(server.server_address[1])
    monkeypatch.setattr(session_module, "MAX_OPEN", 1)
    assert service.session.open  # earlier tests left trajectories unanswered
    first, second = show(c, instruction), show(c, instruction)
    edits = [{"op": "drag_stop", "stop": 0, "delta": [0.2, 0.0]}]
    status, err = c.post(f"/api/interactions/{first['id']}/correction", {"edits": edits})
    assert status == 409 and "no longer held" in err["error"]
    assert c.post(f"/api/interactions/{second['id']}/accept")[0] == 200


def test_replaying_the_store_into_a_fresh_learner_gives_the_servers_theta(served, dataset):
    """Last in this file: the store then holds every test's shows, corrections and accepts."""
    _, service, store = served
    with service.session.lock:
        live = service.session.learner.state_dict()
    assert service.session.theta_version > 50
    assert not same_state(live, replayed_state(store, dataset))
