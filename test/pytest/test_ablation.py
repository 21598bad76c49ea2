"""config/ablations.yaml and the ablation table (bala.evaluation.ablation; the runs themselves
are `make ablation`, a benchmark)."""
import os

import pytest

from bala import _q_core
from bala.evaluation import ablation
from bala.scenes import PACKAGE_ROOT

SHIPPED_FILE = os.path.join(PACKAGE_ROOT, "config", "ablations.yaml")


def test_every_shipped_ablation_changes_a_real_setting_the_learner_accepts():
    defaults = _q_core.default_settings()
    entries = ablation.load_ablations(SHIPPED_FILE)
    assert len(entries) >= 10
    for entry in entries:
        for key, value in entry["remove"].items():
            assert key in defaults, "%s: %s is no q_learner setting" % (entry["name"], key)
            assert float(value) != defaults[key], "%s: %s = %r is the shipped value" % (entry["name"], key, value)
        _q_core.QLearner({k: float(v) for k, v in entry["remove"].items()}, "")  # in range, or ValueError


def test_malformed_ablation_files_are_refused(tmp_path):
    cases = {
        "expected a list": "name: x\n",
        "entry 1 needs exactly": "- {name: a, rule: r}\n",
        "reserved or repeated": "- {name: a, rule: r, remove: {score_frames: 1}}\n"
                                "- {name: a, rule: r, remove: {score_frames: 2}}\n",
        "remove must map": "- {name: a, rule: r, remove: {}}\n",
        "is not a number": "- {name: a, rule: r, remove: {score_frames: many}}\n",
    }
    for message, text in cases.items():
        path = tmp_path / "a.yaml"
        path.write_text(text)
        with pytest.raises(ablation.AblationError, match=message):
            ablation.load_ablations(str(path))
    (tmp_path / "s.yaml").write_text("- {name: shipped, rule: r, remove: {score_frames: 1}}\n")
    with pytest.raises(ablation.AblationError, match="reserved"):
        ablation.load_ablations(str(tmp_path / "s.yaml"))


def test_settings_become_evaluate_arguments():
    assert ablation.q_setting_args({"same_top_streak": False, "score_frames": 1}) == [
        "--q-setting", "same_top_streak=false", "--q-setting", "score_frames=1"]


def test_table_shows_each_figure_and_its_change_from_the_shipped_learner():
    results = {"scenes": ["a", "b"], "methods": {"bala": {
        "acc2": [0.9, 0.1], "cost2": [3.0, 0.5], "questions2": [2.5, 0.5], "forgetting": [0.0, 0.0],
        "novelty_auroc": [0.8, 0.1], "stable_fraction": [1.0, 0.0], "unasked_error": 0.04,
        "unasked_error_frames": 900}}}
    shipped = ablation.figures(results)
    assert shipped["accN"] == 0.9 and shipped["costN"] == 3.0 and shipped["unasked_error"] == 0.04
    assert shipped["unasked_error_test"] is None
    worse = dict(shipped, accN=0.7, novelty_auroc=None)
    table = ablation.markdown([{"name": "shipped", "rule": "(the shipped learner)", "figures": shipped},
                               {"name": "x", "rule": "the x rule", "figures": worse}], ["a", "b"])
    lines = table.splitlines()
    assert lines[-2].startswith("| shipped | (the shipped learner) | 0.90 | 3.00 |")
    assert "| x | the x rule | 0.70 (-0.20) | 3.00 (+0.00) |" in lines[-1] and "| – |" in lines[-1]
