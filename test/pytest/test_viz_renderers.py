"""The viz node's ROS-free renderers: image conversion, overlay bars, the rolling confidence
plot (one line per scene, threshold, marks, novelty band) and the Q heat map's cells."""
import numpy as np
import pytest

from bala.viz.confidence_plot import NOVELTY_BAND, NO, QUESTION, YES, ConfidenceHistory, plot_area, render_plot
from bala.viz.images import BadImage, bgr_fields, to_bgr
from bala.viz.overlay import BAR_BACKGROUND, OverlayState, answer_phrase, bar_geometry, draw_overlay
from bala.viz.palette import COLOURS, ScenePalette
from bala.viz.q_heatmap import colour_of, heat_geometry, render_heatmap

SCENES = ["wipe_table", "do_nothing", "open_door"]


def camera(width=640, height=400, value=128):
    return np.full((height, width, 3), value, dtype=np.uint8)


# ---------------------------------------------------------------- images and palette

def test_rgb8_becomes_bgr_and_padding_is_dropped():
    rgb = np.zeros((2, 3, 3), dtype=np.uint8)
    rgb[..., 0] = 200  # red
    padded = np.zeros((2, 12), dtype=np.uint8)
    padded[:, :9] = rgb.reshape(2, 9)
    out = to_bgr("rgb8", 2, 3, 12, padded.tobytes())
    assert out.shape == (2, 3, 3)
    assert (out[..., 2] == 200).all() and (out[..., 0] == 0).all()


def test_mono_and_bgra_convert():
    assert to_bgr("mono8", 1, 2, 2, bytes([7, 9]))[0, 1].tolist() == [9, 9, 9]
    assert to_bgr("bgra8", 1, 1, 4, bytes([1, 2, 3, 4]))[0, 0].tolist() == [1, 2, 3]


@pytest.mark.parametrize("args, words", [
    (("yuv422", 2, 2, 4, bytes(8)), "unsupported encoding"),
    (("rgb8", 2, 2, 6, bytes(5)), "bytes of data"),
    (("rgb8", 2, 2, 3, bytes(12)), "step"),
    (("rgb8", 0, 2, 6, b""), "empty"),
])
def test_malformed_images_are_refused_with_a_reason(args, words):
    with pytest.raises(BadImage, match=words):
        to_bgr(*args)


def test_bgr_fields_round_trip():
    image = np.random.default_rng(1).integers(0, 255, (5, 7, 3), dtype=np.uint8)
    height, width, step, data = bgr_fields(image)
    assert (height, width, step) == (5, 7, 21)
    assert (to_bgr("bgr8", height, width, step, data) == image).all()


def test_palette_keeps_a_scene_colour_when_others_come_and_go():
    palette = ScenePalette()
    first = palette.colour("wipe_table")
    assert palette.colour("open_door") != first
    assert palette.colour("wipe_table") == first == COLOURS[0]


# ---------------------------------------------------------------- overlay

def state(**overrides):
    values = dict(scenes=SCENES, confidences=[0.8, 0.1, 0.45], stable=[True, False, False], decision="wipe_table",
                  decision_confidence=0.8, novelty=0.2, waiting_for=0, threshold=0.5, novelty_threshold=0.4)
    values.update(overrides)
    return OverlayState(**values)


def test_overlay_keeps_the_camera_size_and_scales_a_small_frame_up():
    palette = ScenePalette()
    assert draw_overlay(camera(), state(), palette).shape == (400, 640, 3)
    assert draw_overlay(camera(227, 227), state(), palette, min_width=640).shape == (640, 640, 3)
    assert draw_overlay(camera(227, 227), state(), palette, min_width=0).shape == (227, 227, 3)


def test_overlay_bars_match_the_confidences():
    palette = ScenePalette()
    st = state()
    out = draw_overlay(camera(), st, palette)
    bars = bar_geometry(st, 640, 400)
    assert [b.label for b in bars] == SCENES + ["novelty"]
    for bar, confidence in zip(bars, st.confidences):
        length = (bar.x_value - bar.x0) / float(bar.x_full - bar.x0)
        assert length == pytest.approx(confidence, abs=0.01)
        y = (bar.y0 + bar.y1) // 2
        assert tuple(out[y, bar.x0 + 2]) == palette.colour(bar.label)       # filled start
        assert tuple(out[y, bar.x_value - 2]) == palette.colour(bar.label)  # filled up to the confidence
        assert tuple(out[y, bar.x_value + 3]) == BAR_BACKGROUND if bar.x_value + 3 < bar.x_full - 3 else True
    # A different belief gives different bars.
    assert bar_geometry(state(confidences=[0.1, 0.9, 0.0]), 640, 400)[1].x_value > bars[1].x_value


