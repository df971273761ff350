"""Tokens, the seed lexicon, CCG categories/combinators and the chart parser."""

from __future__ import annotations

import pytest
from test_language_fixtures import kitchen, seq, task  # noqa: F401  (fixture)

from coactive_torch.language import LanguageGrounder
from coactive_torch.language import semantics as sm
from coactive_torch.language.categories import combinations, combine_semantics, parse_cat
from coactive_torch.language.lexicon import Lexicon
from coactive_torch.language.tokens import tokenize


@pytest.fixture(scope="module")
def grounder():
    return LanguageGrounder()


def test_tokens_are_lemmatised_by_simplemma_and_contractions_split():
    toks = tokenize("Grabbing the mugs, then it's done!")
    assert [t.lemma for t in toks] == ["grab", "the", "mug", ",", "then", "it", "do"]
    assert [t.surface for t in tokenize("Don't drop it.")] == ["do", "drop", "it"]
    assert tokenize("   ?! ") == []
    # a dash between words separates clauses as a comma does; a hyphen in a word does not
    dashed = "wipe the desk - mug and cup to the shelf \u2014 thanks"
    assert [t.surface for t in tokenize(dashed)] == (
        ["wipe", "the", "desk", ",", "mug", "and", "cup", "to", "the", "shelf", ",", "thanks"]
    )
    assert [t.surface for t in tokenize("the t-shirt")] == ["the", "t", "shirt"]


def test_seed_lexicon_has_canonical_names_not_synonyms(vocab):
    lx = Lexicon(vocab)
    assert lx.is_known("sofa") and lx.is_known("fridge") and lx.is_known("blue")
    for word in ("couch", "refrigerator", "grab", "fetch", "telly", "beside"):
        assert not lx.is_known(word), word
    nouns = {e.seed[0] for es in lx.entries.values() for e in es if e.cls == "noun"}
    assert nouns == set(vocab.categories)
    # multi-word canonical names are single entries
    assert any(e.seed == ("coffee_table",) for e in lx.entries[("coffee", "table")])


def test_categories_parse_and_print():
    c = parse_cat("(S/PP)/NP")
    assert str(c) == "(S/PP)/NP" and c.arg is parse_cat("NP") and c.res is parse_cat("S/PP")
    assert parse_cat("(S/PP)/NP") is c  # interned
    with pytest.raises(ValueError):
        parse_cat("(S/PP")
    with pytest.raises(ValueError):
        parse_cat("Q/NP")


def test_combinators():
    S, NP, N = parse_cat("S"), parse_cat("NP"), parse_cat("N")
    assert ("fapp", S) in combinations(parse_cat("S/NP"), NP)
    assert ("bapp", N) in combinations(N, parse_cat("N\\N"))
    assert ("fcomp", parse_cat("S/NP")) in combinations(parse_cat("S/S"), parse_cat("S/NP"))
    conj = combinations(parse_cat("CONJ"), S)
    assert conj and conj[0][0] == "conj" and conj[0][1].conj
    assert ("coord", S) in combinations(S, conj[0][1])
    assert combinations(NP, NP) == ()
    # semantics follow: forward application of a verb saturates into a clause
    verb = sm.Verb(sm.Word("open", "verb", (0, 1), ("open",)), "S/NP")
    ref = sm.Ref(nouns=(sm.Word("fridge", "noun", (1, 2), ("fridge",)),), span=(1, 2))
    plan = combine_semantics("fapp", verb, ref)
    assert isinstance(plan, sm.Plan) and plan.clauses[0].args == (ref,)
    # composition: (then ∘ open)(the fridge) = open(the fridge)
    then = sm.Seq(sm.Word("then", "seq", (0, 1), ("then",)))
    assert combine_semantics("fcomp", then, verb).apply(ref) == plan


def _root(grounder, ctx, text):
    parsed = grounder._lex(text)
    theta = grounder._weights_np()
    roots = grounder._parse(parsed, grounder.scene_features(ctx.scene), theta, {})
    return roots[0], [t.surface for t in parsed.tokens]


