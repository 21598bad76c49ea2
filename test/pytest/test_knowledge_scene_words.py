"""The bag of words over a sliding window (paper Eq. 1) and knowledge_node's core logic."""
import os
import shutil

import pytest

from bala.knowledge import GraphStore, KnowledgeGraph, NOUN, SCENE, VERB, build
from bala.knowledge.bow import SlidingBagOfWords
from bala.knowledge.scene_words import ASSOCIATED, NS, BadInput, SceneWordsCore, SceneWordsParams, node_position

FIXTURES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "knowledge")
T0 = 1000 * NS  # a frame stamp, ns
FRAME = NS // 10


def test_bag_scores_frequency_times_confidence():
    bag = SlidingBagOfWords(window=1.0, min_confidence=0.1, min_score=0.0, max_words=10)
    bag.add(0.1, {1: 0.9, 2: 0.5})
    bag.add(0.2, {1: 0.7, 3: 0.05})   # 3 is below min_confidence: not counted
    bag.add(0.3, {1: 0.8, 2: 0.5})
    assert bag.words(0.3) == [(1, pytest.approx(0.8)), (2, pytest.approx(1.0 / 3))]


def test_bag_window_slides_and_limits():
    bag = SlidingBagOfWords(window=1.0, min_confidence=0.0, min_score=0.3, max_words=1)
    for k in range(20):
        bag.add(k * 0.1, {1: 1.0} if k < 10 else {2: 1.0})
    assert len(bag) == 10  # frames in (0.9, 1.9]
    assert bag.words(1.9) == [(2, pytest.approx(1.0))]  # word 1 left the window
    assert bag.words(1.0) == [(2, pytest.approx(1.0))]  # max_words=1, 2 (10 frames) beats 1 (none left)
    assert not bag.add(0.5, {3: 1.0})  # older than the window: dropped
    assert bag.add(1.85, {1: 1.0}) and len(bag) == 11  # late but inside: kept in stamp order
    assert bag.add(1.85, {2: 0.5}) and len(bag) == 11  # same stamp: replaced
    assert [f.stamp for f in bag.frames_until(1.9)] == sorted(f.stamp for f in bag.frames_until(1.9))


@pytest.fixture(scope="module")
def built_db(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("kg") / "knowledge.db")
    graph_store = GraphStore(path)
    build.build_graph(graph_store, build.read_clips(FIXTURES), log=lambda m: None)
    graph_store.close()
    return path


@pytest.fixture
def core(built_db, tmp_path):
    path = str(tmp_path / "knowledge.db")
    shutil.copy(built_db, path)
    graph = KnowledgeGraph.open(path)
    yield SceneWordsCore(graph, SceneWordsParams(window=1.0), build.wordnet_links_for(build.BuildParams()))
    graph.close()


def frame(core, k, nouns, verbs):
    """Feeds frame k (nouns, then verbs) and returns every output it caused."""
    stamp = T0 + k * FRAME
    out, _ = core.on_candidates(NOUN, stamp, list(range(len(nouns))), list(nouns), list(nouns.values()))
    out2, _ = core.on_candidates(VERB, stamp, list(range(len(verbs))), list(verbs), list(verbs.values()))
    return out + out2


def test_one_output_per_frame_with_window_stamps(core):
    outputs = []
    for k in range(15):
        outputs += frame(core, k, {"table": 0.9, "cloth": 0.6}, {"wipe": 0.8})
    assert len(outputs) == 15
    last = outputs[-1]
    assert last.stamp == last.window_end == T0 + 14 * FRAME
    assert last.window_start == T0 + 5 * FRAME  # (end - 1 s, end]: 10 frames
    assert outputs[0].window_start == T0
    g = core.graph
    by_kind = {(e.kind, e.word): e for e in last.entries}
    assert by_kind[(NOUN, "table")].weight == pytest.approx(0.9)
    assert by_kind[(NOUN, "table")].id == g.lookup(NOUN, "table")  # graph ids, not vocabulary ids
    assert by_kind[(VERB, "wipe")].weight == pytest.approx(0.8)
    associated = [e for e in last.entries if e.kind == ASSOCIATED]
    assert associated and len(associated) <= core.params.max_associated
    assert "clean" in [e.word for e in associated] and "desk" in [e.word for e in associated]
    assert all(0.0 < e.weight <= 1.0 for e in last.entries)
    assert not {e.id for e in associated} & {e.id for e in last.entries if e.kind != ASSOCIATED}


def test_late_verbs_do_not_stop_the_output(core):
    stamp = T0
    out, _ = core.on_candidates(NOUN, stamp, [0], ["table"], [0.9])
    assert out == []  # waiting for the frame's verbs
    out, _ = core.on_candidates(NOUN, stamp + FRAME, [0], ["table"], [0.9])
    assert [o.stamp for o in out] == [stamp]  # superseded: published without verbs
    out, _ = core.on_candidates(VERB, stamp, [0], ["wipe"], [0.9])  # late verbs of frame 0
    assert out == []
    out, _ = core.on_candidates(VERB, stamp + FRAME, [0], ["wipe"], [0.9])
    assert [o.stamp for o in out] == [stamp + FRAME]
    assert ("wipe", VERB) in [(e.word, e.kind) for e in out[0].entries]
    core.params.require_verbs = False
    out, _ = core.on_candidates(NOUN, stamp + 2 * FRAME, [0], ["table"], [0.9])
    assert [o.stamp for o in out] == [stamp + 2 * FRAME]


