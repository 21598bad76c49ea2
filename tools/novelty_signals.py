"""Which combination of q_learner's novelty signals separates new scenes from learned ones best?

    /usr/bin/python3 tools/novelty_signals.py --dump FILE.pkl -- EVALUATE-ARGUMENTS...
    /usr/bin/python3 tools/novelty_signals.py --load FILE.pkl

Run in a sourced devel space. The first form runs scripts/evaluate's BALA protocol (the
arguments after --, e.g. `--models models --interactive data/corpus/interactive --test
data/corpus/tuning --tuning --scenes all --orders 5 --methods bala --noise "" --out /tmp/x`) and
records, for every frame of every test pass, the novelty signals the learner reported (unknown
mass, best score, instability, the raw distance to the episodic memory) and whether the frame
counts as a positive (a not-yet-learned scene) or a negative (a learned scene) of the protocol's
novelty AUROC. The second form (or the first, after the run) rescores those frames with other
weights, memory mappings and smoothing windows and prints each variant's AUROC (mean over the
orders, as scripts/evaluate reports it, on the frames with evidence; --grid searches a grid).
The learning itself is the shipped one; a variant that changes the score also changes when the
learner asks, so a variant worth keeping must be rerun through scripts/evaluate. Use the tuning
corpus (seeds 250000-), never the test clips, to choose."""
import argparse
import itertools
import pickle
import sys

import numpy as np

from bala.evaluation import metrics, protocol, runner


class _Frame(float):
    """A novelty value the protocol collects, carrying where it came from."""
    __slots__ = ("play", "index")


def record(evaluate_args):
    plays = []   # per test pass of one clip: list of per-frame signal dicts
    results = []
    original_play = protocol.StreamPlayer.play

    def play(self, clip, learning=True):
        if learning:
            return original_play(self, clip, learning)
        frames = []
        learner = self.learner
        inner = learner.q.observe

        def observe(*args, **kwargs):
            d = inner(*args, **kwargs)
            confidences = list(d["confidences"])
            frames.append({"novelty": d["novelty"], "unknown": d["unknown_mass"], "unstable": d["instability"],
                           "far": d["far_from_memory"], "distance": d.get("memory_distance", -1.0),
                           "best": max(confidences) if confidences else 0.0, "evidence": d.get("evidence", True)})
            return d

        learner.q = _Proxy(learner.q, observe)
        try:
            decision, asked, novelty = original_play(self, clip, learning)
        finally:
            learner.q = learner.q.target
        every = getattr(novelty, "all_frames", novelty)
        skip = len(frames) - len(every)
        tagged = []
        for i, value in enumerate(every):
            f = _Frame(value)
            f.play, f.index = len(plays), skip + i
            tagged.append(f)
        plays.append(frames)
        return decision, asked, protocol.NoveltyTrace([f for f in tagged if frames[f.index]["evidence"]], tagged)

    original_run_order = runner.run_order

    def run_order(*args, **kwargs):
        result = original_run_order(*args, **kwargs)
        results.append(([(f.play, f.index) for f in result.novelty_positive_all_frames],
                        [(f.play, f.index) for f in result.novelty_negative_all_frames]))
        return result

    protocol.StreamPlayer.play = play
    runner.run_order = run_order
    from bala.evaluation import cli
    cli.main(evaluate_args)
    return {"plays": plays, "runs": results}


class _Proxy:
    """The learner's _q_core.QLearner with observe wrapped."""

    def __init__(self, target, observe):
        self.target = target
        self.observe = observe

    def __getattr__(self, name):
        return getattr(self.target, name)


