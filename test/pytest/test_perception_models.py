"""CNN and LSTM: shapes, dtypes, the paper's layout, backends, BN folding, the window policy."""
import numpy as np
import pytest
import torch

from bala.perception import cnn as cnn_module
from bala.perception import lstm as lstm_module
from bala.perception.runtime import select_device, set_threads

set_threads(2)


def frames(n, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (n, 227, 227, 3), dtype=np.uint8)


def test_paper_layout():
    cnn = cnn_module.NounCNN("bala")
    convs = [m for m in cnn.features if isinstance(m, torch.nn.Conv2d)]
    assert [(c.out_channels, c.kernel_size, c.stride) for c in convs] == [
        (128, (11, 11), (4, 4)), (256, (5, 5), (1, 1)), (256, (3, 3), (1, 1)), (256, (3, 3), (1, 1)),
        (256, (3, 3), (1, 1))]
    pools = [m for m in list(cnn.features) + [cnn.reduce] if isinstance(m, torch.nn.MaxPool2d)]
    assert all(p.kernel_size == 3 for p in pools) and len(pools) == 4
    assert not any(isinstance(m, torch.nn.Linear) for m in cnn.modules())  # no FC layer at inference
    weights = 11 * 11 * 3 * 128 + 5 * 5 * 128 * 256 + 3 * (3 * 3 * 256 * 256)
    assert sum(p.numel() for p in cnn.parameters()) == weights + 128 + 4 * 256  # ~2.6M: 10.5 MB in float32
    x = torch.zeros(1, 3, 227, 227)
    assert tuple(cnn.features(x).shape) == (1, 256, 6, 6)
    assert tuple(cnn.reduce(cnn.features(x)).shape) == (1, 256, 4, 4)


@pytest.mark.parametrize("variant", ["bala", "alexnet"])
def test_noun_vector_shape_dtype(variant):
    encoder = cnn_module.NounEncoder(cnn_module.NounCNN(variant).eval())
    vectors = encoder.encode(frames(2))
    assert vectors.shape == (2, 4096) and vectors.dtype == torch.float32
    assert torch.isfinite(vectors).all() and (vectors >= 0).all()  # ReLU then max pooling


def test_normalisation_is_documented_imagenet_convention():
    x = cnn_module.normalise(np.full((1, 2, 2, 3), 255, np.uint8))
    expected = [(1.0 - m) / s for m, s in zip(cnn_module.MEAN, cnn_module.STD)]
    assert x.shape == (1, 3, 2, 2)
    assert torch.allclose(x[0, :, 0, 0], torch.tensor(expected))
    rgb = np.zeros((1, 1, 1, 3), np.uint8)
    rgb[..., 0] = 255  # red goes to channel 0
    assert cnn_module.normalise(rgb)[0, 0, 0, 0] > cnn_module.normalise(rgb)[0, 1, 0, 0]


def test_colour_jitter():
    """Strength 0 is the identity; a hue turn keeps grey grey and the brightness (Y) of any colour;
    a dropped colour makes R = G = B; the matrices come from the generator alone."""
    frames = np.random.default_rng(0).integers(0, 256, (3, 5, 5, 3), dtype=np.uint8)
    identity = cnn_module.colour_jitter_matrices(np.random.default_rng(1), 3, 0.0)
    assert np.allclose(identity, np.eye(3), atol=1e-6)
    assert torch.allclose(cnn_module.normalise_jittered(frames, identity), cnn_module.normalise(frames), atol=1e-5)
    m = cnn_module.colour_jitter_matrices(np.random.default_rng(2), 64, 1.0)
    assert m.shape == (64, 3, 3) and m.dtype == np.float32
    assert np.array_equal(m, cnn_module.colour_jitter_matrices(np.random.default_rng(2), 64, 1.0))
    assert not np.allclose(m, m[:1])  # per-image transforms
    grey = m @ np.ones(3)
    assert np.allclose(grey, grey[:, :1], atol=1e-5)  # grey stays grey (only its brightness scales)
    luma = np.array([0.299, 0.587, 0.114])
    brightness = grey[:, 0]
    colour = np.array([0.8, 0.2, 0.1])
    assert np.allclose((m @ colour) @ luma, brightness * (colour @ luma), atol=1e-5)
    dropped = [i for i in range(64) if np.linalg.matrix_rank(m[i], tol=1e-4) == 1]
    assert dropped and all(np.allclose(m[i] @ colour, (m[i] @ colour)[0], atol=1e-5) for i in dropped)
    x = cnn_module.normalise_jittered(np.full((1, 2, 2, 3), 255, np.uint8), np.eye(3, dtype=np.float32)[None] * 2)
    assert torch.allclose(x, cnn_module.normalise(np.full((1, 2, 2, 3), 255, np.uint8)))  # clipped to white


