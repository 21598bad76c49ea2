"""`make eval`: the paper's Table 1 on the stand-in's clips, every method in one run.

Reads an interactive corpus and a test corpus (disjoint seed ranges, both exported by the
stand-in), a model set (the frozen CNN and LSTM) and the pretrained knowledge graph; runs the
protocol of bala.evaluation.protocol for BALA and DQN, trains the supervised baselines on the
same interactive clips, and writes eval.json, table.md and plots into the output folder.

Decision rule per test clip (every method): the scene with the highest mean confidence
(BALA) or probability (baselines) over the clip's frames after ``skip_s`` seconds."""
import json
import os
import random
import time

import numpy as np

from bala.evaluation import metrics as m
from bala.evaluation.baselines import DQNBaseline, SupervisedBaseline
from bala.evaluation.protocol import ProtocolParams, run_order

PAPER_TABLE1 = {  # the paper's Table 1, for reference only
    "cnn": (0.8235, 100, 0.7282, 100), "rnn": (0.8848, 150, 0.7168, 150),
    "cnn_rnn": (0.9181, 200, 0.7853, 200), "dqn": (0.9287, 800, 0.8129, 800), "bala": (0.9418, 50, 0.8036, 50)}
METHODS = ("bala", "cnn", "rnn", "cnn_rnn", "dqn")


def frame_features(clip, kind):
    """[T, D] per-frame inputs of a baseline (NaN rows where the LSTM window is not full)."""
    if kind == "cnn":
        return clip["cnn"].astype(np.float32)
    if kind == "rnn":
        return clip["lstm"].astype(np.float32)
    return np.concatenate([clip["cnn"].astype(np.float32), clip["lstm"].astype(np.float32)], axis=1)


def _stack(clips, kind, skip_frames=0):
    xs, ys = [], []
    for clip in clips:
        x = frame_features(clip, kind)[skip_frames:]
        keep = np.isfinite(x).all(axis=1)
        xs.append(x[keep])
        ys += [clip["scene"]] * int(keep.sum())
    return np.concatenate(xs), ys


def clip_probability_decision(model_predict, clip, kind, scenes, skip_frames):
    x = frame_features(clip, kind)[skip_frames:]
    x = x[np.isfinite(x).all(axis=1)]
    if not len(x):
        return None
    return m.clip_decision(scenes, model_predict(x))


def run_supervised(kind, order, interactive, test, params, seed):
    """Classic classification on every scene's interactive clips (the last clip of each scene
    validates the epoch count, which is the method's cost)."""
    skip = int(params.skip_s * params.rate_hz)
    train = [c for s in order for c in interactive[s][:-1]]
    val = [interactive[s][-1] for s in order]
    x, y = _stack(train, kind)
    vx, vy = _stack(val, kind, skip)
    model = SupervisedBaseline(kind, x.shape[1], order, seed=seed)
    epochs = model.fit(x, y, vx, vy)
    row = {}
    for scene in order:
        decisions = [clip_probability_decision(model.predict_proba, c, kind, order, skip) for c in test[scene]]
        row[scene] = sum(d == scene for d in decisions) / float(len(decisions))
    return {"cost": float(epochs), "accuracy": float(np.mean(list(row.values()))), "row": row}


def run_dqn(order, interactive, test, params, seed, decide_every=10):
    """The DQN on the interactive stream: one reward query (one interaction) per decision."""
    rng = random.Random(seed)
    skip = int(params.skip_s * params.rate_hz)
    dqn = DQNBaseline(4096 + 80, seed=seed)
    dqn.set_normalizer(_stack([c for s in order for c in interactive[s]], "cnn_rnn")[0])
    wrong_rng = random.Random(seed + 1)
    cursor = {s: 0 for s in order}
    costs, rows = {}, []

    def next_clip(scene):
        clip = interactive[scene][cursor[scene] % len(interactive[scene])]
        cursor[scene] += 1
        return clip

    def greedy(clip):
        if not dqn.scenes:
            return None
        return clip_probability_decision(dqn.predict_proba, clip, "cnn_rnn", dqn.scenes, skip)

    def learn_on(clip):
        asked = 0
        x = frame_features(clip, "cnn_rnn")
        for i in range(skip, clip["frames"], decide_every):
            if not np.isfinite(x[i]).all():
                continue
            truth = clip["scene"]
            if wrong_rng.random() < params.error_rate:  # a wrong answer: the reward flips
                truth = "__wrong__"
            proposal = dqn.act(x[i])
            asked += 1
            if proposal is not None:
                dqn.reward(x[i], proposal, 1.0 if proposal == truth else -1.0)
            if proposal != clip["scene"] and clip["scene"] not in dqn.scenes:
                dqn.add_scene(clip["scene"])  # the human names the scene
                dqn.reward(x[i], clip["scene"], 1.0)
        return asked

    for k, scene in enumerate(order):
        known = order[:k]
        asked, recent, shown = 0, [], 0
        while shown < params.max_step_clips:
            clip = next_clip(scene)
            asked += learn_on(clip)
            shown += 1
            recent.append(greedy(clip) == scene)
            if len(recent) >= params.stable_clips and all(recent[-params.stable_clips:]):
                break
            if known:
                asked += learn_on(next_clip(rng.choice(known)))
        costs[scene] = asked
        rows.append({s: sum(greedy(c) == s for c in test[s]) / float(len(test[s])) for s in order[:k + 1]})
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


