"""Why the live and the continuous offline streams misread do_nothing: the LSTM's running baseline.

    /usr/bin/python3 tools/stream_baseline_probe.py [--models models] [--test data/corpus/test]
        [--interactive data/corpus/interactive] [--probe data/corpus/tuning] [--cache build/eval_cache]

Run in a sourced devel space (it uses the evaluation's feature cache). Part 1: each do_nothing
test clip is played after a clip of another scene (3 rounds, seeded), through the continuous
stream of the offline evaluation (features.ContinuousVerbs: one sliding window and one running
baseline over the clips as played), and the share of its frames after the window is full whose
top verb is a do_nothing verb (happen, stay, stand, wait, idle) is printed, for the stream
without restarts, with lstm_node's settle restart (lstm.SettleRestart), with the baseline started
again at the clip's first frame (what no stream can see), and with the window started again
there. Part 2: the learner probe's part 3 (cosine prototypes of one-frame verb candidates trained
on every interactive frame, the probe clip decided by its mean cosine after 3 s) with the shipped
baseline (from the clip's first frame) and with a baseline started at each window's first frame,
which would make every window independent of what came before (README "Settle restart of the
running baseline").
"""
import argparse
import os
import random
import sys

import numpy as np
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from learner_probe import SKIP, clip_accuracy, frame_candidates  # noqa: E402

from bala.evaluation.features import ContinuousVerbs, FeatureExtractor, top_candidates  # noqa: E402
from bala.perception import lstm as lstm_module  # noqa: E402
from bala.perception.corpus import Corpus  # noqa: E402
from bala.perception.model_files import ModelSet  # noqa: E402

DO_NOTHING_VERBS = {"happen", "stay", "stand", "wait", "idle"}


def part1(models, extractor, test, rounds=3, seed=0):
    by_scene = {}
    for f in test:
        by_scene.setdefault(f["scene"], []).append(f)
    others = sorted(s for s in by_scene if s != "do_nothing")
    print("do_nothing test clips played after another scene's clip (continuous stream), "
          "frames whose top verb is a do_nothing verb:")
    for mode in ("no restart", "settle restart (lstm_node's)", "baseline restarted at the clip",
                 "window restarted at the clip"):
        rng = random.Random(seed)
        stream = ContinuousVerbs(models, extractor.top_k, extractor.ranking,
                                 lstm_module.SettleRestart() if mode.startswith("settle") else None)
        hits = []
        for r in range(rounds):
            for f in by_scene["do_nothing"]:
                before = by_scene[rng.choice(others)]
                stream.clip(before[r % len(before)])
                if mode.startswith("baseline"):
                    stream.baseline = None
                elif mode.startswith("window"):
                    stream.tail = None
                for row in stream.clip(f):
                    if row is not None:
                        hits.append(row[1][int(np.argmax(row[2]))] in DO_NOTHING_VERBS)
        print("  %-32s %.2f of %d frames" % (mode, np.mean(hits), len(hits)))


@torch.no_grad()
def window_baseline_verbs(models, extractor, recurrence, f):
    """The clip's verb candidates with a running baseline started at each window's first frame."""
    window, tau = models.window, recurrence.baseline_frames
    p = recurrence.project(torch.from_numpy(np.asarray(f["cnn"], np.float32)))
    rows = [None] * len(p)
    if len(p) >= window:
        segments = torch.stack([p[e - window + 1:e + 1] for e in range(window - 1, len(p))])
        vectors = recurrence.recur(recurrence.relative(segments, lstm_module.running_baseline(segments, tau)))
        rows[window - 1:] = top_candidates(models.verbs, vectors, extractor.top_k, extractor.ranking)
    return dict(f, verbs=rows)


def part2(models, extractor, train, probe):
    size = len(models.verbs.words)
    classes = sorted({f["scene"] for f in train})

    def accuracy(tr, pr):
        rows = lambda clips: [(f["scene"], frame_candidates(f, "verbs", size)[SKIP:]) for f in clips]
        prototypes = np.stack([np.concatenate([a for s, a in rows(tr) if s == k]).mean(0) for k in classes])
        return clip_accuracy(prototypes, rows(pr), classes)
    recurrence = lstm_module.VerbRecurrence(models.lstm)
    print("one-frame verb prototypes (learner probe part 3, k = 1), per probe clip:")
    print("  baseline from the clip's first frame (shipped)   %.3f" % accuracy(train, probe))
    tw = [window_baseline_verbs(models, extractor, recurrence, f) for f in train]
    pw = [window_baseline_verbs(models, extractor, recurrence, f) for f in probe]
    print("  baseline from each window's first frame          %.3f" % accuracy(tw, pw))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--models", default="models")
    ap.add_argument("--test", default="data/corpus/test")
    ap.add_argument("--interactive", default="data/corpus/interactive")
    ap.add_argument("--probe", default="data/corpus/tuning")
    ap.add_argument("--cache", default="build/eval_cache")
    args = ap.parse_args()
    torch.set_num_threads(1)
    models = ModelSet(args.models)
    extractor = FeatureExtractor(models, cache_dir=args.cache)

    def load(root):
        corpus = Corpus(root)
        return [extractor.clip(corpus, c) for c in sorted(corpus.clips, key=lambda c: c.seed)]
    part1(models, extractor, load(args.test))
    part2(models, extractor, load(args.interactive), load(args.probe))


if __name__ == "__main__":
    main()
