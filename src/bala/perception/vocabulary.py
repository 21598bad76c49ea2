"""Bag-of-words vocabularies of the paper's Eq. (1): words with prototype vectors, and the top-k
candidate words of a noun vector (4096-d) or a verb vector (80-d) with confidences in [0, 1].

Words are lemmas from the pretraining captions (bala.text). A word's prototype is the mean of the
unit-normalised vectors of the samples it describes (frames for nouns, windows for verbs, from the
clips whose captions contain it; see bala.perception.pretrain for which samples exactly).

Scoring a vector v (unit-normalised, like the prototypes), with c the mean of all samples:
    s_w(v) = max_m cos(v - c, d_wm)
over the word's M directions d_wm. By default M = 1 and d_w = p_w - c, which points from the
average scene towards the scenes the word describes (it is proportional to the difference of the
word's positive and negative means), so words that are in every scene do not win by default.
A mean is a blur of every scene a word describes ("take": take_phone, pick_up_book, eat_apple,
...), so the directions can instead be *fitted* (fit_directions, build_vocabulary's
`directions_per_word`): M directions per word, starting at p_w - c, trained to tell the word's
samples from the others (a per-word logistic loss on the score above, the max letting each
direction cover some of the word's scenes). On the stand-in's held-out clips fitted directions
read the verbs out better than the means (doc/experiments.md, "Perception and pretraining").
The confidence is a per-word logistic calibration of that score,
    conf_w(v) = sigmoid(a_w * s_w(v) + b_w),
fitted on the pretraining samples: it estimates the probability that the word applies, so it is
comparable across words and frames (several nouns can apply to one frame at once).

Candidates (top_k) are ranked, by default, by the word's *evidence* instead:
    evidence_w(v) = sigmoid(a_w * s_w(v)),
the calibrated confidence without the word's prior log-odds b_w, i.e. the probability the word
applies were it as common as not. The probability ranks the words that apply to most frames
first (the room's door, table and floor are in view in nearly every scene), so every frame gets
the same candidates and the bag of words cannot tell scenes apart (ranked by probability, the
top-3 nouns of every stand-in clip of the paper's four scenes are door, table and floor); the evidence
ranks first what this frame shows more than the average frame does (paper Eq. 1 keeps the
candidates of high confidence: here, high evidence).

A vocabulary can instead read a vector out by its *nearest reference samples* (NeighbourVote; the
shipped verb vocabulary does, doc/perception.md, "Vocabularies"): the confidence of a word is the
share of the k reference samples most similar to v (cosine) whose clip's captions use it,
smoothed by half a vote so that it is never 0 or 1,
    conf_w(v) = (count_w + 1/2) / (k + 1),
and its evidence is that probability with the log-odds of the word's share p_w among all the
reference samples taken out, as above,
    evidence_w(v) = sigmoid(logit(conf_w(v)) - logit(p_w)).
(Smoothing towards p_w instead, (count_w + p_w) / (k + 1), breaks the many ties between the
verbs of one scene's captions in favour of the common ones and loses held-out verb top-1.)
The directions fitted to the pretraining windows tell those windows' verbs apart better than the
vote does (leaving clips out of the pretraining windows), but the LSTM was trained on the same
windows, and on clips it never saw the vote generalises better (doc/experiments.md,
"Perception and pretraining").
"""
import torch

FORMAT = "bala-vocabulary/1"
KINDS = ("noun", "verb")
RANKINGS = ("evidence", "probability")


def unit(vectors):
    return vectors / torch.clamp(vectors.norm(dim=-1, keepdim=True), min=1e-12)


