"""What the learner's word states can tell apart, and how much of it a scoring rule keeps.

    /usr/bin/python3 tools/learner_probe.py [--models models] [--interactive data/corpus/interactive]
                                            [--probe data/corpus/tuning] [--cache build/eval_cache]

Run in a sourced devel space (it uses bala._q_core's neighbours and the evaluation's feature
cache). Part 1: a clip's mean noun candidates, mean verb candidates, both, or its mean 80-d
verb vector -> scene, by nearest centroid (cosine) and softmax regression trained on the
interactive clips, scored on the probe clips. Part 2: the states the learner sees (SceneWords
windows through SceneWordsCore, kind factors applied), with a Q column per scene trained on every
interactive window (supervised, no questions): the weighted-mean rule with its reward update, and
cosine prototypes (the mean window per scene). The decision per probe clip is the best mean score
over its windows after 3 s, as in the evaluation. Part 3: the verb candidates averaged over a
sliding window of k frames (a bag of words without thresholds), cosine prototypes of every
interactive window, and the probe clip's decision by the mean cosine over its windows after 3 s
(as the evaluation decides) — how long a bag-of-words window should be (README "Per-frame words,
averaged scores"). Part 4: cosine prototypes built as the learner builds them from a few
answers, each rewarding a run of consecutive frames — how many frames an answer should teach
(README "Follow-through"). Use the tuning corpus, never the test clips, when the answer chooses
settings (README "Cosine scores")."""
import argparse

import numpy as np
import torch

from bala.evaluation.features import FeatureExtractor
from bala.evaluation.learner import BalaLearner
from bala.perception.corpus import Corpus
from bala.perception.model_files import ModelSet

SKIP = 30  # frames (3 s at 10 Hz), as ProtocolParams.skip_s


def softmax_regression(x, y, classes, test_x):
    xt = torch.tensor(x, dtype=torch.float32)
    yi = torch.tensor([classes.index(v) for v in y])
    w = torch.zeros(x.shape[1], len(classes), requires_grad=True)
    b = torch.zeros(len(classes), requires_grad=True)
    opt = torch.optim.LBFGS([w, b], max_iter=500)

    def closure():
        opt.zero_grad()
        loss = torch.nn.functional.cross_entropy(xt @ w + b, yi) + 1e-3 * (w ** 2).sum()
        loss.backward()
        return loss
    opt.step(closure)
    with torch.no_grad():
        return [classes[i] for i in (torch.tensor(test_x, dtype=torch.float32) @ w + b).argmax(1).tolist()]


def nearest_centroid(x, y, classes, test_x):
    y = np.array(y)
    c = np.stack([x[y == k].mean(0) for k in classes])
    c /= np.linalg.norm(c, axis=1, keepdims=True) + 1e-9
    t = test_x / (np.linalg.norm(test_x, axis=1, keepdims=True) + 1e-9)
    return [classes[i] for i in np.argmax(t @ c.T, 1)]


def frame_candidates(f, key, size):
    """[frames, size]: each frame's candidates of `key` ("nouns" or "verbs"): confidence at the
    vocabulary index, 0 elsewhere and in frames without candidates."""
    out = np.zeros((f["frames"], size))
    for i, c in enumerate(f[key]):
        if c is not None:
            out[i, list(c[0])] = c[2]
    return out


def clip_vector(f, which, sizes):
    parts = []
    for kind, key in (("n", "nouns"), ("v", "verbs")):
        if kind in which:
            reported = sum(c is not None for c in f[key][SKIP:])
            parts.append(frame_candidates(f, key, sizes[key])[SKIP:].sum(0) / max(1, reported))
    if "l" in which:
        x = f["lstm"][SKIP:]
        parts.append(x[np.isfinite(x).all(1)].mean(0))
    return np.concatenate(parts)


