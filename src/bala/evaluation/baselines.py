"""The paper's baselines (Table 1), on the same frozen CNN and LSTM vectors as BALA.

* ``cnn``:     4096 -> 100 -> N classifier on CNN noun vectors (per frame);
* ``rnn``:     80 -> 50 -> N classifier on LSTM verb vectors (per frame);
* ``cnn_rnn``: both vectors concatenated (4176 -> 50 -> N, the paper's 50-unit hidden layer);
  these three are trained supervised on k labelled clips of every scene (every frame of them),
  with a training budget fixed beforehand (``TRAINING_BUDGET``, chosen on the tuning split by
  ``make eval-budget``); no early stopping, so nothing is chosen on a validation clip. Their cost is
  k human acts per scene: one labelled clip is one act.
* ``dqn``:     a Q network over the concatenated vectors (4176 -> 100 -> actions), one action
  per learned scene, trained online by the same interactive rewards as BALA (+1 when the
  proposed scene is right, -1 otherwise). It has no asking policy: each decision it asks
  about costs one human act, and naming a new scene one more, until it is stable. Contextual
  bandit (discount 0), epsilon-greedy exploration, experience replay; a new action is added
  when the human names a new scene.

All models are ROS-free torch modules; clip decisions use bala.evaluation.metrics.clip_decision
on their per-frame probabilities.
"""
import random

import numpy as np
import torch
from torch import nn

HIDDEN = {"cnn": 100, "rnn": 50, "cnn_rnn": 50}


def _mlp(in_dim, hidden, out_dim):
    return nn.Sequential(nn.Linear(in_dim, hidden), nn.ReLU(), nn.Linear(hidden, out_dim))


class Standardizer:
    """Per-dimension standardisation fitted on training features only."""

    def __init__(self, features):
        features = np.asarray(features, dtype=np.float32)
        self.mean = features.mean(axis=0)
        self.scale = features.std(axis=0) + 1e-6

    def __call__(self, features):
        return (np.asarray(features, dtype=np.float32) - self.mean) / self.scale


# The supervised baselines' training budget: Adam steps on shuffled batches of frames, whatever
# the number of labelled clips, per kind. Chosen on the tuning split (make eval-budget
# SCENES=all: 22 scenes, 5 orders, 10 to 1600 steps, results/tuning/budget_sweep_full.json):
# for each kind the step count with the highest tuning accuracy averaged over k = 1, 2, 4, 8
# labelled clips per scene. The classifiers on the
# 4096-d CNN vectors do best after the fewest steps tried and worse the longer they train
# (they fit the labelled clips' looks, which the test clips do not share); the one on the 80-d
# verb vectors peaks at a few hundred.
TRAINING_STEPS = {"cnn": 10, "rnn": 200, "cnn_rnn": 10}
TRAINING_BUDGET = {"steps": TRAINING_STEPS, "batch": 128, "lr": 1e-3, "weight_decay": 1e-4}


def training_steps(kind, steps=None):
    """The steps a kind trains for: `steps` if given (an int for every kind, or a dict by kind),
    else its shipped budget."""
    steps = TRAINING_STEPS if steps is None else steps
    return int(steps[kind] if isinstance(steps, dict) else steps)


class SupervisedBaseline:
    """A 3-layer classifier trained supervised for a fixed number of steps."""

    def __init__(self, kind, in_dim, scenes, seed=0, steps=None, batch=TRAINING_BUDGET["batch"],
                 lr=TRAINING_BUDGET["lr"], weight_decay=TRAINING_BUDGET["weight_decay"]):
        self.kind = kind
        self.scenes = list(scenes)
        self.seed = seed
        self.in_dim = in_dim
        self.steps = training_steps(kind, steps)
        self.lr = lr
        self.weight_decay = weight_decay
        self.batch = batch
        self.model = None
        self.norm = None

    def fit(self, train_x, train_y, checkpoints=(), on_checkpoint=None):
        """train_y: scene names. Trains for self.steps steps; at each step count in checkpoints,
        calls on_checkpoint(steps) with the model as trained so far (for the budget sweep)."""
        torch.manual_seed(self.seed)
        rng = np.random.default_rng(self.seed)
        index = {s: i for i, s in enumerate(self.scenes)}
        self.norm = Standardizer(train_x)
        x = torch.from_numpy(self.norm(train_x))
        y = torch.tensor([index[s] for s in train_y])
        self.model = _mlp(self.in_dim, HIDDEN[self.kind], len(self.scenes))
        optimizer = torch.optim.Adam(self.model.parameters(), lr=self.lr, weight_decay=self.weight_decay)
        loss_fn = nn.CrossEntropyLoss()
        checkpoints = set(checkpoints)
        order, cursor = rng.permutation(len(x)), 0
        for step in range(1, self.steps + 1):
            if cursor + self.batch > len(x):
                order, cursor = rng.permutation(len(x)), 0
            idx = torch.from_numpy(order[cursor:cursor + self.batch])
            cursor += self.batch
            self.model.train()
            optimizer.zero_grad()
            loss_fn(self.model(x[idx]), y[idx]).backward()
            optimizer.step()
            if step in checkpoints and on_checkpoint is not None:
                self.model.eval()
                on_checkpoint(step)
        self.model.eval()
        return self

    def predict_proba(self, features):
        with torch.no_grad():
            logits = self.model(torch.from_numpy(self.norm(features)))
            return torch.softmax(logits, dim=1).numpy()


