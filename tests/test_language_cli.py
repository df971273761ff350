"""The ``python -m coactive_torch.language`` commands."""

from __future__ import annotations

import json
import pickle

import pytest
import torch
import yaml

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


def _instruction_file(path, source, ids, split):
    doc = yaml.safe_load(source.read_text())
    doc["split"] = split
    doc["instructions"] = [i for i in doc["instructions"] if i["id"] in ids]
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_evaluate_command_trains_and_evaluates_the_files_it_is_given(tmp_path, capsys):
    from coactive_torch.data.dataset import load_dataset
    from coactive_torch.world.paths import INSTRUCTIONS_DIR, SCENES_DIR

    train = _instruction_file(
        tmp_path / "mine_train.yaml", INSTRUCTIONS_DIR / "train.yaml", {"tr_007", "tr_016"}, "train"
    )
    held_out = _instruction_file(
        tmp_path / "mine_test.yaml", INSTRUCTIONS_DIR / "test.yaml", {"te_004"}, "test"
    )
    argv = ["evaluate", "--epochs", "3", "--scenes", str(SCENES_DIR), "--train", str(train)]
    assert main([*argv, "--instructions", str(held_out)]) == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert set(res) == {"untrained", "supervised", "dataset"}
    assert res["dataset"]["train"] == {"files": [str(train)], "n": 2}
    assert res["dataset"]["evaluated"] == {"files": [str(held_out)], "n": 1}
    ds = load_dataset(SCENES_DIR, [train, held_out])
    assert res["dataset"]["fingerprint"] == ds.fingerprint()
    ds.close()
    # The perceptron learned from its two sentences (both misread untrained).
    assert res["untrained"]["train_ied"] < res["supervised"]["train_ied"]
    # A file given for both is refused by name.
    assert main([*argv, "--instructions", str(train)]) == 2
    assert "--instructions: also given as --train" in capsys.readouterr().err


def test_ground_text_may_start_with_a_dash(capsys):
    assert main(["ground", "- put the mug on the side table", "--scene", "living_room_01"]) == 0
    out = capsys.readouterr().out
    assert "text: '- put the mug on the side table'" in out
    assert main(["ground", "--scene", "living_room_01", "-k", "2", "--- mug pls"]) == 0
    out = capsys.readouterr().out
    assert "text: '--- mug pls'" in out and " 2. " in out and " 3. " not in out
    # After the conventional "--", the text is the text, whatever it starts with.
    assert main(["ground", "--scene", "living_room_01", "--", "-put the mug away"]) == 0
    assert "text: '-put the mug away'" in capsys.readouterr().out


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


def test_ground_says_what_it_did_not_understand_and_exits_0(capsys):
    assert main(["ground", "feed the cat", "--scene", "kitchen_01"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    res = json.loads(lines[-1])
    assert res["understood"] is False and "cat" in res["unknown_words"]
    assert res["candidates"][0]["sequence"] == []
    assert any(line.startswith("not understood: ") and "cat" in line for line in lines)
    assert main(["ground", "open the fridge", "--scene", "kitchen_01"]) == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert res["understood"] is True and res["unknown_words"] == []
    assert res["candidates"][0]["sequence"][-1].startswith("OPEN(fridge")


def test_ground_answers_a_condition_that_does_not_hold_with_its_reason(capsys):
    # living_room_03: the tv is off.
    assert main(["ground", "if the tv is on, turn it off", "--scene", "living_room_03"]) == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert res["understood"] is True and res["unknown_words"] == []
    assert res["candidates"][0]["sequence"] == []
    assert "tv_1 is off" in res["reason"]
    assert main(["ground", "if the tv is off, turn it on", "--scene", "living_room_03"]) == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert res["understood"] is True and res["candidates"][0]["sequence"][-1] == "TURN_ON(tv_1)"