def test_backends_agree():
    torch.manual_seed(0)
    cnn = cnn_module.NounCNN().eval()
    batch = frames(2, seed=1)
    reference = cnn_module.NounEncoder(cnn, backend="plain").encode(batch)
    for backend in ("mkldnn", "channels_last"):
        other = cnn_module.NounEncoder(cnn, backend=backend).encode(batch)
        assert torch.allclose(reference, other, rtol=1e-3, atol=1e-4 * reference.abs().max().item()), backend


@pytest.mark.parametrize("variant", ["bala", "alexnet"])
def test_encoder_equals_the_documented_network(variant):
    """The encoder (normalisation folded into conv1 for the paper layout) computes
    cnn(normalise(frames)) exactly as documented."""
    torch.manual_seed(4)
    cnn = cnn_module.NounCNN(variant).eval()
    batch = frames(2, seed=5)
    with torch.no_grad():
        expected = cnn(cnn_module.normalise(batch).contiguous())
    encoder = cnn_module.NounEncoder(cnn, backend="plain")
    assert encoder.folded == (variant == "bala")
    got = encoder.encode(batch)
    assert torch.allclose(expected, got, rtol=1e-3, atol=1e-4 * expected.abs().max().item())


def test_fold_batch_norm_is_exact():
    torch.manual_seed(1)
    trainer = cnn_module.NounCNNTrainer(classes=5)
    with torch.no_grad():  # non-trivial BN statistics
        for module in trainer.modules():
            if isinstance(module, torch.nn.BatchNorm2d):
                module.running_mean.uniform_(-0.2, 0.2)
                module.running_var.uniform_(0.5, 2.0)
                module.weight.uniform_(0.5, 1.5)
                module.bias.uniform_(-0.1, 0.1)
    trainer.eval()
    x = cnn_module.normalise(frames(2, seed=2)).contiguous()
    folded = cnn_module.fold_batch_norm(trainer)
    with torch.no_grad():
        expected, got = trainer.embed(x), folded(x)
    assert torch.allclose(expected, got, rtol=1e-4, atol=1e-4 * expected.abs().max().item())


def test_conv_flops():
    # conv1 55x55x128x(11*11*3) + conv2 27x27x256x(5*5*128) + 3 x 13x13x256x(3*3*256), 2 FLOPs per MAC
    assert cnn_module.conv_flops("bala") == 2 * (55 * 55 * 128 * 363 + 27 * 27 * 256 * 3200 + 3 * 13 * 13 * 256 * 2304)


def test_determinism_under_a_seed():
    torch.manual_seed(5)
    a = cnn_module.NounCNNTrainer(3).state_dict()
    torch.manual_seed(5)
    b = cnn_module.NounCNNTrainer(3).state_dict()
    assert all(torch.equal(a[k], b[k]) for k in a)
    encoder = cnn_module.NounEncoder(cnn_module.fold_batch_norm(cnn_module.NounCNNTrainer(3).eval()))
    batch = frames(1, seed=3)
    assert torch.equal(encoder.encode(batch), encoder.encode(batch))


INPUTS = [(False, 0), (True, 0), (False, 5), (True, 5)]  # (motion, baseline_frames)


@pytest.mark.parametrize("motion,baseline", INPUTS)
def test_lstm_shapes_and_recurrence_equals_lstm(motion, baseline):
    torch.manual_seed(2)
    model = lstm_module.VerbLSTM(motion=motion, baseline_frames=baseline).eval()
    model.set_standardisation(torch.rand(4096), torch.rand(4096) + 0.5)
    x = torch.rand(3, 7, 4096)
    with torch.no_grad():
        hidden = model(x)
        verbs = model.verb_vectors(x)
    assert hidden.shape == (3, 7, 80) and verbs.shape == (3, 80) and verbs.dtype == torch.float32
    recurrence = lstm_module.VerbRecurrence(model)
    fast = recurrence.recur(torch.stack([recurrence.baselined(recurrence.project(s)) for s in x]))
    assert torch.allclose(fast, verbs, atol=1e-5)


