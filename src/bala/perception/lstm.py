"""The LSTM of the paper's hippocampus pathway: noun vectors over time -> 80-d "verb vector".

VerbLSTM: per-dimension standardisation of the 4096-d noun vector (mean and scale fitted on the
pretraining features, stored with the weights), then one LSTM layer of 80 units (torch's nn.LSTM,
gate order i, f, g, o). The verb vector is the LSTM's hidden state after the last frame.

Motion input (motion=True, `scripts/pretrain --lstm-motion`; off in the shipped set): each step's
input is the frame's standardised noun vector x_t together with its change since the previous
frame, [x_t, x_t - x_{t-1}] (zero change at a window's first frame), so the layer's input weight
is [4H, 2 x 4096]; the node still feeds one 4096-d noun vector per frame. The two-stream idea
(appearance + temporal difference) at the level of the CNN's output. A linear probe of window
means gains from the late-minus-early difference, but the LSTM does not: it already sees every
frame of the window, and the doubled input weight overfits the training clips faster
(doc/experiments.md, "Perception and pretraining").

Running baseline (baseline_frames=tau > 0, `scripts/pretrain --lstm-baseline-frames`): the LSTM
sees each noun vector minus a running mean of the stream's noun vectors,
    d_t = x_t - b_t,   b_0 = x_0,   b_t = (1 - 1/tau) b_{t-1} + x_t / tau,
i.e. what changed in view against what has stayed there over the last ~tau frames. Why: most of
a noun vector is the room (furniture, light, camera pose), which differs from clip to clip
around the same scenes, while the person's action is the part that changes; with the room in
the input the LSTM learns the training rooms (its input fits its own clips almost perfectly
and new rooms poorly), and without the room it generalises to new ones (held-out verb top-1
per window rises markedly; doc/experiments.md, "Perception and pretraining"). The shipped set
uses tau = 30 frames and is trained on stream starts too (bala.perception.pretrain). The
baseline runs over the whole stream (a clip from its first frame offline, or after run_in frames
of what came before; the live stream since the last reset), not per window.
It costs no extra large product: the projection is linear, so W d_t = W x_t - (running mean of
W x)_t, kept in the 4H-wide projection space.

Temporal policy (the node's and the offline tools'): a sliding window of the last W frames
(W is trained with the model, `window` in lstm.pt; the paper's scene is ~100 frames at 10 Hz).
Each new frame, the LSTM runs from a zero state over the W newest frames. This is what the LSTM
was trained on (windows cut from clips), so its input statistics never drift, and a scene change
is fully forgotten after W frames, with no reset signal needed (the learner sees only frames).
It stays cheap: each frame's input projection (4096 -> 4x80, the only large product) is computed
once when the frame arrives and kept; a new window costs only the 80-unit recurrence over W
cached projections (VerbWindow). The window is cleared when stamps go backwards or jump by more
than a gap (see bala.perception.streams, max_gap).

Inputs that cannot be true (noun_vector_problem): a noun vector of the wrong length, with NaN or
infinite values, or with a value beyond MAX_NOUN_VALUE in magnitude is refused by VerbWindow
before it touches any state (the window, the running baseline, the settle restart), so the next
good vector gives the verb vector it would have given had the bad one never come. Why a bound on
finite values: the CNN's noun vectors come after a ReLU and a max pool, so they are >= 0, and on
the shipped CNN their largest element over the 724 pretraining and held-out clips is 13.4 (norm
50 to 116; black, white and noise frames: at most 11.3); 1e4 is ~750 times that. A value like
1e38 overflows the float32 input projection (a 4096-term sum) to inf, whose NaN then sits in the
window for W frames and in the running baseline until it restarts. If a verb vector, a cached
projection or the baseline is ever non-finite all the same, VerbWindow clears its state and gives
no verb vector for that frame (`cleared`), so no non-finite verb vector leaves it.
"""
import collections

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

INPUT_DIM = 4096
HIDDEN = 80

# The largest magnitude of a noun vector's value that VerbWindow accepts (lstm_node's
# max_noun_value); see the module docstring for the shipped CNN's real range (at most 13.4).
MAX_NOUN_VALUE = 1e4
# The highest bound that may be set: no 8-bit frame can give a value above 2.7e5 through the
# shipped CNN (interval arithmetic over inputs 0..255), and at 1e6 the shipped input projection
# (row sums of |W| up to 3.2e3) stays below 1e10, far inside float32.
MAX_NOUN_VALUE_LIMIT = 1e6


