"""`make eval`: the paper's Table 1 on the stand-in's clips, every method in one run.

Reads an interactive corpus and a test corpus (disjoint seed ranges, both exported by the
stand-in), a model set (the frozen CNN and LSTM) and the pretrained knowledge graph; runs the
protocol of bala.evaluation.protocol for BALA and DQN, trains the supervised baselines on k
labelled clips per scene of the same interactive clips, and writes one results file, its
table and plots into the output folder. Every method's cost is in human acts per scene.

Decision rule per test clip (every method): the scene with the highest mean confidence
(BALA) or probability (baselines) over the clip's frames after ``skip_s`` seconds."""
import functools
import json
import os
import random
import time

import numpy as np

from bala.evaluation import metrics as m
from bala.evaluation.baselines import TRAINING_BUDGET, DQNBaseline, SupervisedBaseline
from bala.evaluation.protocol import ProtocolParams, run_order

PAPER_TABLE1 = {  # the paper's Table 1, for reference only (its cost unit is its own)
    "cnn": (0.8235, 100, 0.7282, 100), "rnn": (0.8848, 150, 0.7168, 150),
    "cnn_rnn": (0.9181, 200, 0.7853, 200), "dqn": (0.9287, 800, 0.8129, 800), "bala": (0.9418, 50, 0.8036, 50)}
METHODS = ("bala", "cnn", "rnn", "cnn_rnn", "dqn")
SUPERVISED = ("cnn", "rnn", "cnn_rnn")
# Labelled clips per scene the supervised baselines are trained on: their points on the
# label-efficiency curve (one labelled clip is one human act).
CLIPS_PER_SCENE = (1, 2, 4, 8)
VERB_DIM = 80


def frame_features(clip, kind, lstm_rows=None):
    """[T, D] per-frame inputs of a baseline (NaN rows where the LSTM window is not full).
    lstm_rows: {clip_id: [T, 80]} verb vectors of a stream (default: the clip's own)."""
    lstm = clip["lstm"] if lstm_rows is None else lstm_rows[clip["clip_id"]]
    if kind == "cnn":
        return clip["cnn"].astype(np.float32)
    if kind == "rnn":
        return np.asarray(lstm, np.float32)
    return np.concatenate([clip["cnn"].astype(np.float32), np.asarray(lstm, np.float32)], axis=1)


def _stack(clips, kind, lstm_rows=None, skip_frames=0):
    xs, ys = [], []
    for clip in clips:
        x = frame_features(clip, kind, lstm_rows)[skip_frames:]
        keep = np.isfinite(x).all(axis=1)
        xs.append(x[keep])
        ys += [clip["scene"]] * int(keep.sum())
    return np.concatenate(xs), ys


def clip_probability_decision(model_predict, x, scenes, skip_frames):
    """The clip decision of a per-frame classifier over a clip's [T, D] features after skip_frames."""
    x = x[skip_frames:]
    x = x[np.isfinite(x).all(axis=1)]
    if not len(x):
        return None
    return m.clip_decision(scenes, model_predict(x))


def vector_rows(vectors):
    """ContinuousVerbs' per-frame vectors (None before the window fills) -> [T, 80] with NaN rows."""
    rows = np.full((len(vectors), VERB_DIM), np.nan, np.float32)
    for i, v in enumerate(vectors):
        if v is not None:
            rows[i] = v
    return rows


def stream_rows(clips, make_verbs, seed):
    """The verb vectors of clips played as one stream in a seeded order (a camera that watched them
    one after the other): {clip_id: [T, 80]}; None when make_verbs is None (each clip's own)."""
    if make_verbs is None:
        return None
    order = list(clips)
    random.Random(seed).shuffle(order)
    verbs = make_verbs()
    return {clip["clip_id"]: vector_rows(verbs.clip_with_vectors(clip)[1]) for clip in order}


def labelled_clips(order, interactive, k, seed):
    """k labelled clips of every scene, drawn without replacement (seeded)."""
    rng = random.Random("%d-%d" % (seed, k))
    return [c for s in order for c in rng.sample(interactive[s], k)]


def test_accuracy(predict, kind, order, test, lstm_rows, skip):
    """{scene: fraction of its test clips decided right} of a per-frame classifier."""
    row = {}
    for scene in order:
        decisions = [clip_probability_decision(predict, frame_features(c, kind, lstm_rows), order, skip)
                     for c in test[scene]]
        row[scene] = sum(d == scene for d in decisions) / float(len(decisions))
    return row