@pytest.mark.parametrize("bad", [
    dict(confidences=[float("nan")]),
    dict(confidences=[1.5]),
    dict(confidences=[0.5, 0.5]),          # lengths differ
    dict(words=["Table!"]),                # not a lemma
    dict(words=[""]),
    dict(stamp=0),
    dict(kind=7),
])
def test_bad_candidates_are_refused_and_change_nothing(core, bad):
    frame(core, 0, {"table": 0.9}, {"wipe": 0.8})
    before = (core.last_output, len(core.graph), len(core._bags[NOUN]))
    message = dict(kind=NOUN, stamp=T0 + FRAME, ids=[0], words=["table"], confidences=[0.5])
    message.update(bad)
    with pytest.raises(BadInput):
        core.on_candidates(**message)
    assert (core.last_output, len(core.graph), len(core._bags[NOUN])) == before


def test_unknown_words_are_added_or_refused(core):
    assert core.graph.lookup(NOUN, "broom") is None
    frame(core, 0, {"broom": 0.9}, {"sweep": 0.8})
    broom = core.graph.lookup(NOUN, "broom")
    assert broom is not None and core.graph.lookup(VERB, "sweep") is not None
    assert core.graph.neighbours(core.graph.lookup(VERB, "sweep"))  # WordNet links: sweep ~ wipe, clean
    core.params.add_unknown_words = False
    with pytest.raises(BadInput, match="mop"):
        core.on_candidates(NOUN, T0 + FRAME, [0, 1], ["table", "mop"], [0.5, 0.5])
    assert core.graph.lookup(NOUN, "mop") is None


def test_clock_going_back_restarts_the_window(core):
    for k in range(5):
        frame(core, 100 + k, {"table": 0.9}, {"wipe": 0.8})
    out, reset = core.on_candidates(NOUN, T0, [0], ["door"], [0.9])
    assert reset and len(core._bags[NOUN]) == 1 and len(core._bags[VERB]) == 0


def test_learn_scene_from_the_window_and_its_name(core):
    for k in range(10):
        frame(core, k, {"table": 0.9, "cloth": 0.5}, {"wipe": 0.8})
    scene_id, links, note = core.learn_scene("wipe_table")
    g = core.graph
    assert g.node(scene_id).kind == SCENE
    table, wipe, cloth = g.lookup(NOUN, "table"), g.lookup(VERB, "wipe"), g.lookup(NOUN, "cloth")
    assert links[table] == pytest.approx(1.0) and links[wipe] == pytest.approx(1.0)  # name words: weight 1
    assert links[cloth] == pytest.approx(0.5)  # window score
    assert not any(g.node(i).kind == SCENE for i in links)
    # the scene is a Q column, not a state: windows do not publish it (nor reach words through it)
    out = frame(core, 10, {"table": 0.9, "cloth": 0.5}, {"wipe": 0.8})
    assert "wipe_table" not in [e.word for e in out[-1].entries]


def test_transfer_prior_for_a_new_label(core):
    """"clean_floor" reaches the learned wipe_table scene through clean ~ wipe."""
    g = core.graph
    scene_id, _, _ = core.learn_scene("wipe_table", [g.lookup(VERB, "wipe"), g.lookup(NOUN, "cloth")], [1.0, 0.7])
    seeds, associations, missing = core.associate("clean_floor")
    assert [g.node(i).name for i, _ in seeds] == ["clean"] and missing == ["floor"]
    assert scene_id in [a.id for a in associations]
    seeds, associations, _ = core.associate("", [g.lookup(VERB, "clean")], [0.5])
    assert seeds == [(g.lookup(VERB, "clean"), 0.5)] and scene_id in [a.id for a in associations]
    # learning the new scene adds its unknown name word "floor" (a WordNet noun) to the graph
    core.learn_scene("clean_floor", [g.lookup(VERB, "clean")], [0.9])
    assert g.lookup(NOUN, "floor") is not None


@pytest.mark.parametrize("name", ["", "   ", "Wipe Table", "wipe-table", "x" * 65])
def test_bad_scene_names_are_refused(core, name):
    with pytest.raises(BadInput):
        core.learn_scene(name, [core.graph.lookup(NOUN, "table")], [0.5])
    assert core.graph.scenes() == {}


def test_bad_service_requests_are_refused(core):
    table = core.graph.lookup(NOUN, "table")
    with pytest.raises(BadInput):
        core.learn_scene("wipe_table", [table, 999999], [0.5, 0.5])
    with pytest.raises(BadInput):
        core.learn_scene("wipe_table", [table], [])
    with pytest.raises(BadInput):
        core.associate("", [table], [float("nan")])
    with pytest.raises(BadInput):
        core.associate("", [table, table], [0.5])
    with pytest.raises(BadInput):
        core.forget_scene("never_learned")
    assert core.graph.scenes() == {}


