"""The Q matrix as a heat map: one row per state (its word), one column per scene, each
cell coloured by its Q value on a fixed scale (viridis, vmin..vmax), with the value written
in the cell when it is large enough to read."""
from dataclasses import dataclass

import cv2
import numpy as np

from bala.viz.drawing import fit, text

BACKGROUND = (255, 255, 255)
ACTIVE_BAR = (150, 150, 150)  # a row's activation in the latest window
# OpenCV's viridis colour map as 256 BGR tuples (looked up once, not per cell).
_VIRIDIS = [tuple(int(c) for c in bgr) for bgr in
            cv2.applyColorMap(np.arange(256, dtype=np.uint8).reshape(-1, 1), cv2.COLORMAP_VIRIDIS)[:, 0]]


@dataclass
class HeatGeometry:
    x0: int      # left edge of the first column
    y0: int      # top edge of the first row
    cell_w: float
    cell_h: float
    rows: int
    columns: int

    def cell(self, row, column):
        """(x_a, y_a, x_b, y_b) of a cell, inclusive-exclusive."""
        return (int(round(self.x0 + column * self.cell_w)), int(round(self.y0 + row * self.cell_h)),
                int(round(self.x0 + (column + 1) * self.cell_w)), int(round(self.y0 + (row + 1) * self.cell_h)))


def colour_of(value, vmin=0.0, vmax=1.0):
    """The BGR colour of a Q value on the scale."""
    level = 0.0 if vmax <= vmin else (min(vmax, max(vmin, float(value))) - vmin) / (vmax - vmin)
    return _VIRIDIS[int(round(level * 255))]


def heat_geometry(rows, columns, width, height):
    s = width / 640.0
    x0, y0 = int(150 * s), int(40 * s)
    colour_bar = int(46 * s)
    cell_w = (width - x0 - colour_bar) / float(max(1, columns))
    cell_h = min(36 * s, (height - y0 - 6 * s) / float(max(1, rows)))
    return HeatGeometry(x0, y0, cell_w, cell_h, rows, columns)


def render_heatmap(scenes, row_labels, values, width=640, height=480, vmin=0.0, vmax=1.0, palette=None,
                   title="Q matrix", activations=None):
    """A new HxWx3 BGR image. values: len(row_labels) x len(scenes), row-major (any array-like).
    activations (optional, per row, in [0, 1]): drawn as a grey bar under each row's label."""
    values = np.asarray(values, dtype=np.float64).reshape(len(row_labels), len(scenes)) if len(scenes) else \
        np.zeros((len(row_labels), 0))
    image = np.full((height, width, 3), BACKGROUND, dtype=np.uint8)
    s = width / 640.0
    small = 0.4 * s
    text(image, "%s: %d states x %d scenes" % (title, len(row_labels), len(scenes)), (8 * s, 16 * s), small * 1.2,
         (30, 30, 30))
    if not len(scenes) or not len(row_labels):
        text(image, "no learned scenes yet" if not len(scenes) else "no states yet", (8 * s, 60 * s), small * 1.3,
             (90, 90, 90))
        return image
    geo = heat_geometry(len(row_labels), len(scenes), width, height)
    for column, scene in enumerate(scenes):
        x_a, _, x_b, _ = geo.cell(0, column)
        colour = palette.colour(scene) if palette is not None else (30, 30, 30)
        cv2.rectangle(image, (x_a + 1, geo.y0 - int(6 * s)), (x_b - 2, geo.y0 - int(3 * s)), colour, -1)
        text(image, fit(scene, small, x_b - x_a - 4), (x_a + 2, geo.y0 - 10 * s), small, (30, 30, 30))
    for row, label in enumerate(row_labels):
        _, y_a, _, y_b = geo.cell(row, 0)
        text(image, fit(label, small, geo.x0 - 8 * s), (4 * s, (y_a + y_b) / 2 + 4 * s), small, (30, 30, 30))
        if activations is not None and row < len(activations) and np.isfinite(activations[row]):
            length = int(round((geo.x0 - 8 * s) * min(1.0, max(0.0, float(activations[row])))))
            if length > 0:
                cv2.rectangle(image, (int(4 * s), y_b - 4), (int(4 * s) + length, y_b - 2), ACTIVE_BAR, -1)
        for column in range(len(scenes)):
            value = values[row, column]
            x_a, y_a, x_b, y_b = geo.cell(row, column)
            cv2.rectangle(image, (x_a, y_a), (x_b - 1, y_b - 1), colour_of(value, vmin, vmax), -1)
            if geo.cell_h >= 12 * s and geo.cell_w >= 34 * s and np.isfinite(value):
                level = (min(vmax, max(vmin, value)) - vmin) / max(1e-9, vmax - vmin)
                ink = (0, 0, 0) if level > 0.6 else (255, 255, 255)
                text(image, "%.2f" % value, (x_a + 3 * s, (y_a + y_b) / 2 + 4 * s), small * 0.9, ink)
    # Colour bar with its scale.
    x_bar = int(width - 40 * s)
    y_top, y_bottom = geo.y0, int(geo.y0 + geo.rows * geo.cell_h)
    for y in range(y_top, y_bottom):
        level = 1.0 - (y - y_top) / float(max(1, y_bottom - y_top - 1))
        cv2.line(image, (x_bar, y), (x_bar + int(10 * s), y), colour_of(vmin + level * (vmax - vmin), vmin, vmax), 1)
    text(image, "%.1f" % vmax, (x_bar + 12 * s, y_top + 8 * s), small * 0.9, (30, 30, 30))
    text(image, "%.1f" % vmin, (x_bar + 12 * s, y_bottom), small * 0.9, (30, 30, 30))
    return image
