"""bala._q_core: the q_learner core from Python (used by the offline evaluation)."""
import os

import pytest
import yaml

from bala import _q_core

CONFIG = os.path.join(os.path.dirname(__file__), "..", "..", "config", "q_learner.yaml")
NODE_ONLY = {"database_path", "on_corrupt_memory", "associate_service", "associate_wait", "ask_enabled", "max_pending_calls",
             "warn_throttle", "words_queue_size", "tick_period", "q_matrix_rate", "q_matrix_rows", "q_matrix_order",
             "use_verb_vectors", "verb_vector_max_age"}


def config_settings():
    with open(CONFIG) as f:
        values = yaml.safe_load(f)
    return {k: v for k, v in values.items() if k not in NODE_ONLY}


def test_every_config_key_is_a_setting_or_a_node_parameter():
    with open(CONFIG) as f:
        keys = set(yaml.safe_load(f))
    unknown = keys - set(_q_core.setting_names()) - NODE_ONLY
    assert not unknown, "config/q_learner.yaml keys the core does not know: %s" % sorted(unknown)
    _q_core.QLearner(config_settings())  # all accepted


def test_bad_settings_and_frames_are_refused():
    with pytest.raises(ValueError, match="unknown q_learner setting"):
        _q_core.QLearner({"no_such_setting": 1.0})
    with pytest.raises(ValueError, match="out of range"):
        _q_core.QLearner({"cooldown": -1.0})
    learner = _q_core.QLearner()
    with pytest.raises(ValueError):
        learner.observe([1, 2], [0], [0.5, 0.5], 0.0, 1.0, 1.0)  # lengths differ
    with pytest.raises(ValueError):
        learner.observe([1], [0], [float("nan")], 0.0, 1.0, 1.0)


def frame(learner, scene_ids, t):
    return learner.observe(scene_ids, [1] * len(scene_ids), [1.0] * len(scene_ids), t - 3.0, t, t)  # VERB states


def test_learns_two_scenes_from_answers_and_stops_asking():
    learner = _q_core.QLearner({**config_settings(), "cooldown": 0.5})
    words = {"wipe_table": [1, 2, 3], "do_nothing": [4, 5]}
    t, asked = 10.0, 0
    for block in range(30):
        scene = ["wipe_table", "do_nothing"][block % 2]
        for _ in range(30):  # 3 s of frames at 10 Hz
            t += 0.1
            belief = frame(learner, words[scene], t)
            q = belief["question"]
            if q is not None:
                asked += 1
                assert q["stamp"] == pytest.approx(t)
                if q["proposed_scene"] == scene:
                    ok, _ = learner.answer(q["id"], _q_core.YES, now=t + 0.2)
                else:
                    ok, _ = learner.answer(q["id"], _q_core.NO, scene, now=t + 0.2)
                assert ok
    assert asked <= 10
    assert {s["name"] for s in learner.scenes()} == {"wipe_table", "do_nothing"}
    for scene in words:  # 2.5 s of each: the decision is on the scores of the last score_frames frames
        for _ in range(25):
            t += 0.1
            belief = frame(learner, words[scene], t)
            assert belief["question"] is None
        assert belief["decision"] == scene
    kinds = [e["kind"] for e in learner.take_events()]
    assert kinds.count("learned") == 2


def test_config_documents_every_core_setting_with_its_default():
    with open(CONFIG) as f:
        values = yaml.safe_load(f)
    defaults = _q_core.default_settings()
    missing = sorted(set(_q_core.setting_names()) - set(values))
    assert not missing, "config/q_learner.yaml lacks %s" % missing
    differ = {k: (values[k], defaults[k]) for k in defaults if float(values[k]) != pytest.approx(float(defaults[k]))}
    assert not differ, "config/q_learner.yaml (value, core default) differ: %s" % differ


def test_verb_vectors_reach_the_episodic_memory_through_the_binding():
    learner = _q_core.QLearner({**config_settings(), "ask_after_frames": 1000})
    near, far = [1.0] + [0.0] * 79, [0.0] * 40 + [1.0] + [0.0] * 39
    t = 10.0
    for _ in range(5):
        t += 0.1
        belief = learner.observe([1, 2], [1, 1], [1.0, 0.8], t - 0.1, t, t, near)
    assert belief["far_from_memory"] == -1.0  # nothing remembered yet
    ok, message = learner.label("wipe_table", now=t)
    assert ok, message
    assert learner.exemplars() == [5]
    t += 0.1
    assert learner.observe([1, 2], [1, 1], [1.0, 0.8], t - 0.1, t, t, near)["far_from_memory"] == 0.0
    t += 0.1
    assert learner.observe([1, 2], [1, 1], [1.0, 0.8], t - 0.1, t, t, far)["far_from_memory"] == 1.0
    with pytest.raises(ValueError, match="verb vector"):
        learner.observe([1], [1], [1.0], t, t, t, [float("nan")] * 80)
    assert learner.observe([1], [1], [1.0], t, t, t + 0.1, [1.0] * 64)["verb_vector_mismatch"]