class NeighbourVote:
    """The k-nearest-reference-samples read-out (module docstring).

    vectors: [R, D] reference samples (unit-normalised here); groups: [R] integer, the clip of each
    sample; group_words: [G, V] bool, which words each clip's captions use; k: neighbours voting.
    The vectors are kept as float16 values, as they are stored, so that a vote read from its file
    is the vote that was measured; `normalised` (a file's vectors) skips normalising them again."""

    def __init__(self, vectors, groups, group_words, k, normalised=False):
        vectors = torch.as_tensor(vectors, dtype=torch.float32)
        groups = torch.as_tensor(groups)
        group_words = torch.as_tensor(group_words)
        if vectors.ndim != 2 or vectors.shape[0] < 1:
            raise ValueError("neighbour vectors must be a non-empty [samples, dim] tensor, got %s" % (tuple(vectors.shape),))
        if groups.shape != (vectors.shape[0],) or groups.is_floating_point() or group_words.ndim != 2:
            raise ValueError("neighbour groups %s / group words %s do not match %d samples" % (
                tuple(groups.shape), tuple(group_words.shape), vectors.shape[0]))
        if int(groups.min()) < 0 or int(groups.max()) >= group_words.shape[0]:
            raise ValueError("neighbour groups must index the %d groups, got %d..%d" % (
                group_words.shape[0], int(groups.min()), int(groups.max())))
        if isinstance(k, bool) or int(k) != k or not 1 <= int(k) <= vectors.shape[0]:
            raise ValueError("neighbour k must be an integer in [1, %d], got %r" % (vectors.shape[0], k))
        self.vectors = (vectors if normalised else unit(vectors)).half().float()
        self.groups = groups.long()
        self.group_words = group_words.bool()
        self.k = int(k)
        self.prior = self.group_words[self.groups].float().mean(0).clamp(1e-4, 1 - 1e-4)
        self._prior_log_odds = torch.logit(self.prior)  # evidence() takes it out on every frame

    @property
    def words(self):
        return self.group_words.shape[1]

    def confidences(self, vectors, chunk=512):
        """[N, D] -> [N, V] smoothed vote shares of the k nearest samples."""
        queries = unit(torch.as_tensor(vectors, dtype=torch.float32))
        rows = []
        for start in range(0, queries.shape[0], chunk):
            nearest = (queries[start:start + chunk] @ self.vectors.t()).topk(self.k, 1).indices
            counts = self.group_words[self.groups[nearest]].sum(1, dtype=torch.float32)
            rows.append((counts + 0.5) / (self.k + 1))
        return torch.cat(rows) if rows else torch.zeros(0, self.words)

    def evidence(self, vectors):
        """[N, D] -> [N, V] the confidence without the word's prior log-odds."""
        return torch.sigmoid(torch.logit(self.confidences(vectors)) - self._prior_log_odds)

    def to_dict(self):
        return {"neighbour_vectors": self.vectors.half(), "neighbour_groups": self.groups.int(),
                "neighbour_group_words": self.group_words, "neighbour_k": self.k}

    @classmethod
    def from_dict(cls, data):
        return cls(data["neighbour_vectors"].float(), data["neighbour_groups"], data["neighbour_group_words"],
                   data["neighbour_k"], normalised=True)


# k is capped at the reference samples of this many clips on average (the shipped vote, k = 100 of
# 18,232 windows from 660 clips, is 3.6 clips' worth, under the cap of 110).
NEIGHBOUR_CLIPS = 4

NEIGHBOUR_KEYS = ("neighbour_vectors", "neighbour_groups", "neighbour_group_words", "neighbour_k")


