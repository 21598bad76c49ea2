"""Vocabularies: lemmatised caption words, prototypes, calibrated top-k candidates; the labels."""
import pytest
import torch

from bala.perception import labels
from bala.perception.vocabulary import Vocabulary, build_vocabulary, fit_calibration


def test_caption_words_are_lemmatised():
    words = labels.ClipWords(["a man is wiping the tables", "someone wipes a desk with cloths"])
    assert {"table", "desk", "cloth", "man"} <= words.nouns
    assert "wipe" in words.verbs and "wiping" not in words.verbs and "tables" not in words.nouns


def test_frequent_words_and_cnn_classes():
    clips = [labels.ClipWords(["a man is wiping the table"]), labels.ClipWords(["a woman opens the door"]),
             labels.ClipWords(["the man opens a table drawer"])]
    verbs, counts = labels.frequent_words(clips, "verbs", 2)
    assert verbs == ["open"] and counts == [2]
    visibility = [[{"person": 0.2, "table": 0.1}], [{"door": 0.3}]]
    assert labels.cnn_classes(visibility, clips, 2) == (["door", "person", "table"], "visible")
    assert labels.cnn_classes([[{}], [{}]], clips, 2) == (["man", "table"], "captions")


def test_frame_labels():
    words = labels.ClipWords(["a man is wiping the table with a cloth"])
    targets, mask = labels.cnn_targets(["cloth", "person", "table"], {"person": 0.2, "cloth": 0.001}, words, 0.002)
    assert targets == [0.0, 1.0, 0.0] and mask == [1.0, 1.0, 1.0]  # cloth too small, table not reported
    # nouns of a frame: in the captions (and in view where the frame reports them)
    assert labels.noun_positives(["cloth", "man", "table", "door"], {"cloth": 0.001, "table": 0.3}, words,
                                 0.002) == [False, True, True, False]
    assert labels.verb_positives(["open", "wipe"], words) == [False, True]


def clustered(n_per, centres, seed=0):
    generator = torch.Generator().manual_seed(seed)
    rows, truth = [], []
    for index, centre in enumerate(centres):
        rows.append(centre + 0.05 * torch.randn(n_per, centre.shape[0], generator=generator))
        truth += [index] * n_per
    return torch.cat(rows).abs(), torch.tensor(truth)


def three_labelled_clusters(n_per, dim, seed, words):
    """clustered() around three seeded centres; positives [N, words]: word i describes cluster i."""
    generator = torch.Generator().manual_seed(seed)
    vectors, truth = clustered(n_per, [torch.rand(dim, generator=generator) for _ in range(3)])
    positives = torch.zeros(len(truth), words, dtype=torch.bool)
    positives[torch.arange(len(truth)), truth] = True
    return vectors, truth, positives


def test_build_vocabulary_prototypes_and_top_k():
    vectors, truth, positives = three_labelled_clusters(40, 32, seed=1, words=4)
    positives[:, 3] = True  # a word that describes every sample ("person")
    vocabulary = build_vocabulary("noun", ["ball", "box", "cup", "person"], vectors, positives, [5, 5, 5, 15])
    assert vocabulary.words == ["ball", "box", "cup", "person"] and vocabulary.dim == 32
    confidences = vocabulary.confidences(vectors)
    assert confidences.shape == (120, 4) and ((confidences >= 0) & (confidences <= 1)).all()
    # the right object word is the most confident of the three object words
    assert (confidences[:, :3].argmax(1) == truth).float().mean() > 0.95
    assert confidences[:, 3].min() > 0.9  # calibrated: it always applies
    ids, words, values = vocabulary.top_k(vectors[0], 2)
    assert len(ids) == 2 and words == [vocabulary.words[i] for i in ids] and values == sorted(values, reverse=True)
    restored = Vocabulary.from_dict(vocabulary.to_dict())
    assert torch.allclose(restored.confidences(vectors), confidences)


def test_word_without_samples_is_dropped():
    vectors = torch.rand(10, 8)
    positives = torch.zeros(10, 2, dtype=torch.bool)
    positives[:5, 0] = True
    vocabulary = build_vocabulary("verb", ["wipe", "fly"], vectors, positives)
    assert vocabulary.words == ["wipe"]


def test_calibration_orders_positives_above_negatives():
    scores = torch.cat([torch.linspace(-1, 0.2, 50), torch.linspace(0.0, 1.0, 50)])[:, None]
    labels_ = torch.cat([torch.zeros(50), torch.ones(50)])[:, None]
    a, b = fit_calibration(scores, labels_)[0].tolist()
    assert a > 0
    p = torch.sigmoid(scores * a + b)
    assert p[:50].mean() < 0.3 and p[50:].mean() > 0.7


