#!/usr/bin/python3
"""Linear verb probe on cached noun vectors: how much of the verbs a window's features carry.

Trains a linear multi-label head (BCE over the caption verbs, AdamW, cosine schedule, dropout
0.5) on 40-frame windows of the training clips' noun vectors and prints held-out verb top-1
(the most confident verb is one of the clip's caption verbs) over every second window, plus the
same on every fourth training clip (how well it fits what it saw). Features: the cache that
`scripts/pretrain` writes (WORK/features/<cnn sha256[:16]>/{train,heldout}/<clip id>.pt).

  /usr/bin/python3 tools/verb_probe.py data/pretrain_work/features/<sha> --probe meandiff

Probes: `mean` (the window's mean standardised noun vector) and `meandiff` (that plus the mean
of its last 10 frames minus the mean of its first 10). Deterministic under --seed.
"""
import argparse
import math
import os
import sys

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from bala.perception import labels, lstm  # noqa: E402
from bala.perception.pretrain import _cosine_lr  # noqa: E402
from bala.perception.corpus import Corpus  # noqa: E402

WINDOW = 40


def load(features, split, corpus_dir, step=1):
    corpus = Corpus(corpus_dir)
    clips = corpus.clips[::step]
    vectors = [torch.load(os.path.join(features, split, c.id + ".pt"), weights_only=True).float() for c in clips]
    verbs = [labels.ClipWords(corpus.meta(c).get("captions") or c.captions).verbs for c in clips]
    return vectors, verbs


class Probe(nn.Module):
    def __init__(self, dim, classes, with_difference):
        super().__init__()
        self.with_difference = with_difference
        self.head = nn.Linear(dim * (2 if with_difference else 1), classes)
        self.dropout = nn.Dropout(0.5)

    def forward(self, x):
        features = x.mean(1)
        if self.with_difference:
            features = torch.cat([features, x[:, -10:].mean(1) - x[:, :10].mean(1)], 1)
        return self.head(self.dropout(features))


def subtract_baseline(x, kind, ema_frames):
    """[T, D] noun vectors -> the same minus a per-clip baseline (what stays still in view)."""
    if kind == "none":
        return x
    if kind == "clip-mean":
        return x - x.mean(0)
    if kind == "first":
        return x - x[:1]
    return lstm.subtract_running_baseline(x, ema_frames)


def top1(model, vectors, targets, every):
    model.eval()
    hits = count = 0
    with torch.no_grad():
        for x, y in zip(vectors, targets):
            starts = range(0, x.shape[0] - WINDOW + 1, every)
            best = model(torch.stack([x[s:s + WINDOW] for s in starts])).argmax(1)
            hits += float(y[best].sum())
            count += len(starts)
    return hits / count


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("features", help="feature cache folder of one CNN (WORK/features/<sha>)")
    parser.add_argument("--probe", choices=["mean", "meandiff"], default="meandiff")
    parser.add_argument("--train-split", default="train", help="subfolder of the training clips' vectors")
    parser.add_argument("--train-corpus", default="data/corpus/pretrain")
    parser.add_argument("--train-step", type=int, default=1, help="use every n-th training clip")
    parser.add_argument("--heldout-corpus", default="data/corpus/heldout")
    parser.add_argument("--baseline", choices=["none", "clip-mean", "first", "ema"], default="none",
                        help="subtract from each noun vector its clip's mean (not causal: an upper bound), "
                             "its clip's first frame, or a running mean (--ema-frames)")
    parser.add_argument("--ema-frames", type=float, default=100.0,
                        help="time constant of the running mean, frames (default %(default)s)")
    parser.add_argument("--epochs", type=int, default=24)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    train, train_verbs = load(args.features, args.train_split, args.train_corpus, args.train_step)
    heldout, heldout_verbs = load(args.features, "heldout", args.heldout_corpus)
    words = sorted({v for s in train_verbs + heldout_verbs for v in s})
    train = [subtract_baseline(x, args.baseline, args.ema_frames) for x in train]
    heldout = [subtract_baseline(x, args.baseline, args.ema_frames) for x in heldout]
    stacked = torch.cat(train)
    mean, std = stacked.mean(0), stacked.std(0).clamp(min=1e-3)
    train = [(x - mean) / std for x in train]
    heldout = [(x - mean) / std for x in heldout]
    y_train = torch.tensor([[w in s for w in words] for s in train_verbs]).float()
    y_heldout = torch.tensor([[w in s for w in words] for s in heldout_verbs]).float()
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    model = Probe(train[0].shape[1], len(words), args.probe == "meandiff")
    optimizer = torch.optim.AdamW(model.parameters(), lr=2e-3, weight_decay=1e-4)
    batch, per_clip = 64, 8
    steps = math.ceil(len(train) * per_clip / batch)
    total = steps * args.epochs
    for epoch in range(args.epochs):
        samples = [(c, int(rng.integers(0, train[c].shape[0] - WINDOW + 1)))
                   for c in range(len(train)) for _ in range(per_clip)]
        order = rng.permutation(len(samples))
        model.train()
        for step in range(steps):
            chosen = [samples[i] for i in order[step * batch:(step + 1) * batch]]
            x = torch.stack([train[c][s:s + WINDOW] for c, s in chosen])
            for group in optimizer.param_groups:
                group["lr"] = _cosine_lr(2e-3, epoch * steps + step, total)
            loss = F.binary_cross_entropy_with_logits(model(x), y_train[[c for c, _ in chosen]])
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
    print("baseline %s: " % args.baseline, end="")
    print("probe %s: %d training clips, %d held-out clips, %d verbs: held-out verb top-1 %.4f, training %.4f"
          % (args.probe, len(train), len(heldout), len(words), top1(model, heldout, y_heldout, 2),
             top1(model, train[::4], y_train[::4], 4)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