class Vocabulary:
    def __init__(self, kind, words, prototypes, center, calibration, clip_counts=None, directions=None,
                 neighbours=None):
        if kind not in KINDS:
            raise ValueError("vocabulary kind must be one of %s, got %r" % (KINDS, kind))
        prototypes = torch.as_tensor(prototypes, dtype=torch.float32)
        center = torch.as_tensor(center, dtype=torch.float32)
        calibration = torch.as_tensor(calibration, dtype=torch.float32)
        if prototypes.ndim != 2 or prototypes.shape[0] != len(words):
            raise ValueError("prototypes %s do not match %d words" % (tuple(prototypes.shape), len(words)))
        if center.shape != (prototypes.shape[1],) or calibration.shape != (len(words), 2):
            raise ValueError("center %s / calibration %s do not match prototypes %s" % (
                tuple(center.shape), tuple(calibration.shape), tuple(prototypes.shape)))
        self.kind = kind
        self.words = list(words)
        self.ids = {word: i for i, word in enumerate(self.words)}
        self.prototypes = prototypes
        self.center = center
        self.calibration = calibration
        self.clip_counts = list(clip_counts) if clip_counts is not None else [0] * len(self.words)
        self.source_clips = None  # ids of the clips the vocabulary was built from (provenance), if known
        # [V, M, D] unit directions; None = the prototypes' own (M = 1, not stored in the file)
        self.fitted_directions = None
        if directions is not None:
            directions = torch.as_tensor(directions, dtype=torch.float32)
            if directions.ndim != 3 or directions.shape[0] != len(words) or directions.shape[2] != prototypes.shape[1] \
                    or directions.shape[1] < 1:
                raise ValueError("directions %s do not match %d words of dimension %d" % (
                    tuple(directions.shape), len(words), prototypes.shape[1]))
            self.fitted_directions = unit(directions)
        self._directions = self.fitted_directions if directions is not None else unit(prototypes - center)[:, None]
        if neighbours is not None and (neighbours.words != len(words) or neighbours.vectors.shape[1] != prototypes.shape[1]):
            raise ValueError("neighbour vote over %d words of dimension %d does not match %d words of dimension %d" % (
                neighbours.words, neighbours.vectors.shape[1], len(words), prototypes.shape[1]))
        self.neighbours = neighbours

    @property
    def readout(self):
        """How confidences are read out: "neighbours" (NeighbourVote) or "directions"."""
        return "neighbours" if self.neighbours is not None else "directions"

    @property
    def dim(self):
        return self.prototypes.shape[1]

    def __len__(self):
        return len(self.words)

    @property
    def directions_per_word(self):
        return self._directions.shape[1]

    def scores(self, vectors):
        """[N, D] -> [N, V] cosine scores s_w(v)."""
        vectors = torch.as_tensor(vectors, dtype=torch.float32)
        return direction_scores(unit(unit(vectors) - self.center), self._directions)

    def confidences(self, vectors):
        """[N, D] -> [N, V] confidences in [0, 1]: the neighbour vote's, or the calibrated direction scores'."""
        if self.neighbours is not None:
            return self.neighbours.confidences(vectors)
        return self.direction_confidences(vectors)

    def direction_confidences(self, vectors):
        """[N, D] -> [N, V] the calibrated direction scores (the read-out without a neighbour vote)."""
        return torch.sigmoid(self.scores(vectors) * self.calibration[:, 0] + self.calibration[:, 1])

    def evidence(self, vectors):
        """[N, D] -> [N, V] evidence in [0, 1]: the confidence without the word's prior (module docstring)."""
        if self.neighbours is not None:
            return self.neighbours.evidence(vectors)
        return torch.sigmoid(self.scores(vectors) * self.calibration[:, 0])

    def ranked(self, vectors, ranking="evidence"):
        """[N, D] -> [N, V] candidate confidences by `ranking` ("evidence" or "probability")."""
        if ranking == "evidence":
            return self.evidence(vectors)
        if ranking == "probability":
            return self.confidences(vectors)
        raise ValueError("ranking must be one of %s, got %r" % (", ".join(RANKINGS), ranking))

    def top_k(self, vector, k, ranking="evidence"):
        """One vector -> (ids, words, confidences) of the k best words by `ranking`, best first."""
        confidences = self.ranked(torch.as_tensor(vector).reshape(1, -1), ranking)[0]
        values, ids = torch.topk(confidences, min(int(k), len(self.words)))
        ids = ids.tolist()
        return ids, [self.words[i] for i in ids], values.tolist()

    def to_dict(self, dtype=torch.float32):
        data = {"format": FORMAT, "kind": self.kind, "words": self.words, "dim": self.dim,
                "prototypes": self.prototypes.to(dtype), "center": self.center.to(dtype),
                "calibration": self.calibration, "clip_counts": [int(c) for c in self.clip_counts]}
        if self.fitted_directions is not None:
            data["directions"] = self.fitted_directions.to(dtype)
        if self.neighbours is not None:  # float16 vectors whatever dtype: NeighbourVote keeps them so
            data.update(self.neighbours.to_dict())
        if self.source_clips is not None:
            data["source_clips"] = [str(c) for c in self.source_clips]
        return data

    @classmethod
    def from_dict(cls, data):
        directions = data.get("directions")
        neighbours = NeighbourVote.from_dict(data) if "neighbour_k" in data else None
        vocabulary = cls(data["kind"], data["words"], data["prototypes"].float(), data["center"].float(),
                         data["calibration"].float(), data.get("clip_counts"),
                         directions.float() if directions is not None else None, neighbours)
        vocabulary.source_clips = data.get("source_clips")
        return vocabulary


