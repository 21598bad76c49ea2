"""Training and evaluation labels derived from a corpus: caption words and per-frame nouns.

Caption words are lemmas from bala.text.caption_words, united over a clip's captions.

CNN classes (the temporary head): the clip's caption verbs (what the person does, see
cnn_targets) and the nouns that the corpus reports per frame in `visible`
(objects and people in view, fraction of the image's pixels). A class is positive in a frame when
its fraction is >= min_visible; a noun the frame does not report counts as not in view (the
exporter reports each scene's own nouns; without that assumption no class would ever see a
negative). A clip without `visible` (an imported MSVD corpus) falls back to its caption nouns,
for every frame.

Which samples a vocabulary word describes (prototypes, calibration, metrics):
  noun w in a frame: w is in the clip's caption nouns and, where the frame reports w's visibility,
                     w is in view (>= min_visible); or w is reported in view though no caption names it;
  verb w in a window of a clip: w is in the clip's caption verbs.
"""
import collections

from bala import text


class ClipWords:
    """Caption lemmas of one clip."""

    def __init__(self, captions):
        nouns, verbs = set(), set()
        for caption in captions:
            caption_nouns, caption_verbs = text.caption_words(caption)
            nouns.update(caption_nouns)
            verbs.update(caption_verbs)
        self.nouns = nouns
        self.verbs = verbs


def frame_visibility(meta):
    """Per-frame dicts noun -> visible fraction (empty dicts where the corpus has none)."""
    return [dict(frame.get("visible") or {}) for frame in meta["frames"]]


def frequent_words(clip_words, attribute, min_clips):
    """Words of `attribute` ('nouns' or 'verbs') in at least min_clips clips, sorted; and their clip counts."""
    counts = collections.Counter()
    for words in clip_words:
        counts.update(getattr(words, attribute))
    words = sorted(w for w, c in counts.items() if c >= min_clips)
    return words, [counts[w] for w in words]


def cnn_classes(visibilities, clip_words, min_clips):
    """The CNN head's classes: nouns reported in `visible` anywhere, else frequent caption nouns."""
    reported = sorted({noun for clip in visibilities for frame in clip for noun in frame})
    if reported:
        return reported, "visible"
    return frequent_words(clip_words, "nouns", min_clips)[0], "captions"


def cnn_targets(classes, visibility, words, min_visible, action_verbs=()):
    """(targets, mask) lists of 0/1 floats over classes (then action_verbs) for one frame.

    action_verbs: extra head classes, positive when the clip's captions use the verb. Objects in
    view alone barely tell scenes apart (the room's objects are in view in nearly every scene),
    so without them the temporary head teaches the CNN little about what the person does.

    The mask is all ones today; it stays in the training loss so that a corpus with explicitly
    unknown labels can be supported by changing only this function."""
    verbs = [1.0 if v in words.verbs else 0.0 for v in action_verbs]
    if not visibility:
        targets = [1.0 if c in words.nouns else 0.0 for c in classes]
    else:
        targets = [1.0 if visibility.get(c, 0.0) >= min_visible else 0.0 for c in classes]
    return targets + verbs, [1.0] * (len(classes) + len(verbs))


def noun_positives(vocabulary_words, visibility, words, min_visible):
    """0/1 list over vocabulary_words: which nouns describe this frame (module docstring)."""
    result = []
    for w in vocabulary_words:
        if w in visibility:
            result.append(visibility[w] >= min_visible)
        else:
            result.append(w in words.nouns)
    return result


def verb_positives(vocabulary_words, words):
    return [w in words.verbs for w in vocabulary_words]
