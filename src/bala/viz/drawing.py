"""Small OpenCV drawing helpers shared by the renderers."""
import cv2
import numpy as np

FONT = cv2.FONT_HERSHEY_SIMPLEX


def text(image, label, origin, scale, colour, thickness=1):
    """Anti-aliased text with its baseline at origin (x, y)."""
    cv2.putText(image, label, (int(origin[0]), int(origin[1])), FONT, scale, colour, thickness, cv2.LINE_AA)


def text_width(label, scale, thickness=1):
    return cv2.getTextSize(label, FONT, scale, thickness)[0][0]


def fit(label, scale, max_width, thickness=1):
    """label, cut with '~' until it is at most max_width pixels wide."""
    if text_width(label, scale, thickness) <= max_width:
        return label
    while len(label) > 1 and text_width(label + "~", scale, thickness) > max_width:
        label = label[:-1]
    return label + "~"


def shade(image, top_left, bottom_right, colour, alpha):
    """Blends a filled rectangle into image (in place) with opacity alpha."""
    x0, y0 = max(0, int(top_left[0])), max(0, int(top_left[1]))
    x1, y1 = min(image.shape[1], int(bottom_right[0])), min(image.shape[0], int(bottom_right[1]))
    if x1 <= x0 or y1 <= y0:
        return
    region = image[y0:y1, x0:x1]
    region[:] = (region * (1.0 - alpha) + np.array(colour, dtype=np.float64) * alpha).astype(np.uint8)


def dashed_hline(image, x0, x1, y, colour, dash=8, gap=5, thickness=1):
    x = int(x0)
    while x < x1:
        cv2.line(image, (x, int(y)), (int(min(x + dash, x1)), int(y)), colour, thickness, cv2.LINE_AA)
        x += dash + gap