def direction_scores(centred, directions):
    """centred [N, D] (unit(unit(v) - c)), directions [V, M, D] unit -> [N, V]: the best direction's cosine."""
    words, per_word, dim = directions.shape
    return (centred @ directions.reshape(words * per_word, dim).t()).reshape(-1, words, per_word).max(-1).values


def fit_directions(centred, positives, initial, per_word, steps=400, learning_rate=0.01, seed=0):
    """`per_word` unit directions per word [V, M, D], fitted so that the score max_m cos(x, d_wm)
    tells each word's samples from the others: Adam on a per-word logistic loss
    sigmoid(a_w * score + b_w) against positives [N, V], full batch, deterministic under `seed`.
    Returns (directions, calibration [V, 2] = the fitted (a_w, b_w)): fitted with the directions,
    the calibration needs no ridge (fit_calibration's shrinks the large a_w that fitted directions
    reach, and lost 0.05 of held-out verb top-1).

    centred: [N, D] unit(unit(v) - c); initial: [V, D] the prototypes' directions (each of the M
    starts there, with a small seeded perturbation so that they can part)."""
    generator = torch.Generator().manual_seed(seed)
    labels = torch.as_tensor(positives, dtype=torch.float32)
    start = unit(initial)[:, None].expand(-1, per_word, -1)
    noise = torch.randn(start.shape, generator=generator) * 0.1 if per_word > 1 else torch.zeros(start.shape)
    directions = torch.nn.Parameter((start + noise).clone())
    scale = torch.nn.Parameter(torch.full((labels.shape[1],), 8.0))
    offset = torch.nn.Parameter(torch.zeros(labels.shape[1]))
    optimizer = torch.optim.Adam([directions, scale, offset], lr=learning_rate)
    for _ in range(steps):
        logits = direction_scores(centred, unit(directions)) * scale + offset
        loss = torch.nn.functional.binary_cross_entropy_with_logits(logits, labels)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    return unit(directions.detach()), torch.stack([scale.detach(), offset.detach()], 1)


def fit_calibration(scores, labels, iterations=60, ridge=1e-3):
    """Per-word logistic regression of labels [N, V] (0/1) on scores [N, V]: returns [V, 2] (a, b).

    Newton's method on each word's two parameters at once (vectorised over words); the small ridge
    keeps a perfectly separated word from diverging."""
    scores = scores.double()
    labels = labels.double()
    words = scores.shape[1]
    positive = labels.mean(0).clamp(1e-4, 1 - 1e-4)
    params = torch.stack([torch.full((words,), 4.0, dtype=torch.float64), torch.log(positive / (1 - positive))], 1)
    for _ in range(iterations):
        logits = scores * params[:, 0] + params[:, 1]
        p = torch.sigmoid(logits)
        r = p - labels
        w = p * (1 - p)
        n = scores.shape[0]
        grad = torch.stack([(r * scores).sum(0), r.sum(0)], 1) / n + ridge * params * torch.tensor([1.0, 0.0],
                                                                                                   dtype=torch.float64)
        h_aa = (w * scores * scores).sum(0) / n + ridge
        h_ab = (w * scores).sum(0) / n
        h_bb = w.sum(0) / n + 1e-9
        det = h_aa * h_bb - h_ab * h_ab
        step_a = (h_bb * grad[:, 0] - h_ab * grad[:, 1]) / det
        step_b = (h_aa * grad[:, 1] - h_ab * grad[:, 0]) / det
        step = torch.stack([step_a, step_b], 1).clamp(-10, 10)
        params = params - step
        if step.abs().max() < 1e-7:
            break
    return params.float()


