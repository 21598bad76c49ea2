"""A recorded live run, replayed in-process: how the asking policy behaves on a live stream.

    /usr/bin/python3 tools/live_replay.py BAG [BAG ...] [--models models] [--cache build/live_replay]
                                          [--q-setting NAME=VALUE ...] [--verbose]

Run in a sourced devel space. A bag from record.launch (make e2e and make demo record one)
holds the frames the learner saw (/bala/frame) and the stand-in's ground truth (/standin/scene).
Each frame goes through the nodes' own per-message code (bala.perception.streams: cnn_node's
NounStream, lstm_node's VerbStream, streaming across clips and the walks between them, as live)
and the candidates are cached per bag and model set. The cached stream is then played into the
in-process learner (bala.evaluation.learner.BalaLearner: knowledge_node's and q_learner's cores)
with the simulated cooperator answering from the ground truth at each question's stamp after
0.5 s, as simulated_cooperator does live (walks between scenes: no answer).

The stream is the recorded one: scenes come when the recording's story showed them, whatever
this learner learns. Printed per bag: the questions (with the truth they were about), the
questions asked during walks, the questions about a scene after the next scene appeared
(re-asks), whether each scene was flagged as new before it was learned (the demo director's
rule: novelty >= 0.5 while unlearned, or a "what is it?" about it), and the clip decisions.
The bags of make e2e and make demo play the stand-in's interactive seeds (200000-), never the
test clips, so settings may be chosen with this tool."""
import argparse
import os

import torch

from bala.evaluation.cli import parse_q_settings
from bala.evaluation.live_replay import extract, replay
from bala.perception.model_files import ModelSet


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("bags", nargs="+")
    p.add_argument("--models", default="models")
    p.add_argument("--cache", default="build/live_replay")
    p.add_argument("--q-setting", action="append", default=[], metavar="NAME=VALUE")
    p.add_argument("--verbose", action="store_true", help="print every question")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    q_settings = parse_q_settings(args.q_setting)
    models = ModelSet(args.models)
    totals = {"questions": 0, "walk_questions": 0, "reasks": 0, "flag_misses": 0, "wrong_clips": 0}  # flag misses: learned scenes never flagged as new
    for bag in args.bags:
        data = extract(bag, models, args.cache)
        run = replay(data, os.path.join(args.models, "knowledge.db"), os.path.join(args.cache, "work"), q_settings,
                     args.verbose)
        print("%s: %d questions (%d during walks, %d unanswered); per scene %s" % (
            os.path.basename(bag), run["questions"], run["walk_questions"], run["no_answer"], run["per_scene"]))
        print("  asked again after the next scene appeared: %s" % run["reasks_after_next"])
        print("  flagged as new before learned: %s" % run["flagged"])
        print("  learned %s; known clips right %.2f of %d; wrong %s" % (
            run["learned"], run["known_clip_accuracy"], run["known_clips"], run["wrong_clips"]))
        totals["questions"] += run["questions"]
        totals["walk_questions"] += run["walk_questions"]
        totals["reasks"] += sum(run["reasks_after_next"].values())
        totals["flag_misses"] += sum(1 for s in run["learned"] if not run["flagged"].get(s))
        totals["wrong_clips"] += len(run["wrong_clips"])
    print("total: %s" % totals)


if __name__ == "__main__":
    main()
