"""bala.knowledge: building the graph from captions, WordNet relations, association,
persistence, a corrupt file refused or moved aside, learning and forgetting scenes."""
import os
import shutil
import sqlite3

import pytest

from bala.knowledge import GraphStore, KnowledgeGraph, NOUN, SCENE, VERB, StoreError, build, store
from bala.knowledge.graph import AssociationParams

FIXTURES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures", "knowledge")


@pytest.fixture(scope="module")
def built_db(tmp_path_factory):
    """A graph built once from the fixture corpus (12 clips of 4 scenes)."""
    path = str(tmp_path_factory.mktemp("kg") / "knowledge.db")
    graph_store = GraphStore(path)
    summary = build.build_graph(graph_store, build.read_clips(FIXTURES), source="fixture", log=lambda m: None)
    graph_store.close()
    return path, summary


@pytest.fixture
def graph(built_db, tmp_path):
    """A private copy of the built graph (tests may change it)."""
    path = str(tmp_path / "knowledge.db")
    shutil.copy(built_db[0], path)
    g = KnowledgeGraph.open(path)
    yield g
    g.close()


def word(g, kind, name):
    node_id = g.lookup(kind, name)
    assert node_id is not None, "%s %r is not in the graph" % (store.KIND_NAMES[kind], name)
    return node_id


def test_builds_lemmatised_nouns_and_verbs(built_db, graph):
    summary = built_db[1]
    assert summary["clips"] == 12 and summary["captions"] == 30
    nouns = {n for (k, n) in graph._by_name if k == NOUN}
    verbs = {n for (k, n) in graph._by_name if k == VERB}
    # "wiping", "wipes" -> wipe; "tables" never appears but "table"/"desk" do; "taking" -> take
    assert {"wipe", "clean", "open", "take", "pick"} <= verbs
    assert {"table", "desk", "cloth", "door", "phone", "telephone", "person", "man"} <= nouns
    assert not {"wiping", "wipes", "cleans", "opening", "taking", "is", "the"} & (nouns | verbs)
    assert graph.counts()["nouns"] == summary["nouns"] and graph.counts()["verbs"] == summary["verbs"]


def test_cooccurrence_edges_are_npmi_over_clips(graph):
    wipe, cloth, door = word(graph, VERB, "wipe"), word(graph, NOUN, "cloth"), word(graph, NOUN, "door")
    relations = graph.relations(wipe, cloth)
    assert 0.0 < relations[store.COOCCURRENCE] <= 1.0
    assert store.COOCCURRENCE not in graph.relations(wipe, door)  # never in one clip
    # NPMI: independent words score 0, words always together score 1
    assert build.npmi(0.25, 0.5, 0.5) == pytest.approx(0.0)
    assert build.npmi(0.5, 0.5, 0.5) == pytest.approx(1.0)
    assert build.npmi(0.1, 0.5, 0.5) < 0


def test_cooccurrence_counts_clips_softly():
    clips = [("c1", ["a man wipes the table", "a man cleans the table"]),
             ("c2", ["a man opens the door"])]
    counts = build.count_clips(clips)
    assert counts.clips == 2 and counts.captions == 3
    assert counts.word[(VERB, "wipe")] == pytest.approx(0.5)   # in one caption of two
    assert counts.word[(NOUN, "man")] == pytest.approx(2.0)    # in every caption of both clips
    assert counts.pair[((NOUN, "table"), (VERB, "wipe"))] == pytest.approx(0.5)
    assert counts.pair[((VERB, "clean"), (VERB, "wipe"))] == pytest.approx(0.25)  # across captions of one clip