def build_vocabulary(kind, words, vectors, positives, clip_counts=None, calibration_samples=20000, seed=0,
                     directions_per_word=0, neighbour_k=0, neighbour_stride=1, groups=None):
    """words: V lemmas; vectors: [N, D]; positives: [N, V] bool, which words describe each sample.

    Words with no positive sample are dropped (they have no prototype). directions_per_word 0
    scores by the prototypes; M >= 1 fits M directions per word (fit_directions, on at most
    `calibration_samples` samples). The calibration is fitted on at most `calibration_samples`
    samples (a seeded random subset), which bounds its memory. neighbour_k >= 1 reads out by a
    NeighbourVote of every `neighbour_stride`-th sample (its vectors rounded to float16, as stored)
    instead (k at most the picked samples of NEIGHBOUR_CLIPS clips on average); `groups` [N]
    gives each sample's clip (samples of one clip share their positives)."""
    vectors = unit(torch.as_tensor(vectors, dtype=torch.float32))
    positives = torch.as_tensor(positives, dtype=torch.bool)
    keep = positives.any(0)
    kept = [i for i in range(len(words)) if keep[i]]
    words = [words[i] for i in kept]
    positives = positives[:, kept]
    counts = [clip_counts[i] for i in kept] if clip_counts is not None else None
    neighbours = None
    if neighbour_k:
        if groups is None:
            raise ValueError("a neighbour vote needs the clip of each sample (groups)")
        groups = torch.as_tensor(groups, dtype=torch.long)
        if groups.shape != (vectors.shape[0],):
            raise ValueError("groups %s do not match %d samples" % (tuple(groups.shape), vectors.shape[0]))
        clips, inverse = torch.unique(groups, return_inverse=True)
        group_words = torch.zeros(len(clips), len(words), dtype=torch.bool)
        group_words[inverse] = positives
        picked = torch.arange(0, vectors.shape[0], int(neighbour_stride))
        # At most the samples of NEIGHBOUR_CLIPS clips on average vote: a small corpus would
        # otherwise let every sample vote and name its most common word for every vector.
        k = max(1, min(int(neighbour_k), round(NEIGHBOUR_CLIPS * len(picked) / len(clips))))
        neighbours = NeighbourVote(vectors[picked], inverse[picked], group_words, k)
    center = vectors.mean(0)
    weights = positives.float()
    prototypes = (weights.t() @ vectors) / weights.sum(0)[:, None]
    if vectors.shape[0] > calibration_samples:
        subset = torch.randperm(vectors.shape[0], generator=torch.Generator().manual_seed(seed))[:calibration_samples]
        vectors, weights = vectors[subset], weights[subset]
    if directions_per_word:
        directions, calibration = fit_directions(unit(vectors - center), weights, prototypes - center,
                                                 int(directions_per_word), seed=seed)
        return Vocabulary(kind, words, prototypes, center, calibration, counts, directions, neighbours)
    draft = Vocabulary(kind, words, prototypes, center, torch.zeros(len(words), 2), counts)
    calibration = fit_calibration(draft.scores(vectors), weights)
    return Vocabulary(kind, words, prototypes, center, calibration, counts, neighbours=neighbours)
