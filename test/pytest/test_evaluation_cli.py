"""scripts/evaluate's argument handling: q_learner settings for tuning runs, seed-range checks."""
import json
from types import SimpleNamespace

import pytest

from bala.evaluation import cli


def test_q_settings_parse_numbers_and_booleans():
    assert cli.parse_q_settings(["cosine_scores=false", "learning_rate=0.3", "noun_factor = 1"]) == {
        "cosine_scores": 0.0, "learning_rate": 0.3, "noun_factor": 1.0}
    assert cli.parse_q_settings(["cosine_scores=TRUE"]) == {"cosine_scores": 1.0}
    assert cli.parse_q_settings([]) == {}


@pytest.mark.parametrize("item, message", [("learning_rate", "NAME=VALUE"), ("=0.3", "NAME=VALUE"),
                                           ("learning_rate=fast", "not a number"),
                                           ("no_such_setting=1", "unknown q_learner setting"),
                                           ("cooldown=-1", "out of range")])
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
    assert cli.check_seeds("interactive", corpus_of([250000, 250065])) == [250000, 250065]
    with pytest.raises(SystemExit, match="outside 300000-399999"):
        cli.check_seeds("test", corpus_of([250000]))  # a tuning corpus is not a test corpus


def test_online_agreement_reads_the_run_with_the_same_scene_count(tmp_path):
    from bala.evaluation import online

    def run(n, accs):
        return {"scenes": ["s%d" % i for i in range(n)],
                "methods": {"bala": {"acc_per_order": accs, "cost_per_order": [5.0] * len(accs),
                                     "acc%d" % n: [sum(accs) / len(accs), 0.0]}}}
    # make eval then make eval-full: the top level is the 22-scene run, runs holds both
    evaluation = dict(run(22, [0.66, 0.58]), runs={"4": run(4, [1.0, 0.9]), "22": run(22, [0.66, 0.58])})
    path = tmp_path / "eval.json"
    path.write_text(json.dumps(evaluation))
    result = online.compare_with_offline({"acc4": 0.95}, str(path), 4, 1)
    assert result["offline"]["acc4"] == 0.9
    assert result["agreement"] == {"acc_difference": 0.05, "within_0.05": True}
    result = online.compare_with_offline({"acc4": 0.85}, str(path), 4, 0)
    assert result["agreement"]["within_0.05"] is False
    path.write_text(json.dumps(run(22, [0.66])))
    with pytest.raises(ValueError, match="no 4-scene run"):
        online.compare_with_offline({"acc4": 0.85}, str(path), 4, 0)
