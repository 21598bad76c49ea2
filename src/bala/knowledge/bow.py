"""Bag of words over a sliding window of word candidates (the paper's Eq. 1).

The perception nodes publish, for every frame, their top candidate words with a confidence
in [0, 1]. The bag keeps the frames whose stamp lies in the window (t_end - W, t_end], t_end
being the newest frame's stamp, and scores each word by

    score(w) = (1 / F) * sum over the F frames of the window of  c_w,f

where c_w,f is w's confidence in frame f, or 0 when w is not a candidate there or its
confidence is below ``min_confidence``. The score is the word's frequency in the window
times its mean confidence when present ("the words with high confidence and frequency"),
in [0, 1]. Words scoring at least ``min_score`` are kept, the ``max_words`` best first.
Stamps and the window are in one unit of the caller's choice (knowledge_node: nanoseconds,
so the window's stamps are exact).
"""
import collections

Frame = collections.namedtuple("Frame", "stamp confidences")  # {id: confidence}


class SlidingBagOfWords:
    def __init__(self, window, min_confidence=0.1, min_score=0.15, max_words=10):
        if window <= 0:
            raise ValueError("window must be > 0")
        self.window, self.min_confidence = window, float(min_confidence)
        self.min_score, self.max_words = float(min_score), int(max_words)
        self._frames = collections.deque()  # sorted by stamp

    def __len__(self):
        return len(self._frames)

    def clear(self):
        self._frames.clear()

    @property
    def newest(self):
        return self._frames[-1].stamp if self._frames else None

    def add(self, stamp, confidences):
        """Adds one frame's candidates {id: confidence}. A frame with the stamp of one already
        in the bag replaces it; one older than the window is dropped. Returns True if kept."""
        kept = {i: c for i, c in confidences.items() if c >= self.min_confidence}
        frames = self._frames
        if frames and stamp <= frames[-1].stamp - self.window:
            return False
        for k in range(len(frames) - 1, -1, -1):
            if frames[k].stamp == stamp:
                frames[k] = Frame(stamp, kept)
                return True
            if frames[k].stamp < stamp:
                frames.insert(k + 1, Frame(stamp, kept))
                break
        else:
            frames.appendleft(Frame(stamp, kept))
        self._evict(frames[-1].stamp)
        return True

    def _evict(self, end):
        while self._frames and self._frames[0].stamp <= end - self.window:
            self._frames.popleft()

    def frames_until(self, end):
        """The frames in (end - W, end]."""
        return [f for f in self._frames if end - self.window < f.stamp <= end]

    def words(self, end):
        """[(id, score)] of the window ending at `end`, best first (ties by id)."""
        frames = self.frames_until(end)
        if not frames:
            return []
        total = collections.defaultdict(float)
        for frame in frames:
            for word_id, confidence in frame.confidences.items():
                total[word_id] += confidence
        scored = [(i, min(s / len(frames), 1.0)) for i, s in total.items()]
        scored = [w for w in scored if w[1] >= self.min_score]
        scored.sort(key=lambda w: (-w[1], w[0]))
        return scored[:self.max_words]
