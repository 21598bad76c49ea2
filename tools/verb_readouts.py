#!/usr/bin/python3
"""Other read-outs of the same LSTM verb vectors, and where in a clip the verbs fail.

Runs `scripts/pretrain`'s stages up to the LSTM in WORK (each resumes from its cache: with the
shipped CNN's features and LSTM checkpoints there, nothing is trained again; in an empty WORK it
computes the features, about 17 min on 2 cores, and trains the LSTM, about 7 min), then scores held-out
verb top-1 per window (as the manifest's `verb_top1`) with:
  - the vocabulary's fitted directions, M per verb (the shipped read-out is M = 2);
  - the LSTM's temporary verb head (sigmoid of its logits; not shipped, dropped after training);
  - a k-nearest-neighbour vote over the pretraining windows' verb vectors (cosine; the score of a
    verb is the share of the k windows whose clip's captions use it);
  - a scene softmax on the verb vectors times each scene's caption-verb rates (the corpus' scene
    names; it also prints the softmax's held-out scene accuracy), and the same with the true scene
    (the ceiling of tools/verb_ceiling.py).
Then, with the shipped read-out, top-1 by the frame where the window ends, next to the scene
softmax's accuracy, the ceiling and the share of the windows' frames in the scene's `approach`
phase (meta.json) there.

  /usr/bin/python3 tools/verb_readouts.py --work data/pretrain_work --heldout data/corpus/heldout \
      [--corpus data/corpus/pretrain] [--cnn-weights models/cnn.pt] [--lstm-scene-weight 0] [--k 100,400]
"""
import argparse
import collections
import glob
import os
import sys

import torch

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from bala.perception import labels, lstm as lstm_module, pretrain  # noqa: E402
from bala.perception.vocabulary import build_vocabulary, unit  # noqa: E402


def top1(confidences, positives):
    """Per window: 1 when the most confident verb is one of its clip's caption verbs (a window whose
    clip has none of the vocabulary's verbs counts nowhere: `labelled` masks it out)."""
    best = torch.argmax(confidences, 1)
    return positives[torch.arange(len(best)), best].float()