@pytest.mark.parametrize(
    "text, n_clauses",
    [
        ("go to the fridge then open it", 2),
        ("go to the fridge, open it and take the apple", 3),
        ("first open the fridge, after that take the apple", 2),
        ("open the fridge. take the apple.", 2),
    ],
)
def test_chart_parses_multi_clause_instructions(grounder, kitchen, text, n_clauses):  # noqa: F811
    root, toks = _root(grounder, kitchen, text)
    assert isinstance(root.sem, sm.Plan) and len(root.sem.clauses) == n_clauses
    tree = root.tree(toks)
    assert "⊢" in tree and ("coord" in root.rules() or "discourse" in root.rules())


def test_ordering_words_reorder_clauses(grounder, kitchen):  # noqa: F811
    before = grounder.ground(
        task("before you take the apple, open the fridge"), kitchen
    ).best.sequence
    after = grounder.ground(
        task("after you open the fridge, take the apple"), kitchen
    ).best.sequence
    want = seq("NAVIGATE(fridge_1) OPEN(fridge_1) PICK(apple_1)")
    assert before == want and after == want


def test_word_order_matters_not_keywords(grounder, kitchen):  # noqa: F811
    # The blue mug stands on the counter (WordNet: a counter is a kind of table).
    a = grounder.ground(task("put the blue mug on the table"), kitchen).best.sequence
    b = grounder.ground(task("put the blue mug in the sink"), kitchen).best.sequence
    assert a[-1] == seq("PLACE(mug_1,on,dining_table_1)")[0]
    assert b[-1] == seq("PLACE(mug_1,in,sink_1)")[0]
    # the same words in another construction: a post-nominal modifier picks the referent
    c = grounder.ground(task("pick up the cup on the table"), kitchen).best.sequence
    d = grounder.ground(task("pick up the cup next to the sink"), kitchen).best.sequence
    assert c[-1] == seq("PICK(cup_2)")[0] and d[-1] == seq("PICK(cup_1)")[0]


def test_particle_verbs_and_coordinated_objects(grounder, kitchen):  # noqa: F811
    assert grounder.ground(task("turn the lamp on"), kitchen).best.sequence == seq(
        "NAVIGATE(lamp_1) TURN_ON(lamp_1)"
    )
    got = grounder.ground(
        task("take the blue mug and the red mug and put them in the sink"), kitchen
    ).best.sequence
    assert got == seq(
        "NAVIGATE(mug_1) PICK(mug_1) NAVIGATE(sink_1) PLACE(mug_1,in,sink_1) "
        "NAVIGATE(mug_2) PICK(mug_2) NAVIGATE(sink_1) PLACE(mug_2,in,sink_1)"
    )


def test_counted_phrases_and_put_back(grounder, kitchen):  # noqa: F811
    two = grounder.ground(task("put the two mugs in the sink"), kitchen).best.sequence
    assert [a for a in two if a.name == "PLACE"] == list(
        seq("PLACE(mug_2,in,sink_1) PLACE(mug_1,in,sink_1)")
    ) or [a for a in two if a.name == "PLACE"] == list(
        seq("PLACE(mug_1,in,sink_1) PLACE(mug_2,in,sink_1)")
    )
    back = grounder.ground(
        task("pick up the red mug, put it in the sink, then put it back"), kitchen
    ).best.sequence
    assert back[-1] == seq("PLACE(mug_2,on,dining_table_1)")[0]


@pytest.mark.slow  # grounds the whole dataset twice (~10 s)
def test_the_parsers_meaning_memo_never_changes_a_grounding(dataset):
    """A parser builds each meaning once and shares it with later parses: the test split and half
    the train split, grounded under two θ, gives the same k-best lists, scores, probabilities and
    derivations from a parser that has parsed everything before as from a fresh one."""
    import torch

    warm = LanguageGrounder()
    items = list(dataset.train)[::2] + list(dataset.test)
    for ins in items:
        warm.ground(ins.task, dataset.context(ins.task.scene_id), k=5)
    for perturb in (0.0, 0.3):
        theta = perturb * torch.sin(torch.arange(warm.theta.numel(), dtype=warm.theta.dtype))
        with torch.no_grad():
            warm.theta.copy_(theta)
        for ins in items[::-1]:  # the other order, too
            ctx = dataset.context(ins.task.scene_id)
            fresh = LanguageGrounder()  # has parsed nothing
            with torch.no_grad():
                fresh.theta.copy_(theta)
            fresh.clear_memo()
            a = fresh.ground(ins.task, ctx, k=5)
            fresh.clear_memo()
            b = warm.ground(ins.task, ctx, k=5)
            assert [(g.sequence, g.score, g.probability, g.derivation) for g in a.candidates] == [
                (g.sequence, g.score, g.probability, g.derivation) for g in b.candidates
            ], ins.id
    assert len(warm.parser._combined) > 1000  # the memo was used