def check_max_noun_value(max_value):
    """max_value as a float, or ValueError unless 0 < max_value <= MAX_NOUN_VALUE_LIMIT."""
    value = float(max_value)
    if not 0.0 < value <= MAX_NOUN_VALUE_LIMIT:  # NaN fails too
        raise ValueError("max_noun_value must be > 0 and <= %g (the largest noun-vector value accepted), got %r"
                         % (MAX_NOUN_VALUE_LIMIT, max_value))
    return value


def noun_vector_problem(noun_vector, max_value=MAX_NOUN_VALUE, dim=INPUT_DIM):
    """Why a noun vector (numpy array or CPU tensor, 1-d or [1, D]) cannot be one, or None: the
    wrong length, NaN or infinite values, or a value beyond +-max_value."""
    x = np.asarray(noun_vector, np.float32).reshape(-1)
    if x.shape[0] != dim:
        return "length %d, expected %d" % (x.shape[0], dim)
    finite = np.isfinite(x)
    if not finite.all():
        bad = np.flatnonzero(~finite)
        return "holds NaN or infinite values (%d of them, the first %r at index %d)" % (len(bad), float(x[bad[0]]),
                                                                                       bad[0])
    peak = int(np.argmax(np.abs(x)))
    if abs(float(x[peak])) > max_value:
        return ("holds %.3g at index %d, beyond the largest magnitude a noun vector can have (max_noun_value %g)"
                % (float(x[peak]), peak, max_value))
    return None


def all_finite(tensor):
    return tensor is None or bool(torch.isfinite(tensor).all())


def advance_baseline(baseline, x, frames):
    """One step of the running mean, in place: b <- (1 - 1/frames) b + x / frames."""
    rate = 1.0 / float(frames)
    return baseline.mul_(1.0 - rate).add_(x, alpha=rate)


def running_baseline(x, frames, run_in=None):
    """[..., T, D] -> the running mean b_t of the docstring over T (b_0 = x_0), float32.
    run_in [..., R, D]: frames before x that feed the baseline first (b_0 then starts at their first)."""
    if run_in is not None and run_in.shape[-2]:
        return running_baseline(torch.cat([run_in.float(), x.float()], -2), frames)[..., run_in.shape[-2]:, :]
    x = x.float()
    out = torch.empty_like(x)
    baseline = x[..., 0, :].clone()
    for t in range(x.shape[-2]):
        out[..., t, :] = advance_baseline(baseline, x[..., t, :], frames)
    return out


def subtract_running_baseline(x, frames, run_in=None):
    """[..., T, D] -> x_t - b_t (unchanged when frames is 0: no baseline); run_in as in running_baseline."""
    if not frames:
        return x
    return x.float() - running_baseline(x, frames, run_in)


def frame_changes(x):
    """[B, T, ...] -> the change since the previous step, x_t - x_{t-1}, zero at t = 0.

    Linear, so it commutes with the input weight: W (x_t - x_{t-1}) = frame_changes(W x)_t."""
    return torch.cat([torch.zeros_like(x[:, :1]), x[:, 1:] - x[:, :-1]], 1)