def run_supervised(kind, order, interactive, test, params, seed, k, train_rows=None, test_rows=None,
                   budget=None, checkpoints=()):
    """Classic classification trained on k labelled clips of every scene (every frame of them) for
    a fixed budget: {"cost": k, "accuracy", "row"}; with checkpoints also {"by_steps": {steps: accuracy}}."""
    budget = dict(TRAINING_BUDGET, **(budget or {}))
    skip = int(params.skip_s * params.rate_hz)
    x, y = _stack(labelled_clips(order, interactive, k, seed), kind, train_rows)
    model = SupervisedBaseline(kind, x.shape[1], order, seed=seed, **budget)
    by_steps = {}

    def checkpoint(steps):
        row = test_accuracy(model.predict_proba, kind, order, test, test_rows, skip)
        by_steps[steps] = float(np.mean(list(row.values())))

    model.fit(x, y, checkpoints, checkpoint)
    row = test_accuracy(model.predict_proba, kind, order, test, test_rows, skip)
    result = {"cost": float(k), "accuracy": float(np.mean(list(row.values()))), "row": row}
    if checkpoints:
        result["by_steps"] = by_steps
    return result


class _ClipInputs:
    """The DQN's per-frame inputs of each clip as played: the clip's own verb vectors, or those of
    one stream (make_verbs) that runs over the clips in the order they are played."""

    def __init__(self, make_verbs):
        self.verbs = make_verbs() if make_verbs is not None else None

    def __call__(self, clip):
        if self.verbs is None:
            return frame_features(clip, "cnn_rnn")
        rows = vector_rows(self.verbs.clip_with_vectors(clip)[1])
        return np.concatenate([clip["cnn"].astype(np.float32), rows], axis=1)


def run_dqn(order, interactive, test, params, seed, decide_every=10, make_verbs=None, normalizer_rows=None):
    """The DQN on the interactive stream: one reward query (one human act) per decision, and one
    act more when the human names a new scene."""
    rng = random.Random(seed)
    skip = int(params.skip_s * params.rate_hz)
    dqn = DQNBaseline(4096 + VERB_DIM, seed=seed)
    dqn.set_normalizer(_stack([c for s in order for c in interactive[s]], "cnn_rnn", normalizer_rows)[0])
    inputs = _ClipInputs(make_verbs)
    wrong_rng = random.Random(seed + 1)
    cursor = {s: 0 for s in order}
    costs, rows = {}, []

    def next_clip(scene):
        clip = interactive[scene][cursor[scene] % len(interactive[scene])]
        cursor[scene] += 1
        return clip

    def greedy(x):
        if not dqn.scenes:
            return None
        return clip_probability_decision(dqn.predict_proba, x, dqn.scenes, skip)

    def learn_on(clip):
        acts = 0
        x = inputs(clip)
        for i in range(skip, clip["frames"], decide_every):
            if not np.isfinite(x[i]).all():
                continue
            truth = clip["scene"]
            if wrong_rng.random() < params.error_rate:  # a wrong answer: the reward flips
                truth = "__wrong__"
            proposal = dqn.act(x[i])
            acts += 1
            if proposal is not None:
                dqn.reward(x[i], proposal, 1.0 if proposal == truth else -1.0)
            if proposal != clip["scene"] and clip["scene"] not in dqn.scenes:
                dqn.add_scene(clip["scene"])  # the human names the scene: one act more
                acts += 1
                dqn.reward(x[i], clip["scene"], 1.0)
        return acts, x

    for k, scene in enumerate(order):
        known = order[:k]
        acts, recent, shown = 0, [], 0
        while shown < params.max_step_clips:
            spent, x = learn_on(next_clip(scene))
            acts += spent
            shown += 1
            recent.append(greedy(x) == scene)
            if len(recent) >= params.stable_clips and all(recent[-params.stable_clips:]):
                break
            if known:
                acts += learn_on(next_clip(rng.choice(known)))[0]
        costs[scene] = acts
        rows.append({s: sum(greedy(inputs(c)) == s for c in test[s]) / float(len(test[s])) for s in order[:k + 1]})
    return {"costs": costs, "rows": rows}


def scene_orders(scenes, orders, seed):
    """The cross-validation orders of introduction (the online evaluation replays these)."""
    order_rng = random.Random(seed)
    orders_list = []
    for _ in range(orders):
        order = list(scenes)
        order_rng.shuffle(order)
        orders_list.append(order)
    return orders_list