def test_a_noun_used_as_a_verb_puts_the_object_in_or_on_what_it_names(grounder, kitchen):  # noqa: F811
    # Held-out phrasings: the noun's category decides in (a container) or on (a surface).
    assert grounder.ground(task("sink the blue mug"), kitchen).best.sequence == seq(
        "NAVIGATE(mug_1) PICK(mug_1) NAVIGATE(sink_1) PLACE(mug_1,in,sink_1)"
    )
    assert (
        grounder.ground(task("counter the apple"), kitchen).best.sequence[-1]
        == seq("PLACE(apple_1,on,counter_1)")[0]
    )
    parsed = grounder._lex("sink the blue mug")
    assert any(lx.word.cls == "denominal" and lx.cat == "S/NP" for lx in parsed.lexical)
    # A noun that cannot hold things is not read as a verb ("mug the cup" is no request).
    assert not any(lx.word.cls == "denominal" for lx in grounder._lex("mug the cup").lexical)


@pytest.fixture(scope="module")
def shipped():
    """The shipped scenes (read once)."""
    from coactive_torch.world.paths import SCENES_DIR
    from coactive_torch.world.scene_io import load_scenes

    return load_scenes(SCENES_DIR)


def _ground_in(shipped, scene_id: str, text: str):
    from coactive_torch.language import SeedGrounder
    from coactive_torch.world.context import SceneContext

    return SeedGrounder().ground(task(text, scene_id), SceneContext(shipped[scene_id]))


def test_a_verbless_conjunct_reuses_the_verb_before_it(shipped):
    # gapping: "and [put] the white one on the dining table"; "one" is the white mug
    r = _ground_in(
        shipped, "kitchen_05", "put the red mug in the sink and the white one on the dining table"
    )
    assert r.best.sequence == seq(
        "NAVIGATE(mug_3) PICK(mug_3) NAVIGATE(sink_1) PLACE(mug_3,in,sink_1) "
        "NAVIGATE(mug_2) PICK(mug_2) NAVIGATE(dining_table_1) PLACE(mug_2,on,dining_table_1)"
    )


def test_one_stands_for_the_noun_of_the_phrase_in_the_same_role(shipped):
    # "the yellow one" is the yellow box, not the (yellow) banana
    r = _ground_in(
        shipped,
        "kitchen_05",
        "move the red box to the counter and the yellow one to the kitchen island",
    )
    placed = [a for a in r.best.sequence if a.name == "PLACE"]
    assert [(a.args[0], a.args[2]) for a in placed] == [
        ("box_1", "counter_2"),
        ("box_2", "kitchen_island_1"),
    ]


def test_one_anaphora_and_gapping_are_rules_of_the_meanings():
    from coactive_torch.language.anaphora import resolve_one_anaphora

    def word(key, cls, at, seed=()):
        return sm.Word(key, cls, (at, at + 1), seed)

    put = word("put", "verb", 0, ("place",))
    mug = sm.Ref(nouns=(word("mug", "noun", 2, ("mug",)),), span=(1, 3), det="the")
    sink = sm.PP(word("in", "rel", 3, ("in",)), sm.Ref(nouns=(word("sink", "noun", 5),)))
    one = sm.Ref(adjs=(word("white", "adj", 8, ("white",)),), span=(7, 10), det="the")
    table = sm.PP(word("on", "rel", 10, ("on",)), sm.Ref(nouns=(word("table", "noun", 12),)))
    left = sm.Plan((sm.Clause(put, "(S/PP)/NP", (mug, sink)),))
    gapped = sm.verbless(one).apply(table)
    plan = sm.coordinate(left, sm.Conjoined(word("and", "conj", 6), gapped))
    second = plan.clauses[1]
    assert second.verb == put and second.syntax == "(S/PP)/NP"  # the verb before the gap
    resolved = resolve_one_anaphora(plan).clauses[1].args[0]
    assert [w.key for w in resolved.nouns] == ["mug"]  # the theme's noun, not the goal's
    assert resolved.nouns[0].span == (9, 10) and resolved.adjs == one.adjs
    assert resolve_one_anaphora(left) is left  # nothing to resolve: the same plan