def test_marker_positions_are_fixed_per_node():
    assert node_position(42, NOUN) == node_position(42, NOUN)
    assert node_position(42, NOUN) != node_position(43, NOUN)
    x, y, z = node_position(7, VERB, radius=2.0)
    assert x * x + y * y <= 4.0 + 1e-9 and z > node_position(7, NOUN)[2]


def test_scene_events_keep_the_graph_in_step_with_the_learner(core):
    outputs = []
    for k in range(10):
        outputs += frame(core, k, {"table": 0.9, "cloth": 0.8}, {"wipe": 0.9})
    window = [(e.id, e.weight) for e in outputs[-1].entries]
    ids, weights = [i for i, _ in window], [w for _, w in window]
    assert core.apply_scene_event(core.LEARNED, "wipe_table", ids, weights)
    scenes = core.graph.scenes()
    assert "wipe_table" in scenes
    linked = {core.graph.node(i).name for i in core.graph.scene_words(scenes["wipe_table"])}
    assert {"table", "wipe"} <= linked
    # a scene id among the rewarded ids is skipped, not linked to itself
    assert core.apply_scene_event(core.REINFORCED, "wipe_table", ids + [scenes["wipe_table"]], weights + [1.0])
    core.apply_scene_event(core.FORGOTTEN, "wipe_table")
    assert "wipe_table" not in core.graph.scenes()
    with pytest.raises(BadInput):
        core.apply_scene_event(core.FORGOTTEN, "wipe_table")  # nothing to forget
    core.apply_scene_event(core.LEARNED, "a", ids, weights)
    core.apply_scene_event(core.LEARNED, "b", ids, weights)
    core.apply_scene_event(core.RESET, "")
    assert not core.graph.scenes()
    with pytest.raises(BadInput):
        core.apply_scene_event(9, "x")


def test_destructive_scene_events_take_nothing_the_learner_still_holds(core):
    """A stale or forged FORGOTTEN / RESET (anyone may publish on the topic) is checked against
    the learner's own scenes: FORGOTTEN of a held scene is refused, RESET removes only the
    scenes the learner no longer holds."""
    ids = [core.graph.lookup(NOUN, "table"), core.graph.lookup(VERB, "wipe")]
    for name in ("a", "b", "c"):
        core.apply_scene_event(core.LEARNED, name, ids, [1.0, 1.0])
    with pytest.raises(BadInput, match="still holds scene 'a'"):
        core.apply_scene_event(core.FORGOTTEN, "a", learner_scenes=["a", "b", "c"])
    assert set(core.graph.scenes()) == {"a", "b", "c"}
    core.apply_scene_event(core.FORGOTTEN, "a", learner_scenes=["b", "c"])
    assert set(core.graph.scenes()) == {"b", "c"}
    note = core.apply_scene_event(core.RESET, "", learner_scenes=["b", "c"])
    assert set(core.graph.scenes()) == {"b", "c"} and "kept the 2" in note
    core.apply_scene_event(core.RESET, "", learner_scenes=["c"])
    assert set(core.graph.scenes()) == {"c"}
    core.apply_scene_event(core.RESET, "", learner_scenes=[])
    assert not core.graph.scenes()


def test_transfer_priors_are_the_name_words_and_their_associations(core):
    priors = core.transfer_priors("wipe_table")
    names = {core.graph.node(i).name: w for i, w in priors}
    assert names["wipe"] == 1.0 and names["table"] == 1.0
    assert len(priors) > 2 and all(0.0 < w <= 1.0 for _, w in priors)
    assert core.transfer_priors("zzqx_qqzz") == []  # words the graph does not know: no priors


def test_window_associations_do_not_pass_through_learned_scenes(core):
    """A take_phone window must not activate wipe_table's words through the shared "table":
    learning a scene leaves every window's associations as they were."""
    def associated_after(k0, nouns, verbs):
        outputs = []
        for k in range(k0, k0 + 10):
            outputs += frame(core, k, nouns, verbs)
        return [(e.id, round(e.weight, 6)) for e in outputs[-1].entries if e.kind == ASSOCIATED]

    before = associated_after(0, {"table": 0.9, "phone": 0.8}, {"take": 0.9})
    window = [(e.id, e.weight) for e in frame(core, 10, {"table": 0.9, "cloth": 0.8}, {"wipe": 0.9})[-1].entries]
    core.apply_scene_event(core.LEARNED, "wipe_table", [i for i, _ in window], [w for _, w in window])
    after = associated_after(100, {"table": 0.9, "phone": 0.8}, {"take": 0.9})
    assert before and after == before
    # the label's transfer priors still reach the scene's words through its links
    assert core.graph.scenes()["wipe_table"] in dict(core.transfer_priors("clean table"))
