"""Inputs that cannot be true, refused at the door of the verb path: a noun vector with NaN, inf
or a value like +-1e38 changes nothing in the LSTM's streaming state (window, running baseline,
settle restart), the next good vector gives what it would have given without it, and no verb
vector or noun vector that is not finite is ever given out."""
import numpy as np
import pytest
import torch

from bala.perception import lstm as lstm_module
from bala.perception.model_files import ModelSet
from bala.perception.runtime import set_threads
from bala.perception.streams import NounStream, VerbStream
from bala.perception.synthetic import write_untrained_model_set

set_threads(1)

INPUTS = [(False, 0), (True, 0), (False, 5), (True, 5)]  # (motion, baseline_frames)
WINDOW = 4


def bad_vectors():
    """(name, vector) of noun vectors lstm_node must refuse."""
    out = []
    for name, index, value in (("+1e38", 3, 1e38), ("-1e38", 4000, -1e38), ("NaN", 7, np.nan),
                               ("+inf", 0, np.inf), ("-inf", 9, -np.inf), ("2e4", 11, 2e4)):
        x = torch.rand(4096)
        x[index] = value
        out.append((name, x))
    out.append(("all 1e38", torch.full((4096,), 1e38)))
    return out


def make_recurrence(motion, baseline, seed=11):
    torch.manual_seed(seed)
    model = lstm_module.VerbLSTM(motion=motion, baseline_frames=baseline).eval()
    model.set_standardisation(torch.rand(4096), torch.rand(4096) + 0.5)
    return lstm_module.VerbRecurrence(model)


def state_of(window):
    """Everything a refused push must leave as it was."""
    settle = window.settle
    return (len(window), [p.clone() for p in window.projections],
            None if window.baseline is None else window.baseline.clone(),
            None if settle is None else ([r.clone() for r in settle.recent], settle.armed, settle.run, settle.restarts))


def assert_same_state(a, b):
    assert a[0] == b[0]
    assert all(torch.equal(x, y) for x, y in zip(a[1], b[1]))
    assert (a[2] is None) == (b[2] is None) and (a[2] is None or torch.equal(a[2], b[2]))
    if a[3] is not None:
        assert len(a[3][0]) == len(b[3][0]) and all(torch.equal(x, y) for x, y in zip(a[3][0], b[3][0]))
        assert a[3][1:] == b[3][1:]


@pytest.mark.parametrize("motion,baseline", INPUTS)
def test_window_refuses_impossible_noun_vectors_and_changes_nothing(motion, baseline):
    recurrence = make_recurrence(motion, baseline)
    torch.manual_seed(12)
    good = torch.rand(12, 4096)
    reference_window = lstm_module.VerbWindow(recurrence, WINDOW, lstm_module.SettleRestart(lag=2, frames=2))
    reference = [reference_window.push(v) for v in good]
    window = lstm_module.VerbWindow(recurrence, WINDOW, lstm_module.SettleRestart(lag=2, frames=2))
    outputs = []
    for t, v in enumerate(good):
        outputs.append(window.push(v))
        assert window.refused is None
        if t in (1, 6):  # before the window is full, and once it is
            for name, bad in bad_vectors():
                before = state_of(window)
                assert window.push(bad) is None, name
                assert window.refused and window.cleared is None, name
                assert_same_state(before, state_of(window))
    assert window.refusals == 2 * len(bad_vectors())
    assert outputs[:WINDOW - 1] == [None] * (WINDOW - 1)
    for got, want in zip(outputs[WINDOW - 1:], reference[WINDOW - 1:]):
        assert bool(torch.isfinite(got).all())
        assert torch.equal(got, want), "a refused vector changed a later verb vector"


def test_refusal_reasons_name_the_value():
    assert lstm_module.noun_vector_problem(np.zeros(4096, np.float32)) is None
    assert lstm_module.noun_vector_problem(np.full(4096, 1e4, np.float32)) is None  # the bound itself
    x = np.zeros(4096, np.float32)
    x[5] = -1e38
    assert "-1e+38 at index 5" in lstm_module.noun_vector_problem(x)
    assert "max_noun_value 10000" in lstm_module.noun_vector_problem(x)
    x[5] = 20.0
    assert lstm_module.noun_vector_problem(x, max_value=10.0).startswith("holds 20 at index 5")
    x[6] = np.nan
    assert "NaN or infinite values (1 of them" in lstm_module.noun_vector_problem(x)
    assert "length 100" in lstm_module.noun_vector_problem(np.zeros(100, np.float32))


def test_max_noun_value_is_bounded():
    recurrence = make_recurrence(False, 0)
    assert lstm_module.VerbWindow(recurrence, WINDOW).max_value == lstm_module.MAX_NOUN_VALUE == 1e4
    assert lstm_module.VerbWindow(recurrence, WINDOW, max_value=lstm_module.MAX_NOUN_VALUE_LIMIT).max_value == 1e6
    for bad in (0.0, -1.0, 1.0000001e6, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="max_noun_value"):
            lstm_module.VerbWindow(recurrence, WINDOW, max_value=bad)


