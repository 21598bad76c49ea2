"""The paper's baselines (Table 1), on the same frozen CNN and LSTM vectors as BALA.

* ``cnn``:     4096 -> 100 -> N classifier on CNN noun vectors (per frame);
* ``rnn``:     80 -> 50 -> N classifier on LSTM verb vectors (per frame);
* ``cnn_rnn``: both vectors concatenated (4176 -> 50 -> N, the paper's 50-unit hidden layer);
  these three are trained supervised on every learned scene's training clips; their cost
  is their best number of training iterations (epochs, chosen on a validation split of
  the training clips — never the test clips), as in the paper;
* ``dqn``:     a Q network over the concatenated vectors (4176 -> 100 -> actions), one action
  per learned scene, trained online by the same interactive rewards as BALA (+1 when the
  proposed scene is right, -1 otherwise). It has no asking policy: each decision it asks
  about costs one interaction, until it is stable. Contextual bandit (discount 0), epsilon-
  greedy exploration, experience replay; a new action is added when the human names a new
  scene.

All models are ROS-free torch modules; clip decisions use bala.evaluation.metrics.clip_decision
on their per-frame probabilities.
"""
import copy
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


class SupervisedBaseline:
    """A 3-layer classifier trained supervised; picks its best epoch count on validation."""

    def __init__(self, kind, in_dim, scenes, seed=0, max_epochs=200, patience=20, lr=1e-3, batch=256):
        self.kind = kind
        self.scenes = list(scenes)
        self.seed = seed
        self.in_dim = in_dim
        self.max_epochs = max_epochs
        self.patience = patience
        self.lr = lr
        self.batch = batch
        self.model = None
        self.norm = None
        self.best_epochs = None

    def fit(self, train_x, train_y, val_x, val_y):
        """train_y / val_y: scene names. Returns the best epoch count (the method's cost)."""
        torch.manual_seed(self.seed)
        rng = np.random.default_rng(self.seed)
        index = {s: i for i, s in enumerate(self.scenes)}
        self.norm = Standardizer(train_x)
        x = torch.from_numpy(self.norm(train_x))
        y = torch.tensor([index[s] for s in train_y])
        vx = torch.from_numpy(self.norm(val_x))
        vy = torch.tensor([index[s] for s in val_y])
        model = _mlp(self.in_dim, HIDDEN[self.kind], len(self.scenes))
        optimizer = torch.optim.Adam(model.parameters(), lr=self.lr)
        loss_fn = nn.CrossEntropyLoss()
        best_acc, best_state, best_epoch, since_best = -1.0, None, 0, 0
        for epoch in range(1, self.max_epochs + 1):
            model.train()
            order = torch.from_numpy(rng.permutation(len(x)))
            for start in range(0, len(x), self.batch):
                idx = order[start:start + self.batch]
                optimizer.zero_grad()
                loss_fn(model(x[idx]), y[idx]).backward()
                optimizer.step()
            model.eval()
            with torch.no_grad():
                acc = (model(vx).argmax(1) == vy).float().mean().item()
            if acc > best_acc + 1e-9:
                best_acc, best_state, best_epoch, since_best = acc, copy.deepcopy(model.state_dict()), epoch, 0
            else:
                since_best += 1
                if since_best >= self.patience:
                    break
        model.load_state_dict(best_state)
        self.model = model.eval()
        self.best_epochs = best_epoch
        return best_epoch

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
