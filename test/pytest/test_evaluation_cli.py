"""scripts/evaluate's argument handling: q_learner settings for tuning runs, seed-range checks."""
import json
from types import SimpleNamespace

import pytest

from bala.evaluation import cli


def test_q_settings_parse_numbers_and_booleans():
    assert cli.parse_q_settings(["same_top_streak=false", "learning_rate=0.3", "noun_factor = 1"]) == {
        "same_top_streak": 0.0, "learning_rate": 0.3, "noun_factor": 1.0}
    assert cli.parse_q_settings(["same_top_streak=TRUE"]) == {"same_top_streak": 1.0}
    assert cli.parse_q_settings([]) == {}


@pytest.mark.parametrize("item, message", [("learning_rate", "NAME=VALUE"), ("=0.3", "NAME=VALUE"),
                                           ("learning_rate=fast", "not a number"),
                                           ("no_such_setting=1", "unknown q_learner setting"),
                                           ("cooldown=-1", "out of range"),
                                           ("learning_rate=1.5", r"'learning_rate' = 1.5 .*\[0, 1\]"),
                                           ("same_top_streak=0.5", "a boolean")])
def test_bad_q_settings_are_refused_with_a_reason(item, message):
    with pytest.raises(SystemExit, match=message):
        cli.parse_q_settings([item])


def test_words_settings_parse_to_scene_words_params():
    from bala.knowledge.scene_words import SceneWordsParams
    settings = cli.parse_words_settings(["window=5", "max_verbs = 12", "min_score=0.1"])
    assert settings == {"window": 5.0, "max_verbs": 12, "min_score": 0.1}
    params = SceneWordsParams(**settings)
    assert (params.window, params.max_verbs, params.min_score) == (5.0, 12, 0.1)


@pytest.mark.parametrize("item, message", [("window", "NAME=VALUE"), ("learning_rate=0.3", "NAME=VALUE"),
                                           ("window=long", "not a number"), ("window=-1", "positive"),
                                           ("max_verbs=nan", "positive"), ("min_score=2", r"in \[0, 1\]")])
def test_bad_words_settings_are_refused_with_a_reason(item, message):
    with pytest.raises(SystemExit, match=message):
        cli.parse_words_settings([item])


def corpus_of(seeds):
    """What check_seeds reads of a Corpus: its root and its clips' seeds."""
    return SimpleNamespace(root="corpus", clips=[SimpleNamespace(seed=s) for s in seeds])


def test_seed_ranges_are_checked_per_role():
    assert cli.check_seeds("interactive", corpus_of([400000, 400175])) == [400000, 400175]
    assert cli.check_seeds("tuning_test", corpus_of([250000, 250109])) == [250000, 250109]
    with pytest.raises(SystemExit, match="outside 450000-499999"):
        cli.check_seeds("test", corpus_of([250000]))  # a tuning corpus is not a test corpus
    with pytest.raises(SystemExit, match="outside 200000-249999"):
        cli.check_seeds("tuning_interactive", corpus_of([400000]))  # nor a test-run corpus a tuning one
    with pytest.raises(SystemExit, match="retired range 300000-399999"):
        cli.check_seeds("test", corpus_of([300004]))  # the test clips the rules were chosen with in view


def test_the_seed_ranges_of_the_uses_are_disjoint():
    ranges = sorted(cli.SEED_RANGES.values()) + [cli.RETIRED_SEEDS]
    ranges.sort()
    assert all(a[1] < b[0] for a, b in zip(ranges, ranges[1:]))


@pytest.mark.parametrize("option", [["--q-setting", "cooldown=2"], ["--words-setting", "window=1"],
                                    ["--top-k", "3"], ["--settle-still", "0"], ["--budget-steps", "100"],
                                    ["--budget-sweep", "50,100"]])
def test_a_test_run_refuses_what_only_a_tuning_run_may_set(option):
    base = ["--interactive", "i", "--test", "t"]
    with pytest.raises(SystemExit, match="only a tuning run may"):
        cli.check_tuning_only(cli.parse_args(base + option))
    cli.check_tuning_only(cli.parse_args(base + option + ["--tuning"]))  # a tuning run may


def test_the_headline_protocol_is_the_default():
    args = cli.parse_args(["--interactive", "i", "--test", "t"])
    assert (args.stream, args.names, args.tuning) == ("continuous", "opaque", False)
    cli.check_tuning_only(args)