def test_evidence_ranking_does_not_put_the_common_word_first():
    """A word that applies to nearly every frame (high prior b) wins by probability on a frame
    that shows another word's direction; by evidence the shown word comes first."""
    import pytest
    import torch
    from bala.perception.vocabulary import Vocabulary
    center = torch.zeros(3)
    prototypes = torch.tensor([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    calibration = torch.tensor([[4.0, 4.0], [4.0, -2.0]])  # "door": common (b=+4); "cloth": rare (b=-2)
    vocabulary = Vocabulary("noun", ["door", "cloth"], prototypes, center, calibration)
    frame = torch.tensor([0.2, 1.0, 0.0])
    assert vocabulary.top_k(frame, 1, "probability")[1] == ["door"]
    ids, words, confidences = vocabulary.top_k(frame, 2)
    assert words == ["cloth", "door"] and 0.5 < confidences[0] <= 1.0
    with pytest.raises(ValueError):
        vocabulary.ranked(frame[None], "loudest")


def test_fitted_directions_cover_a_word_of_two_scenes():
    """"take" describes two scenes (clusters) far apart, "wipe" a third between them, "stand" a
    fourth: the mean prototype of "take" points between its scenes, towards "wipe"'s, and wins on
    "wipe"'s samples (measured: right on half the samples); two fitted directions per word cover
    both of "take"'s scenes and leave "wipe"'s to "wipe"."""
    axes = torch.eye(16)
    vectors, truth = clustered(60, [axes[0], axes[1], (axes[0] + axes[1]) / 2 ** 0.5, axes[2]], seed=3)
    positives = torch.stack([(truth == 0) | (truth == 1), truth == 2, truth == 3], 1)
    words = ["take", "wipe", "stand"]
    means = build_vocabulary("verb", words, vectors, positives)
    fitted = build_vocabulary("verb", words, vectors, positives, directions_per_word=2)
    assert means.directions_per_word == 1 and fitted.directions_per_word == 2

    def top1(vocabulary):
        best = vocabulary.confidences(vectors).argmax(1)
        return positives[torch.arange(len(truth)), best].float().mean().item()
    assert top1(fitted) > 0.95 and top1(fitted) > top1(means) + 0.1
    # deterministic under the seed, and the directions survive the file format
    again = build_vocabulary("verb", words, vectors, positives, directions_per_word=2)
    assert torch.equal(again.confidences(vectors), fitted.confidences(vectors))
    restored = Vocabulary.from_dict(fitted.to_dict())
    assert torch.allclose(restored.confidences(vectors), fitted.confidences(vectors))
    assert "directions" not in means.to_dict()  # mean prototypes: the file is as before


def test_directions_must_match_the_words():
    import pytest
    with pytest.raises(ValueError, match="directions"):
        Vocabulary("verb", ["wipe", "take"], torch.rand(2, 8), torch.zeros(8), torch.zeros(2, 2),
                   directions=torch.rand(3, 2, 8))


def test_neighbour_vote_shares_and_evidence():
    """conf_w = (count_w + 1/2) / (k + 1) over the k nearest samples; evidence takes the word's
    share among all the samples out (vocabulary docstring)."""
    from bala.perception.vocabulary import NeighbourVote
    vectors = torch.tensor([[1.0, 0.0], [0.9, 0.1], [0.0, 1.0], [0.1, 0.9]])
    groups = torch.tensor([0, 0, 1, 1])
    group_words = torch.tensor([[True, True], [False, True]])  # word 1 describes every clip
    vote = NeighbourVote(vectors, groups, group_words, 2)
    confidences = vote.confidences(torch.tensor([[1.0, 0.05], [0.05, 1.0]]))
    assert torch.allclose(confidences, torch.tensor([[2.5 / 3, 2.5 / 3], [0.5 / 3, 2.5 / 3]]))
    evidence = vote.evidence(torch.tensor([[1.0, 0.05]]))[0]
    # word 0: half the samples, so its evidence is its confidence; word 1 is in every clip: no evidence
    assert abs(float(evidence[0]) - 2.5 / 3) < 1e-4 and float(evidence[1]) < 0.01
    with pytest.raises(ValueError, match="neighbour k must be an integer in"):
        NeighbourVote(vectors, groups, group_words, 5)
    with pytest.raises(ValueError, match="neighbour groups must index"):
        NeighbourVote(vectors, torch.tensor([0, 0, 1, 2]), group_words, 2)


def test_build_vocabulary_with_a_neighbour_vote():
    vectors, truth, positives = three_labelled_clusters(30, 16, seed=3, words=3)
    clips = torch.arange(len(truth)) // 10  # ten samples a clip, one word a clip
    vocabulary = build_vocabulary("verb", ["sit", "wave", "wipe"], vectors, positives, neighbour_k=7,
                                  neighbour_stride=2, groups=clips)
    assert vocabulary.readout == "neighbours" and vocabulary.neighbours.vectors.shape == (45, 16)
    assert (vocabulary.confidences(vectors).argmax(1) == truth).float().mean() > 0.95
    assert vocabulary.neighbours.vectors.dtype == torch.float32  # float16 values, computed in float32
    assert torch.equal(vocabulary.neighbours.vectors, vocabulary.neighbours.vectors.half().float())
    # a small corpus: k is capped at the samples of 4 clips (of 9 here, 10 samples each: 40)
    small = build_vocabulary("verb", ["sit", "wave", "wipe"], vectors, positives, neighbour_k=100, groups=clips)
    assert small.neighbours.k == 40 and (small.confidences(vectors).argmax(1) == truth).float().mean() > 0.95
    with pytest.raises(ValueError, match="needs the clip of each sample"):
        build_vocabulary("verb", ["sit"], vectors, positives[:, :1], neighbour_k=3)