def test_wordnet_relations_link_wipe_clean_and_table_desk(graph):
    wipe, clean = word(graph, VERB, "wipe"), word(graph, VERB, "clean")
    table, desk = word(graph, NOUN, "table"), word(graph, NOUN, "desk")
    phone, telephone = word(graph, NOUN, "phone"), word(graph, NOUN, "telephone")
    assert graph.relations(table, desk)[store.HYPERNYM] == build.WORDNET_WEIGHTS[store.HYPERNYM]  # a desk is a table
    assert store.SHARED_HYPONYM in graph.relations(wipe, clean)  # sweeping is wiping and cleaning
    assert graph.relations(phone, telephone)[store.SYNONYM] == build.WORDNET_WEIGHTS[store.SYNONYM]


def test_wordnet_ignores_rare_senses():
    links = build.wordnet_neighbours(VERB, "clean", known=lambda k, w: True)
    # clean.v.02 ("clean, pick": remove feathers) is among pick's rarest senses: no synonym link
    assert store.SYNONYM not in links.get((VERB, "pick"), {})
    assert store.HYPERNYM in build.wordnet_neighbours(NOUN, "desk")[(NOUN, "table")]


def test_association_is_normalised_and_sensible(graph):
    clean = word(graph, VERB, "clean")
    result = graph.associate({clean: 1.0}, explain=True)
    names = [a.name for a in result]
    weights = [a.weight for a in result]
    assert result and all(0.0 < w <= 1.0 for w in weights)
    assert weights == sorted(weights, reverse=True)
    assert clean not in [a.id for a in result]  # seeds are not repeated
    assert names.index("wipe") < 3 and "table" in names and "desk" in names
    assert "door" not in names[:5]
    # weaker seeds activate less, linearly for a single seed and one hop
    one_hop = AssociationParams(hops=1)
    full = {a.id: a.weight for a in graph.associate({clean: 1.0}, one_hop)}
    half = {a.id: a.weight for a in graph.associate({clean: 0.5}, one_hop)}
    assert all(half[i] == pytest.approx(full[i] / 2) for i in half)
    # a direct neighbour's weight is activation * edge weight * decay
    wipe = word(graph, VERB, "wipe")
    edge = dict(graph.neighbours(clean))[wipe]
    assert full[wipe] == pytest.approx(edge * one_hop.decay)
    # two supporting seeds activate a common neighbour more than either alone (noisy-OR), still <= 1
    table, cloth = word(graph, NOUN, "table"), word(graph, NOUN, "cloth")
    both = {a.id: a.weight for a in graph.associate({clean: 1.0, wipe: 1.0}, one_hop)}
    assert both[table] > full[table] and both[table] <= 1.0
    assert both[cloth] == pytest.approx(1 - (1 - full[cloth]) * (1 - dict(graph.neighbours(wipe))[cloth] * 0.8))
    # the second hop reaches further, more weakly
    two = {a.id: a for a in graph.associate({clean: 1.0}, explain=True)}
    hop2 = [a for a in two.values() if a.id not in full]
    assert hop2 and all(a.weight < max(full.values()) for a in hop2)
    assert all(a.via is not None for a in two.values())


def test_association_rejects_bad_seeds(graph):
    clean = word(graph, VERB, "clean")
    with pytest.raises(ValueError):
        graph.associate({999999: 1.0})
    with pytest.raises(ValueError):
        graph.associate({clean: float("nan")})
    with pytest.raises(ValueError):
        graph.associate({clean: 1.5})
    assert graph.associate({}) == []


def test_fanout_bounds_the_work_per_node(graph):
    clean = word(graph, VERB, "clean")
    limited = graph.associate({clean: 1.0}, AssociationParams(hops=1, fanout=2))
    strongest = [i for i, _ in graph.neighbours(clean)[:2]]
    assert sorted(a.id for a in limited) == sorted(strongest)


def test_persistence_round_trip(graph):
    path = graph.store.path
    before = {(k, n): i for (k, n), i in graph._by_name.items()}
    clean = word(graph, VERB, "clean")
    assoc = graph.associate({clean: 0.7})
    graph.close()
    again = KnowledgeGraph.open(path)
    assert again._by_name == before
    assert again.edge_count == graph.edge_count
    assert [(a.id, round(a.weight, 9)) for a in again.associate({clean: 0.7})] == \
        [(a.id, round(a.weight, 9)) for a in assoc]
    assert again.store.con.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    again.close()