@pytest.mark.parametrize("motion,baseline", INPUTS)
def test_window_streaming_equals_batch_windows(motion, baseline):
    """The node's streaming windows equal the offline windows of the same sequence, and the
    training path on windows cut from the sequence prepared once (a running baseline runs from
    the sequence's first frame, not each window's)."""
    torch.manual_seed(3)
    model = lstm_module.VerbLSTM(motion=motion, baseline_frames=baseline).eval()
    model.set_standardisation(torch.rand(4096), torch.rand(4096) + 0.5)
    recurrence = lstm_module.VerbRecurrence(model)
    sequence = torch.rand(9, 4096)
    window = lstm_module.VerbWindow(recurrence, 4)
    streamed = [window.push(v) for v in sequence]
    assert all(s is None for s in streamed[:3])  # nothing until the window is full
    batch = recurrence.windows(sequence, 4)
    assert batch.shape == (6, 80)
    for i, s in enumerate(streamed[3:]):
        with torch.no_grad():
            direct = model.verb_vectors(model.standardise(sequence)[i:i + 4][None], standardised=True)[0]
        assert torch.allclose(s, batch[i], atol=1e-5) and torch.allclose(s, direct, atol=1e-5)
    window.reset()
    assert len(window) == 0 and window.push(sequence[0]) is None
    again = [window.push(v) for v in sequence[1:]]  # after a reset the baseline starts afresh
    assert torch.allclose(again[-1], batch[-1], atol=1e-5)


def test_run_in_frames_feed_the_baseline_only():
    """windows(x, W, run_in=r): the windows of x alone, with a baseline that ran over r first,
    as in a stream where x follows r; equal to the windows of [r, x] that end inside x."""
    torch.manual_seed(4)
    model = lstm_module.VerbLSTM(baseline_frames=6).eval()
    recurrence = lstm_module.VerbRecurrence(model)
    before, sequence = torch.rand(5, 4096), torch.rand(8, 4096)
    joined = recurrence.windows(torch.cat([before, sequence]), 4)
    assert torch.allclose(recurrence.windows(sequence, 4, run_in=before), joined[5:], atol=1e-5)
    assert not torch.allclose(recurrence.windows(sequence, 4), joined[5:], atol=1e-3)
    plain = lstm_module.VerbRecurrence(lstm_module.VerbLSTM().eval())  # no baseline: run-in ignored
    assert torch.equal(plain.windows(sequence, 4, run_in=before), plain.windows(sequence, 4))


def test_settle_restart_fires_once_when_the_view_settles_after_motion():
    """SettleRestart: no restart on a view that was always still, one when a change of at least
    `motion` over `lag` frames is followed by `frames` frames changing less than `still`, and not
    again until the next motion; still 0 never restarts; bad settings are refused."""
    torch.manual_seed(5)
    here, there = torch.rand(4096) + 1.0, torch.rand(4096) + 1.0
    walk = [here + (there - here) * (i / 10.0) for i in range(11)]  # the person moves over 1 s
    settle = lstm_module.SettleRestart(still=0.03, frames=10, motion=0.10, lag=5)
    assert not any(settle.update(here) for _ in range(30)), "never moved: nothing to restart"
    fired = [settle.update(v) for v in walk] + [settle.update(there) for _ in range(30)]
    assert sum(fired) == 1 and settle.restarts == 1
    # the change falls below `still` within `lag` frames of the walk's end, then 10 still frames
    assert len(walk) + 10 - 1 <= fired.index(True) <= len(walk) + 5 + 10 - 1
    assert not any(settle.update(there) for _ in range(30)), "once per motion"
    never = lstm_module.SettleRestart(still=0.0)
    assert not any(never.update(v) for v in walk + [there] * 30)
    with pytest.raises(ValueError):
        lstm_module.SettleRestart(still=0.2, motion=0.1)
    with pytest.raises(ValueError):
        lstm_module.SettleRestart(frames=0)


