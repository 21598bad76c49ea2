"""Plots of the evaluation (matplotlib, PNG): the paper's Fig. 8 and Fig. 9 as confidence
over time, the accuracy matrix, cost and accuracy against the number of learned scenes, and
every method's accuracy against human acts per scene (label efficiency)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.ticker  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def confidence_figure(trace, path, title, t_from=None, t_to=None, name=str):
    """name: the label a scene is drawn with (the true name of an opaque id)."""
    rows = [r for r in trace if (t_from is None or r[0] >= t_from) and (t_to is None or r[0] <= t_to)]
    if not rows:
        return None
    t0 = rows[0][0]
    scenes = sorted({s for r in rows for s in r[2]})
    fig, ax = plt.subplots(figsize=(9, 3.2))
    for scene in scenes:
        ax.plot([r[0] - t0 for r in rows], [r[2].get(scene, np.nan) for r in rows], label=name(scene), lw=1.2)
    asked = [r[0] - t0 for r in rows if r[4]]
    ax.scatter(asked, [1.02] * len(asked), marker="v", color="k", s=14, label="question")
    truth_changes = [i for i in range(1, len(rows)) if rows[i][1] != rows[i - 1][1]]
    for i in [0] + truth_changes:
        ax.text(rows[i][0] - t0, -0.12, name(rows[i][1]), fontsize=7, rotation=0)
    ax.set_ylim(-0.15, 1.08)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("confidence")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, loc="upper right", ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_all(run, results, out_dir, suffix=""):
    trace = run.confidence_trace
    # the run's scene ids (opaque ones too) drawn by their true names
    truth_of = {opaque: scene for scene, opaque in (results.get("protocol", {}).get("names_map") or {}).items()}

    def name(scene):
        return truth_of.get(scene, scene)
    if trace:
        # Fig. 8: the first learning steps (the learned scenes' confidences as they are learned)
        confidence_figure(trace, os.path.join(out_dir, "fig8_learning%s.png" % suffix),
                          "Learning %s, then %s (BALA, first order)" % (name(run.order[0]),
                                                                       ", ".join(map(name, run.order[1:3]))),
                          t_to=trace[0][0] + 200.0, name=name)
        # Fig. 9: an unlearned scene among learned ones (the novelty test pass after step 3)
        unlearned = run.order[3] if len(run.order) > 3 else None
        if unlearned:
            rows = [i for i, r in enumerate(trace) if r[1] == unlearned]
            if rows:
                t_mid = trace[rows[0]][0]
                confidence_figure(trace, os.path.join(out_dir, "fig9_unlearned%s.png" % suffix),
                                  "%s before it is learned, among learned scenes" % name(unlearned),
                                  t_from=t_mid - 60.0, t_to=t_mid + 40.0, name=name)
    bala = results["methods"].get("bala", {})
    matrix = bala.get("accuracy_matrix")
    if matrix:
        values = np.array([[np.nan if v is None else v for v in row] for row in matrix["values"]], float)
        fig, ax = plt.subplots(figsize=(5, 4))
        im = ax.imshow(values, vmin=0, vmax=1, cmap="viridis")
        ax.set_xticks(range(len(matrix["scenes"])))
        ax.set_xticklabels(matrix["scenes"], rotation=90, fontsize=6)
        ax.set_ylabel("after learning scene k")
        ax.set_title("accuracy matrix (BALA)", fontsize=10)
        fig.colorbar(im)
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "accuracy_matrix%s.png" % suffix), dpi=110)
        plt.close(fig)
    curve = bala.get("curve")
    if curve:
        fig, ax = plt.subplots(figsize=(6, 3))
        ax.plot(curve["scenes"], curve["acts"], "o-", label="human acts for the new scene")
        ax2 = ax.twinx()
        ax2.plot(curve["scenes"], curve["accuracy"], "s-", color="C1", label="accuracy on learned scenes")
        ax.set_xlabel("number of learned scenes")
        ax.set_ylabel("human acts")
        ax2.set_ylabel("accuracy")
        ax2.set_ylim(0, 1.05)
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "cost_accuracy_vs_scenes%s.png" % suffix), dpi=110)
        plt.close(fig)


def label_efficiency(results, path):
    """Accuracy against human acts per scene: a line per supervised baseline (k labelled clips per
    scene), a point for BALA and for the DQN."""
    curves = results.get("curves") or {}
    if not curves:
        return None
    n = len(results["scenes"])
    colours = {"bala": "C3", "cnn": "C0", "rnn": "C1", "cnn_rnn": "C2", "dqn": "C4"}
    fig, ax = plt.subplots(figsize=(6, 3.6))
    for method, curve in curves.items():
        name = method.upper().replace("_", "+")
        xs, ys = [p[0] for p in curve], [p[1] for p in curve]
        colour = colours.get(method)
        if len(curve) > 1:
            ax.plot(xs, ys, "o-", label=name, lw=1.2, color=colour)
        else:
            ax.scatter(xs, ys, marker="*" if method == "bala" else "D", s=160 if method == "bala" else 40,
                       label=name, zorder=3, color=colour)
    ax.set_xscale("log", base=2)
    ax.xaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: "%g" % v))
    ax.set_xlabel("human acts per scene")
    ax.set_ylabel("Acc%d" % n)
    ax.set_ylim(0, 1.02)
    protocol = results.get("protocol", {})
    ax.set_title("%d scenes, %s stream, %s names" % (n, protocol.get("stream", "?"), protocol.get("names", "?")),
                 fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
