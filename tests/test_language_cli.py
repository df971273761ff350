"""The ``python -m coactive_torch.language`` commands."""

from __future__ import annotations

import json
import pickle

import pytest
import torch

from coactive_torch.language.__main__ import main


def test_ground_command_prints_the_k_best(capsys):
    assert (
        main(["ground", "--scene", "living_room_01", "-k", "3", "put the mug on the side table"])
        == 0
    )
    out = capsys.readouterr().out.splitlines()
    ranked = [line for line in out if line.strip()[:2].strip().rstrip(".").isdigit()]
    assert len(ranked) == 3
    assert "PLACE(mug_1,on,side_table_1)" in ranked[0]


def test_ground_command_reports_bad_scene_and_empty_text(capsys):
    assert main(["ground", "--scene", "no_such_scene", "go"]) == 2
    assert "no scene" in capsys.readouterr().err
    assert main(["ground", "--scene", "living_room_01", ""]) == 0
    assert "empty instruction" in capsys.readouterr().out


def test_evaluate_command_last_line_is_json(capsys, monkeypatch, vocab):
    from test_language_fixtures import kitchen_scene, seq, task

    import coactive_torch.data.dataset as dataset_mod
    from coactive_torch.data.instructions import GoldStep, LabeledInstruction

    def lab(text, gold, split):
        return LabeledInstruction(task(text), tuple(GoldStep(a, ()) for a in seq(gold)), split)

    scene = kitchen_scene(vocab)
    train = [
        lab("go to the couch", "NAVIGATE(sofa_1)", "train"),
        lab("grab the blue mug", "NAVIGATE(mug_1) PICK(mug_1)", "train"),
    ]
    test = [
        lab("grab the red mug", "NAVIGATE(mug_2) PICK(mug_2)", "test"),
        lab("head to the couch", "NAVIGATE(sofa_1)", "test"),
    ]
    small = dataset_mod.Dataset(scenes={scene.id: scene}, train=train, test=test, vocab=vocab)
    monkeypatch.setattr(dataset_mod, "load_dataset", lambda: small)
    assert main(["evaluate", "--epochs", "3"]) == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    res = json.loads(last)
    assert set(res) == {"untrained", "supervised"}
    assert res["supervised"]["train_ied"] == 100.0 > res["untrained"]["train_ied"]
    assert res["supervised"]["ied"] > res["untrained"]["ied"]  # couch and grab transfer


def test_ground_command_refuses_bad_checkpoints_and_counts(tmp_path, capsys):
    random_bytes = tmp_path / "random.pt"
    random_bytes.write_bytes(bytes(range(256)) * 8)
    a_pickle = tmp_path / "evil.pt"
    a_pickle.write_bytes(pickle.dumps({"theta": object()}))
    not_a_dict = tmp_path / "list.pt"
    torch.save([1, 2], not_a_dict)
    nan = tmp_path / "nan.pt"
    torch.save({"theta": torch.tensor([float("nan")])}, nan)
    for bad, problem in (
        (random_bytes, "not a saved state dict"),
        (a_pickle, "not a saved state dict"),
        (not_a_dict, "expected a LanguageGrounder state dict"),
        (nan, "NaN or inf"),
        (tmp_path / "missing.pt", "not a saved state dict"),
    ):
        code = main(["ground", "--scene", "living_room_01", "--checkpoint", str(bad), "go"])
        err = capsys.readouterr().err
        assert code == 2 and problem in err and str(bad) in err, err
    for k in ("0", "-5"):
        with pytest.raises(SystemExit) as exit_info:
            main(["ground", "--scene", "living_room_01", "-k", k, "go"])
        assert exit_info.value.code == 2