# The jobs of run_jobs, for its forked workers (set in the parent before the fork: only indices
# go to the workers, results come back pickled).
_JOBS = None


def _run_job(index):
    import torch
    torch.set_num_threads(1)  # the workers share the cores
    return _JOBS[index]()


def run_jobs(jobs, workers=1, progress=print):
    """jobs: [(label, a function of no arguments)] -> their results, in order, computed in `workers`
    forked processes (each job independent: its own learner, cooperator, stream and seeds)."""
    global _JOBS
    if workers <= 1 or len(jobs) <= 1:
        results = []
        for label, job in jobs:
            progress(label)
            results.append(job())
        return results
    import multiprocessing
    _JOBS = [job for _, job in jobs]
    try:
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            results = []
            for (label, _), result in zip(jobs, pool.imap(_run_job, range(len(jobs)))):
                progress(label + " (done)")
                results.append(result)
    finally:
        _JOBS = None
    return results


class single_thread:
    """torch on one thread inside the block (a result then does not depend on the thread count)."""

    def __enter__(self):
        import torch
        self.before = torch.get_num_threads()
        torch.set_num_threads(1)

    def __exit__(self, *exc):
        import torch
        torch.set_num_threads(self.before)


GROUPS = ("novel", "familiar")  # the scene-type groups of config/scene_types.yaml, in the tables' order


def group_figures(rows, costs, groups):
    """Per scene-type group: {"acc_<g>": mean final accuracy over its scenes, "cost_<g>": mean
    cost of teaching them}, one value per run. rows: the runs' final {scene: accuracy}; costs:
    the runs' {scene: human acts} (or one number per run, the same for every scene); groups:
    {scene: "familiar" | "novel"}. A group without scenes in the run is left out."""
    figures = {}
    for group in GROUPS:
        members = [s for s, g in groups.items() if g == group]
        accs = [np.mean([row[s] for s in members if s in row]) for row in rows if any(s in row for s in members)]
        if not accs:
            continue
        figures["acc_%s" % group] = m.mean_std(accs)
        figures["cost_%s" % group] = m.mean_std(
            [c if not isinstance(c, dict) else np.mean([c[s] for s in members if s in c]) for c in costs])
    return figures


def novelty_by_group(runs, groups):
    """Novelty AUROC (every frame) of each group's not-yet-taught scenes against the learned
    scenes' frames: {"novelty_auroc_<g>": (mean, std) over the runs}."""
    figures = {}
    for group in GROUPS:
        values = []
        for run in runs:
            positives = [v for s, frames in run.novelty_positive_by_scene.items() if groups.get(s) == group
                         for v in frames]
            if positives:
                values.append(m.auroc(positives, run.novelty_negative_all_frames))
        if values:
            figures["novelty_auroc_%s" % group] = m.mean_std(values)
    return figures


def unasked_figures(runs):
    """The realised error rate of the decisions made without asking, pooled over the runs' frames:
    unasked_error (while learning, the human answering), unasked_error_test (the frozen test
    passes, unseen scenes' clips included), each with the count of frames so decided (..._frames)."""
    out = {}
    for phase, key in (("learning", "unasked_error"), ("test", "unasked_error_test")):
        counted = [run.unasked[phase] for run in runs if phase in run.unasked]
        if not counted:
            continue
        decided = sum(c[0] for c in counted)
        out[key] = float(sum(c[1] for c in counted)) / decided if decided else None
        out[key + "_frames"] = int(decided)
    return out


