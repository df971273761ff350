"""``python -m coactive_torch.feedback export``: every correction and accept as a JSON line."""

from __future__ import annotations

import json

from coactive_torch.feedback.__main__ import main
from coactive_torch.feedback.store import AcceptRecord, FeedbackStore, trajectory_from_json
from tests.test_feedback_store import correction, shown, trajectory


def test_export_writes_one_line_per_answer_with_what_was_shown(tmp_path, capsys):
    url = str(tmp_path / "fb.sqlite")
    store = FeedbackStore(url=url)
    store.add_shown(shown(1))
    store.add_shown(shown(2, version=0))
    store.add_correction(correction(2, 1))
    store.add_accept(AcceptRecord(interaction="0001", theta_version=1, created=4.0))
    store.add_shown(shown(3, version=1))  # not answered: not exported
    store.close()
    out = tmp_path / "corrections.jsonl"
    assert main(["export", f"store={url}", "--out", str(out)]) == 0
    assert json.loads(capsys.readouterr().out) == {
        "out": str(out),
        "corrections": 1,
        "accepts": 1,
    }
    lines = [json.loads(x) for x in out.read_text().splitlines()]
    assert [(x["kind"], x["interaction"], x["event"]) for x in lines] == [
        ("correction", "0002", 3),
        ("accept", "0001", 4),
    ]
    c = lines[0]
    assert c["scene"] == "bedroom_01" and c["text"] == "switch off the lamp"
    assert c["edits"] == correction(2, 1).edits and c["theta_version"] == 1
    assert trajectory_from_json(c["shown"]) == trajectory(2)
    assert trajectory_from_json(c["corrected"]) == trajectory(102)


def test_export_of_a_missing_store_is_a_clear_error(tmp_path, capsys):
    missing = tmp_path / "nope.sqlite"
    assert main(["export", f"store={missing}", "--out", str(tmp_path / "x.jsonl")]) == 2
    assert "nope.sqlite" in capsys.readouterr().err
    assert not missing.exists()  # an export never creates a store