def scene_softmax(train_vectors, train_scenes, scenes, seed=0, steps=500):
    """A linear softmax over scenes on standardised verb vectors (full batch, Adam, seeded)."""
    mean, std = train_vectors.mean(0), train_vectors.std(0) + 1e-6
    torch.manual_seed(seed)
    head = torch.nn.Linear(train_vectors.shape[1], len(scenes))
    optimizer = torch.optim.Adam(head.parameters(), lr=0.01, weight_decay=1e-4)
    x = (train_vectors - mean) / std
    for _ in range(steps):
        loss = torch.nn.functional.cross_entropy(head(x), train_scenes)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    return lambda vectors: torch.softmax(head((vectors - mean) / std), 1).detach()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--work", required=True)
    parser.add_argument("--heldout", required=True)
    parser.add_argument("--corpus", default="data/corpus/pretrain")
    parser.add_argument("--cnn-weights", default="models/cnn.pt")
    parser.add_argument("--lstm-scene-weight", type=float, default=0.0)
    parser.add_argument("--directions", default="2,4", help="M values for the fitted directions (the shipped M always)")
    parser.add_argument("--k", default="100,400", help="k values for the nearest-neighbour vote")
    parser.add_argument("--knn-strides", default="1", help="keep every s-th pretraining window as a neighbour (s values)")
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args(argv)
    config = pretrain.PretrainConfig(corpus=args.corpus, heldout=args.heldout, work=args.work, out="",
                                     cnn_weights=args.cnn_weights, threads=args.threads, progress=False,
                                     lstm_scene_weight=args.lstm_scene_weight)
    p = pretrain.Pretrainer(config)
    features, cnn_sha = p.extract_features(p.train_cnn())
    model = p.train_lstm(features, cnn_sha)
    recurrence = lstm_module.VerbRecurrence(model)
    train_vectors, train_positives, train_clips = p.vocabulary_verb_samples(features, recurrence)
    vectors, positives, clip_of = p._verb_samples(p.heldout_labels, features["heldout"], recurrence)
    words = p.verb_words
    labelled = positives.any(1)
    rows = []
    counts_m = sorted({int(x) for x in args.directions.split(",") if x} | {config.verb_directions})
    for m in counts_m:  # always the shipped M too: the table by window end uses it
        vocabulary = build_vocabulary("verb", words, train_vectors, train_positives, seed=config.seed,
                                      directions_per_word=m)
        scored = torch.zeros(len(vectors), len(words))
        scored[:, [words.index(w) for w in vocabulary.words]] = vocabulary.confidences(vectors)
        hits = top1(scored, positives)
        rows.append(("fitted directions, M = %d%s" % (m, " (shipped)" if m == config.verb_directions else ""), hits))
        if m == config.verb_directions:
            shipped = hits
    folder = os.path.join(p._stage_dir("lstm"), cnn_sha[:16])
    epochs = sorted(glob.glob(os.path.join(folder, "epoch_*.pt")))
    if not epochs:
        sys.exit("%s: no epoch_*.pt checkpoint, so no LSTM head to read out (train the LSTM in this work folder)"
                 % folder)
    state = torch.load(epochs[-1], weights_only=True)
    head = torch.nn.Linear(model.hidden, len(words))
    head.load_state_dict(state["head"])
    rows.append(("the LSTM's temporary verb head", top1(torch.sigmoid(head(vectors)).detach(), positives)))
    queries = unit(vectors)
    for stride in [int(x) for x in args.knn_strides.split(",") if x]:
        reference, votes = unit(train_vectors)[::stride], train_positives.float()[::stride]
        for k in [int(x) for x in args.k.split(",") if x]:
            scored = torch.cat([votes[(queries[i:i + 512] @ reference.t()).topk(k, 1).indices].mean(1)
                                for i in range(0, len(queries), 512)])
            rows.append(("nearest pretraining windows, k = %d, every %d" % (k, stride), top1(scored, positives)))
    scenes = sorted({c.scene for c in p.train.clips})
    rates = torch.zeros(len(scenes), len(words))
    per_scene = collections.Counter(c.scene for c in p.train.clips)
    for clip, clip_words in zip(p.train.clips, p.train_labels.words):
        used = torch.tensor(labels.verb_positives(words, clip_words), dtype=torch.float32)
        rates[scenes.index(clip.scene)] += used / per_scene[clip.scene]
    softmax = scene_softmax(train_vectors, torch.tensor([scenes.index(p.train.clips[c].scene) for c in train_clips]),
                            scenes, config.seed)(vectors)
    truth = torch.tensor([scenes.index(p.heldout.clips[c].scene) for c in clip_of])
    scene_right = (softmax.argmax(1) == truth).float()
    rows.append(("scene softmax x the scene's verb rates", top1(softmax @ rates, positives)))
    rows.append(("the true scene x its verb rates (ceiling)", top1(torch.eye(len(scenes))[truth] @ rates, positives)))
    print("held-out %s: %d clips, %d windows; scene softmax on the verb vectors names the scene in %.4f"
          % (args.heldout, len(p.heldout.clips), int(labelled.sum()), scene_right[labelled].mean()))
    for name, hits in rows:
        print("  %-44s verb top-1 %.4f" % (name, hits[labelled].mean()))
    counts = collections.Counter(clip_of)
    ends = torch.tensor([config.lstm_window + i for c in sorted(counts) for i in range(counts[c])])
    ceiling = rows[-1][1]
    # How much of each window shows the scene's walk to where its action happens (meta.json's phase).
    phases = [[f.get("phase") for f in meta["frames"]] for meta in p.heldout_labels.metas]
    approach = torch.tensor([phases[c][i:i + config.lstm_window].count("approach") / config.lstm_window
                             for c in sorted(counts) for i in range(counts[c])])
    print("by the frame where the window ends (shipped read-out; windows of %d frames at 10 Hz; %d of %d clips have "
          "an approach phase):" % (config.lstm_window, sum("approach" in f for f in phases), len(phases)))
    for low, high in [(40, 50), (50, 60), (60, 70), (70, 80), (80, 90), (90, 10 ** 6)]:
        inside = (ends >= low) & (ends < high) & labelled
        if inside.any():
            print("  frames %3d-%-4s %5d windows: verb top-1 %.4f, scene %.4f, ceiling %.4f, approach frames %.3f"
                  % (low, "" if high > 10 ** 5 else high - 1, int(inside.sum()), shipped[inside].mean(),
                     scene_right[inside].mean(), ceiling[inside].mean(), approach[inside].mean()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