def _bala_entry(n, runs, noisy, groups=None):
    acc, cost, questions, forget, stable = [], [], [], [], []
    aurocs, fprs, aurocs_evidence, fprs_evidence = [], [], [], []
    for run in runs:
        acc.append(np.mean(list(run.accuracy_rows[-1].values())))
        cost.append(m.cost({s.scene: s.acts for s in run.steps}))
        questions.append(m.cost({s.scene: s.interactions for s in run.steps}))
        stable.append(float(np.mean([s.stable for s in run.steps])))
        forget.append(m.forgetting(m.accuracy_matrix(run.accuracy_rows)[1]))
        aurocs.append(m.auroc(run.novelty_positive_all_frames, run.novelty_negative_all_frames))
        fprs.append(m.fpr_at_tpr(run.novelty_positive_all_frames, run.novelty_negative_all_frames))
        aurocs_evidence.append(m.auroc(run.novelty_positive, run.novelty_negative))
        fprs_evidence.append(m.fpr_at_tpr(run.novelty_positive, run.novelty_negative))
    entry = {"acc%d" % n: m.mean_std(acc), "cost%d" % n: m.mean_std(cost), "questions%d" % n: m.mean_std(questions),
             "forgetting": m.mean_std(forget), "acc_per_order": [float(a) for a in acc],
             "cost_per_order": [float(c) for c in cost],
             "novelty_auroc": m.mean_std(aurocs), "novelty_fpr95": m.mean_std(fprs),
             "novelty_auroc_with_evidence": m.mean_std(aurocs_evidence),
             "novelty_fpr95_with_evidence": m.mean_std(fprs_evidence),
             "stable_fraction": m.mean_std(stable)}
    entry.update(unasked_figures(runs))
    for rate, accs in noisy.items():
        entry["acc%d_noise%02d" % (n, round(rate * 100))] = m.mean_std(accs)
    if groups:
        entry.update(group_figures([run.accuracy_rows[-1] for run in runs],
                                   [{s.scene: s.acts for s in run.steps} for run in runs], groups))
        entry.update(novelty_by_group(runs, groups))
    first = runs[0]
    entry["curve"] = {"scenes": list(range(1, n + 1)), "acts": [s.acts for s in first.steps],
                      "accuracy": [float(np.mean(list(r.values()))) for r in first.accuracy_rows]}
    order0, matrix0 = m.accuracy_matrix(first.accuracy_rows)
    entry["accuracy_matrix"] = {"scenes": order0, "values": np.where(np.isnan(matrix0), None, matrix0).tolist()}
    return entry


