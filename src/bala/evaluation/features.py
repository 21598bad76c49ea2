"""Per-clip perception outputs for the offline evaluation, computed once and cached.

For every frame of a clip: the CNN noun vector and its top-k noun candidates (what cnn_node
publishes), and once the LSTM's window is full the verb vector and its top-k verb candidates
(what lstm_node publishes), with the same models and the same code paths (batched). The
LSTM's window restarts at each clip: clips are played with a gap longer than lstm_node's
max_gap, which clears its window too."""
import hashlib
import json
import os

import numpy as np
import torch

from bala.perception import cnn as cnn_module
from bala.perception import lstm as lstm_module


class FeatureExtractor:
    def __init__(self, models, top_k=5, batch=16, cache_dir="", ranking="evidence"):
        self.models = models
        self.encoder = cnn_module.NounEncoder(models.cnn)
        self.recurrence = lstm_module.VerbRecurrence(models.lstm)
        self.window = models.window
        self.top_k = top_k
        self.ranking = ranking  # as cnn_node's and lstm_node's ~ranking
        self.batch = batch
        self.cache_dir = cache_dir
        key = "|".join([models.id("cnn"), models.id("lstm"), models.id("nouns"), models.id("verbs"), str(top_k)] +
                       ([] if ranking == "probability" else [ranking]))
        self.key = hashlib.sha256(key.encode()).hexdigest()[:16]

    def _candidates(self, vocabulary, vectors):
        confidences = vocabulary.ranked(vectors, self.ranking)
        values, ids = torch.topk(confidences, min(self.top_k, len(vocabulary.words)), dim=1)
        return [(i.tolist(), [vocabulary.words[j] for j in i.tolist()], v.tolist()) for i, v in zip(ids, values)]

    def clip(self, corpus, clip):
        cached = self._load(clip)
        if cached is not None:
            return cached
        frames = corpus.frames(clip)
        with torch.no_grad():
            nouns = torch.cat([self.encoder.encode(frames[i:i + self.batch]) for i in range(0, len(frames), self.batch)])
            window = min(self.window, len(frames))
            verbs = self.recurrence.windows(nouns, window)
        verb_rows = np.full((len(frames), verbs.shape[1]), np.nan, np.float32)
        verb_rows[window - 1:] = verbs.numpy()
        verb_candidates = [None] * (window - 1) + self._candidates(self.models.verbs, verbs)
        features = {"clip_id": clip.id, "scene": clip.scene, "seed": clip.seed, "frames": len(frames),
                    "nouns": self._candidates(self.models.nouns, nouns), "verbs": verb_candidates,
                    "cnn": nouns.numpy().astype(np.float16), "lstm": verb_rows}
        self._store(clip, features)
        return features

    def _path(self, clip):
        return os.path.join(self.cache_dir, self.key, clip.id) if self.cache_dir else ""

    def _load(self, clip):
        path = self._path(clip)
        if not path or not os.path.exists(path + ".json"):
            return None
        with open(path + ".json") as f:
            features = json.load(f)
        with np.load(path + ".npz") as arrays:
            features["cnn"], features["lstm"] = arrays["cnn"], arrays["lstm"]
        features["nouns"] = [tuple(c) for c in features["nouns"]]
        features["verbs"] = [tuple(c) if c is not None else None for c in features["verbs"]]
        return features

    def _store(self, clip, features):
        path = self._path(clip)
        if not path:
            return
        os.makedirs(os.path.dirname(path), exist_ok=True)
        np.savez(path + ".npz", cnn=features["cnn"], lstm=features["lstm"])
        light = {k: v for k, v in features.items() if k not in ("cnn", "lstm")}
        with open(path + ".json.tmp", "w") as f:
            json.dump(light, f)
        os.replace(path + ".json.tmp", path + ".json")  # the json last: its presence means complete