def part1(train, probe, sizes):
    y, ty = [f["scene"] for f in train], [f["scene"] for f in probe]
    classes = sorted(set(y))
    print("clip -> scene from mean candidates (%d scenes; trained on %d interactive clips, scored on %d probe clips)"
          % (len(classes), len(train), len(probe)))
    for which, name in (("n", "noun candidates"), ("v", "verb candidates"), ("nv", "noun + verb candidates"),
                        ("l", "80-d verb vector")):
        x = np.stack([clip_vector(f, which, sizes) for f in train])
        tx = np.stack([clip_vector(f, which, sizes) for f in probe])
        mu, sd = x.mean(0), x.std(0) + 1e-6
        reg = softmax_regression((x - mu) / sd, y, classes, (tx - mu) / sd)
        cen = nearest_centroid(x, y, classes, tx)
        print("  %-24s nearest centroid %.3f  softmax regression %.3f"
              % (name, np.mean(np.array(cen) == ty), np.mean(np.array(reg) == ty)))


def learner_windows(learner, clips, factors):
    """[(scene, [{state id: activation} per window after SKIP])]; stamps keep rising across calls."""
    t, out = getattr(learner, "probe_clock", 1000.0), []
    for f in clips:
        windows = []
        for i in range(f["frames"]):
            t += 0.1
            for o in learner.scene_words(t, f["nouns"][i], f["verbs"][i]):
                if i < SKIP:
                    continue
                w = {}
                for e in o.entries:
                    a = e.weight * factors[e.kind]
                    if a > 0:
                        w[e.id] = max(w.get(e.id, 0.0), a)
                windows.append(w)
        out.append((f["scene"], windows))
        t += 5.0  # a gap longer than the words window between clips
    learner.probe_clock = t
    return out


def part2(learner, train, probe, factors, label):
    tr, pr = learner_windows(learner, train, factors), learner_windows(learner, probe, factors)
    ids = sorted({i for _, ws in tr + pr for w in ws for i in w})
    col = {i: n for n, i in enumerate(ids)}
    classes = sorted({s for s, _ in tr})

    def matrix(ws):
        a = np.zeros((len(ws), len(ids)), np.float32)
        for r, w in enumerate(ws):
            for i, v in w.items():
                a[r, col[i]] = v
        return a
    x = np.concatenate([matrix(ws) for _, ws in tr])
    y = np.concatenate([[classes.index(s)] * len(ws) for s, ws in tr])
    keep = x.sum(1) > 0  # windows with no active state (verbs only, before the LSTM's window fills)
    x, y = x[keep], y[keep]
    probes = [(classes.index(s), matrix(ws)) for s, ws in pr if ws]

    def accuracy(score):
        return np.mean([np.argmax(score(a).mean(0)) == s for s, a in probes])
    mean_score = lambda q: lambda a: (a @ q) / np.maximum(a.sum(1, keepdims=True), 1e-9)
    rng = np.random.default_rng(0)
    q = np.zeros((len(ids), len(classes)), np.float32)
    best = 0.0
    for _ in range(3):  # the mean rule's update (learning rates 0.5, push-down above 0.2), every window
        for r in rng.permutation(len(x))[:20000]:
            a, s = x[r], y[r]
            nz = a > 0
            rel, scores = a[nz] / a.max(), (a @ q) / a.sum()
            q[nz, s] = np.clip(q[nz, s] + 0.5 * rel * (1 - scores[s]), 0, 1)
            for c in np.nonzero(scores >= 0.2)[0]:
                if c != s:
                    q[nz, c] = np.clip(q[nz, c] - 0.5 * rel * scores[c], 0, 1)
        best = max(best, accuracy(mean_score(q)))
    p = np.stack([x[y == c].mean(0) for c in range(len(classes))], 1)
    pn = p / (np.linalg.norm(p, axis=0, keepdims=True) + 1e-9)
    cosine = accuracy(lambda a: (a / (np.linalg.norm(a, axis=1, keepdims=True) + 1e-9)) @ pn)
    print("  %-34s %4d states  mean rule (best of 3 epochs) %.3f  cosine prototypes %.3f"
          % (label, len(ids), best, cosine))


def unit(x):
    return x / (np.linalg.norm(x, axis=-1, keepdims=True) + 1e-9)


def clip_accuracy(prototypes, probe, classes):
    """Share of probe clips ((scene, [frames, size]) after SKIP) whose mean cosine to the
    prototypes ([classes, size]) is highest for their own scene, as the evaluation decides."""
    p = unit(prototypes)
    return np.mean([classes[int(np.argmax((unit(a) @ p.T).mean(0)))] == s for s, a in probe])


