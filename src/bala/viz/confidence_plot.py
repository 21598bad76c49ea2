"""A rolling plot of every learned scene's confidence over the last seconds, as in the
paper's Fig. 8 and 9: one coloured line per scene, the decision threshold (dashed), the
question and answer marks on the time axis, and the novelty as a shaded band where it is at
or above its threshold (with the novelty itself as a thin grey line)."""
import collections
import math
from dataclasses import dataclass

import cv2
import numpy as np

from bala.viz.drawing import dashed_hline, fit, shade, text, text_width

QUESTION, YES, NO, NO_ANSWER = "question", "yes", "no", "unknown"
MARK_COLOURS = {QUESTION: (40, 40, 40), YES: (40, 160, 40), NO: (40, 40, 210), NO_ANSWER: (130, 130, 130)}
MARK_LETTERS = {QUESTION: "?", YES: "Y", NO: "N", NO_ANSWER: "-"}
NOVELTY_BAND = (190, 200, 255)  # BGR light red
NOVELTY_LINE = (150, 150, 150)
BACKGROUND = (255, 255, 255)


class ConfidenceHistory:
    """Beliefs and interaction marks of the last window_s seconds (times in seconds, any clock,
    as long as one clock is used: the node uses message stamps, so replayed bags plot right)."""

    def __init__(self, window_s=60.0, max_samples=20000):
        self.window_s = float(window_s)
        self.samples = collections.deque(maxlen=max_samples)  # (t, {scene: confidence}, novelty)
        self.marks = collections.deque(maxlen=1000)           # (t, kind)

    def add_belief(self, t, scenes, confidences, novelty):
        if len(scenes) != len(confidences):
            raise ValueError("%d scenes but %d confidences" % (len(scenes), len(confidences)))
        if self.samples and t < self.samples[-1][0]:
            self.clear()  # time went back (a bag restarted, sim time reset): start a new plot
        values = {name: float(c) for name, c in zip(scenes, confidences) if math.isfinite(c)}
        self.samples.append((float(t), values, float(novelty) if math.isfinite(novelty) else 0.0))

    def add_mark(self, t, kind):
        if kind not in MARK_COLOURS:
            raise ValueError("unknown mark kind '%s'" % kind)
        self.marks.append((float(t), kind))

    def clear(self):
        self.samples.clear()
        self.marks.clear()

    def latest_time(self):
        return self.samples[-1][0] if self.samples else None

    def prune(self, now):
        start = now - self.window_s
        while self.samples and self.samples[0][0] < start:
            self.samples.popleft()
        while self.marks and self.marks[0][0] < start:
            self.marks.popleft()

    def scenes(self):
        """Every scene in the window, in order of first appearance."""
        seen = {}
        for _, values, _ in self.samples:
            for name in values:
                seen.setdefault(name, None)
        return list(seen)


@dataclass
class PlotArea:
    """Pixel mapping of the plot: time now - window_s .. now to x0 .. x1, confidence 0..1 to y1..y0."""
    x0: int
    x1: int
    y0: int
    y1: int
    now: float
    window_s: float

    def x(self, t):
        return int(round(self.x0 + (self.x1 - self.x0) * (t - (self.now - self.window_s)) / self.window_s))

    def y(self, value):
        return int(round(self.y1 - (self.y1 - self.y0) * min(1.0, max(0.0, value))))


def plot_area(width, height, now, window_s):
    s = min(width / 640.0, height / 360.0)
    legend = int(max(90, 140 * s))
    return PlotArea(int(42 * s), width - legend, int(14 * s), height - int(40 * s), now, window_s)


def _tick_step(window_s):
    for step in (1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1800, 3600):
        if window_s / step <= 8:
            return step
    return 7200


