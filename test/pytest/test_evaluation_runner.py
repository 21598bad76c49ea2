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


class OwnVerbs:
    """A stand-in for features.ContinuousVerbs on synthetic clips: each clip's own verbs, but
    through the continuous stream's code path (no gap, no flush at a clip's end)."""
    made = 0

    def __init__(self):
        OwnVerbs.made += 1

    def clip_with_vectors(self, clip):
        return clip["verbs"], [None if np.isnan(r).any() else r for r in clip["lstm"]]


def synthetic_split():
    interactive = {s: [with_vectors(synthetic_clip(s, 200000 + i), k) for i in range(5)] for k, s in enumerate(SCENES)}
    test = {s: [with_vectors(synthetic_clip(s, 300000 + i), k) for i in range(3)] for k, s in enumerate(SCENES)}
    return interactive, test


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    interactive, test = synthetic_split()
    workdir = str(tmp_path_factory.mktemp("eval"))
    return evaluate(interactive, test, lambda: BalaLearner(None, workdir, {"cooldown": 1.0}, SYNTHETIC_WORDS), SCENES,
                    orders=2, noise=(0.1,), params=ProtocolParams(stream="clips"), progress=lambda m: None,
                    budget={"steps": 200})


def test_every_method_reports_acc_and_cost_in_human_acts(results):
    for method in ("bala", "cnn", "rnn", "cnn_rnn", "dqn"):
        entry = results["methods"][method]
        acc, cost = entry["acc4"], entry["cost4"]
        assert 0.0 <= acc[0] <= 1.0 and acc[1] >= 0.0, method
        assert cost[0] > 0, method
    bala = results["methods"]["bala"]
    assert bala["acc4"][0] >= 0.9 and bala["cost4"][0] <= 10
    # a question answered NO with a name costs two acts: acts >= questions, and more when names were given
    assert bala["cost4"][0] > bala["questions4"][0] >= 1
    assert bala["forgetting"][0] <= 0.1
    assert bala["novelty_auroc"][0] > 0.8 and "novelty_auroc_with_evidence" in bala
    assert "acc4_noise10" in bala
    assert len(bala["curve"]["acts"]) == 4


def test_supervised_baselines_cost_their_labelled_clips(results):
    # 5 interactive clips per scene: the curve's points k = 1, 2, 4 (8 needs more clips)
    for kind in ("cnn", "rnn", "cnn_rnn"):
        assert [point[0] for point in results["curves"][kind]] == [1.0, 2.0, 4.0], kind
        assert results["methods"][kind]["cost4"][0] == 4.0
    assert results["methods"]["cnn"]["acc4"][0] >= 0.9  # separable vectors: the classifier learns them
    assert results["curves"]["bala"] == [[results["methods"]["bala"]["cost4"][0], results["methods"]["bala"]["acc4"][0]]]
    comparison = results["comparison"]
    assert set(comparison) == {"cnn", "rnn", "cnn_rnn", "dqn"}
    for kind in ("cnn", "rnn", "cnn_rnn"):
        assert 0.0 <= comparison[kind]["acc_at_bala_cost"] <= 1.0


def test_the_continuous_stream_reads_one_verb_stream_per_pass(tmp_path):
    interactive, test = synthetic_split()
    OwnVerbs.made = 0
    results = evaluate(interactive, test, lambda: BalaLearner(None, str(tmp_path), {"cooldown": 1.0}, SYNTHETIC_WORDS),
                       SCENES, orders=1, methods=("bala", "rnn", "dqn"), noise=(), params=ProtocolParams(),
                       progress=lambda m: None, make_verbs=OwnVerbs, budget={"steps": 50})
    # BALA's run, the baselines' training and test streams (the DQN's normaliser reads the training one), the DQN's
    assert OwnVerbs.made == 4
    assert results["methods"]["bala"]["acc4"][0] >= 0.75
    with pytest.raises(ValueError, match="needs make_verbs"):
        evaluate(interactive, test, None, SCENES, params=ProtocolParams(stream="continuous"))


