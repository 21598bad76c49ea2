"""Metric code of the evaluation: known values for perfect and random learners, Eq. 4 cost."""
import numpy as np
import pytest

from bala.evaluation import metrics as m

SCENES = ["a", "b", "c", "d"]


def test_clip_decision_uses_mean_confidence_after_the_window():
    conf = np.array([[0.9, 0.1], [0.9, 0.1], [0.2, 0.8], [0.3, 0.7], [0.1, 0.9]])
    assert m.clip_decision(["x", "y"], conf) == "y"
    assert m.clip_decision(["x", "y"], conf[:3], skip_frames=0) == "x"
    assert m.clip_decision(["x", "y"], conf, skip_frames=2) == "y"
    assert m.clip_decision(["x", "y"], np.full((3, 2), np.nan)) is None
    assert m.clip_decision([], np.zeros((3, 0))) is None


def test_perfect_learner_has_accuracy_one():
    truths = [s for s in SCENES for _ in range(10)]
    assert m.mean_accuracy(truths, list(truths)) == 1.0


def test_random_learner_has_chance_accuracy():
    rng = np.random.default_rng(0)
    truths = [s for s in SCENES for _ in range(5000)]
    decisions = list(rng.choice(SCENES, size=len(truths)))
    assert m.mean_accuracy(truths, decisions) == pytest.approx(0.25, abs=0.01)


def test_accuracy_weighs_scenes_equally():
    truths = ["a"] * 90 + ["b"] * 10
    decisions = ["a"] * 100  # always "a"
    assert m.mean_accuracy(truths, decisions) == pytest.approx(0.5)


def test_interactions_until_stable_follows_the_criterion():
    ev = lambda asked, correct: {"asked": asked, "correct": correct}
    events = [ev(True, False), ev(False, True), ev(True, False), ev(False, True), ev(False, True),
              ev(False, False), ev(True, True)] + [ev(False, True)] * 5 + [ev(True, True)]
    assert m.interactions_until_stable(events, "a", stable_windows=5) == (3, True)
    assert m.interactions_until_stable(events, "a", stable_windows=50) == (4, False)
    assert m.interactions_until_stable([ev(False, True)] * 5, "a", 5) == (0, True)


def test_cost_is_the_mean_over_scenes_of_the_interaction_count():
    # Eq. 4: Cost_N = 1/N sum_i maxInteractionTimes_i
    assert m.cost({"a": 7, "b": 3, "c": 5, "d": 1}) == 4.0
    assert m.cost([10]) == 10.0


def test_accuracy_matrix_and_forgetting():
    rows = [{"a": 1.0, "b": 1.0}, {"a": 0.9, "b": 1.0, "c": 0.8}, {"a": 0.7, "b": 1.0, "c": 0.8, "d": 1.0}]
    order, matrix = m.accuracy_matrix(rows)
    assert order == ["a", "b", "c", "d"]
    assert np.isnan(matrix[0, 2]) and matrix[2, 3] == 1.0
    # a: 1.0 -> 0.7 (0.3), b: no loss, c: 0.8 -> 0.8: (0.3 + 0 + 0) / 3
    assert m.forgetting(matrix) == pytest.approx(0.1)
    assert m.forgetting(matrix[:1]) == 0.0
    perfect = m.accuracy_matrix([{"a": 1, "b": 1}, {"a": 1, "b": 1, "c": 1}])[1]
    assert m.forgetting(perfect) == 0.0


def test_auroc_known_values():
    assert m.auroc([0.9, 0.8, 0.7], [0.1, 0.2]) == 1.0
    assert m.auroc([0.1, 0.2], [0.9, 0.8]) == 0.0
    assert m.auroc([0.5, 0.5], [0.5, 0.5]) == 0.5
    rng = np.random.default_rng(1)
    assert m.auroc(rng.random(4000), rng.random(4000)) == pytest.approx(0.5, abs=0.02)
    assert np.isnan(m.auroc([], [0.1]))


def test_fpr_at_95_tpr():
    pos = np.linspace(0.5, 1.0, 100)
    assert m.fpr_at_tpr(pos, np.linspace(0.0, 0.4, 50)) == 0.0
    assert m.fpr_at_tpr(pos, np.linspace(0.0, 1.0, 101)) == pytest.approx(0.47, abs=0.02)
    assert m.fpr_at_tpr(pos, pos) == pytest.approx(0.95, abs=0.02)


def test_mean_std_ignores_missing():
    assert m.mean_std([1.0, 3.0, float("nan"), None]) == (2.0, 1.0)


def test_online_offline_agreement_counts_one_clip_in_twenty_as_within_005():
    assert m.agreement(0.70, 0.75) == {"acc_difference": 0.05, "within_0.05": True}
    assert m.agreement(0.75, 0.70)["within_0.05"]
    assert not m.agreement(0.65, 0.75)["within_0.05"]
    assert not m.agreement(0.70, 0.7501)["within_0.05"]
