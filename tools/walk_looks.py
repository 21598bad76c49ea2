"""Why a walk looks new live: the LSTM's verbs and verb vectors per ground-truth phase of recorded runs.

    /usr/bin/python3 tools/walk_looks.py BAG [BAG ...] [--models models] [--cache build/live_replay]
                                         [--first-seconds 55]

Run in a sourced devel space, on bags of make e2e or make demo (record.launch). Each bag's frames
go through cnn_node's and lstm_node's stream code as in tools/live_replay.py (sharing its cache).
Frames are grouped by the stand-in's ground truth: "transition" (the walk between two scenes),
"approach" (a scene's own first walk) and each scene's other phases
(bala.evaluation.live_replay.walk_looks). Printed:
  * per group, the verbs most often among the LSTM's top 3 (share of the group's frames);
  * per (scene, phase) shown both in the story's first --first-seconds (phase 1 of the e2e story,
    where the first scenes are learned) and later, how far a later frame's verb vector lies from
    the nearest first-phase vector of the same (scene, phase): the share within q_learner's
    memory_near (0.1, where the episodic memory calls a frame remembered), within 0.2, and the
    median cosine distance. The two walk phases are pooled per scene walked to ("walk to X").
The episodic memory can make a look familiar only if later frames of it come back near the
remembered ones (README "Live end to end")."""
import argparse

import numpy as np
import torch

from bala.evaluation.live_replay import extract, walk_looks
from bala.perception.model_files import ModelSet


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("bags", nargs="+")
    p.add_argument("--models", default="models")
    p.add_argument("--cache", default="build/live_replay")
    p.add_argument("--first-seconds", type=float, default=55.0,
                   help="the story's first phase, whose vectors count as remembered, s (e2e phase 1 ends at about 58 s)")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    models = ModelSet(args.models)
    verbs, distances = walk_looks([extract(bag, models, args.cache) for bag in args.bags], args.first_seconds)
    print("LSTM verbs among the top 3, share of the group's frames:")
    for group, (n, words) in sorted(verbs.items(), key=lambda item: -item[1][0]):
        print("  %-12s %5d frames: %s" % (group, n, ", ".join("%s %.2f" % (w, c / n) for w, c in words.most_common(6))))
    print("later frames against the first %.0f s of the same (scene, phase): within 0.1 / within 0.2 / median distance"
          % args.first_seconds)
    for key in sorted(distances):
        d = distances[key]
        print("  %-28s %5d frames: %.2f / %.2f / %.3f" % ("%s %s" % key, len(d), (d < 0.1).mean(), (d < 0.2).mean(),
                                                           float(np.median(d))))


if __name__ == "__main__":
    main()
