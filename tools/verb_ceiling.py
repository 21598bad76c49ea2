#!/usr/bin/python3
"""Ceiling of held-out verb top-1 on a corpus' captions: a perfect scene recogniser that names,
for every window of a held-out clip, the verb most often in its scene's training captions.

Top-1 counts a window right when the named verb is among the clip's caption verbs, and a clip's
five captions do not always use its scene's most frequent verb, so even perfect recognition
stays below 1. Prints the ceiling per clip and per window (as scripts/pretrain counts windows).

  /usr/bin/python3 tools/verb_ceiling.py [--corpus data/corpus/pretrain] [--heldout data/corpus/heldout]
"""
import argparse
import collections
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from bala.perception import labels  # noqa: E402
from bala.perception.corpus import Corpus  # noqa: E402
from bala.perception.pretrain import CorpusLabels, PretrainConfig  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--corpus", default="data/corpus/pretrain")
    parser.add_argument("--heldout", default="data/corpus/heldout")
    args = parser.parse_args(argv)
    defaults = PretrainConfig(corpus="", heldout="")
    train, heldout = Corpus(args.corpus), Corpus(args.heldout)
    train_words = CorpusLabels(train, False).words
    heldout_words = CorpusLabels(heldout, False).words
    verbs, _ = labels.frequent_words(train_words, "verbs", defaults.min_word_clips)
    counts = collections.defaultdict(collections.Counter)
    for clip, words in zip(train.clips, train_words):
        counts[clip.scene].update(v for v in words.verbs if v in verbs)
    clips = clip_hits = windows = window_hits = 0
    for clip, words in zip(heldout.clips, heldout_words):
        # ties by name: a caption's verbs are a set, whose order changes with Python's hash seed
        named = min(counts[clip.scene].items(), key=lambda item: (-item[1], item[0]))[0]
        hit = named in words.verbs
        count = max(0, clip.frames - defaults.lstm_window + 1)
        clips, clip_hits = clips + 1, clip_hits + hit
        windows, window_hits = windows + count, window_hits + hit * count
    print("verb top-1 ceiling: %.4f per clip (%d clips), %.4f per window (%d windows of %d frames)"
          % (clip_hits / clips, clips, window_hits / windows, windows, defaults.lstm_window))
    return 0


if __name__ == "__main__":
    sys.exit(main())