def test_outputs_are_one_run_each(results, tmp_path):
    table = markdown_table(results)
    assert "| BALA |" in table and "| CNN+RNN (4 clips per scene) |" in table and "0.9418" in table
    assert "human acts per scene" in table and "k = 4" in table
    data = write_outputs(dict(results), str(tmp_path), {"protocol": {"stream": "clips", "commit": "abc"}})
    stored = json.load(open(os.path.join(str(tmp_path), "eval.json")))
    assert stored["methods"]["bala"]["acc4"] == pytest.approx(data["methods"]["bala"]["acc4"])
    assert stored["protocol"]["commit"] == "abc"
    for name in ("table.md", "fig8_learning.png", "fig9_unlearned.png", "accuracy_matrix.png",
                 "cost_accuracy_vs_scenes.png", "label_efficiency.png"):
        assert os.path.getsize(os.path.join(str(tmp_path), name)) > 100, name
    write_outputs(_fake_run(22, 0.90, 4.0, 0.95), str(tmp_path), suffix="_full")
    assert json.load(open(os.path.join(str(tmp_path), "eval.json"))) == stored  # nothing merged into it
    assert "| Acc22 |" in open(os.path.join(str(tmp_path), "table_full.md")).read()


def _fake_run(n, bala_acc, bala_cost, cnn_acc):
    return {"scenes": ["s%d" % i for i in range(n)], "orders": 5,
            "methods": {"bala": {"acc%d" % n: [bala_acc, 0.0], "cost%d" % n: [bala_cost, 0.0],
                                 "forgetting": [0.01 * n, 0.0], "novelty_auroc": [0.96, 0.0]},
                        "cnn": {"acc%d" % n: [cnn_acc, 0.0], "cost%d" % n: [8.0, 0.0]}},
            "curves": {"bala": [[bala_cost, bala_acc]], "cnn": [[1.0, cnn_acc - 0.3], [8.0, cnn_acc]]}}


def test_missed_targets_are_marked_in_the_table():
    from bala.evaluation.runner import target_checks
    checks = {what: met for what, _, _, met in target_checks(22, _fake_run(22, 0.90, 8.0, 0.95))}
    assert checks["acc22 >= 0.9"] is True and checks["cost22 <= 5"] is False
    assert checks["forgetting <= 0.02"] is False and checks["novelty_auroc >= 0.9"] is True
    assert [met for what, met in checks.items() if "every baseline" in what] == [False]
    assert "**NO (missed)**" in markdown_table(_fake_run(22, 0.90, 8.0, 0.95))
    four = _fake_run(4, 0.98, 3.0, 0.8)
    four["methods"]["bala"]["forgetting"] = [0.0, 0.0]
    assert "**NO" not in markdown_table(four)


def test_a_baseline_is_compared_at_bala_s_cost():
    from bala.evaluation.runner import compare_at_bala_cost
    run = _fake_run(4, 0.90, 4.5, 0.95)  # cnn: 0.65 at 1 clip, 0.95 at 8: 0.80 at 4.5
    run["curves"]["dqn"] = [[20.0, 0.85]]
    comparison = compare_at_bala_cost(4, run)
    assert comparison["cnn"]["acc_at_bala_cost"] == pytest.approx(0.80)
    assert comparison["cnn"]["bala_ahead"] is True
    assert comparison["dqn"] == {"acc_at_bala_cost": 0.85, "bala_cost": 4.5, "bala_ahead": True}
    run["curves"]["dqn"] = [[2.0, 0.85]]  # cheaper than BALA: not compared at equal cost
    assert compare_at_bala_cost(4, run)["dqn"]["bala_ahead"] is None


def test_parallel_bala_runs_give_the_same_figures(tmp_path):
    interactive, test = synthetic_split()

    def make_learner():  # a folder per process, as scripts/evaluate makes it
        return BalaLearner(None, str(tmp_path / str(os.getpid())), {"cooldown": 1.0}, SYNTHETIC_WORDS)
    runs = [evaluate(interactive, test, make_learner, SCENES, orders=2, methods=("bala", "dqn"), noise=(0.1,),
                     params=ProtocolParams(stream="clips"), progress=lambda m: None, workers=workers)
            for workers in (1, 2)]
    one, two = (r["methods"]["bala"] for r in runs)
    for key in ("acc4", "cost4", "questions4", "forgetting", "novelty_auroc", "acc4_noise10", "curve"):
        assert one[key] == two[key], key
    assert runs[0]["methods"]["dqn"] == runs[1]["methods"]["dqn"]
    assert len(runs[1]["_bala_runs"][0].confidence_trace) > 0  # the first run keeps its trace for the plots