class Frames:
    """Every recorded frame, flat, with each frame's play start (smoothing stays within a play)."""

    def __init__(self, data):
        plays = data["plays"]
        offsets = np.cumsum([0] + [len(p) for p in plays])
        flat = [f for p in plays for f in p]
        self.recorded = np.array([f["novelty"] for f in flat])
        self.unknown = np.array([f["unknown"] for f in flat])
        self.low = 1.0 - np.clip(np.array([f["best"] for f in flat]), 0.0, 1.0)
        self.unstable = np.array([f["unstable"] for f in flat])
        self.distance = np.array([f["distance"] for f in flat], float)
        self.distance[self.distance < 0] = np.nan
        self.evidence = np.array([f.get("evidence", True) for f in flat], bool)
        self.start = np.repeat(offsets[:-1], [len(p) for p in plays])
        self.runs = [(np.array([offsets[p] + i for p, i in pos], int), np.array([offsets[p] + i for p, i in neg], int))
                     for pos, neg in data["runs"]]

    def smoothed(self, values, frames):
        """Trailing mean over `frames` frames within a play, ignoring NaN."""
        if frames <= 1:
            return values
        finite = np.isfinite(values)
        sums = np.concatenate([[0.0], np.cumsum(np.where(finite, values, 0.0))])
        counts = np.concatenate([[0], np.cumsum(finite)])
        j = np.arange(len(values))
        lo = np.maximum(self.start, j - frames + 1)
        n = counts[j + 1] - counts[lo]
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(n > 0, (sums[j + 1] - sums[lo]) / np.maximum(n, 1), np.nan)

    def scores(self, w_unknown, w_low, w_unstable, w_memory, near, far, smooth_memory, smooth_score):
        memory = np.clip((self.smoothed(self.distance, smooth_memory) - near) / max(far - near, 1e-6), 0.0, 1.0)
        has = np.isfinite(memory)
        wm = np.where(has, w_memory, 0.0)
        total = w_unknown + w_low + w_unstable + wm
        score = (w_unknown * self.unknown + w_low * self.low + w_unstable * self.unstable +
                 wm * np.where(has, memory, 0.0)) / np.maximum(total, 1e-9)
        return self.smoothed(np.clip(score, 0.0, 1.0), smooth_score)

    def auroc(self, values, evidence_only=True):
        """Mean over the orders; evidence_only: the protocol's frames (those with evidence)."""
        keep = self.evidence if evidence_only else np.ones(len(values), bool)
        return float(np.mean([metrics.auroc(values[pos[keep[pos]]], values[neg[keep[neg]]]) for pos, neg in self.runs]))


SHIPPED = dict(w_unknown=0.5, w_low=0.25, w_unstable=0.25, w_memory=1.0, near=0.1, far=0.3, smooth_memory=1,
               smooth_score=1)


def report(data, grid=False):
    frames = Frames(data)
    print("recorded novelty: AUROC %.4f on frames with evidence, %.4f on all frames" % (
        frames.auroc(frames.recorded), frames.auroc(frames.recorded, evidence_only=False)))
    print("shipped rescored: AUROC %.4f" % frames.auroc(frames.scores(**SHIPPED)))
    singles = {"unknown only": dict(w_low=0, w_unstable=0, w_memory=0),
               "low score only": dict(w_unknown=0, w_unstable=0, w_memory=0),
               "instability only": dict(w_unknown=0, w_low=0, w_memory=0),
               "memory only": dict(w_unknown=0, w_low=0, w_unstable=0)}
    for name, change in singles.items():
        print("%-18s AUROC %.4f" % (name, frames.auroc(frames.scores(**dict(SHIPPED, **change)))))
    for key in ("smooth_memory", "smooth_score"):
        for n in (3, 5, 10, 20):
            print("shipped with %s=%d: AUROC %.4f" % (key, n, frames.auroc(frames.scores(**dict(SHIPPED, **{key: n})))))
    if not grid:
        return
    rows = []
    for wu, wl, wi, wm, (near, far), sm, ss in itertools.product(
            (0.25, 0.5, 1.0), (0.0, 0.25, 0.5), (0.0, 0.25), (0.5, 1.0, 2.0),
            ((0.1, 0.3), (0.05, 0.3), (0.1, 0.4), (0.05, 0.5), (0.15, 0.3)), (1, 5, 10), (1, 5, 10)):
        variant = dict(w_unknown=wu, w_low=wl, w_unstable=wi, w_memory=wm, near=near, far=far,
                       smooth_memory=sm, smooth_score=ss)
        rows.append((frames.auroc(frames.scores(**variant)), variant))
    rows.sort(key=lambda r: -r[0])
    print("best variants:")
    for value, variant in rows[:25]:
        print("  AUROC %.4f  %s" % (value, variant))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    split = argv.index("--") if "--" in argv else len(argv)
    own, rest = argv[:split], argv[split + 1:]
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--dump", default="", help="run scripts/evaluate with the arguments after -- and save here")
    p.add_argument("--load", default="", help="rescore a saved recording")
    p.add_argument("--grid", action="store_true", help="also search 4860 combinations of weights, memory "
                   "mappings and smoothing windows")
    args = p.parse_args(own)
    if args.dump:
        data = record(rest)
        with open(args.dump, "wb") as f:
            pickle.dump(data, f)
    elif args.load:
        with open(args.load, "rb") as f:
            data = pickle.load(f)
    else:
        p.error("--dump or --load")
    report(data, args.grid)


if __name__ == "__main__":
    main()