def test_overlay_draws_on_the_image_and_shows_the_question():
    palette = ScenePalette()
    plain = draw_overlay(camera(), state(), palette)
    asking = draw_overlay(camera(), state(waiting_for=1, question="Is this wipe_table?", answer="YES"), palette)
    assert (plain != camera()).any()
    # The question banner darkens the bottom rows only when there is something to say.
    assert plain[395].mean() == pytest.approx(128, abs=1)
    assert asking[395].mean() < 100


def test_overlay_survives_nan_and_missing_parts():
    out = draw_overlay(camera(), state(confidences=[float("nan"), 2.0, -1.0], stable=[], novelty=float("nan"),
                                       decision=""), ScenePalette())
    assert out.shape == (400, 640, 3)


def test_answer_phrase():
    assert answer_phrase(1, "", False) == "YES"
    assert answer_phrase(2, "open_door", True) == "NO: open_door (will demonstrate)"


# ---------------------------------------------------------------- confidence plot

def history_with(scenes=SCENES, seconds=20.0, rate=10.0):
    history = ConfidenceHistory(window_s=30.0)
    for k in range(int(seconds * rate)):
        t = 100.0 + k / rate
        confidences = [0.2 + 0.6 * (i == int(t) % len(scenes)) for i in range(len(scenes))]
        history.add_belief(t, scenes, confidences, 0.6 if 110.0 <= t < 112.0 else 0.1)
    return history


def test_plot_has_the_requested_size():
    assert render_plot(history_with(), ScenePalette(), width=800, height=300).shape == (300, 800, 3)
    assert render_plot(ConfidenceHistory(), ScenePalette()).shape == (360, 640, 3)


@pytest.mark.parametrize("count", [1, 2, 4])
def test_plot_draws_one_line_per_scene(count):
    scenes = ["scene_%d" % i for i in range(count)]
    palette = ScenePalette()
    image = render_plot(history_with(scenes), palette, width=640, height=360)
    area = plot_area(640, 360, 120.0, 30.0)
    inside = image[area.y0 + 1:area.y1, area.x0 + 1:area.x1]
    drawn = [c for c in COLOURS if (inside == np.array(c, dtype=np.uint8)).all(axis=2).sum() > 50]
    assert drawn == [palette.colour(name) for name in scenes]


def test_plot_line_follows_the_confidence():
    palette = ScenePalette()
    history = ConfidenceHistory(window_s=10.0)
    for k in range(101):
        history.add_belief(k * 0.1, ["a"], [0.75], 0.0)
    image = render_plot(history, palette)
    area = plot_area(640, 360, 10.0, 10.0)
    x = (area.x0 + area.x1) // 2
    column = image[area.y0:area.y1 + 1, x]
    rows = np.nonzero((column == np.array(palette.colour("a"), dtype=np.uint8)).all(axis=1))[0] + area.y0
    assert rows.size and abs(rows.mean() - area.y(0.75)) <= 1.5


def test_plot_shades_novelty_and_marks_questions():
    history = history_with()
    history.add_mark(105.0, QUESTION)
    history.add_mark(106.0, YES)
    history.add_mark(107.0, NO)
    image = render_plot(history, ScenePalette(), now=120.0, novelty_threshold=0.4)
    area = plot_area(640, 360, 120.0, 30.0)
    band = np.array(NOVELTY_BAND, dtype=np.uint8)
    row = area.y0 + 3  # near the top, above every line
    assert (image[row, area.x(110.5)] == band).all()       # novelty 0.6 >= 0.4: shaded
    assert not (image[row, area.x(115.0)] == band).all()   # novelty 0.1: not shaded
    assert (image[area.y0 + 3, area.x(105.0)] != 255).any()  # the question's vertical line
    below = image[area.y1 + 2:, area.x(106.0) - 5:area.x(107.0) + 8]
    assert (below[..., 1] > below[..., 2] + 60).any() and (below[..., 2] > below[..., 1] + 60).any()  # Y green, N red


