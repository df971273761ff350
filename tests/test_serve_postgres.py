"""The correction app on a lab's PostgreSQL: a real cluster, the server, replay equals live."""

from __future__ import annotations

import pytest

from coactive_torch.feedback.store import FeedbackStore
from tests.postgres_server import missing_reason, postgres_cluster
from tests.serve_helpers import Client, running_server
from tests.test_replay import replayed_state, same_state


@pytest.mark.slow
def test_the_server_on_postgresql_stores_and_replays(tmp_path, dataset):
    reason = missing_reason()
    if reason:
        pytest.skip(reason)
    ins = next(i for i in dataset.train if i.task.id == "tr_002")
    with postgres_cluster() as url:
        with running_server(url, dataset, checkpoint_dir=str(tmp_path / "ck")) as (server, svc):
            c = Client(server.server_address[1])
            status, cur = c.post(
                "/api/interactions", {"scene": ins.task.scene_id, "text": ins.task.text}
            )
            assert status == 200
            for n in range(3):
                edits = [{"op": "drag_stop", "stop": 0, "delta": [0.3, 0.1 * n]}]
                status, out = c.post(f"/api/interactions/{cur['id']}/correction", {"edits": edits})
                assert status == 200 and out["theta_version"] == n + 1
                cur = out["next"]
            assert c.post(f"/api/interactions/{cur['id']}/accept")[0] == 200
            status, err = c.post(f"/api/interactions/{cur['id']}/accept")
            assert status == 409 and cur["id"] in err["error"]
            live = svc.session.learner.state_dict()
        reader = FeedbackStore(url=url, create=False)
        assert reader.counts() == {"shown": 4, "corrections": 3, "accepts": 1, "last_event": 8}
        reader.close()
        assert not same_state(live, replayed_state(url, dataset))
