"""One colour per scene name, shared by the overlay, the plot and the heat map."""

# BGR, distinguishable on dark and light backgrounds (Tableau 10, reordered).
COLOURS = (
    (180, 119, 31), (14, 127, 255), (44, 160, 44), (40, 39, 214), (189, 103, 148),
    (75, 86, 140), (194, 119, 227), (34, 189, 188), (207, 190, 23), (127, 127, 127),
)


class ScenePalette:
    """Gives each scene the next colour the first time it is seen and keeps it, so a scene
    keeps its colour when others are learned or forgotten."""

    def __init__(self, colours=COLOURS):
        self._colours = tuple(colours)
        self._of = {}

    def colour(self, scene):
        if scene not in self._of:
            self._of[scene] = self._colours[len(self._of) % len(self._colours)]
        return self._of[scene]
