"""The per-message logic of cnn_node and lstm_node, ROS-free (the nodes only convert messages).

NounStream: one RGB frame -> noun vector + top-k noun candidates.
VerbStream: one noun vector (with its stamp) -> after W frames, a verb vector + top-k verb
candidates per frame, under the sliding-window policy of bala.perception.lstm. The window is
cleared when a stamp is older than the previous one (a bag looped, or time was reset), and when
the gap to the previous frame exceeds max_gap seconds (frames were lost: the window would mix
moments that are far apart). A repeated stamp is ignored. A noun vector that cannot be one
(lstm.noun_vector_problem: wrong length, NaN or inf, a value beyond max_noun_value) is refused
before anything changes, and a verb vector or noun vector that is not finite is never given out.
"""
import numpy as np
import torch

from bala.perception import cnn as cnn_module
from bala.perception import lstm as lstm_module
from bala.perception.model_files import sha_of_model_id

FRAME_ENCODING = "rgb8"


def frame_problem(width, height, encoding, step, data_length, size=cnn_module.INPUT_SIZE):
    """Why a frame cannot be used, or None. The CNN takes exactly size x size rgb8."""
    if encoding != FRAME_ENCODING:
        return "encoding %r, expected %r" % (encoding, FRAME_ENCODING)
    if (width, height) != (size, size):
        return "size %dx%d, expected %dx%d (frame_capture's width/height)" % (width, height, size, size)
    if step != width * 3:
        return "step %d, expected %d for %d rgb8 pixels per row" % (step, width * 3, width)
    if data_length != step * height:
        return "data length %d, expected step * height = %d" % (data_length, step * height)
    return None


class NounStream:
    def __init__(self, models, device=torch.device("cpu"), backend="mkldnn", top_k=5, ranking="evidence"):
        self.encoder = cnn_module.NounEncoder(models.cnn, device, backend)
        self.nouns = models.nouns
        self.top_k = int(top_k)
        self.nouns.ranked(torch.zeros(1, self.nouns.dim), ranking)  # refuses an unknown ranking now
        self.ranking = ranking
        self.model_id = models.id("cnn")

    def vector(self, rgb):
        """uint8 [227, 227, 3] -> float32 [4096] noun vector (a tensor)."""
        return self.encoder.encode(rgb[None])[0]

    @staticmethod
    def vector_problem(vector):
        """Why the CNN's output cannot be published, or None: NaN or infinite values (cnn_node skips it)."""
        finite = torch.isfinite(vector)
        if bool(finite.all()):
            return None
        return "the CNN gave %d NaN or infinite values of %d" % (int((~finite).sum()), finite.numel())

    def candidates(self, vector):
        """noun vector -> (ids, words, confidences) of the top-k nouns."""
        return self.nouns.top_k(vector, self.top_k, self.ranking)

    def process(self, rgb):
        """uint8 [227, 227, 3] -> (float32 [4096] vector, ids, words, confidences)."""
        vector = self.vector(rgb)
        return (vector.numpy(),) + tuple(self.candidates(vector))


class VerbStream:
    def __init__(self, models, device=torch.device("cpu"), window=0, max_gap=1.0, top_k=5, ranking="evidence",
                 settle=None, max_noun_value=lstm_module.MAX_NOUN_VALUE):
        """settle: a lstm.SettleRestart (when the running baseline starts again), None: never.
        max_noun_value: the largest magnitude of a noun vector's value accepted (lstm.MAX_NOUN_VALUE)."""
        self.recurrence = lstm_module.VerbRecurrence(models.lstm, device)
        self.window = lstm_module.VerbWindow(self.recurrence, int(window) or models.window, settle, max_noun_value)
        self.verbs = models.verbs
        self.top_k = int(top_k)
        self.verbs.ranked(torch.zeros(1, self.verbs.dim), ranking)  # refuses an unknown ranking now
        self.ranking = ranking
        self.max_gap = float(max_gap)
        self.model_id = models.id("lstm")
        self.feature_sha = (models.feature_sha or "")[:12]
        self.last_stamp = None
        # why the window was cleared before the last pushed frame ("backwards", "gap") or at it
        # ("non_finite": the recurrence gave a non-finite value; no verb vector for that frame), or None
        self.reset = None
        self.resets = {"backwards": 0, "gap": 0, "non_finite": 0}

    def vector_problem(self, data, model):
        """Why an incoming noun vector cannot be used, or None."""
        problem = self.window.problem(data)
        if problem:
            return problem
        if self.feature_sha and sha_of_model_id(model) != self.feature_sha:
            return "from CNN %r, but the LSTM was trained on CNN @%s (check model_dir of both nodes)" % (
                model, self.feature_sha)
        return None

    def push(self, stamp, data):
        """Returns (verb vector float32 [80], ids, words, confidences) once the window is full,
        else None. `reset` tells why the window was cleared before this frame, if it was.
        A noun vector vector_problem() refuses for its values gives None and changes nothing
        (not even the last stamp); the node drops it before."""
        self.reset = None
        if self.window.problem(data):
            return None
        if self.last_stamp is not None:
            if stamp == self.last_stamp:
                return None
            if stamp < self.last_stamp:
                self.reset = "backwards"
            elif stamp - self.last_stamp > self.max_gap:
                self.reset = "gap"
            if self.reset:
                self.resets[self.reset] += 1
                self.window.reset()
        self.last_stamp = stamp
        verb = self.window.push(torch.from_numpy(np.array(data, np.float32)))  # a copy: message buffers are read-only
        if self.window.cleared:
            self.reset = self.window.cleared
            self.resets[self.reset] += 1
        if verb is None:
            return None
        ids, words, confidences = self.verbs.top_k(verb, self.top_k, self.ranking)
        return verb.numpy(), ids, words, confidences