def test_rebuild_keeps_ids_and_learned_scenes(graph):
    table = word(graph, NOUN, "table")
    scene_id, _ = graph.learn_scene("wipe_table", {table: 0.9})
    path = graph.store.path
    graph.close()
    graph_store = GraphStore(path)
    more = build.read_clips(FIXTURES) + [("extra", ["a man sweeps the floor with a broom", "someone sweeps a floor"]),
                                         ("extra2", ["a woman sweeps the floor"])]
    build.build_graph(graph_store, more, log=lambda m: None)
    graph_store.close()
    rebuilt = KnowledgeGraph.open(path)
    assert rebuilt.lookup(NOUN, "table") == table
    assert rebuilt.lookup(NOUN, "floor") > scene_id  # new words get new, larger ids
    assert rebuilt.scenes() == {"wipe_table": scene_id}
    assert rebuilt.scene_words(scene_id) == {table: pytest.approx(0.9)}
    rebuilt.close()


def test_learned_scene_links_and_transfer_to_a_related_scene(graph):
    """The paper's conclusion: having learned "wiping the table" helps "cleaning the floor"."""
    wipe, table, cloth = word(graph, VERB, "wipe"), word(graph, NOUN, "table"), word(graph, NOUN, "cloth")
    scene_id, links = graph.learn_scene("wipe_table", {wipe: 1.0, table: 1.0, cloth: 0.6})
    assert graph.node(scene_id) == (scene_id, SCENE, "wipe_table")
    assert graph.scene_words(scene_id) == pytest.approx({wipe: 1.0, table: 1.0, cloth: 0.6})
    assert graph.relations(scene_id, cloth) == {store.SCENE_WORD: pytest.approx(0.6)}
    clean = word(graph, VERB, "clean")
    floor = graph.add_word(NOUN, "floor", build.wordnet_links_for(build.BuildParams()))
    reached = {a.id: a for a in graph.associate({clean: 1.0, floor: 1.0}, explain=True)}
    assert scene_id in reached and reached[scene_id].kind == SCENE
    door = word(graph, NOUN, "door")
    assert scene_id not in {a.id for a in graph.associate({door: 1.0})}
    # the update was one committed transaction: a second connection sees it
    other = sqlite3.connect(graph.store.path)
    assert other.execute("SELECT count(*) FROM edge WHERE relation = ?", (store.SCENE_WORD,)).fetchone()[0] == 3
    other.close()


def test_relearning_moves_links_toward_the_new_words(graph):
    wipe, table, cloth = word(graph, VERB, "wipe"), word(graph, NOUN, "table"), word(graph, NOUN, "cloth")
    scene_id, _ = graph.learn_scene("wipe_table", {wipe: 1.0, cloth: 0.8})
    again, links = graph.learn_scene("wipe_table", {wipe: 1.0, table: 0.6}, relearn_rate=0.5)
    assert again == scene_id
    assert links == pytest.approx({wipe: 1.0, table: 0.3, cloth: 0.4})


def test_learn_scene_refuses_bad_links_and_changes_nothing(graph):
    table = word(graph, NOUN, "table")
    edges = graph.edge_count
    for bad in ({999999: 0.5}, {table: float("nan")}, {table: 0.0}, {table: 1.5}):
        with pytest.raises(ValueError):
            graph.learn_scene("wipe_table", bad)
    scene_id, _ = graph.learn_scene("wipe_table", {table: 0.5})
    with pytest.raises(ValueError):
        graph.learn_scene("other", {scene_id: 0.5})  # a scene is not a word
    assert graph.edge_count == edges + 1 and graph.scenes() == {"wipe_table": scene_id}