def test_the_bound_is_far_above_the_cnns_outputs():
    """The shipped CNN's largest value over its corpora is 13.4 (lstm.py); an untrained CNN on
    extreme frames stays far below the bound too (ReLU + max pool: never negative)."""
    from bala.perception.cnn import NounCNN, NounEncoder
    torch.manual_seed(0)
    encoder = NounEncoder(NounCNN("bala").eval(), backend="plain")
    frames = np.stack([np.zeros((227, 227, 3), np.uint8), np.full((227, 227, 3), 255, np.uint8),
                       np.random.default_rng(0).integers(0, 256, (227, 227, 3), dtype=np.uint8)])
    vectors = encoder.encode(frames)
    assert float(vectors.min()) >= 0.0
    assert float(vectors.max()) * 100 < lstm_module.MAX_NOUN_VALUE
    assert all(lstm_module.noun_vector_problem(v) is None for v in vectors)


@pytest.mark.parametrize("motion,baseline", INPUTS)
def test_a_non_finite_recurrence_clears_the_state_and_gives_no_verb_vector(motion, baseline):
    """A model whose input projection overflows on a value inside the bound (two input weights
    of 1e35): that frame gives no verb vector, the state is cleared, and good frames give verb
    vectors again once the window refills, as from a fresh start."""
    recurrence = make_recurrence(motion, baseline)
    recurrence.w_proj[:, :2] = 1e35  # 1e35 * (x0 + x1) overflows only for x of thousands
    torch.manual_seed(13)
    good = torch.rand(14, 4096)
    spike = good[5].clone()
    spike[0], spike[1] = 5000.0, -5000.0  # inside max_noun_value: +inf + -inf = NaN in the projection
    window = lstm_module.VerbWindow(recurrence, WINDOW)
    outputs = [window.push(v) for v in good[:5]]
    assert outputs[-1] is not None
    assert window.push(spike) is None
    assert window.cleared == "non_finite" and window.non_finite_resets == 1 and window.refused is None
    assert len(window) == 0 and window.baseline is None
    after = [window.push(v) for v in good[6:]]
    assert window.cleared is None
    fresh = lstm_module.VerbWindow(recurrence, WINDOW)
    expected = [fresh.push(v) for v in good[6:]]
    assert after[:WINDOW - 1] == [None] * (WINDOW - 1)
    for got, want in zip(after[WINDOW - 1:], expected[WINDOW - 1:]):
        assert bool(torch.isfinite(got).all()) and torch.equal(got, want)


@pytest.fixture(scope="module")
def models(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("models"))
    write_untrained_model_set(folder, seed=2, window=3)
    return ModelSet(folder)


def test_verb_stream_refuses_before_anything_changes(models):
    stream = VerbStream(models)
    cnn = models.id("cnn")
    vectors = np.random.default_rng(3).random((6, 4096)).astype(np.float32)
    for name, bad in bad_vectors():
        assert stream.vector_problem(bad.numpy(), cnn), name
    plain = VerbStream(models)
    expected = [plain.push(10.0 + 0.1 * i, v) for i, v in enumerate(vectors)]
    got = []
    for i, v in enumerate(vectors):
        got.append(stream.push(10.0 + 0.1 * i, v))
        huge = np.full(4096, 1e38, np.float32)
        length, last = len(stream.window), stream.last_stamp
        assert stream.push(50.0, huge) is None  # would be a gap if it counted
        assert (len(stream.window), stream.last_stamp, stream.reset) == (length, last, None)
    for a, b in zip(got, expected):
        assert (a is None) == (b is None)
        if a is not None:
            assert np.all(np.isfinite(a[0])) and np.array_equal(a[0], b[0])
    assert stream.resets == {"backwards": 0, "gap": 0, "non_finite": 0}
    with pytest.raises(ValueError, match="max_noun_value"):
        VerbStream(models, max_noun_value=0.0)


def test_verb_stream_reports_a_non_finite_reset(models):
    stream = VerbStream(models)
    stream.recurrence.w_proj[:, :2] = 1e35
    vectors = np.random.default_rng(4).random((5, 4096)).astype(np.float32)
    results = [stream.push(1.0 + 0.1 * i, vectors[i]) for i in range(3)]  # window 3: full at the third
    assert results[:2] == [None, None] and np.all(np.isfinite(results[2][0]))
    spike = vectors[3].copy()
    spike[0], spike[1] = 5000.0, -5000.0
    assert stream.push(1.3, spike) is None
    assert stream.reset == "non_finite" and stream.resets["non_finite"] == 1 and len(stream.window) == 0


def test_noun_stream_names_a_non_finite_cnn_output(models):
    stream = NounStream(models)
    assert stream.vector_problem(torch.rand(4096)) is None
    bad = torch.rand(4096)
    bad[[3, 9]] = float("nan")
    assert stream.vector_problem(bad) == "the CNN gave 2 NaN or infinite values of 4096"
    bad[[3, 9]] = float("inf")
    assert "2 NaN or infinite" in stream.vector_problem(bad)
