"""The per-message logic of cnn_node and lstm_node, ROS-free (the nodes only convert messages).

NounStream: one RGB frame -> noun vector + top-k noun candidates.
VerbStream: one noun vector (with its stamp) -> after W frames, a verb vector + top-k verb
candidates per frame, under the sliding-window policy of bala.perception.lstm. The window is
cleared when a stamp is older than the previous one (a bag looped, or time was reset), and when
the gap to the previous frame exceeds max_gap seconds (frames were lost: the window would mix
moments that are far apart). A repeated stamp is ignored.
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

    def candidates(self, vector):
        """noun vector -> (ids, words, confidences) of the top-k nouns."""
        return self.nouns.top_k(vector, self.top_k, self.ranking)

    def process(self, rgb):
        """uint8 [227, 227, 3] -> (float32 [4096] vector, ids, words, confidences)."""
        vector = self.vector(rgb)
        return (vector.numpy(),) + tuple(self.candidates(vector))


class VerbStream:
    def __init__(self, models, device=torch.device("cpu"), window=0, max_gap=1.0, top_k=5, ranking="evidence",
                 settle=None):
        """settle: a lstm.SettleRestart (when the running baseline starts again), None: never."""
        self.recurrence = lstm_module.VerbRecurrence(models.lstm, device)
        self.window = lstm_module.VerbWindow(self.recurrence, int(window) or models.window, settle)
        self.verbs = models.verbs
        self.top_k = int(top_k)
        self.verbs.ranked(torch.zeros(1, self.verbs.dim), ranking)  # refuses an unknown ranking now
        self.ranking = ranking
        self.max_gap = float(max_gap)
        self.model_id = models.id("lstm")
        self.feature_sha = (models.feature_sha or "")[:12]
        self.last_stamp = None
        self.reset = None  # why the window was cleared before the last pushed frame, or None
        self.resets = {"backwards": 0, "gap": 0}

    def vector_problem(self, data, model):
        """Why an incoming noun vector cannot be used, or None."""
        if len(data) != lstm_module.INPUT_DIM:
            return "length %d, expected %d" % (len(data), lstm_module.INPUT_DIM)
        if not np.all(np.isfinite(data)):
            return "holds NaN or infinite values"
        if self.feature_sha and sha_of_model_id(model) != self.feature_sha:
            return "from CNN %r, but the LSTM was trained on CNN @%s (check model_dir of both nodes)" % (
                model, self.feature_sha)
        return None

    def push(self, stamp, data):
        """Returns (verb vector float32 [80], ids, words, confidences) once the window is full,
        else None. `reset` tells why the window was cleared before this frame, if it was."""
        self.reset = None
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
        if verb is None:
            return None
        ids, words, confidences = self.verbs.top_k(verb, self.top_k, self.ranking)
        return verb.numpy(), ids, words, confidences