def evaluate(interactive, test, make_learner, scenes, orders=5, methods=METHODS, noise=(0.05, 0.10),
             params=None, seed=0, progress=print, make_verbs=None):
    """interactive / test: {scene: [clip features]}; make_verbs: see protocol.run_order (BALA's
    stream; the baselines classify clips). Returns the results dict (eval.json)."""
    params = params or ProtocolParams()
    started = time.time()
    n = len(scenes)
    results = {"scenes": list(scenes), "orders": orders, "methods": {}, "protocol": vars(params).copy()}
    orders_list = scene_orders(scenes, orders, seed)
    results["scene_orders"] = orders_list
    bala_runs = []
    if "bala" in methods:
        acc, cost, forget, aurocs, fprs, stable, aurocs_all = [], [], [], [], [], [], []
        for i, order in enumerate(orders_list):
            progress("bala: order %d/%d" % (i + 1, orders))
            run = run_order(make_learner, order, interactive, test, ProtocolParams(**{**vars(params), "seed": seed + i}),
                            make_verbs)
            bala_runs.append(run)
            acc.append(np.mean(list(run.accuracy_rows[-1].values())))
            cost.append(m.cost({s.scene: s.interactions for s in run.steps}))
            stable.append(float(np.mean([s.stable for s in run.steps])))
            _, matrix = m.accuracy_matrix(run.accuracy_rows)
            forget.append(m.forgetting(matrix))
            aurocs.append(m.auroc(run.novelty_positive, run.novelty_negative))
            fprs.append(m.fpr_at_tpr(run.novelty_positive, run.novelty_negative))
            aurocs_all.append(m.auroc(run.novelty_positive_all_frames, run.novelty_negative_all_frames))
        entry = {"acc%d" % n: m.mean_std(acc), "cost%d" % n: m.mean_std(cost), "forgetting": m.mean_std(forget),
                 "acc_per_order": [float(a) for a in acc], "cost_per_order": [float(c) for c in cost],
                 "novelty_auroc": m.mean_std(aurocs), "novelty_fpr95": m.mean_std(fprs),
                 "novelty_auroc_all_frames": m.mean_std(aurocs_all),
                 "stable_fraction": m.mean_std(stable)}
        for rate in noise:
            noisy = []
            for i, order in enumerate(orders_list):
                progress("bala: %d%% wrong answers, order %d/%d" % (round(rate * 100), i + 1, orders))
                run = run_order(make_learner, order, interactive, test,
                                ProtocolParams(**{**vars(params), "seed": seed + i, "error_rate": rate}), make_verbs)
                noisy.append(np.mean(list(run.accuracy_rows[-1].values())))
            entry["acc%d_noise%02d" % (n, round(rate * 100))] = m.mean_std(noisy)
        first = bala_runs[0]
        entry["curve"] = {"scenes": list(range(1, n + 1)),
                          "interactions": [s.interactions for s in first.steps],
                          "accuracy": [float(np.mean(list(r.values()))) for r in first.accuracy_rows]}
        order0, matrix0 = m.accuracy_matrix(first.accuracy_rows)
        entry["accuracy_matrix"] = {"scenes": order0, "values": np.where(np.isnan(matrix0), None, matrix0).tolist()}
        results["methods"]["bala"] = entry
    for kind in ("cnn", "rnn", "cnn_rnn"):
        if kind not in methods:
            continue
        progress("%s: supervised baseline" % kind)
        runs = [run_supervised(kind, order, interactive, test, params, seed + i) for i, order in enumerate(orders_list)]
        results["methods"][kind] = {"acc%d" % n: m.mean_std([r["accuracy"] for r in runs]),
                                    "cost%d" % n: m.mean_std([r["cost"] for r in runs])}
    if "dqn" in methods:
        acc, cost, forget = [], [], []
        for i, order in enumerate(orders_list):
            progress("dqn: order %d/%d" % (i + 1, orders))
            run = run_dqn(order, interactive, test, params, seed + i)
            acc.append(np.mean(list(run["rows"][-1].values())))
            cost.append(m.cost(run["costs"]))
            forget.append(m.forgetting(m.accuracy_matrix(run["rows"])[1]))
        results["methods"]["dqn"] = {"acc%d" % n: m.mean_std(acc), "cost%d" % n: m.mean_std(cost),
                                     "forgetting": m.mean_std(forget)}
    results["wall_seconds"] = time.time() - started
    results["_bala_runs"] = bala_runs
    return results


