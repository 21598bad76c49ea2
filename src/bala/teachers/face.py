"""Baxter's face screen as a teacher: the question rendered for /robot/xdisplay, answered
with the navigator buttons (OK = yes, back = no). ROS-free rendering and button logic."""
import textwrap

import cv2
import numpy as np

from bala.teachers.answers import NO, UNKNOWN, YES

XDISPLAY_WIDTH, XDISPLAY_HEIGHT = 1024, 600
BUTTON_OK, BUTTON_BACK, BUTTON_SHOW = 0, 1, 2


def render_question(text, candidates=(), seconds_left=None, width=XDISPLAY_WIDTH, height=XDISPLAY_HEIGHT):
    """A BGR image of the question for the face screen (at most 1024x600)."""
    image = np.full((height, width, 3), (60, 40, 20), np.uint8)  # dark blue
    cv2.rectangle(image, (0, 0), (width - 1, 90), (110, 70, 30), -1)
    cv2.putText(image, "bala asks", (30, 62), cv2.FONT_HERSHEY_SIMPLEX, 1.6, (255, 255, 255), 3, cv2.LINE_AA)
    y = 180
    for line in textwrap.wrap(text, 34)[:4]:
        cv2.putText(image, line, (40, y), cv2.FONT_HERSHEY_SIMPLEX, 1.6, (255, 255, 255), 3, cv2.LINE_AA)
        y += 70
    if candidates:
        cv2.putText(image, "maybe: " + ", ".join(c.replace("_", " ") for c in candidates[:3]), (40, y + 10),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.9, (200, 200, 200), 2, cv2.LINE_AA)
    cv2.putText(image, "OK (wheel) = YES      back = NO", (40, height - 50), cv2.FONT_HERSHEY_SIMPLEX, 1.2,
                (120, 255, 120), 3, cv2.LINE_AA)
    if seconds_left is not None:
        cv2.putText(image, "%d s" % max(0, int(seconds_left)), (width - 140, 62), cv2.FONT_HERSHEY_SIMPLEX, 1.4,
                    (255, 255, 255), 3, cv2.LINE_AA)
    return image


def render_idle(message="watching", width=XDISPLAY_WIDTH, height=XDISPLAY_HEIGHT):
    image = np.full((height, width, 3), (40, 30, 20), np.uint8)
    cv2.putText(image, message, (40, height // 2), cv2.FONT_HERSHEY_SIMPLEX, 2.0, (220, 220, 220), 3, cv2.LINE_AA)
    return image


class ButtonEdges:
    """Turns navigator button states into presses (rising edges), per navigator."""

    def __init__(self):
        self._last = {}

    def presses(self, navigator, buttons):
        last = self._last.get(navigator, [False] * len(buttons))
        self._last[navigator] = list(buttons)
        return [i for i, down in enumerate(buttons) if down and not (i < len(last) and last[i])]


def answer_for_press(button):
    if button == BUTTON_OK:
        return YES
    if button == BUTTON_BACK:
        return NO
    return UNKNOWN