def evaluate(interactive, test, make_learner, scenes, orders=5, methods=METHODS, noise=(0.05, 0.10),
             params=None, seed=0, progress=print, make_verbs=None, clips_per_scene=CLIPS_PER_SCENE, budget=None,
             budget_checkpoints=(), workers=1, groups=None):
    """interactive / test: {scene: [clip features]}, or lists of them, one per world (order i is
    played in world i mod W: one person, room and camera per stream); make_verbs(): a fresh features.ContinuousVerbs,
    required for the "continuous" stream (every method that uses the LSTM then reads one stream's
    verb vectors). budget: overrides of baselines.TRAINING_BUDGET; budget_checkpoints: step counts
    at which the supervised baselines are also tested (the tuning split's budget sweep);
    workers: processes for BALA's protocol runs and the DQN's orders (the same figures with any count);
    groups: {scene: "familiar" | "novel"}, to report each scene-type group apart (group_figures).
    Returns the results dict (eval.json)."""
    params = params or ProtocolParams()
    # One world per stream: interactive / test may be lists, world w's clips (its own person, room
    # and camera); order i is played in world i mod W, its clips only.
    worlds = list(zip(interactive, test)) if isinstance(interactive, (list, tuple)) else [(interactive, test)]
    if isinstance(interactive, (list, tuple)) and (not worlds or len(interactive) != len(test)):
        raise ValueError("interactive and test need one corpus per world each, got %d and %d"
                         % (len(interactive), len(test)))

    def world(i):
        return worlds[i % len(worlds)]
    if params.stream == "continuous" and make_verbs is None:
        raise ValueError("the continuous stream needs make_verbs (the LSTM that runs over it)")
    stream_verbs = make_verbs if params.stream == "continuous" else None
    started = time.time()
    n = len(scenes)
    results = {"scenes": list(scenes), "orders": orders, "methods": {}, "curves": {}}
    orders_list = scene_orders(scenes, orders, seed)
    results["scene_orders"] = orders_list
    bala_runs = []
    if "bala" in methods:
        def bala_run(i, order, fields, keep_trace):
            run = run_order(make_learner, order, *world(i), ProtocolParams(**fields), make_verbs)
            if not keep_trace:
                run.confidence_trace = []  # only the first run's is drawn
            return run
        jobs = [("bala: order %d/%d" % (i + 1, orders),
                 functools.partial(bala_run, i, order, {**vars(params), "seed": seed + i}, i == 0))
                for i, order in enumerate(orders_list)]
        for rate in noise:
            jobs += [("bala: %d%% wrong answers, order %d/%d" % (round(rate * 100), i + 1, orders),
                      functools.partial(bala_run, i, order, {**vars(params), "seed": seed + i, "error_rate": rate},
                                        False))
                     for i, order in enumerate(orders_list)]
        runs = run_jobs(jobs, workers, progress)
        bala_runs = runs[:orders]
        noisy = {rate: [np.mean(list(run.accuracy_rows[-1].values()))
                        for run in runs[orders * (1 + r):orders * (2 + r)]] for r, rate in enumerate(noise)}
        entry = _bala_entry(n, bala_runs, noisy, groups)
        results["methods"]["bala"] = entry
        results["curves"]["bala"] = [[entry["cost%d" % n][0], entry["acc%d" % n][0]]]
    train_streams = {}

    def train_rows_of(i, order):
        """Order i's interactive clips as one stream (the supervised baselines' labelled clips and the
        DQN's normaliser read it), computed once."""
        if i not in train_streams:
            train_streams[i] = stream_rows([c for s in order for c in world(i)[0][s]], stream_verbs, seed + i)
        return train_streams[i]

    supervised = [kind for kind in SUPERVISED if kind in methods]
    available = min(len(w[0][s]) for w in worlds for s in scenes)
    ks = [k for k in clips_per_scene if k <= available]
    if supervised and ks:
        per = {kind: {k: [] for k in ks} for kind in supervised}
        final_rows = {kind: [] for kind in supervised}  # at the largest k
        sweeps = {kind: {k: [] for k in ks} for kind in supervised}
        for i, order in enumerate(orders_list):
            progress("supervised baselines: order %d/%d" % (i + 1, orders))
            train_rows = train_rows_of(i, order)
            test_rows = stream_rows([c for s in order for c in world(i)[1][s]], stream_verbs, seed + 1000 + i)
            for kind in supervised:
                for k in ks:
                    run = run_supervised(kind, order, *world(i), params, seed + i, k, train_rows, test_rows,
                                         budget, budget_checkpoints)
                    per[kind][k].append(run["accuracy"])
                    if k == ks[-1]:
                        final_rows[kind].append(run["row"])
                    sweeps[kind][k].append(run.get("by_steps", {}))
        for kind in supervised:
            top = ks[-1]
            entry = {"acc%d" % n: m.mean_std(per[kind][top]), "cost%d" % n: (float(top), 0.0),
                     "clips_per_scene": {str(k): {"acc%d" % n: m.mean_std(per[kind][k]), "cost%d" % n: float(k)}
                                         for k in ks}}
            if groups:
                entry.update(group_figures(final_rows[kind], [float(top)] * len(final_rows[kind]), groups))
            if budget_checkpoints:
                entry["budget_sweep"] = {str(k): {str(steps): m.mean_std([sweep[steps] for sweep in sweeps[kind][k]])
                                                  for steps in budget_checkpoints} for k in ks}
            results["methods"][kind] = entry
            results["curves"][kind] = [[float(k), m.mean_std(per[kind][k])[0]] for k in ks]
    if "dqn" in methods:
        def dqn_run(i, order):
            with single_thread():  # the same figures in a worker and here
                return run_dqn(order, *world(i), params, seed + i, make_verbs=stream_verbs,
                               normalizer_rows=train_rows_of(i, order))
        acc, cost, forget = [], [], []
        dqn_runs = run_jobs([("dqn: order %d/%d" % (i + 1, orders), functools.partial(dqn_run, i, order))
                             for i, order in enumerate(orders_list)], workers, progress)
        for run in dqn_runs:
            acc.append(np.mean(list(run["rows"][-1].values())))
            cost.append(m.cost(run["costs"]))
            forget.append(m.forgetting(m.accuracy_matrix(run["rows"])[1]))
        results["methods"]["dqn"] = {"acc%d" % n: m.mean_std(acc), "cost%d" % n: m.mean_std(cost),
                                     "forgetting": m.mean_std(forget)}
        if groups:
            results["methods"]["dqn"].update(group_figures([run["rows"][-1] for run in dqn_runs],
                                                           [run["costs"] for run in dqn_runs], groups))
        results["curves"]["dqn"] = [[m.mean_std(cost)[0], m.mean_std(acc)[0]]]
    results["comparison"] = compare_at_bala_cost(n, results)
    results["wall_seconds"] = time.time() - started
    results["_bala_runs"] = bala_runs
    return results