def render_plot(history, palette, now=None, width=640, height=360, threshold=0.5, novelty_threshold=0.4):
    """A new HxWx3 BGR image of history's last window_s seconds before now (default: its newest sample)."""
    if now is None:
        now = history.latest_time() or 0.0
    image = np.full((height, width, 3), BACKGROUND, dtype=np.uint8)
    area = plot_area(width, height, now, history.window_s)
    s = min(width / 640.0, height / 360.0)
    small = 0.4 * s
    samples = [sample for sample in history.samples if sample[0] >= now - history.window_s and sample[0] <= now]

    # Novelty band: the spans where novelty >= its threshold.
    for (t, _, novelty), nxt in zip(samples, samples[1:] + [None]):
        if novelty >= novelty_threshold:
            t_end = nxt[0] if nxt is not None else t
            x_a, x_b = area.x(t), max(area.x(t_end), area.x(t) + 1)
            shade(image, (x_a, area.y0), (x_b, area.y1 + 1), NOVELTY_BAND, 1.0)

    # Axes and grid.
    for level in (0.0, 0.25, 0.5, 0.75, 1.0):
        y = area.y(level)
        cv2.line(image, (area.x0, y), (area.x1, y), (225, 225, 225), 1)
        text(image, "%.2f" % level, (2 * s, y + 4 * s), small, (90, 90, 90))
    step = _tick_step(history.window_s)
    first = math.ceil((now - history.window_s) / step) * step
    t = first
    while t <= now + 1e-9:
        x = area.x(t)
        cv2.line(image, (x, area.y1), (x, area.y1 + int(4 * s)), (90, 90, 90), 1)
        label = "%d s" % round(t - now) if abs(t - now) > 1e-6 else "now"
        text(image, label, (x - text_width(label, small) / 2, area.y1 + 16 * s), small, (90, 90, 90))
        t += step
    cv2.rectangle(image, (area.x0, area.y0), (area.x1, area.y1), (120, 120, 120), 1)
    dashed_hline(image, area.x0, area.x1, area.y(threshold), (60, 60, 60), thickness=1)

    # Novelty (thin grey) under the scene lines.
    if len(samples) >= 2:
        points = np.array([[area.x(t), area.y(n)] for t, _, n in samples], dtype=np.int32)
        cv2.polylines(image, [points], False, NOVELTY_LINE, 1, cv2.LINE_AA)

    # One line per scene; a scene learned during the window starts where it first appears.
    thick = max(2, int(round(2 * s)))
    scenes = history.scenes()
    for name in scenes:
        runs, run = [], []
        for t, values, _ in samples:
            if name in values:
                run.append([area.x(t), area.y(values[name])])
            elif run:
                runs.append(run)
                run = []
        if run:
            runs.append(run)
        for points in runs:
            if len(points) == 1:
                points = points * 2
            cv2.polylines(image, [np.array(points, dtype=np.int32)], False, palette.colour(name), thick, cv2.LINE_AA)

    # Question and answer marks below the time axis.
    for t, kind in history.marks:
        if t < now - history.window_s or t > now:
            continue
        x = area.x(t)
        colour = MARK_COLOURS[kind]
        cv2.line(image, (x, area.y0), (x, area.y1), colour, 1) if kind == QUESTION else None
        y = area.y1 + int(30 * s)
        text(image, MARK_LETTERS[kind], (x - 4 * s, y), small * 1.2, colour, max(1, int(round(1.5 * s))))

    # Legend: scenes, threshold, novelty.
    x_legend = area.x1 + int(8 * s)
    y = area.y0 + int(12 * s)
    row = int(18 * s)
    for name in scenes:
        cv2.line(image, (x_legend, y - int(4 * s)), (x_legend + int(16 * s), y - int(4 * s)), palette.colour(name), thick)
        text(image, fit(name, small, width - x_legend - 22 * s), (x_legend + 20 * s, y), small, (40, 40, 40))
        y += row
    dashed_hline(image, x_legend, x_legend + int(16 * s), y - int(4 * s), (60, 60, 60), dash=5, gap=3)
    text(image, "threshold", (x_legend + 20 * s, y), small, (40, 40, 40))
    y += row
    shade(image, (x_legend, y - int(10 * s)), (x_legend + int(16 * s), y), NOVELTY_BAND, 1.0)
    text(image, "novel", (x_legend + 20 * s, y), small, (40, 40, 40))
    y += row
    text(image, "? Y N", (x_legend, y), small, (40, 40, 40))
    text(image, "asked/answer", (x_legend, y + row * 0.8), small * 0.9, (90, 90, 90))
    if not samples:
        text(image, "no beliefs yet", (area.x0 + 10 * s, (area.y0 + area.y1) / 2), small * 1.3, (90, 90, 90))
    return image