class VerbLSTM(nn.Module):
    def __init__(self, input_dim=INPUT_DIM, hidden=HIDDEN, input_dropout=0.0, motion=False, baseline_frames=0):
        super().__init__()
        if int(baseline_frames) != baseline_frames or baseline_frames < 0:
            raise ValueError("baseline_frames must be a whole number of frames >= 0 (0: no running baseline), "
                             "got %r" % (baseline_frames,))
        self.baseline_frames = int(baseline_frames)
        self.register_buffer("input_mean", torch.zeros(input_dim))
        self.register_buffer("input_scale", torch.ones(input_dim))
        self.input_dropout = float(input_dropout)
        self.motion = bool(motion)
        self.lstm = nn.LSTM(input_dim * (2 if self.motion else 1), hidden, batch_first=True)

    @property
    def hidden(self):
        return self.lstm.hidden_size

    @property
    def input_dim(self):
        """Per-frame input size (a noun vector), whether or not the motion input doubles the layer's."""
        return self.input_mean.shape[0]

    def _with_motion(self, x):
        """[B, T, D] -> [B, T, 2D] = [x_t, x_t - x_{t-1}] with zero change at t = 0 (motion models only)."""
        if not self.motion:
            return x
        return torch.cat([x, frame_changes(x)], 2)

    def standardise(self, x):
        """Noun vectors [..., T, 4096] of one sequence each -> the LSTM's input (before dropout):
        minus the running baseline (when the model has one), then scale()d."""
        return self.scale(subtract_running_baseline(x, self.baseline_frames))

    def scale(self, x):
        """The per-dimension standardisation alone (of vectors whose baseline is subtracted already)."""
        return (x - self.input_mean) * self.input_scale

    def _standardised(self, x, already=False):
        if not already:
            x = self.standardise(x)
        if self.training and self.input_dropout > 0:
            # The same noun-vector dimensions dropped over the whole window (one mask per sample):
            # a strong regulariser for 4096 inputs, and 40x fewer random draws than per frame.
            keep = 1.0 - self.input_dropout
            x = x * (torch.bernoulli(torch.full((x.shape[0], 1, x.shape[2]), keep, device=x.device)) / keep)
        return x

    def forward(self, x):
        """x: [B, T, 4096] noun vectors -> [B, T, 80] hidden states (the last one is the verb vector).
        A running baseline starts at each sequence's first frame."""
        return self.lstm(self._with_motion(self._standardised(x)))[0]

    def verb_vectors(self, x, standardised=False):
        """x: [B, T, 4096] -> [B, 80], the hidden state after the last frame; equal to forward(x)[:, -1].
        standardised: x went through standardise() already (pretraining does it once per clip, so that
        a window's running baseline starts at its clip's first frame, as at run time).

        Written out for training speed: the input projection of all frames is one matrix product
        (nn.LSTM on the CPU does one per time step), then only the small recurrence loops."""
        x = self._standardised(x, standardised)
        lstm = self.lstm
        bias = lstm.bias_ih_l0 + lstm.bias_hh_l0
        if self.motion:  # W [x, dx] = W_a x + W_m dx, without building the [B, T, 2D] input
            dim = self.input_dim
            projections = (F.linear(x, lstm.weight_ih_l0[:, :dim], bias)
                           + frame_changes(F.linear(x, lstm.weight_ih_l0[:, dim:])))
        else:
            projections = F.linear(x, lstm.weight_ih_l0, bias)
        h = x.new_zeros(x.shape[0], lstm.hidden_size)
        c = h
        for step in projections.unbind(1):  # unbind: one gradient buffer, not one per time step
            i, f, g, o = (step + F.linear(h, lstm.weight_hh_l0)).chunk(4, 1)
            c = torch.sigmoid(f) * c + torch.sigmoid(i) * torch.tanh(g)
            h = torch.sigmoid(o) * torch.tanh(c)
        return h

    def set_standardisation(self, mean, std, floor=1e-3):
        with torch.no_grad():
            self.input_mean.copy_(mean)
            self.input_scale.copy_(1.0 / torch.clamp(std, min=floor))

    def expected_shapes(self):
        return {name: tuple(t.shape) for name, t in self.state_dict().items()}