def test_scene_type_groups_are_reported_apart(tmp_path):
    """With groups, every method reports acc_/cost_ of the novel and the familiar types, each
    the mean over that group's scenes only, and BALA the novelty AUROC of each group's unseen
    scenes; the table shows them."""
    from bala.evaluation.runner import group_figures
    groups = {"do_nothing": "familiar", "wipe_table": "familiar", "open_door": "novel", "take_phone": "novel"}
    rows = [{"do_nothing": 1.0, "wipe_table": 0.5, "open_door": 0.0, "take_phone": 0.5}]
    costs = [{"do_nothing": 2, "wipe_table": 4, "open_door": 6, "take_phone": 8}]
    figures = group_figures(rows, costs, groups)
    assert figures["acc_familiar"] == (0.75, 0.0) and figures["acc_novel"] == (0.25, 0.0)
    assert figures["cost_familiar"] == (3.0, 0.0) and figures["cost_novel"] == (7.0, 0.0)
    assert group_figures(rows, [4.0], groups)["cost_novel"] == (4.0, 0.0)
    assert "acc_novel" not in group_figures([{"do_nothing": 1.0}], [1.0], groups)
    interactive, test = synthetic_split()
    results = evaluate(interactive, test, lambda: BalaLearner(None, str(tmp_path), {"cooldown": 1.0}, SYNTHETIC_WORDS),
                       SCENES, orders=1, noise=(), params=ProtocolParams(stream="clips"), progress=lambda m: None,
                       budget={"steps": 50}, methods=["bala", "cnn", "dqn"], groups=groups)
    for method in ("bala", "cnn", "dqn"):
        entry = results["methods"][method]
        for key in ("acc_novel", "cost_novel", "acc_familiar", "cost_familiar"):
            assert key in entry, (method, key)
    bala = results["methods"]["bala"]
    final = results["_bala_runs"][0].accuracy_rows[-1]
    assert bala["acc_novel"][0] == pytest.approx(np.mean([final["open_door"], final["take_phone"]]))
    assert 0.0 <= bala["novelty_auroc_novel"][0] <= 1.0 or np.isnan(bala["novelty_auroc_novel"][0])
    data = json.loads(json.dumps({k: v for k, v in results.items() if k != "_bala_runs"}, default=float))
    data["methods"]["cnn"].update(acc_novel=[0.25, 0.0], cost_novel=[1.0, 0.0], acc_familiar=[0.75, 0.0],
                                  cost_familiar=[2.0, 0.0])
    table = markdown_table(data)
    assert "| Acc novel | Cost novel | Acc familiar | Cost familiar |" in table
    assert "| CNN | 0.2500 ± 0.0000 | 1.0 ± 0.0 | 0.7500 ± 0.0000 | 2.0 ± 0.0 |" in table


def test_each_order_is_played_in_its_own_world(tmp_path):
    """Lists of clip sets are worlds: order i is played in world i mod W and nowhere else."""
    a_interactive, a_test = synthetic_split()
    b_interactive = {s: [with_vectors(synthetic_clip(s, 201000 + i), k + 7) for i in range(5)]
                     for k, s in enumerate(SCENES)}
    b_test = {s: [with_vectors(synthetic_clip(s, 301000 + i), k + 7) for i in range(3)] for k, s in enumerate(SCENES)}

    def run(interactive, test):
        return evaluate(interactive, test, lambda: BalaLearner(None, str(tmp_path), {"cooldown": 1.0}, SYNTHETIC_WORDS),
                        SCENES, orders=2, noise=(), params=ProtocolParams(stream="clips"), progress=lambda m: None,
                        methods=["bala"])
    mixed = run([a_interactive, b_interactive], [a_test, b_test])
    only_a = run([a_interactive, a_interactive], [a_test, a_test])
    only_b = run([b_interactive, b_interactive], [b_test, b_test])
    per_order = [r["methods"]["bala"]["acc_per_order"] for r in (mixed, only_a, only_b)]
    assert per_order[0] == [per_order[1][0], per_order[2][1]]
    with pytest.raises(ValueError, match="one corpus per world"):
        evaluate([a_interactive], [a_test, b_test], None, SCENES)
