"""Is the distance of a verb vector to remembered ones a better open-set signal than the words?

    /usr/bin/python3 tools/episodic_probe.py [--models models] [--interactive data/corpus/interactive]
                                             [--test data/corpus/tuning] [--clips 1,2,3] [--stride 5]

Run in a sourced devel space. The protocol's novelty measurement of scripts/evaluate (22 scenes,
the same 5 orders from its seed 0): after the first k scenes of an order are learned, the test
clips of those scenes give negatives and those of scene k+1 positives, one score per frame after
the first 3 s. Here the memory is an oracle one: the verb vectors (every `stride`-th frame once the
LSTM window is full) of the first M interactive clips of each learned scene, and a frame's score
is 1 - its highest cosine to them (the "far from memory" distance of q_learner's episodic memory
before the mapping). Printed per M: the novelty AUROC, and the clip accuracy of the nearest
remembered vector's scene (the majority over a clip's frames, averaged over every step).
The per-clip perception outputs come from scripts/evaluate's cache (build/eval_cache), computed
when missing. Seeds: interactive 200000-, tuning 250000-; no test clip (300000-) is read."""
import argparse

import numpy as np

from bala.evaluation import metrics
from bala.evaluation.features import FeatureExtractor
from bala.evaluation.runner import scene_orders
from bala.perception.corpus import Corpus
from bala.perception.model_files import ModelSet
from bala.perception.runtime import set_threads

SKIP_FRAMES = 30  # the protocol's skip_s (3 s) at 10 Hz


def load(extractor, path):
    corpus = Corpus(path)
    clips = {}
    for clip in sorted(corpus.clips, key=lambda c: c.seed):
        clips.setdefault(clip.scene, []).append(extractor.clip(corpus, clip))
    return clips


def unit_rows(features, start=0):
    rows = np.asarray(features["lstm"], np.float32)[start:]
    rows = rows[~np.isnan(rows).any(1)]
    return rows / np.linalg.norm(rows, axis=1, keepdims=True).clip(1e-9)


def probe(interactive, test, scenes, clips_per_scene, stride):
    aurocs, accuracies = [], []
    for order in scene_orders(scenes, 5, 0):
        positives, negatives, correct, total = [], [], 0, 0
        for k in range(1, len(order)):
            memory, labels = [], []
            for j, scene in enumerate(order[:k]):
                for features in interactive[scene][:clips_per_scene]:
                    rows = unit_rows(features)[::stride]
                    memory.append(rows)
                    labels += [j] * len(rows)
            memory, labels = np.concatenate(memory), np.asarray(labels)

            def far(features):
                similarity = unit_rows(features, SKIP_FRAMES) @ memory.T
                return 1.0 - similarity.max(1), labels[similarity.argmax(1)]

            for j, scene in enumerate(order[:k]):
                for features in test[scene]:
                    distance, nearest = far(features)
                    negatives += distance.tolist()
                    correct += np.bincount(nearest, minlength=k).argmax() == j
                    total += 1
            for features in test[order[k]]:
                positives += far(features)[0].tolist()
        aurocs.append(metrics.auroc(positives, negatives))
        accuracies.append(correct / total)
    return float(np.mean(aurocs)), float(np.mean(accuracies))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--models", default="models")
    p.add_argument("--interactive", default="data/corpus/interactive")
    p.add_argument("--test", default="data/corpus/tuning")
    p.add_argument("--cache", default="build/eval_cache")
    p.add_argument("--clips", default="1,2,3", help="interactive clips per learned scene in the memory")
    p.add_argument("--stride", type=int, default=5, help="every n-th frame of a clip is remembered")
    p.add_argument("--threads", type=int, default=2)
    args = p.parse_args()
    set_threads(args.threads)
    extractor = FeatureExtractor(ModelSet(args.models), top_k=5, cache_dir=args.cache)
    interactive, test = load(extractor, args.interactive), load(extractor, args.test)
    scenes = sorted(set(interactive) & set(test))
    for m in (int(v) for v in args.clips.split(",")):
        auroc, accuracy = probe(interactive, test, scenes, m, args.stride)
        print("memory of %d clip(s) per scene: novelty AUROC %.3f, nearest-vector clip accuracy %.3f" % (
            m, auroc, accuracy))


if __name__ == "__main__":
    main()