def sliding_mean(a, frames):
    sums = np.cumsum(np.vstack([np.zeros(a.shape[1]), a]), 0)
    return np.array([(sums[i + 1] - sums[max(0, i + 1 - frames)]) / min(i + 1, frames) for i in range(len(a))])


def part3(train, probe, size):
    print("verb candidates over a sliding window of k frames, cosine prototypes, clip decision by the mean cosine")
    classes = sorted({f["scene"] for f in train})
    for frames in (1, 2, 4, 10, 30, 100):
        tr = [(f["scene"], sliding_mean(frame_candidates(f, "verbs", size), frames)[SKIP:]) for f in train]
        pr = [(f["scene"], sliding_mean(frame_candidates(f, "verbs", size), frames)[SKIP:]) for f in probe]
        prototypes = np.stack([np.concatenate([a for s, a in tr if s == k]).mean(0) for k in classes])
        clip = clip_accuracy(prototypes, pr, classes)
        p = unit(prototypes)
        window = np.mean(np.concatenate([np.argmax(unit(a) @ p.T, 1) == classes.index(s) for s, a in pr]))
        print("  k = %3d frames  per clip %.3f  per window %.3f" % (frames, clip, window))


def part4(train, probe, size, seed=0, repeats=20):
    """Prototypes from a few answers: each answer rewards the mean of `frames` consecutive frames
    of a random interactive clip of the scene (after SKIP), the column a running average at the
    shipped learning rate 0.3 (the first answer sets it); decision as in part 3 (one frame of words)."""
    print("cosine prototypes from n answers, each rewarding `frames` consecutive frames (running average at 0.3)")
    classes = sorted({f["scene"] for f in train})
    clips = {k: [frame_candidates(f, "verbs", size) for f in train if f["scene"] == k] for k in classes}
    pr = [(f["scene"], frame_candidates(f, "verbs", size)[SKIP:]) for f in probe]
    rng = np.random.default_rng(seed)
    for frames in (5, 20, 35):
        for answers in (1, 2, 4, 8):
            accuracies = []
            for _ in range(repeats):
                columns = []
                for k in classes:
                    column = None
                    for _ in range(answers):
                        a = clips[k][rng.integers(len(clips[k]))]
                        start = rng.integers(SKIP, max(SKIP + 1, len(a) - frames))
                        e = a[start:start + frames].mean(0)
                        e = e / (e.max() + 1e-9)
                        column = e if column is None else column + 0.3 * (e - column)
                    columns.append(column)
                accuracies.append(clip_accuracy(np.stack(columns), pr, classes))
            print("  %2d frames x %d answers  per clip %.3f +- %.3f" % (frames, answers, np.mean(accuracies),
                                                                     np.std(accuracies)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--models", default="models")
    ap.add_argument("--interactive", default="data/corpus/interactive")
    ap.add_argument("--probe", default="data/corpus/tuning", help="clips to score on (the tuning corpus)")
    ap.add_argument("--cache", default="build/eval_cache")
    ap.add_argument("--workdir", default="build/learner_probe")
    args = ap.parse_args()
    models = ModelSet(args.models)
    extractor = FeatureExtractor(models, cache_dir=args.cache)

    def load(root):
        corpus = Corpus(root)
        return [extractor.clip(corpus, c) for c in sorted(corpus.clips, key=lambda c: c.seed)]
    train, probe = load(args.interactive), load(args.probe)
    part1(train, probe, {"nouns": len(models.nouns.words), "verbs": len(models.verbs.words)})
    part3(train, probe, len(models.verbs.words))
    part4(train, probe, len(models.verbs.words))
    print("scene from the learner's states, a Q column per scene trained on every interactive window")
    for factors, label in (((1.0, 1.0, 0.5), "nouns 1, verbs 1, associated 0.5"),
                           ((0.0, 1.0, 0.0), "verbs only")):
        learner = BalaLearner(args.models + "/knowledge.db", args.workdir)
        try:
            part2(learner, train, probe, {0: factors[0], 1: factors[1], 2: factors[2]}, label)
        finally:
            learner.close()


if __name__ == "__main__":
    main()
