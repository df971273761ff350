"""The instruction dataset: sizes, split, executability, coverage and variety of phrasing."""

from __future__ import annotations

import re
from collections import Counter

from coactive_torch.world.domain import Domain


def words(text: str) -> list[str]:
    return re.findall(r"[a-z']+", text.lower())


def test_split_sizes_and_unique_ids(dataset):
    # 60 instructions of every kind and 18 ambiguous ones (tests/test_ambiguous_data.py).
    assert len(dataset.train) == 78 and len(dataset.test) == 30
    ids = [i.id for i in dataset.train + dataset.test]
    assert len(set(ids)) == len(ids)


def test_every_gold_sequence_is_executable_and_names_existing_objects(dataset):
    for ins in dataset.train + dataset.test:
        scene = dataset.scenes[ins.task.scene_id]
        for step in ins.gold:
            for oid in step.action.objects:
                assert scene.has(oid), (ins.id, oid)
            assert len(step.goal) == (2 if step.action.name == "NAVIGATE" else 3)
        assert Domain(scene).check(ins.gold_sequence) == [], ins.id
        # Gold sequences are domain-complete: completing them again changes nothing.
        assert Domain(scene).complete(ins.gold_sequence) == ins.gold_sequence, ins.id


def test_test_split_has_unseen_scenes_and_phrasings(dataset):
    train_scenes = {i.task.scene_id for i in dataset.train}
    test_scenes = {i.task.scene_id for i in dataset.test}
    assert len(test_scenes - train_scenes) >= 3
    train_vocab = {w for i in dataset.train for w in words(i.task.text)}
    with_new_words = [i for i in dataset.test if set(words(i.task.text)) - train_vocab]
    assert len(with_new_words) >= 20


def test_coverage_of_phenomena(dataset):
    tags = Counter(t for i in dataset.train + dataset.test for t in i.tags)
    for tag, least in {
        "navigation": 15,
        "multi_step": 45,
        "synonym": 20,
        "attribute": 10,
        "spatial_relation": 8,
        "missing_step": 10,
        "sequencing": 8,
        "chatty": 8,
    }.items():
        assert tags[tag] >= least, (tag, tags[tag])
    for split in (dataset.train, dataset.test):
        kinds = Counter(a.name for i in split for a in i.gold_sequence)
        assert {"NAVIGATE", "PICK", "PLACE", "OPEN"} <= set(kinds)
        assert any(len(i.gold) == 1 for i in split), "simple navigation in every split"
        assert any(len(i.gold) >= 6 for i in split), "long household tasks in every split"
    # Missing steps are really missing from the text: OPEN appears in the gold without "open" in the
    # words.
    implicit = [
        i
        for i in dataset.train + dataset.test
        if any(a.name == "OPEN" for a in i.gold_sequence) and "open" not in words(i.task.text)
    ]
    assert len(implicit) >= 10


def test_phrasing_is_not_one_template(dataset, vocab):
    texts = [i.task.text for i in dataset.train + dataset.test]
    content = {w for c in vocab.categories.values() for w in c.name.split()}
    content |= {v for vals in vocab.attributes.values() for v in vals}

    def template(t: str) -> str:
        return " ".join("X" if w in content else w for w in words(t))

    templates = Counter(template(t) for t in texts)
    assert max(templates.values()) <= 2, templates.most_common(3)
    openings = Counter(words(t)[0] for t in texts)
    assert len(openings) >= 25, openings.most_common(10)
    lengths = [len(words(t)) for t in texts]
    assert min(lengths) <= 3 and max(lengths) >= 18


def test_end_can_measure_planning_preferences(dataset):
    """Some single navigations end where the user's θ* stops and the engineering default does not.

    Without such instructions END would measure grounding only (the planner's default already
    ends at every other gold goal), and a planning-only learner could not improve it.
    """
    import yaml

    from coactive_torch.feedback.persona import persona_weights
    from coactive_torch.learning.factory import make_planner
    from coactive_torch.metrics.spatial import end_distance, end_success
    from coactive_torch.planning.cost.plan_cost import PlanCost
    from coactive_torch.world.paths import CONF_DIR
    from coactive_torch.world.robot import default_robot

    robot = default_robot()
    default = make_planner(seed=0)
    star = make_planner(seed=0)
    persona = yaml.safe_load((CONF_DIR / "persona" / "considerate.yaml").read_text())
    theta = persona_weights(name=persona["name"], theta=persona["theta"])
    star.cost = PlanCost(theta)
    for split, least in ((dataset.train, 3), (dataset.test, 2)):
        n = 0
        for ins in split:
            if len(ins.gold) != 1:
                continue
            ctx = dataset.context(ins.task.scene_id)
            d_default = end_distance(
                default.plan(ins.gold_sequence, ctx).trajectory, ins.final_goal, robot
            )
            d_star = end_distance(
                star.plan(ins.gold_sequence, ctx).trajectory, ins.final_goal, robot
            )
            n += int(
                not end_success(d_default, ins.final_goal) and end_success(d_star, ins.final_goal)
            )
        assert n >= least, (n, least)


WILD_CLASSES = {
    "typo",
    "unknown_synonym",
    "relation",
    "conditional",
    "plural",
    "noun_as_verb",
    "negation",
    "landmark_less",
    "verb_as_noun",
    "chatty",
    "terse",
    "out_of_vocabulary",
}


def test_the_wild_set_is_held_out_and_covers_every_class(scenes):
    """``wild.yaml``: ≥ 80 instructions, every class, ≥ 12 empty golds, none seen in training.

    Its goals are checked with the rest of the data by the slow ``data check`` test.
    """
    from coactive_torch.data.instructions import load_instruction_file
    from coactive_torch.world.paths import INSTRUCTIONS_DIR

    wild = load_instruction_file(INSTRUCTIONS_DIR / "wild.yaml")
    assert len(wild) >= 80
    assert {i.split for i in wild} == {"test"} and all(i.id.startswith("wi_") for i in wild)
    tags = Counter(t for i in wild for t in i.tags)
    assert all(tags[c] >= 5 for c in WILD_CLASSES), tags
    assert all(i.tags & WILD_CLASSES for i in wild)
    assert sum(not i.gold for i in wild) >= 12
    oov = [i for i in wild if "out_of_vocabulary" in i.tags]
    assert len(oov) >= 12 and all(not i.gold for i in oov)
    for ins in wild:
        scene = scenes[ins.task.scene_id]
        assert Domain(scene).check(ins.gold_sequence) == [], ins.id
        assert Domain(scene).complete(ins.gold_sequence) == ins.gold_sequence, ins.id
    seen = {
        " ".join(words(i.task.text))
        for f in ("train.yaml", "test.yaml")
        for i in load_instruction_file(INSTRUCTIONS_DIR / f)
    }
    texts = [" ".join(words(i.task.text)) for i in wild]
    assert not set(texts) & seen, sorted(set(texts) & seen)
    assert len(set(texts)) == len(texts)