def test_history_drops_old_samples_and_restarts_when_time_goes_back():
    history = history_with(seconds=20.0)
    history.prune(130.0)
    assert history.samples[0][0] >= 100.0
    history.prune(140.0)
    assert history.samples[0][0] >= 110.0
    history.add_belief(5.0, ["a"], [0.5], 0.0)
    assert len(history.samples) == 1
    with pytest.raises(ValueError):
        history.add_belief(6.0, ["a", "b"], [0.5], 0.0)
    with pytest.raises(ValueError):
        history.add_mark(6.0, "maybe")


# ---------------------------------------------------------------- Q heat map

def test_heatmap_cells_follow_the_values():
    values = np.array([[0.0, 0.5, 1.0], [0.9, 0.1, 0.3]])
    image = render_heatmap(SCENES, ["wipe", "table"], values.ravel().tolist(), width=640, height=480)
    assert image.shape == (480, 640, 3)
    geo = heat_geometry(2, 3, 640, 480)
    for r in range(2):
        for c in range(3):
            x_a, y_a, x_b, y_b = geo.cell(r, c)
            corner = tuple(int(v) for v in image[y_a + 2, x_a + 2])
            assert corner == colour_of(values[r, c])
    assert colour_of(0.0) != colour_of(1.0)
    assert colour_of(5.0) == colour_of(1.0) and colour_of(-1.0) == colour_of(0.0)  # clipped to the scale


def test_heatmap_without_data_says_so_at_the_requested_size():
    assert render_heatmap([], [], [], width=320, height=200).shape == (200, 320, 3)
    assert render_heatmap(SCENES, [], [], width=320, height=200).shape == (200, 320, 3)
    with pytest.raises(ValueError):
        render_heatmap(SCENES, ["wipe"], [0.1, 0.2], width=320, height=200)


def test_heatmap_draws_each_rows_activation_under_its_label():
    from bala.viz.q_heatmap import ACTIVE_BAR
    image = render_heatmap(SCENES, ["wipe", "table"], [0.1] * 6, activations=[1.0, 0.0])
    geo = heat_geometry(2, 3, 640, 480)
    grey = (image[:, :geo.x0] == np.array(ACTIVE_BAR, dtype=np.uint8)).all(axis=2)
    assert grey[geo.cell(0, 0)[1]:geo.cell(0, 0)[3]].sum() > 100   # active row: a bar
    assert grey[geo.cell(1, 0)[1]:geo.cell(1, 0)[3]].sum() == 0    # inactive row: none


# ---------------------------------------------------------------- XWD (Xvfb's screen file)

def xwd_bytes(pixels, byte_order=0, version=7, bpp=32, name=b"screen\0"):
    import struct
    height, width = pixels.shape[:2]
    header_size = 100 + len(name)
    values = [header_size, version, 2, 24, width, height, 0, byte_order, 32, byte_order, 32, bpp, width * 4, 4,
              0xFF0000, 0x00FF00, 0x0000FF, 8, 256, 1, width, height, 0, 0, 0]
    words = (pixels[..., 2].astype(np.uint32) << 16) | (pixels[..., 1].astype(np.uint32) << 8) | pixels[..., 0]
    data = words.astype(">u4" if byte_order else "<u4").tobytes()
    return struct.pack(">25I", *values) + name + bytes(12) + data


@pytest.mark.parametrize("byte_order", [0, 1])
def test_xwd_screen_reads_as_bgr(byte_order):
    from bala.viz.xwd import read_xwd
    pixels = np.random.default_rng(2).integers(0, 255, (4, 5, 3), dtype=np.uint8)
    assert (read_xwd(xwd_bytes(pixels, byte_order)) == pixels).all()


def test_xwd_refuses_what_it_cannot_read():
    from bala.viz.xwd import read_xwd
    pixels = np.zeros((2, 2, 3), dtype=np.uint8)
    with pytest.raises(ValueError, match="version"):
        read_xwd(xwd_bytes(pixels, version=6))
    with pytest.raises(ValueError, match="bpp"):
        read_xwd(xwd_bytes(pixels, bpp=16))
    with pytest.raises(ValueError, match="cut short"):
        read_xwd(xwd_bytes(pixels)[:-4])
