"""Metrics of the paper's protocol (Eq. 4) and of what it did not measure.

Definitions (documented here once, used by the harness, the report and the tests):

* Per-clip decision (AccN): a clip is classified as the scene with the highest mean
  confidence over its frames once the learner's window has filled (``clip_decision``);
  a clip whose confidences are all missing counts as wrong.
* AccN (paper Eq. 4, first line): the mean over the N learned scenes of the accuracy on
  that scene's held-out test clips, measured after all N scenes are learned.
* CostN (paper Eq. 4, second line, in one unit for every method): the mean over the N scenes
  of the human acts spent on the scene until it was recognised stably. A human act is an
  answer to a question, a scene name, a demonstration or a labelled clip (1 each); BALA's and
  the DQN's acts are counted as they learn, a supervised baseline trained on k labelled clips
  per scene costs k.
* Stable recognition: the scene is decided correctly on ``stable_windows`` consecutive
  decision windows of that scene with no question asked in them.
* Accuracy matrix A[k, j]: accuracy on scene j (in order of introduction) after the k-th
  scene was learned (j <= k; NaN above the diagonal).
* Forgetting (Chaudhry et al. 2018): mean over scenes j < N of
  max_{k < N} A[k, j] - A[N, j]; 0 means nothing learned was lost.
* Novelty detection: frames of not-yet-learned scenes are positives, frames of learned
  scenes negatives, the learner's novelty score the detector; AUROC and the false-positive
  rate at 95 % true-positive rate over every frame after skip_s (``novelty_auroc``,
  ``novelty_fpr95``); the same over the frames on which the learner had evidence (a window
  with activation) are kept as ``novelty_auroc_with_evidence`` and ``novelty_fpr95_with_evidence``.
* Label efficiency: accuracy against human acts per scene, a curve ``[[acts, accuracy], ...]``
  per method; ``accuracy_at_cost`` reads a curve at another method's cost.
"""
import math

import numpy as np


def clip_decision(scene_names, confidences, skip_frames=0):
    """Scene decided for one clip: argmax of the mean confidence over frames[skip_frames:].

    confidences: array [frames, scenes] (NaN for missing values). Returns None when no
    frame has a finite confidence."""
    values = np.asarray(confidences, dtype=float)
    if values.ndim != 2 or values.shape[1] != len(scene_names) or len(scene_names) == 0:
        return None
    values = values[skip_frames:]
    if values.size == 0 or not np.isfinite(values).any():
        return None
    with np.errstate(invalid="ignore"):
        mean = np.nanmean(np.where(np.isfinite(values), values, np.nan), axis=0)
    if not np.isfinite(mean).any():
        return None
    return scene_names[int(np.nanargmax(mean))]


def per_scene_accuracy(truths, decisions, scenes=None):
    """{scene: fraction of its clips decided correctly} over the given scenes (default: all truths)."""
    scenes = list(dict.fromkeys(truths)) if scenes is None else list(scenes)
    result = {}
    for scene in scenes:
        idx = [i for i, t in enumerate(truths) if t == scene]
        if idx:
            result[scene] = sum(1 for i in idx if decisions[i] == scene) / float(len(idx))
    return result


def mean_accuracy(truths, decisions, scenes=None):
    """AccN: the mean over scenes of per-scene accuracy (each scene weighs the same)."""
    acc = per_scene_accuracy(truths, decisions, scenes)
    return float(np.mean(list(acc.values()))) if acc else float("nan")


def interactions_until_stable(events, scene, stable_windows=5):
    """Interactions spent on a new scene until it is recognised stably.

    events: the scene's decision windows in stream order, each a dict with
      "asked" (bool, a question was asked in this window) and "correct" (bool, the
      decision was the scene). Returns (interactions, stable) where stable is False when
      the criterion was never met; interactions then counts every question asked."""
    asked = 0
    run = 0
    for event in events:
        if event["asked"]:
            asked += 1
            run = 0
        elif event["correct"]:
            run += 1
            if run >= stable_windows:
                return asked, True
        else:
            run = 0
    return asked, False