def compare_at_bala_cost(n, results):
    """Each baseline's accuracy at BALA's human acts per scene: a supervised curve read there
    (m.accuracy_at_cost), the DQN's point when it costs at least as much as BALA's (None when
    it is cheaper: then the two are not compared at equal cost). ahead: BALA more accurate."""
    bala = results["methods"].get("bala")
    if not bala:
        return {}
    acc, cost = bala["acc%d" % n][0], bala["cost%d" % n][0]
    comparison = {}
    for method, curve in results["curves"].items():
        if method == "bala":
            continue
        if method in SUPERVISED:
            at = m.accuracy_at_cost(curve, cost)
        else:
            at = curve[0][1] if curve[0][0] >= cost else None
        comparison[method] = {"acc_at_bala_cost": at, "bala_cost": cost,
                              "bala_ahead": None if at is None else bool(acc > at)}
    return comparison


# The targets for BALA: (key, comparison, value).
TARGETS = {4: [("acc4", ">=", 0.97), ("cost4", "<=", 4), ("forgetting", "<=", 0.02), ("novelty_auroc", ">=", 0.90)],
           22: [("acc22", ">=", 0.90), ("cost22", "<=", 5), ("forgetting", "<=", 0.02),
                ("novelty_auroc", ">=", 0.90)]}


# On the novel scene types (issue "learning procedures the robot has never seen").
GROUP_TARGETS = [("acc_novel", ">=", 0.90), ("cost_novel", "<=", 4), ("novelty_auroc_novel", ">=", 0.90)]


def _met(value, comparison, target):
    return value >= target if comparison == ">=" else value <= target


def target_checks(n, results):
    """[(what, measured, target, met)] for BALA on an n-scene run (n = 4 or 22), plus 'more
    accurate than every baseline at the same human acts per scene'."""
    methods = results["methods"]
    bala = methods.get("bala")
    if not bala:
        return []
    checks = []
    for key, comparison, target in TARGETS.get(n, []) + GROUP_TARGETS:
        if key in bala:
            checks.append(("%s %s %g" % (key, comparison, target), bala[key][0], target,
                           _met(bala[key][0], comparison, target)))
    comparison = results.get("comparison") or compare_at_bala_cost(n, results)
    if comparison:
        ahead = all(c["bala_ahead"] for c in comparison.values())
        checks.append(("acc%d above every baseline at BALA's acts per scene (%s)" % (n, ", ".join(comparison)),
                       bala["acc%d" % n][0], None, ahead))
    return checks


def _name(method):
    return method.upper().replace("_", "+")