class VerbRecurrence:
    """The LSTM split in two for fast inference: project() each frame once, recur() per window.

    recur() runs torch's fused LSTM kernel on the cached projections through an input weight that
    is the identity (so no 4096-wide product is repeated); the result equals VerbLSTM's.

    A motion model's projection of a frame is [W_a x_t + b, W_m x_t] (8H values); recur() turns a
    window of them into the steps' inputs W_a x_t + b + W_m x_t - W_m x_{t-1} (no change at the
    window's first frame), since W_m (x_t - x_{t-1}) = W_m x_t - W_m x_{t-1}.

    With a running baseline, baselined() turns a sequence's projections p_t into those of
    x_t - b_t: p_t - (running mean of p)_t + b, because the running mean's weights sum to one."""

    def __init__(self, model, device=torch.device("cpu")):
        model = model.eval()
        hidden = model.hidden
        self.motion = model.motion
        self.baseline_frames = model.baseline_frames
        with torch.no_grad():
            dim = model.input_dim
            self.input_dim = dim
            w_ih = model.lstm.weight_ih_l0[:, :dim] * model.input_scale[None, :]
            b_proj = model.lstm.bias_ih_l0 + model.lstm.bias_hh_l0 - w_ih @ model.input_mean
            if self.motion:  # the change of standardised vectors: the mean cancels, the scale stays
                w_ih = torch.cat([w_ih, model.lstm.weight_ih_l0[:, dim:] * model.input_scale[None, :]])
                b_proj = torch.cat([b_proj, torch.zeros_like(b_proj)])
            self.w_proj = w_ih.to(device)  # [4H or 8H, D] standardisation folded in
            self.b_proj = b_proj.to(device)
            recurrence = nn.LSTM(4 * hidden, hidden, batch_first=True)
            recurrence.weight_ih_l0.copy_(torch.eye(4 * hidden))
            recurrence.bias_ih_l0.zero_()
            recurrence.bias_hh_l0.zero_()
            recurrence.weight_hh_l0.copy_(model.lstm.weight_hh_l0)
        self.recurrence = recurrence.eval().to(device)
        self.device = device
        self.hidden = hidden

    @torch.no_grad()
    def project(self, noun_vectors):
        """[N, 4096] -> [N, 4H] input projections ([N, 8H] for a motion model)."""
        return torch.addmm(self.b_proj, noun_vectors.to(self.device, torch.float32), self.w_proj.t())

    def baselined(self, projections):
        """[T, 4H (8H)] projections of consecutive frames from a sequence's start -> those of the
        frames minus their running baseline (unchanged without one)."""
        if not self.baseline_frames:
            return projections
        return self.relative(projections, running_baseline(projections, self.baseline_frames))

    def relative(self, projections, baseline):
        """Projections of frames and of their running baseline -> the projections of x_t - b_t."""
        return projections - baseline + self.b_proj

    def continue_baseline(self, projections, baseline, restarts=()):
        """[T, 4H (8H)] projections of consecutive frames and the stream's running baseline so far
        (None at its start) -> (those of the frames minus their running baseline, the baseline after
        them). Unchanged without a baseline. The streaming form of baselined(), for a stream fed in
        pieces (VerbWindow frame by frame, the offline evaluation's continuous stream clip by clip).
        restarts: indices of frames where the baseline starts again (SettleRestart)."""
        if not self.baseline_frames:
            return projections, baseline
        relative = torch.empty_like(projections)
        for t in range(projections.shape[0]):
            if baseline is None or t in restarts:
                baseline = projections[t].clone()
            else:
                advance_baseline(baseline, projections[t], self.baseline_frames)
            relative[t] = self.relative(projections[t], baseline)
        return relative, baseline

    def _steps(self, projections):
        """[B, T, 4H or 8H] projections of a window -> [B, T, 4H] the steps' inputs."""
        if not self.motion:
            return projections
        appearance, motion = projections.split(4 * self.hidden, 2)
        return (appearance + frame_changes(motion)).contiguous()

    @torch.no_grad()
    def recur(self, projections):
        """[B, T, 4H (8H)] -> [B, H] hidden state after the last step, from a zero state."""
        return self.recurrence(self._steps(projections))[0][:, -1]

    @torch.no_grad()
    def windows(self, noun_vectors, window, run_in=None):
        """Every full window of one sequence: [T, 4096] -> [T - W + 1, H] verb vectors (batched).
        A running baseline starts at the sequence's first frame, or at run_in's ([R, 4096]: frames
        seen before the sequence, which feed the baseline only)."""
        if run_in is not None and len(run_in) and self.baseline_frames:  # one product, as for one sequence
            projections = self.baselined(self.project(torch.cat([run_in, noun_vectors])))[len(run_in):]
        else:
            projections = self.baselined(self.project(noun_vectors))
        return self.recur_windows(projections, window)

    @torch.no_grad()
    def recur_windows(self, projections, window):
        """[T, 4H (8H)] (baselined) projections of consecutive frames -> [T - W + 1, H] the verb
        vectors of every full window (batched)."""
        count = projections.shape[0] - window + 1
        if count <= 0:
            return torch.zeros(0, self.hidden)
        stacked = projections.unfold(0, window, 1).permute(0, 2, 1)  # [count, W, 4H]
        return self.recur(stacked.contiguous()).cpu()


SETTLE_DEFAULTS = {"still": 0.03, "frames": 10, "motion": 0.10, "lag": 5}  # lstm_node's (config/lstm_node.yaml)


