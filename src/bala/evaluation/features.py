"""Per-clip perception outputs for the offline evaluation, computed once and cached.

For every frame of a clip: the CNN noun vector and its top-k noun candidates (what cnn_node
publishes), and once the LSTM's window is full the verb vector and its top-k verb candidates
(what lstm_node publishes), with the same models and the same code paths (batched). The
LSTM's window restarts at each clip (the protocol's stream "clips": as if a gap longer than
lstm_node's max_gap, which clears its window, came before each clip).

ContinuousVerbs is the other stream ("continuous"): one LSTM stream over every clip in the
order they are played, its window and running baseline carried from clip to clip, as lstm_node
sees the live stand-in, whose person performs one scene after another."""
import hashlib
import json
import os

import numpy as np
import torch

from bala.perception import cnn as cnn_module
from bala.perception import lstm as lstm_module


def top_candidates(vocabulary, vectors, top_k, ranking):
    """[N, D] vectors -> per row (ids, words, confidences) of its top_k words by `ranking`, as the
    nodes publish them (batched)."""
    confidences = vocabulary.ranked(vectors, ranking)
    values, ids = torch.topk(confidences, min(top_k, len(vocabulary.words)), dim=1)
    return [(i.tolist(), [vocabulary.words[j] for j in i.tolist()], v.tolist()) for i, v in zip(ids, values)]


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
        self.key = hashlib.sha256(key.encode()).hexdigest()[:16]  # what made the features
        self._corpus_keys = {}

    def corpus_key(self, corpus):
        """The cache folder of a corpus's features: the models' key and the corpus's identity (the
        digest of its index.json, which lists every clip with its seeds and names the variations
        file with its content hash), so that clips of the same id rendered under other variation
        ranges, or in another corpus, never share features."""
        if corpus.root not in self._corpus_keys:
            both = "%s|%s" % (self.key, corpus.sha256())
            self._corpus_keys[corpus.root] = hashlib.sha256(both.encode()).hexdigest()[:16]
        return self._corpus_keys[corpus.root]

    def _candidates(self, vocabulary, vectors):
        return top_candidates(vocabulary, vectors, self.top_k, self.ranking)

    def clip(self, corpus, clip):
        cached = self._load(corpus, clip)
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
        self._store(corpus, clip, features)
        return features

    def _path(self, corpus, clip):
        return os.path.join(self.cache_dir, self.corpus_key(corpus), clip.id) if self.cache_dir else ""

    def _load(self, corpus, clip):
        path = self._path(corpus, clip)
        if not path or not os.path.exists(path + ".json"):
            return None
        with open(path + ".json") as f:
            features = json.load(f)
        with np.load(path + ".npz") as arrays:
            features["cnn"], features["lstm"] = arrays["cnn"], arrays["lstm"]
        features["nouns"] = [tuple(c) for c in features["nouns"]]
        features["verbs"] = [tuple(c) if c is not None else None for c in features["verbs"]]
        return features

    def _store(self, corpus, clip, features):
        path = self._path(corpus, clip)
        if not path:
            return
        os.makedirs(os.path.dirname(path), exist_ok=True)
        np.savez(path + ".npz", cnn=features["cnn"], lstm=features["lstm"])
        light = {k: v for k, v in features.items() if k not in ("cnn", "lstm")}
        with open(path + ".json.tmp", "w") as f:
            json.dump(light, f)
        os.replace(path + ".json.tmp", path + ".json")  # the json last: its presence means complete


class ContinuousVerbs:
    """lstm_node's view of the protocol's stream: the clips' cached noun vectors, in the order they
    are played, through one sliding window and one running baseline (bala.perception.lstm's
    VerbWindow, batched per clip; equal to it up to the cache's float16 noun vectors). A clip
    gets verb candidates from its first frame once the stream has seen a window of frames."""

    def __init__(self, models, top_k=5, ranking="evidence", settle=None):
        """settle: a lstm.SettleRestart, as lstm_node's (None: the baseline never starts again)."""
        self.recurrence = lstm_module.VerbRecurrence(models.lstm)
        self.window = models.window
        self.verbs = models.verbs
        self.top_k = top_k
        self.ranking = ranking
        self.settle = settle
        self.baseline = None   # running mean of the projections so far
        self.tail = None       # the last window - 1 (baselined) projections

    def clip(self, features):
        """One clip's features (FeatureExtractor.clip) -> its per-frame verb candidates (None while
        the stream holds less than a window), advancing the stream past the clip."""
        return self.clip_with_vectors(features)[0]

    @torch.no_grad()
    def clip_with_vectors(self, features):
        """As clip(), and the per-frame verb vectors (float32 [80] arrays, None where there are no
        candidates) -> (candidates, vectors)."""
        nouns = torch.from_numpy(np.asarray(features["cnn"], np.float32))
        restarts = {t for t in range(len(nouns)) if self.settle is not None and self.settle.update(nouns[t])}
        projections, self.baseline = self.recurrence.continue_baseline(self.recurrence.project(nouns), self.baseline,
                                                                       restarts)
        sequence = projections if self.tail is None else torch.cat([self.tail, projections])
        self.tail = sequence[-(self.window - 1):].clone() if self.window > 1 else sequence[:0].clone()
        rows = [None] * len(features["cnn"])
        per_frame = [None] * len(rows)
        vectors = self.recurrence.recur_windows(sequence, self.window)
        if len(vectors):
            rows[len(rows) - len(vectors):] = top_candidates(self.verbs, vectors, self.top_k, self.ranking)
            per_frame[len(rows) - len(vectors):] = list(vectors.numpy())
        return rows, per_frame
