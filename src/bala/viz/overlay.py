"""The camera image with what the learner believes drawn on it: the decision, one bar per
scene's confidence (with the decision threshold), the novelty (with its threshold), what the
learner waits for, and the latest question with its answer."""
from dataclasses import dataclass, field

import cv2
import numpy as np

from bala.viz.drawing import fit, shade, text

# SceneBelief.waiting_for -> what the overlay says (WAITING_NOTHING says nothing).
WAITING_TEXT = {1: "asking the human...", 2: "cooldown after a question", 3: "filling the word window",
                4: "watching the demonstration"}
ANSWER_TEXT = {0: "no answer", 1: "YES", 2: "NO"}
NOVELTY_COLOUR = (40, 60, 230)   # BGR red-orange: "this looks new"
BAR_BACKGROUND = (70, 70, 70)


@dataclass
class OverlayState:
    """What the overlay shows; filled by the node from SceneBelief and Interaction."""
    scenes: list = field(default_factory=list)
    confidences: list = field(default_factory=list)
    stable: list = field(default_factory=list)
    decision: str = ""
    decision_confidence: float = 0.0
    novelty: float = 0.0
    waiting_for: int = 0
    interactions: int = 0
    question: str = ""        # the latest question's text ("" = none yet)
    answer: str = ""          # its answer, as a short phrase ("" = none)
    threshold: float = 0.5
    novelty_threshold: float = 0.4


@dataclass
class BarGeometry:
    """Where one bar lies: the full bar spans x0..x_full, the filled part x0..x_value."""
    label: str
    x0: int
    x_full: int
    x_value: int
    y0: int
    y1: int


def answer_phrase(answer, scene_name, will_demonstrate):
    """'YES', 'NO: open_door', 'YES: take_phone (will demonstrate)'."""
    phrase = ANSWER_TEXT.get(int(answer), "answer %d" % int(answer))
    if scene_name:
        phrase += ": " + scene_name
    if will_demonstrate:
        phrase += " (will demonstrate)"
    return phrase


def _finite01(value):
    value = float(value)
    return min(1.0, max(0.0, value)) if np.isfinite(value) else 0.0


def prepare(image, min_width):
    """The camera image, scaled up (keeping its aspect) when narrower than min_width, as a copy."""
    height, width = image.shape[:2]
    if min_width > 0 and width < min_width:
        size = (int(min_width), int(round(height * min_width / float(width))))
        return cv2.resize(image, size, interpolation=cv2.INTER_LINEAR)
    return image.copy()


def bar_geometry(state, width, height):
    """The bars the overlay draws, top to bottom: one per scene, then 'novelty'."""
    s = width / 640.0
    row = max(12, int(round(20 * s)))
    panel_x0 = int(width * 0.60)
    label_w = int(width * 0.17)
    x0 = panel_x0 + label_w
    x_full = width - int(10 * s)
    y = int(44 * s)
    bars = []
    values = list(state.confidences) + [state.novelty]
    labels = list(state.scenes) + ["novelty"]
    for label, value in zip(labels, values):
        if y + row > height - int(30 * s):
            break  # no room: the panel never covers the question banner
        x_value = x0 + int(round((x_full - x0) * _finite01(value)))
        bars.append(BarGeometry(label, x0, x_full, x_value, y + int(3 * s), y + row - int(3 * s)))
        y += row
    return bars


def draw_overlay(image, state, palette, min_width=640):
    """A new BGR image: image (HxWx3 uint8) with state drawn on it."""
    out = prepare(image, min_width)
    height, width = out.shape[:2]
    s = width / 640.0
    small, large = 0.42 * s, 0.62 * s
    thick = max(1, int(round(1.4 * s)))

    # Top banner: the decision and the number of answered questions.
    shade(out, (0, 0), (width, int(32 * s)), (0, 0, 0), 0.6)
    if state.decision:
        colour = palette.colour(state.decision)
        label = "%s  %.2f" % (state.decision, _finite01(state.decision_confidence))
        cv2.rectangle(out, (int(8 * s), int(9 * s)), (int(22 * s), int(23 * s)), colour, -1)
        text(out, fit(label, large, width * 0.55, thick), (28 * s, 23 * s), large, (255, 255, 255), thick)
    else:
        text(out, "no decision", (10 * s, 23 * s), large, (190, 190, 190), thick)
    novel = state.novelty >= state.novelty_threshold
    status = "NEW?  novelty %.2f" % _finite01(state.novelty) if novel else "novelty %.2f" % _finite01(state.novelty)
    text(out, status, (width * 0.60, 23 * s), large, NOVELTY_COLOUR if novel else (220, 220, 220), thick)

    # Right panel: one bar per scene, then the novelty; ticks at the thresholds.
    bars = bar_geometry(state, width, height)
    if bars:
        shade(out, (int(width * 0.60) - int(6 * s), bars[0].y0 - int(6 * s)),
              (width, bars[-1].y1 + int(6 * s)), (0, 0, 0), 0.5)
    for index, bar in enumerate(bars):
        is_novelty = index == len(state.scenes)
        stable = not is_novelty and index < len(state.stable) and bool(state.stable[index])
        label = bar.label + (" *" if stable else "")
        text(out, fit(label, small, bar.x0 - int(width * 0.60) - 4 * s), (width * 0.60, bar.y1 - 1),
             small, (255, 255, 255))
        cv2.rectangle(out, (bar.x0, bar.y0), (bar.x_full, bar.y1), BAR_BACKGROUND, -1)
        colour = (NOVELTY_COLOUR if novel else (160, 160, 160)) if is_novelty else palette.colour(bar.label)
        if bar.x_value > bar.x0:
            cv2.rectangle(out, (bar.x0, bar.y0), (bar.x_value - 1, bar.y1), colour, -1)
        level = state.novelty_threshold if is_novelty else state.threshold
        x_tick = bar.x0 + int(round((bar.x_full - bar.x0) * _finite01(level)))
        cv2.line(out, (x_tick, bar.y0 - 2), (x_tick, bar.y1 + 2), (255, 255, 255), 1)

    # Bottom banner: what the learner waits for, the latest question and its answer.
    lines = []
    waiting = WAITING_TEXT.get(int(state.waiting_for), "")
    if waiting:
        lines.append(("? " + waiting if int(state.waiting_for) == 1 else waiting,
                      (0, 230, 255) if int(state.waiting_for) == 1 else (200, 200, 200)))
    if state.question:
        lines.append(("Q: %s  A: %s" % (state.question, state.answer or "..."), (255, 255, 255)))
    if lines:
        line_h = int(22 * s)
        top = height - line_h * len(lines) - int(6 * s)
        shade(out, (0, top), (width, height), (0, 0, 0), 0.6)
        for i, (label, colour) in enumerate(lines):
            text(out, fit(label, small * 1.15, width - 20 * s), (10 * s, top + line_h * (i + 1) - 4 * s),
                 small * 1.15, colour, thick)
    return out