def markdown_table(results):
    """The results file as tables: the protocol, Table 1 in human acts, the label-efficiency
    curves, the comparison at BALA's cost, BALA's other measures, the targets."""
    n = len(results["scenes"])
    protocol = results.get("protocol", {})
    lines = ["Scenes: %d (%s); %d scene orders; mean ± std over the orders." % (
        n, ", ".join(results["scenes"]) if n <= 6 else "all", results["orders"])]
    if protocol:
        commit = protocol.get("commit") or "unknown"
        lines.append("Stream: %s; names: %s; role: %s; commit %s%s." % (
            protocol.get("stream"), protocol.get("names"), protocol.get("role"), commit[:12],
            " (dirty tree)" if protocol.get("dirty") else ""))
    lines += ["Cost: human acts per scene (an answer, a name, a labelled clip: 1 each).", "",
              "| method | Acc%d | Cost%d (human acts per scene) | paper Acc%d | paper Cost%d (its own unit) |" % (n, n, n, n),
              "|---|---|---|---|---|"]
    for method in METHODS:
        entry = results["methods"].get(method)
        if not entry:
            continue
        acc, cost = entry["acc%d" % n], entry["cost%d" % n]
        paper = PAPER_TABLE1[method]
        paper_acc, paper_cost = (paper[0], paper[1]) if n == 4 else (paper[2], paper[3]) if n == 22 else ("-", "-")
        label = _name(method) + (" (%d clips per scene)" % int(cost[0]) if method in SUPERVISED else "")
        lines.append("| %s | %.4f ± %.4f | %.1f ± %.1f | %s | %s |" % (label, acc[0], acc[1], cost[0], cost[1],
                                                                       paper_acc, paper_cost))
    grouped = [m_ for m_ in METHODS if "acc_novel" in results["methods"].get(m_, {})
               or "acc_familiar" in results["methods"].get(m_, {})]
    if grouped:
        types = protocol.get("scene_types", {})
        lines += ["", "By scene type (config/scene_types.yaml; the models are pretrained on the familiar types only): "
                  "novel %s; familiar %s." % (", ".join(types.get("novel", [])) or "none",
                                              ", ".join(types.get("familiar", [])) or "none"), "",
                  "| method | Acc novel | Cost novel | Acc familiar | Cost familiar |", "|---|---|---|---|---|"]
        for method in grouped:
            entry = results["methods"][method]
            cells = []
            for group in GROUPS:
                acc, cost = entry.get("acc_%s" % group), entry.get("cost_%s" % group)
                cells += ["%.4f ± %.4f" % tuple(acc) if acc else "-", "%.1f ± %.1f" % tuple(cost) if cost else "-"]
            lines.append("| %s | %s |" % (_name(method), " | ".join(cells)))
    ks = sorted({int(k) for method in SUPERVISED for k in results["methods"].get(method, {}).get("clips_per_scene", {})})
    if ks:
        lines += ["", "Label efficiency: accuracy of the supervised baselines on k labelled clips per scene.", "",
                  "| method | " + " | ".join("k = %d" % k for k in ks) + " |", "|---|" + "---|" * len(ks)]
        for method in SUPERVISED:
            per = results["methods"].get(method, {}).get("clips_per_scene")
            if per:
                lines.append("| %s | " % _name(method) + " | ".join(
                    "%.4f ± %.4f" % tuple(per[str(k)]["acc%d" % n]) if str(k) in per else "-" for k in ks) + " |")
    comparison = results.get("comparison") or {}
    if comparison:
        bala = results["methods"]["bala"]
        lines += ["", "At BALA's %.1f human acts per scene (BALA: %.4f):" % (bala["cost%d" % n][0], bala["acc%d" % n][0]),
                  "", "| baseline | accuracy at that cost | BALA more accurate |", "|---|---|---|"]
        for method, c in comparison.items():
            if c["acc_at_bala_cost"] is None:
                lines.append("| %s | not measured (costs fewer acts) | - |" % _name(method))
            else:
                lines.append("| %s | %.4f | %s |" % (_name(method), c["acc_at_bala_cost"],
                                                    "yes" if c["bala_ahead"] else "**no**"))
    bala = results["methods"].get("bala")
    if bala:
        lines += ["", "| BALA, more than the paper measured | value |", "|---|---|"]
        for key in ("questions%d" % n, "forgetting", "novelty_auroc", "novelty_fpr95", "novelty_auroc_with_evidence",
                    "novelty_fpr95_with_evidence", "stable_fraction", "novelty_auroc_novel", "novelty_auroc_familiar") \
                + tuple(k for k in sorted(bala) if "_noise" in k):
            if key in bala:
                lines.append("| %s | %.4f ± %.4f |" % (key, bala[key][0], bala[key][1]))
        for key in ("unasked_error", "unasked_error_test"):  # pooled over the runs' frames
            if bala.get(key) is not None:
                lines.append("| %s | %.4f (of %d frames) |" % (key, bala[key], bala[key + "_frames"]))
    checks = target_checks(n, results)
    if checks:
        lines += ["", "| target (BALA) | measured | met |", "|---|---|---|"]
        for what, value, _, met in checks:
            lines.append("| %s | %.4f | %s |" % (what, value, "yes" if met else "**NO (missed)**"))
    return "\n".join(lines) + "\n"


def write_outputs(results, out_dir, extra=None, suffix=""):
    """Writes one run: eval<suffix>.json (the results and `extra`, e.g. the protocol record),
    table<suffix>.md generated from it, and the plots (*<suffix>.png). Nothing is merged with
    earlier runs."""
    os.makedirs(out_dir, exist_ok=True)
    runs = results.pop("_bala_runs", [])
    data = json.loads(json.dumps(dict(results, **(extra or {})), default=float))
    path = os.path.join(out_dir, "eval%s.json" % suffix)
    with open(path + ".tmp", "w") as f:
        json.dump(data, f, indent=2)
        f.write("\n")
    os.replace(path + ".tmp", path)
    with open(os.path.join(out_dir, "table%s.md" % suffix), "w") as f:
        f.write(markdown_table(data))
    from bala.evaluation import plots
    if runs:
        plots.write_all(runs[0], data, out_dir, suffix=suffix)
    plots.label_efficiency(data, os.path.join(out_dir, "label_efficiency%s.png" % suffix))
    return data