def test_settle_restart_starts_the_windows_baseline_again():
    """A VerbWindow with a settle restart: up to the restart it equals one without; from the
    restart frame on, its baseline is that of a stream that started at that frame."""
    torch.manual_seed(6)
    model = lstm_module.VerbLSTM(baseline_frames=6).eval()
    model.set_standardisation(torch.rand(4096), torch.rand(4096) + 0.5)
    recurrence = lstm_module.VerbRecurrence(model)
    here, there = torch.rand(4096) + 1.0, torch.rand(4096) + 1.0
    sequence = [here] * 8 + [here + (there - here) * (i / 10.0) for i in range(11)] + [there] * 20
    sequence = [v + 0.001 * torch.rand(4096) for v in sequence]
    plain = lstm_module.VerbWindow(recurrence, 4)
    settled = lstm_module.VerbWindow(recurrence, 4, lstm_module.SettleRestart(still=0.03, frames=5, lag=5))
    restart = None
    for t, v in enumerate(sequence):
        a, b = plain.push(v), settled.push(v)
        if restart is None and settled.settle.restarts:
            restart = t
        if restart is None and a is not None:
            assert torch.allclose(a, b, atol=1e-6)
    assert restart is not None
    fresh = recurrence.windows(torch.stack(sequence[restart:]), 4)  # a stream from the restart frame
    assert torch.allclose(b, fresh[-1], atol=1e-5)
    assert not torch.allclose(a, b, atol=1e-3), "without the restart the lagging baseline shows"


def test_running_baseline():
    """b_0 = x_0, b_t = (1 - 1/tau) b_{t-1} + x_t / tau; a still view gives zero input; tau = 1
    keeps nothing; 0 means no baseline."""
    x = torch.rand(2, 6, 3)
    b = lstm_module.running_baseline(x, 4)
    assert torch.allclose(b[:, 0], x[:, 0])
    for t in range(1, 6):
        assert torch.allclose(b[:, t], 0.75 * b[:, t - 1] + 0.25 * x[:, t], atol=1e-6)
    still = torch.rand(1, 1, 3).expand(1, 5, 3)
    assert torch.allclose(lstm_module.subtract_running_baseline(still, 10), torch.zeros(1, 5, 3), atol=1e-6)
    assert torch.allclose(lstm_module.subtract_running_baseline(x, 1), torch.zeros_like(x), atol=1e-6)
    assert lstm_module.subtract_running_baseline(x, 0) is x
    with pytest.raises(ValueError, match="whole number of frames"):
        lstm_module.VerbLSTM(baseline_frames=2.5)
    with pytest.raises(ValueError, match="whole number of frames"):
        lstm_module.VerbLSTM(baseline_frames=-1)


def test_device_selection():
    assert select_device("cpu").type == "cpu"
    assert select_device("auto").type == ("cuda" if torch.cuda.is_available() else "cpu")
    if not torch.cuda.is_available():
        with pytest.raises(RuntimeError, match="CUDA is not available"):
            select_device("cuda")
    with pytest.raises(ValueError):
        set_threads(0)


@pytest.mark.parametrize("motion,baseline", INPUTS)
def test_training_path_equals_nn_lstm(motion, baseline):
    torch.manual_seed(6)
    model = lstm_module.VerbLSTM(input_dropout=0.3, motion=motion, baseline_frames=baseline)
    model.set_standardisation(torch.rand(4096), torch.rand(4096) + 0.5)
    x = torch.rand(2, 5, 4096)
    model.eval()  # no dropout: the written-out recurrence equals torch's LSTM
    with torch.no_grad():
        assert torch.allclose(model.verb_vectors(x), model(x)[:, -1], atol=1e-5)
    model.train()  # dropout: one mask per sample, the same for every frame of the window
    torch.manual_seed(0)
    dropped = model._standardised(torch.ones(3, 4, 4096))
    assert torch.equal(dropped[:, 0] == 0, dropped[:, 3] == 0)
    assert 0.2 < (dropped == 0).float().mean() < 0.4


def test_motion_input_sees_the_change_between_frames():
    """A motion LSTM tells a sequence from its time reversal even where every frame's appearance
    weight is zero: only the frame-to-frame change reaches it."""
    torch.manual_seed(7)
    model = lstm_module.VerbLSTM(motion=True).eval()
    assert model.input_dim == 4096 and model.lstm.input_size == 8192
    with torch.no_grad():
        model.lstm.weight_ih_l0[:, :4096] = 0
    rising = torch.linspace(0, 1, 6)[:, None] * torch.rand(1, 4096)
    with torch.no_grad():
        forward, backward = model.verb_vectors(torch.stack([rising, rising.flip(0)]))
        constant = model.verb_vectors(rising[:1].expand(6, -1)[None])[0]
        still = model.verb_vectors(torch.zeros(1, 6, 4096))[0]
    assert not torch.allclose(forward, backward, atol=1e-3)
    assert torch.allclose(constant, still, atol=1e-6)  # no change, no input
