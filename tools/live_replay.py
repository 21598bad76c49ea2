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
this learner learns. Printed per bag: the questions (with the truth they were about; all of them
with --verbose), those asked during walks, the e2e test's paper-figure checks
(live_replay.story_checks), which scenes were flagged as new before they were learned (the demo
director's rule, bala.demo.tracking.NewSceneFlags), and the clip decisions; then the mean over the
bags (README "Asking on a live stream").
The bags of make e2e and make demo play the stand-in's interactive seeds (200000-), never the
test clips, so settings may be chosen with this tool."""
import argparse
import os

import torch

from bala.evaluation.cli import parse_q_settings, parse_words_settings
from bala.knowledge.scene_words import SceneWordsParams
from bala.evaluation.live_replay import extract, replay, story_checks
from bala.perception.model_files import ModelSet


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("bags", nargs="+")
    p.add_argument("--models", default="models")
    p.add_argument("--cache", default="build/live_replay")
    p.add_argument("--q-setting", action="append", default=[], metavar="NAME=VALUE")
    p.add_argument("--words-setting", action="append", default=[], metavar="NAME=VALUE",
                   help="a knowledge_node parameter (window, min_score, ...), as scripts/evaluate's")
    p.add_argument("--verbose", action="store_true", help="print every question")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    q_settings = parse_q_settings(args.q_setting)
    words_params = SceneWordsParams(**parse_words_settings(args.words_setting))
    models = ModelSet(args.models)
    runs = []
    for bag in args.bags:
        data = extract(bag, models, args.cache)
        run = replay(data, os.path.join(args.models, "knowledge.db"), os.path.join(args.cache, "work"), q_settings,
                     args.verbose, words_params)
        checks = story_checks(run)
        runs.append((run, checks))
        print("%s: %d questions (%d during walks, %d unanswered); per scene %s" % (
            os.path.basename(bag), run["questions"], run["walk_questions"], run["no_answer"], run["per_scene"]))
        print("  e2e checks: phase 1 %d questions, %d later about do_nothing/wipe_table, take_phone %s" % (
            checks["phase1"], checks["asked_again"], "flagged as new" if checks["flagged"] else "not flagged"))
        print("  flagged as new before learned: %s" % run["flagged"])
        print("  learned %s; known clips right %.2f of %d; wrong %s" % (
            run["learned"], run["known_clip_accuracy"], run["known_clips"], run["wrong_clips"]))
    n = float(len(runs))
    print("mean over %d runs: phase 1 %.1f questions (%d runs <= 10), %.1f later about do_nothing/wipe_table "
          "(%d runs with 0), take_phone flagged in %d, %.1f questions per run, %.1f during walks" % (
              n, sum(c["phase1"] for _, c in runs) / n, sum(c["phase1"] <= 10 for _, c in runs),
              sum(c["asked_again"] for _, c in runs) / n, sum(c["asked_again"] == 0 for _, c in runs),
              sum(c["flagged"] for _, c in runs), sum(r["questions"] for r, _ in runs) / n,
              sum(r["walk_questions"] for r, _ in runs) / n))


if __name__ == "__main__":
    main()