class DQNBaseline:
    """A Q network learning scene decisions from interactive +1/-1 rewards."""

    def __init__(self, in_dim, hidden=100, seed=0, lr=1e-3, epsilon=0.1, replay=5000, batch=64,
                 updates_per_step=4):
        self.in_dim = in_dim
        self.hidden = hidden
        self.lr = lr
        self.epsilon = epsilon
        self.batch = batch
        self.updates_per_step = updates_per_step
        self.replay_size = replay
        self.rng = random.Random(seed)
        torch.manual_seed(seed)
        self.scenes = []
        self.replay = []  # (features, action, reward)
        self.body = nn.Sequential(nn.Linear(in_dim, hidden), nn.ReLU())
        self.head = None
        self.optimizer = None
        self.norm = None

    def set_normalizer(self, features):
        self.norm = Standardizer(features)

    def _features(self, features):
        x = np.asarray(features, dtype=np.float32)
        return self.norm(x) if self.norm is not None else x

    def add_scene(self, name):
        """Adds an action; the old actions' weights are kept."""
        if name in self.scenes:
            return
        self.scenes.append(name)
        head = nn.Linear(self.hidden, len(self.scenes))
        with torch.no_grad():
            head.weight.zero_()
            head.bias.zero_()
            if self.head is not None:
                head.weight[:-1] = self.head.weight
                head.bias[:-1] = self.head.bias
        self.head = head
        self.optimizer = torch.optim.Adam(list(self.body.parameters()) + list(self.head.parameters()), lr=self.lr)

    def q_values(self, features):
        if not self.scenes:
            return np.zeros((len(np.atleast_2d(features)), 0), np.float32)
        with torch.no_grad():
            x = torch.from_numpy(self._features(np.atleast_2d(features)))
            return self.head(self.body(x)).numpy()

    def act(self, features, explore=True):
        """The scene proposed for one feature vector (epsilon-greedy when explore)."""
        if not self.scenes:
            return None
        if explore and self.rng.random() < self.epsilon:
            return self.rng.choice(self.scenes)
        return self.scenes[int(np.argmax(self.q_values(features)[0]))]

    def reward(self, features, scene, reward):
        """Stores (features, proposed scene, reward) and trains on a replay batch."""
        self.replay.append((self._features(features), self.scenes.index(scene), float(reward)))
        if len(self.replay) > self.replay_size:
            self.replay.pop(self.rng.randrange(len(self.replay)))
        for _ in range(self.updates_per_step):
            batch = [self.replay[self.rng.randrange(len(self.replay))] for _ in range(min(self.batch, len(self.replay)))]
            x = torch.from_numpy(np.stack([b[0] for b in batch]))
            a = torch.tensor([b[1] for b in batch])
            r = torch.tensor([b[2] for b in batch])
            q = self.head(self.body(x)).gather(1, a[:, None])[:, 0]
            loss = ((q - r) ** 2).mean()
            self.optimizer.zero_grad()
            loss.backward()
            self.optimizer.step()

    def predict_proba(self, features):
        """Softmax over Q values, for clip decisions (the same rule as every method)."""
        q = self.q_values(features)
        if q.shape[1] == 0:
            return q
        e = np.exp(q - q.max(axis=1, keepdims=True))
        return e / e.sum(axis=1, keepdims=True)
