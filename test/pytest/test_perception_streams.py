"""The nodes' per-message logic: frame validation, noun candidates, the verb window policy."""
import numpy as np
import pytest

from bala.perception.model_files import ModelSet
from bala.perception.streams import NounStream, VerbStream, frame_problem
from bala.perception.synthetic import write_untrained_model_set


@pytest.fixture(scope="module")
def models(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("models"))
    write_untrained_model_set(folder, seed=2, window=3)
    return ModelSet(folder)


def test_frame_problems():
    good = 227 * 3
    assert frame_problem(227, 227, "rgb8", good, good * 227) is None
    assert "encoding 'bgr8'" in frame_problem(227, 227, "bgr8", good, good * 227)
    assert "size 640x400" in frame_problem(640, 400, "rgb8", 640 * 3, 640 * 3 * 400)
    assert "step 700" in frame_problem(227, 227, "rgb8", 700, 700 * 227)
    assert "data length 10" in frame_problem(227, 227, "rgb8", good, 10)


def test_noun_stream(models):
    stream = NounStream(models, top_k=2)
    rgb = np.random.default_rng(0).integers(0, 256, (227, 227, 3), dtype=np.uint8)
    vector, ids, words, confidences = stream.process(rgb)
    assert vector.shape == (4096,) and vector.dtype == np.float32
    assert len(ids) == 2 and all(models.nouns.words[i] == w for i, w in zip(ids, words))
    assert all(0 <= c <= 1 for c in confidences) and confidences[0] >= confidences[1]


def test_verb_window_fills_then_publishes_every_frame(models):
    stream = VerbStream(models, top_k=3)
    vectors = np.random.default_rng(1).random((6, 4096)).astype(np.float32)
    results = [stream.push(0.1 * i, v) for i, v in enumerate(vectors)]
    assert results[:2] == [None, None]
    for result in results[2:]:
        verb, ids, words, confidences = result
        assert verb.shape == (80,) and verb.dtype == np.float32 and len(ids) == 3


def test_verb_window_resets(models):
    stream = VerbStream(models, max_gap=1.0)
    vector = np.ones(4096, np.float32)
    for i in range(3):
        stream.push(10.0 + 0.1 * i, vector)
    assert len(stream.window) == 3
    assert stream.push(10.2, vector) is None and stream.reset is None  # a repeated stamp is ignored
    assert len(stream.window) == 3
    assert stream.push(5.0, vector) is None and stream.reset == "backwards"  # a looped bag
    assert len(stream.window) == 1
    stream.push(5.1, vector)
    assert stream.push(7.0, vector) is None and stream.reset == "gap"  # lost frames
    assert stream.resets == {"backwards": 1, "gap": 1, "non_finite": 0}


def test_bad_noun_vectors(models):
    stream = VerbStream(models)
    good_model = models.id("cnn")
    assert stream.vector_problem(np.zeros(4096, np.float32), good_model) is None
    assert "length 100" in stream.vector_problem(np.zeros(100, np.float32), good_model)
    bad = np.zeros(4096, np.float32)
    bad[7] = np.nan
    assert "NaN" in stream.vector_problem(bad, good_model)
    assert "trained on CNN" in stream.vector_problem(np.zeros(4096, np.float32), "other/cnn@0123456789ab")
    bad[7] = 1e38  # finite, but no CNN gives it
    assert "max_noun_value" in stream.vector_problem(bad, good_model)
