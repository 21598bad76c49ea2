"""The evaluation runner on synthetic clips: every method runs, the outputs are written."""
import json
import os

import numpy as np
import pytest

from bala.evaluation.learner import BalaLearner
from bala.evaluation.protocol import ProtocolParams
from bala.evaluation.runner import evaluate, markdown_table, write_outputs
from test_evaluation_protocol import SYNTHETIC_WORDS, synthetic_clip

SCENES = ["do_nothing", "wipe_table", "open_door", "take_phone"]


def with_vectors(clip, index):
    rng = np.random.default_rng(abs(hash(clip["clip_id"])) % (2 ** 32))
    centre_cnn = np.random.default_rng(index).normal(0, 1, 4096)
    centre_lstm = np.random.default_rng(100 + index).normal(0, 1, 80)
    clip["cnn"] = (centre_cnn + rng.normal(0, 1.0, (clip["frames"], 4096))).astype(np.float16)
    lstm = centre_lstm + rng.normal(0, 0.5, (clip["frames"], 80))
    lstm[:4] = np.nan  # the LSTM window fills after 5 frames
    clip["lstm"] = lstm.astype(np.float32)
    return clip


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    interactive = {s: [with_vectors(synthetic_clip(s, 200000 + i), k) for i in range(5)] for k, s in enumerate(SCENES)}
    test = {s: [with_vectors(synthetic_clip(s, 300000 + i), k) for i in range(3)] for k, s in enumerate(SCENES)}
    workdir = str(tmp_path_factory.mktemp("eval"))
    return evaluate(interactive, test, lambda: BalaLearner(None, workdir, {"cooldown": 1.0}, SYNTHETIC_WORDS), SCENES, orders=2,
                    noise=(0.1,), params=ProtocolParams(), progress=lambda m: None)


def test_every_method_reports_acc_and_cost(results):
    for method in ("bala", "cnn", "rnn", "cnn_rnn", "dqn"):
        entry = results["methods"][method]
        acc, cost = entry["acc4"], entry["cost4"]
        assert 0.0 <= acc[0] <= 1.0 and acc[1] >= 0.0, method
        assert cost[0] > 0, method
    bala = results["methods"]["bala"]
    assert bala["acc4"][0] >= 0.9 and bala["cost4"][0] <= 10
    assert bala["forgetting"][0] <= 0.1
    assert bala["novelty_auroc"][0] > 0.8
    assert "acc4_noise10" in bala
    assert results["methods"]["cnn"]["acc4"][0] >= 0.9  # separable vectors: the classifier learns them
    assert len(bala["curve"]["interactions"]) == 4


def test_outputs_are_written(results, tmp_path):
    table = markdown_table(results)
    assert "| BALA |" in table and "| CNN+RNN |" in table and "0.9418" in table
    data = write_outputs(dict(results), str(tmp_path), {"seed_ranges": {"interactive": [200000, 200004]}})
    stored = json.load(open(os.path.join(str(tmp_path), "eval.json")))
    assert stored["methods"]["bala"]["acc4"] == pytest.approx(data["methods"]["bala"]["acc4"])
    for name in ("table.md", "fig8_learning.png", "fig9_unlearned.png", "accuracy_matrix.png",
                 "cost_accuracy_vs_scenes.png"):
        assert os.path.getsize(os.path.join(str(tmp_path), name)) > 100, name


def _fake_run(n, bala_acc, bala_cost, cnn_acc):
    return {"scenes": ["s%d" % i for i in range(n)], "orders": 5,
            "methods": {"bala": {"acc%d" % n: [bala_acc, 0.0], "cost%d" % n: [bala_cost, 0.0],
                                 "forgetting": [0.01 * n, 0.0], "novelty_auroc": [0.96, 0.0]},
                        "cnn": {"acc%d" % n: [cnn_acc, 0.0], "cost%d" % n: [100.0, 0.0]}}}


def test_runs_of_4_and_22_scenes_merge_into_one_eval_json(tmp_path):
    write_outputs(_fake_run(4, 0.98, 6.0, 0.8), str(tmp_path))
    merged = write_outputs(_fake_run(22, 0.90, 8.0, 0.95), str(tmp_path))
    bala = merged["methods"]["bala"]
    assert bala["acc4"] == [0.98, 0.0] and bala["acc22"] == [0.90, 0.0]
    assert bala["forgetting"] == [0.22, 0.0]  # scene-count-free keys: the largest run's
    assert sorted(merged["runs"]) == ["22", "4"]
    table = open(os.path.join(str(tmp_path), "table.md")).read()
    assert "| Acc4 |" in table and "| Acc22 |" in table


def test_missed_targets_are_marked_in_the_table():
    from bala.evaluation.runner import target_checks
    checks = {what: met for what, _, _, met in target_checks(22, _fake_run(22, 0.90, 8.0, 0.95)["methods"])}
    assert checks["acc22 >= 0.92"] is False and checks["cost22 <= 10"] is True
    assert checks["forgetting <= 0.02"] is False and checks["novelty_auroc >= 0.95"] is True
    assert [met for what, met in checks.items() if "every baseline" in what] == [False]
    assert "**NO (missed)**" in markdown_table(_fake_run(22, 0.90, 8.0, 0.95))
    assert "**NO" not in markdown_table(_fake_run(4, 0.98, 6.0, 0.8))