class SettleRestart:
    """When to start a stream's running baseline again: when the view settles after motion.

    The LSTM learned its verbs with the baseline started at each clip's first frame. On a stream
    the baseline lags behind a change of scene by its time constant, and a still scene after a
    walk (do_nothing) reads as whatever the lag holds: in recorded live streams most of
    do_nothing's frames then have another scene's verb on top, and most have a do_nothing verb
    on top with the baseline started again when the performance begins (doc/perception.md,
    "Settle restart of the running baseline"; doc/experiments.md). The learner sees no such
    boundary, but a walk ending is visible: the view changes by `motion` or more
    over `lag` frames (relative norm of the noun vectors' difference), then by less than `still`
    for `frames` frames in a row; there the baseline starts again (once per motion). still 0:
    never."""

    def __init__(self, still=SETTLE_DEFAULTS["still"], frames=SETTLE_DEFAULTS["frames"],
                 motion=SETTLE_DEFAULTS["motion"], lag=SETTLE_DEFAULTS["lag"]):
        if still < 0 or motion < still or int(frames) < 1 or int(lag) < 1:
            raise ValueError("settle restart needs 0 <= still <= motion and frames, lag >= 1 (got still %r, "
                             "motion %r, frames %r, lag %r)" % (still, motion, frames, lag))
        self.still, self.motion, self.frames, self.lag = float(still), float(motion), int(frames), int(lag)
        self.recent = collections.deque(maxlen=self.lag + 1)
        self.armed = False
        self.run = 0
        self.restarts = 0

    def reset(self):
        self.recent.clear()
        self.armed = False
        self.run = 0

    def update(self, noun_vector):
        """One frame's noun vector (1-d tensor) -> True when the baseline should start at this frame."""
        if self.still <= 0:
            return False
        x = noun_vector.reshape(-1).float()
        self.recent.append(x)
        if len(self.recent) <= self.lag:
            return False
        change = float((x - self.recent[0]).norm() / (x.norm() + 1e-9))
        if change >= self.motion:
            self.armed = True
        self.run = self.run + 1 if change < self.still else 0
        if self.armed and self.run >= self.frames:
            self.armed = False
            self.restarts += 1
            return True
        return False


class VerbWindow:
    """Streaming state of the sliding-window policy: push one noun vector, get the verb vector
    once W frames are in the window (None before). The running baseline (if the model has one)
    goes on over the whole stream until reset(), or until `settle` (a SettleRestart, optional)
    says the view settled after motion.

    A noun vector noun_vector_problem() refuses (max_value: its bound on magnitudes) gives None
    and changes nothing; `refused` then says why (None after an accepted one), `refusals` counts
    them. A non-finite projection, baseline or verb vector clears the state and gives None;
    `cleared` is then "non_finite" (else None), `non_finite_resets` counts them."""

    def __init__(self, recurrence, window, settle=None, max_value=MAX_NOUN_VALUE):
        if window < 1:
            raise ValueError("window must be >= 1 frame, got %d" % window)
        self.recurrence = recurrence
        self.window = int(window)
        self.max_value = check_max_noun_value(max_value)
        self.projections = collections.deque(maxlen=self.window)
        self.baseline = None  # running mean of the projections (models with a baseline)
        self.settle = settle
        self.refused = None
        self.refusals = 0
        self.cleared = None
        self.non_finite_resets = 0

    def problem(self, noun_vector):
        """Why push() would refuse this noun vector, or None."""
        return noun_vector_problem(noun_vector, self.max_value, getattr(self.recurrence, "input_dim", INPUT_DIM))

    def __len__(self):
        return len(self.projections)

    def reset(self):
        self.projections.clear()
        self.baseline = None
        if self.settle is not None:
            self.settle.reset()

    def push(self, noun_vector):
        self.refused = self.problem(noun_vector)
        self.cleared = None
        if self.refused:  # before any state changes: the settle restart's, the baseline's, the window's
            self.refusals += 1
            return None
        restart = self.settle is not None and self.settle.update(noun_vector)  # as at a clip's first frame
        projection, self.baseline = self.recurrence.continue_baseline(
            self.recurrence.project(noun_vector.reshape(1, -1)), self.baseline, (0,) if restart else ())
        if not (all_finite(projection) and all_finite(self.baseline)):
            return self._clear_non_finite()
        self.projections.append(projection[0])
        if len(self.projections) < self.window:
            return None
        verb = self.recurrence.recur(torch.stack(tuple(self.projections)).unsqueeze(0))[0].cpu()
        if not all_finite(verb):
            return self._clear_non_finite()
        return verb

    def _clear_non_finite(self):
        self.reset()
        self.cleared = "non_finite"
        self.non_finite_resets += 1
        return None