def test_opaque_names_carry_no_words():
    names = cli.opaque_names(["wipe_table", "do_nothing", "take_phone"])
    assert names == {"do_nothing": "scene_01", "take_phone": "scene_02", "wipe_table": "scene_03"}
    clips = cli.renamed({"wipe_table": [{"scene": "wipe_table", "clip_id": "wipe_table-1"}]}, names)
    assert clips == {"scene_03": [{"scene": "scene_03", "clip_id": "wipe_table-1"}]}


def test_online_agreement_reads_a_run_with_the_same_scene_count(tmp_path):
    from bala.evaluation import online

    def run(n, accs):
        return {"scenes": ["s%d" % i for i in range(n)],
                "methods": {"bala": {"acc_per_order": accs, "cost_per_order": [5.0] * len(accs),
                                     "acc%d" % n: [sum(accs) / len(accs), 0.0]}}}
    path = tmp_path / "eval.json"
    path.write_text(json.dumps(run(4, [1.0, 0.9])))
    result = online.compare_with_offline({"acc4": 0.95}, str(path), 4, 1)
    assert result["offline"]["acc4"] == 0.9
    assert result["agreement"] == {"acc_difference": 0.05, "within_0.05": True}
    result = online.compare_with_offline({"acc4": 0.85}, str(path), 4, 0)
    assert result["agreement"]["within_0.05"] is False
    path.write_text(json.dumps(run(22, [0.66])))
    with pytest.raises(ValueError, match="not a 4-scene run"):
        online.compare_with_offline({"acc4": 0.85}, str(path), 4, 0)


def test_provenance_names_the_commit_and_the_files(tmp_path):
    from bala.evaluation import provenance
    state = provenance.git_state()
    if state["commit"] is not None:  # a git checkout (CI's clean clone is one)
        assert len(state["commit"]) == 40 and isinstance(state["dirty"], bool)
    assert provenance.git_state(str(tmp_path)) == {"commit": None, "dirty": None}
    path = tmp_path / "ranges.yaml"
    path.write_text("camera: {}\n")
    first = provenance.variations_identity(str(path))
    assert first["file"] == str(path) and len(first["sha256"]) == 64
    path.write_text("camera: {x_m: [0, 0]}\n")
    assert provenance.variations_identity(str(path))["sha256"] != first["sha256"]
    assert provenance.variations_identity("") is None
    assert provenance.variations_identity("config/variations.yaml")["sha256"] is not None  # read from the package


def write_corpus_index(folder, scene, seeds):
    """A minimal bala-corpus/1 index (what open_worlds reads: clips, seeds, ids)."""
    import os
    os.makedirs(folder, exist_ok=True)
    clips = [{"id": "%s-%06d" % (scene, s), "scene": scene, "seed": s, "path": "clips/%s-%06d" % (scene, s),
              "frames": 10, "captions": ["a person"]} for s in seeds]
    with open(os.path.join(folder, "index.json"), "w") as f:
        json.dump({"format": "bala-corpus/1", "source": "standin", "rate_hz": 10.0, "width": 227, "height": 227,
                   "seed_range": [min(seeds), max(seeds)], "scenes": [scene], "clips": clips}, f)
    return folder


def test_worlds_pair_the_corpora_and_span_their_seeds(tmp_path):
    a_i = write_corpus_index(str(tmp_path / "i0"), "wipe_table", [400000, 400001])
    a_t = write_corpus_index(str(tmp_path / "t0"), "wipe_table", [450000])
    b_i = write_corpus_index(str(tmp_path / "i1"), "wipe_table", [401000, 401001])
    b_t = write_corpus_index(str(tmp_path / "t1"), "wipe_table", [451000])
    worlds, ranges = cli.open_worlds(",".join([a_i, b_i]), ",".join([a_t, b_t]), tuning=False)
    assert [w["interactive"].root for w in worlds] == [a_i, b_i] and [w["test"].root for w in worlds] == [a_t, b_t]
    assert ranges == {"interactive": [400000, 401001], "test": [450000, 451000]}
    with pytest.raises(SystemExit, match="one folder per world"):
        cli.open_worlds(",".join([a_i, b_i]), a_t, tuning=False)
    with pytest.raises(SystemExit, match="share clip ids"):
        cli.open_worlds(",".join([a_i, a_i]), ",".join([a_t, b_t]), tuning=False)
    with pytest.raises(SystemExit, match="outside 200000-249999"):
        cli.open_worlds(a_i, a_t, tuning=True)