def cost(interactions_per_scene):
    """CostN (Eq. 4): mean over new scenes of their (maximum) interaction count."""
    values = list(interactions_per_scene.values()) if isinstance(interactions_per_scene, dict) \
        else list(interactions_per_scene)
    return float(np.mean(values)) if values else float("nan")


def accuracy_matrix(rows):
    """rows[k] = {scene: accuracy} after the k-th scene was learned -> (scenes, A) with
    A[k, j] for scene j in order of introduction, NaN where j was not yet learned."""
    order = []
    for row in rows:
        for scene in row:
            if scene not in order:
                order.append(scene)
    matrix = np.full((len(rows), len(order)), np.nan)
    for k, row in enumerate(rows):
        for j, scene in enumerate(order):
            if scene in row:
                matrix[k, j] = row[scene]
    return order, matrix


def forgetting(matrix):
    """Mean over scenes j < last of (best earlier accuracy - final accuracy); 0 if too few rows."""
    matrix = np.asarray(matrix, dtype=float)
    if matrix.shape[0] < 2:
        return 0.0
    final = matrix[-1]
    drops = []
    for j in range(matrix.shape[1]):
        earlier = matrix[:-1, j]
        earlier = earlier[np.isfinite(earlier)]
        if earlier.size and np.isfinite(final[j]):
            drops.append(float(earlier.max() - final[j]))
    return float(np.mean(drops)) if drops else 0.0


def auroc(positive_scores, negative_scores):
    """Area under the ROC curve (Mann-Whitney U, ties count one half); NaN without both classes."""
    pos = np.asarray(positive_scores, dtype=float)
    neg = np.asarray(negative_scores, dtype=float)
    if pos.size == 0 or neg.size == 0:
        return float("nan")
    # average ranks over ties: a value's rank is the mean of the 1-based positions its copies take
    _, inverse, counts = np.unique(np.concatenate([pos, neg]), return_inverse=True, return_counts=True)
    first = np.cumsum(counts) - counts
    ranks = (first + (counts - 1) / 2.0 + 1.0)[inverse]
    u = ranks[:pos.size].sum() - pos.size * (pos.size + 1) / 2.0
    return float(u / (pos.size * neg.size))


def accuracy_at_cost(curve, cost):
    """A label-efficiency curve [[acts, accuracy], ...] read at `cost` acts: linear between its
    points; below the first point its first accuracy, above the last its last (a method is never
    credited with more than it was measured at)."""
    points = sorted((float(c), float(a)) for c, a in curve)
    if not points:
        return float("nan")
    costs = [c for c, _ in points]
    return float(np.interp(cost, costs, [a for _, a in points]))


def fpr_at_tpr(positive_scores, negative_scores, tpr=0.95):
    """False-positive rate at the threshold that detects at least tpr of the positives."""
    pos = np.sort(np.asarray(positive_scores, dtype=float))
    neg = np.asarray(negative_scores, dtype=float)
    if pos.size == 0 or neg.size == 0:
        return float("nan")
    # the largest threshold with at least tpr of positives >= threshold
    k = int(math.floor((1.0 - tpr) * pos.size + 1e-9))
    threshold = pos[min(k, pos.size - 1)]
    return float((neg >= threshold).mean())


def mean_std(values):
    """(mean, population std) of finite values, NaN when none."""
    values = np.asarray([v for v in values if v is not None and np.isfinite(v)], dtype=float)
    if values.size == 0:
        return float("nan"), float("nan")
    return float(values.mean()), float(values.std())


def agreement(online_acc, offline_acc, tolerance=0.05):
    """The issue's check: online and offline accuracy within tolerance. Accuracies are clip
    fractions (one clip in 20 is exactly 0.05), so the difference is rounded before comparing:
    0.75 - 0.70 is 0.05000000000000004 in floating point."""
    difference = round(abs(online_acc - offline_acc), 9)
    return {"acc_difference": difference, "within_0.05": difference <= tolerance}
