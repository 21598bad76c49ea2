"""Baselines on small synthetic features: they learn what is learnable, and report a cost."""
import numpy as np

from bala.evaluation.baselines import DQNBaseline, SupervisedBaseline
from bala.evaluation.metrics import mean_accuracy


def blobs(n_per, scenes, dim, seed, spread=1.0):
    rng = np.random.default_rng(seed)
    centres = np.random.default_rng(99).normal(0, 3, size=(len(scenes), dim))
    x = np.concatenate([c + rng.normal(0, spread, size=(n_per, dim)) for c in centres]).astype(np.float32)
    y = [s for s in scenes for _ in range(n_per)]
    return x, y


SCENES = ["a", "b", "c", "d"]


def test_supervised_baseline_learns_separable_scenes_in_its_fixed_budget():
    x, y = blobs(60, SCENES, 80, seed=1)
    tx, ty = blobs(30, SCENES, 80, seed=3)
    seen = []
    model = SupervisedBaseline("rnn", 80, SCENES, seed=0, steps=120, batch=32)
    model.fit(x, y, checkpoints=(1, 60), on_checkpoint=seen.append)
    assert seen == [1, 60]  # the budget sweep's checkpoints, in order
    decisions = [SCENES[i] for i in model.predict_proba(tx).argmax(1)]
    assert mean_accuracy(ty, decisions) > 0.95


def test_supervised_baseline_trains_exactly_its_steps_whatever_the_data_size():
    # a budget in steps: one labelled clip or eight get the same number of updates
    for n_per in (3, 300):
        x, y = blobs(n_per, SCENES, 10, seed=1)
        model = SupervisedBaseline("rnn", 10, SCENES, seed=0, steps=7, batch=16)
        optimizer_steps = []
        model.fit(x, y, checkpoints=range(1, 100), on_checkpoint=optimizer_steps.append)
        assert optimizer_steps == list(range(1, 8))


def test_supervised_baseline_is_deterministic_under_a_seed():
    x, y = blobs(30, SCENES, 20, seed=1, spread=3.0)
    vx, _ = blobs(10, SCENES, 20, seed=2, spread=3.0)
    runs = []
    for _ in range(2):
        model = SupervisedBaseline("rnn", 20, SCENES, seed=5, steps=30)
        model.fit(x, y)
        runs.append(model.predict_proba(vx))
    assert np.allclose(runs[0], runs[1])


def test_dqn_learns_from_rewards_and_grows_actions():
    x, y = blobs(200, SCENES, 30, seed=4)
    dqn = DQNBaseline(30, hidden=32, seed=0, epsilon=0.2)
    dqn.set_normalizer(x)
    order = np.random.default_rng(0).permutation(len(x))
    for i in order:
        truth = y[i]
        if truth not in dqn.scenes:
            dqn.add_scene(truth)  # the human names a new scene
        proposed = dqn.act(x[i])
        dqn.reward(x[i], proposed, 1.0 if proposed == truth else -1.0)
    tx, ty = blobs(30, SCENES, 30, seed=5)
    decisions = [dqn.act(v, explore=False) for v in tx]
    assert mean_accuracy(ty, decisions) > 0.9
    assert dqn.predict_proba(tx).shape == (len(tx), 4)