def test_forgetting_removes_the_scene_and_never_reuses_its_id(graph):
    table = word(graph, NOUN, "table")
    first, _ = graph.learn_scene("wipe_table", {table: 0.9})
    assert graph.forget_scene("wipe_table") == first
    assert graph.forget_scene("wipe_table") is None
    assert graph.scenes() == {} and not graph.has(first)
    assert first not in {a.id for a in graph.associate({table: 1.0})}
    second, _ = graph.learn_scene("wipe_table", {table: 0.9})
    new_word = graph.add_word(NOUN, "broom")
    assert second > first and new_word > second
    path = graph.store.path
    graph.close()
    reopened = KnowledgeGraph.open(path)
    assert reopened.scenes() == {"wipe_table": second} and not reopened.has(first)
    assert reopened.add_word(NOUN, "mop") > new_word
    reopened.close()


def test_corrupt_database_is_refused_untouched_by_default(tmp_path):
    path = str(tmp_path / "knowledge.db")
    garbage = b"this is not an sqlite database" * 100
    with open(path, "wb") as f:
        f.write(garbage)
    with pytest.raises(store.CorruptGraphError, match="knowledge.db is corrupt .*left untouched") as refused:
        GraphStore(path)
    assert refused.value.path == path and refused.value.reason
    with pytest.raises(store.CorruptGraphError):
        build.open_graph(path, FIXTURES, log=lambda m: None)  # not seeded over either
    with open(path, "rb") as f:
        assert f.read() == garbage
    assert os.listdir(str(tmp_path)) == ["knowledge.db"]
    with pytest.raises(ValueError, match="on_corrupt"):
        GraphStore(path, on_corrupt="repair")


def test_corrupt_database_is_moved_aside_not_overwritten_when_starting_empty(tmp_path):
    path = str(tmp_path / "knowledge.db")
    garbage = b"this is not an sqlite database" * 100
    with open(path, "wb") as f:
        f.write(garbage)
    graph_store = GraphStore(path, on_corrupt="start_empty")
    assert graph_store.recovered_from and os.path.basename(graph_store.recovered_from).startswith("knowledge.db.corrupt-")
    with open(graph_store.recovered_from, "rb") as f:
        assert f.read() == garbage  # kept as it was
    assert graph_store.nodes() == []  # a fresh, usable database
    graph_store.close()
    assert GraphStore(path).recovered_from is None


def test_damaged_pages_are_detected(built_db, tmp_path):
    path = str(tmp_path / "knowledge.db")
    shutil.copy(built_db[0], path)
    con = sqlite3.connect(path)
    con.execute("PRAGMA wal_checkpoint(TRUNCATE)")
    page_size = con.execute("PRAGMA page_size").fetchone()[0]
    con.close()
    with open(path, "r+b") as f:  # overwrite the pages after the header with noise
        f.seek(page_size)
        f.write(os.urandom(page_size * 2))
    with open(path, "rb") as f:
        damaged = f.read()
    with pytest.raises(store.CorruptGraphError):
        KnowledgeGraph.open(path)
    with open(path, "rb") as f:
        assert f.read() == damaged  # refused: left byte for byte
    graph = KnowledgeGraph.open(path, on_corrupt="start_empty")
    assert graph.store.recovered_from is not None and len(graph) == 0
    graph.close()


def test_foreign_sqlite_database_is_refused_untouched(tmp_path):
    path = str(tmp_path / "q_matrix.db")
    con = sqlite3.connect(path)
    con.execute("CREATE TABLE q(row INTEGER, col INTEGER, value REAL)")
    con.commit()
    con.close()
    with pytest.raises(StoreError):
        GraphStore(path)
    assert os.listdir(str(tmp_path)) == ["q_matrix.db"]


