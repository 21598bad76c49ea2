"""Learner states from the LSTM's 80-d verb vector, next to the bag of words (a probe; not in the
nodes yet): a codebook of verb-vector directions from the pretraining windows, and the states a
frame's verb vector gives (its nearest codewords). tools/verb_code_probe.py runs the offline
evaluation with them (README "Learner states from the verb vector")."""
import glob
import os

import numpy as np
import torch

from bala.evaluation import learner as learner_module
from bala.knowledge.scene_words import Entry
from bala.knowledge.store import VERB
from bala.perception import lstm as lstm_module

CODE_ID_BASE = 50_000_000  # no word has such an id; code states never reach the knowledge graph


def build_codebook(models, features_root, k, rounds=30, seed=0):
    """(mean [80], centres [k, 80]) from every pretraining window's verb vector (the LSTM windows
    of the cached noun vectors under features_root/*/train)."""
    recurrence = lstm_module.VerbRecurrence(models.lstm)
    files = sorted(glob.glob(os.path.join(features_root, "*", "train", "*.pt")))
    if not files:
        raise FileNotFoundError("no cached pretraining noun vectors under %s/*/train (make pretrain writes them "
                                "to data/pretrain_work/features)" % features_root)
    with torch.no_grad():
        vectors = torch.cat([recurrence.windows(v, min(models.window, len(v)))
                             for v in (torch.load(f, weights_only=True).float() for f in files)])
    mean = vectors.mean(0)
    unit = torch.nn.functional.normalize(vectors - mean, dim=1)
    centres = unit[torch.randperm(len(unit), generator=torch.Generator().manual_seed(seed))[:k]].clone()
    for _ in range(rounds):
        nearest = (unit @ centres.T).argmax(1)
        for c in range(k):
            members = unit[nearest == c]
            if len(members):
                centres[c] = torch.nn.functional.normalize(members.mean(0), dim=0)
    sizes = torch.bincount((unit @ centres.T).argmax(1), minlength=k)
    print("verb codes: %d codewords from %d windows of %d clips (cluster sizes %d to %d)" % (
        k, len(unit), len(files), sizes.min(), sizes.max()))
    return mean.numpy(), centres.numpy()


def code_states(vector, mean, centres, top, factor):
    """[(id, weight)] of the `top` codewords nearest one verb vector (none before the window fills)."""
    if vector is None or np.isnan(vector).any():
        return []
    direction = vector - mean
    direction = direction / (np.linalg.norm(direction) + 1e-9)
    cosines = centres @ direction
    return [(CODE_ID_BASE + int(c), factor * max(0.0, float(cosines[c]))) for c in np.argsort(-cosines)[:top]]


def install(mean, centres, top, factor):
    """Makes the evaluation's BALA learner see the code states, for this process only: the
    learner class of bala.evaluation.learner (scripts/evaluate's cli takes it from there when it
    runs), which the stream player hands each frame's verb vector."""

    class CodeStateLearner(learner_module.BalaLearner):
        verb_vector = None  # the frame's 80-d verb vector (frame() sets it)

        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            apply_scene_event = self.words.apply_scene_event

            def words_only(kind, scene, ids, weights):  # code states never reach the knowledge graph
                kept = [(i, w) for i, w in zip(ids, weights) if i < CODE_ID_BASE]
                apply_scene_event(kind, scene, [i for i, _ in kept], [w for _, w in kept])
            self.words.apply_scene_event = words_only

        def frame(self, stamp, nouns, verbs, verb_vector=None):
            self.verb_vector = None if verb_vector is None else np.asarray(verb_vector, np.float32)
            return super().frame(stamp, nouns, verbs, verb_vector)

        def scene_words(self, stamp, nouns, verbs):
            if self.verb_vector is None:
                return super().scene_words(stamp, nouns, verbs)
            codes = [Entry(i, "code:%d" % (i - CODE_ID_BASE), VERB, w, None)
                     for i, w in code_states(self.verb_vector, mean, centres, top, factor)]
            return [out._replace(entries=out.entries + codes) for out in super().scene_words(stamp, nouns, verbs)]

    learner_module.BalaLearner = CodeStateLearner  # cli.main imports it from the module when it runs