# The targets for BALA: (key, comparison, value).
TARGETS = {4: [("acc4", ">=", 0.97), ("cost4", "<=", 10)],
           22: [("acc22", ">=", 0.92), ("cost22", "<=", 10), ("forgetting", "<=", 0.02),
                ("novelty_auroc", ">=", 0.95)]}


def _met(value, comparison, target):
    return value >= target if comparison == ">=" else value <= target


def target_checks(n, methods):
    """[(what, measured, target, met)] for BALA on an n-scene run (n = 4 or 22), plus
    'ahead of every baseline in accuracy at lower cost'."""
    bala = methods.get("bala")
    if not bala:
        return []
    checks = []
    for key, comparison, target in TARGETS.get(n, []):
        if key in bala:
            checks.append(("%s %s %g" % (key, comparison, target), bala[key][0], target,
                           _met(bala[key][0], comparison, target)))
    acc, cost = "acc%d" % n, "cost%d" % n
    others = [m for m in METHODS if m != "bala" and m in methods]
    if others and acc in bala:
        ahead = all(bala[acc][0] > methods[m][acc][0] and bala[cost][0] < methods[m][cost][0] for m in others)
        checks.append(("%s above and %s below every baseline (%s)" % (acc, cost, ", ".join(others)),
                       bala[acc][0], None, ahead))
    return checks


def markdown_table(results):
    n = len(results["scenes"])
    lines = ["Scenes: %d (%s); %d scene orders; mean ± std over the orders." % (
        n, ", ".join(results["scenes"]) if n <= 6 else "all", results["orders"]), "",
        "| method | Acc%d | Cost%d | paper Acc%d | paper Cost%d |" % (n, n, n, n), "|---|---|---|---|---|"]
    for method in METHODS:
        entry = results["methods"].get(method)
        if not entry:
            continue
        acc, cost = entry["acc%d" % n], entry["cost%d" % n]
        paper = PAPER_TABLE1[method]
        paper_acc, paper_cost = (paper[0], paper[1]) if n == 4 else (paper[2], paper[3]) if n == 22 else ("-", "-")
        lines.append("| %s | %.4f ± %.4f | %.1f ± %.1f | %s | %s |" % (method.upper().replace("_", "+"), acc[0], acc[1],
                                                                       cost[0], cost[1], paper_acc, paper_cost))
    bala = results["methods"].get("bala")
    if bala:
        lines += ["", "| BALA, more than the paper measured | value |", "|---|---|"]
        for key in ("forgetting", "novelty_auroc", "novelty_auroc_all_frames", "novelty_fpr95", "stable_fraction") + tuple(
                k for k in sorted(bala) if "_noise" in k):
            if key in bala:
                lines.append("| %s | %.4f ± %.4f |" % (key, bala[key][0], bala[key][1]))
    checks = target_checks(n, results["methods"])
    if checks:
        lines += ["", "| target (BALA) | measured | met |", "|---|---|---|"]
        for what, value, _, met in checks:
            lines.append("| %s | %.4f | %s |" % (what, value, "yes" if met else "**NO (missed)**"))
    return "\n".join(lines) + "\n"


def merge_runs(previous, data):
    """eval.json keeps one run per scene count (runs["4"], runs["22"]) and, per method, the
    union of their keys (acc4, cost4, acc22, cost22, ...); the scene-count-free keys
    (forgetting, novelty, ...) come from the run with the most scenes."""
    runs = dict(previous.get("runs", {})) if isinstance(previous, dict) else {}
    runs[str(len(data["scenes"]))] = data
    methods = {}
    for n in sorted(runs, key=int):
        for method, entry in runs[n]["methods"].items():
            methods.setdefault(method, {}).update(entry)  # the largest run, visited last, wins
    summary = {k: v for k, v in data.items() if k not in ("methods",)}
    return dict(summary, methods=methods, runs=runs)


def write_outputs(results, out_dir, extra=None):
    """Writes eval.json (merged with an existing one's runs of other scene counts), table.md
    (a table per scene count) and, for this run, the plots."""
    os.makedirs(out_dir, exist_ok=True)
    runs = results.pop("_bala_runs", [])
    data = dict(results, **(extra or {}))
    path = os.path.join(out_dir, "eval.json")
    previous = {}
    if os.path.exists(path):
        try:
            with open(path) as f:
                previous = json.load(f)
        except (OSError, ValueError) as error:
            print("evaluate: ignoring the unreadable previous %s (%s)" % (path, error))
    merged = merge_runs(previous, json.loads(json.dumps(data, default=float)))
    with open(path + ".tmp", "w") as f:
        json.dump(merged, f, indent=2, default=float)
        f.write("\n")
    os.replace(path + ".tmp", path)
    with open(os.path.join(out_dir, "table.md"), "w") as f:
        f.write("\n".join(markdown_table(merged["runs"][n]) for n in sorted(merged["runs"], key=int)))
    if runs:
        from bala.evaluation import plots
        plots.write_all(runs[0], results, out_dir, suffix="" if len(results["scenes"]) == 4 else
                        "_%d" % len(results["scenes"]))
    return merged