def test_msvd_csv_input(tmp_path):
    clips = build.read_clips(os.path.join(FIXTURES, "video_corpus.csv"))
    assert len(clips) == 3
    first = dict(clips)["mv89psg6zh4_33_46"]
    assert len(first) == 3 and not any("hombre" in c for c in first)  # English only
    assert build.read_clips(os.path.join(FIXTURES, "video_corpus.csv"), language="")[0][1][2].startswith("Un hombre")
    graph_store = GraphStore(str(tmp_path / "k.db"))
    summary = build.build_graph(graph_store, clips, build.BuildParams(min_pair_clips=1), log=lambda m: None)
    assert summary["clips"] == 3
    g = KnowledgeGraph(graph_store)
    assert store.COOCCURRENCE in g.relations(word(g, VERB, "wipe"), word(g, NOUN, "table"))
    g.close()


def test_bad_corpora_are_refused(tmp_path):
    with pytest.raises(build.CorpusError):
        build.read_clips(str(tmp_path / "missing"))
    bad = tmp_path / "index.json"
    bad.write_text('{"format": "something-else"}')
    with pytest.raises(build.CorpusError):
        build.read_clips(str(tmp_path))
    csv_file = tmp_path / "v.csv"
    csv_file.write_text("VideoID,Description\nx,a man\n")
    with pytest.raises(build.CorpusError):
        build.read_clips(str(csv_file))


def test_default_path_is_under_ros_home(monkeypatch):
    monkeypatch.setenv("ROS_HOME", "/some/where")
    assert store.default_database_path() == "/some/where/bala/knowledge.db"
    monkeypatch.delenv("ROS_HOME")
    assert store.default_database_path() == os.path.expanduser("~/.ros/bala/knowledge.db")


def test_seed_database_copies_or_builds(built_db, tmp_path):
    copied = str(tmp_path / "copy.db")
    assert "copied" in build.seed_database(copied, built_db[0])
    built = str(tmp_path / "built.db")
    assert "built" in build.seed_database(built, FIXTURES, log=lambda m: None)
    a, b = KnowledgeGraph.open(copied), KnowledgeGraph.open(built)
    assert a._by_name == b._by_name and a.edge_count == b.edge_count
    a.close()
    b.close()


def test_open_graph_seeds_new_and_recovered_databases(tmp_path):
    path = str(tmp_path / "bala" / "knowledge.db")
    graph, notes = build.open_graph(path, FIXTURES, log=lambda m: None)
    assert [level for level, _ in notes] == ["info"] and graph.lookup(VERB, "wipe")
    scene_id, _ = graph.learn_scene("wipe_table", {graph.lookup(VERB, "wipe"): 1.0})
    graph.close()
    graph, notes = build.open_graph(path, FIXTURES, log=lambda m: None)  # not empty: not seeded again
    assert notes == [] and graph.scenes() == {"wipe_table": scene_id}
    graph.close()
    with open(path, "r+b") as f:
        f.write(b"garbage!" * 64)
    graph, notes = build.open_graph(path, FIXTURES, log=lambda m: None, on_corrupt="start_empty")
    assert [level for level, _ in notes] == ["error", "info"]
    assert "moved it aside" in notes[0][1] and graph.lookup(VERB, "wipe") and graph.scenes() == {}
    assert any(name.startswith("knowledge.db.corrupt-") for name in os.listdir(str(tmp_path / "bala")))
    graph.close()
    graph, notes = build.open_graph(str(tmp_path / "empty.db"))
    assert [level for level, _ in notes] == ["warn"] and len(graph) == 0
    graph.close()


def test_the_graph_records_which_clips_made_its_cooccurrences(built_db):
    """Provenance: the ids of the clips whose captions were counted (the shipped graph's test
    reads them to prove that no novel scene type took part)."""
    import json
    graph_store = GraphStore(built_db[0])
    try:
        meta = graph_store.meta()
    finally:
        graph_store.close()
    ids = json.loads(meta["clip_ids"])
    assert len(ids) == int(meta["clips"]) == 12
    assert ids == sorted(ids) and ids == sorted(c for c, _ in build.read_clips(FIXTURES))
