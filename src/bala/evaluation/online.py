"""The offline protocol through ROS (issue 7, "online agreement"), so that the offline harness
is known to measure the real system.

The same protocol code (bala.evaluation.protocol.run_protocol) drives a LivePlayer instead of
the in-process StreamPlayer: each clip is the stand-in's performance of the very (scene, seed)
of the exported corpora, watched by the running nodes (frame_capture, cnn_node, lstm_node,
knowledge_node, q_learner) from the head camera; the simulated cooperator answers from the
stand-in's ground truth, and is told to answer nothing (UNKNOWN, which changes nothing)
during test passes, as offline learning is frozen there. Decisions, questions and novelty
come from /bala/belief and /bala/interactions only."""
import json
import os
import time

import numpy as np
import rospy
from std_srvs.srv import SetBool

from bala.demo.stage import LiveStage
from bala.evaluation import metrics as m
from bala.evaluation.protocol import ProtocolParams, run_protocol
from bala.evaluation.runner import scene_orders


class LivePlayer:
    """player.play(clip, learning) of the protocol, played by the stand-in and the nodes.
    clip: a dict with "scene" and "seed"."""

    def __init__(self, stage, set_answering, params, settle_s=1.0):
        self.stage = stage
        self.set_answering = set_answering
        self.params = params
        self.settle_s = settle_s  # answers are logged after the cooperator's delay
        self.answering = None
        self.clips = []

    def play(self, clip, learning=True):
        if learning != self.answering:
            self.set_answering(learning)
            self.answering = learning
        record = self.stage.show(clip["scene"], clip["seed"])
        if record is None:
            raise RuntimeError("the stand-in did not perform %s (seed %d)" % (clip["scene"], clip["seed"]))
        rospy.sleep(self.settle_s)
        with self.stage.lock:
            asked = [{"id": msg.question_id, "proposed_scene": msg.proposed_scene}
                     for stamp, _, msg in self.stage.tracker.interactions if record.start <= stamp <= record.end]
        novelty = [b[2] for b in record.beliefs if b[0] >= record.start + self.params.skip_s]
        self.clips.append({"scene": clip["scene"], "seed": clip["seed"], "learning": learning,
                           "decision": record.decision, "questions": len(asked)})
        rospy.loginfo("online_evaluation: %s seed %d (%s) -> %s, %d questions", clip["scene"], clip["seed"],
                      "learning" if learning else "test", record.decision, len(asked))
        return record.decision, asked, novelty


def clips_by_scene(corpus, scenes, limit=0):
    """{scene: [{"scene", "seed"}]} in seed order, as the offline evaluation picks them."""
    chosen = {}
    for scene in scenes:
        of_scene = sorted((c for c in corpus.clips if c.scene == scene), key=lambda c: c.seed)
        chosen[scene] = [{"scene": c.scene, "seed": c.seed} for c in (of_scene[:limit] if limit else of_scene)]
    return chosen



def compare_with_offline(result, offline_file, n, order_index):
    """Adds the offline BALA run of the same order (an n-scene results file of scripts/evaluate,
    e.g. results/eval.json) and the agreement to result."""
    with open(offline_file) as f:
        run = json.load(f)
    if len(run.get("scenes", [])) != n:
        raise ValueError("%s is not a %d-scene run (run make eval first)" % (offline_file, n))
    offline = run["methods"]["bala"]
    offline_acc = offline["acc_per_order"][order_index]
    result["offline"] = {"file": offline_file, "acc%d" % n: offline_acc,
                         "cost%d" % n: offline["cost_per_order"][order_index],
                         "acc%d_mean" % n: offline["acc%d" % n][0]}
    result["agreement"] = m.agreement(result["acc%d" % n], offline_acc)
    return result


def run_online(interactive, test, scenes, order_index, orders, seed, out_file, offline_file=""):
    """Runs one order of the protocol live; writes and returns the result dict."""
    params = ProtocolParams(seed=seed + order_index)
    order = scene_orders(scenes, orders, seed)[order_index]
    stage = LiveStage(params.skip_s)
    stage.wait_ready()
    answering_name = rospy.get_param("~answering_service", "simulated_cooperator/set_answering")
    rospy.wait_for_service(answering_name, timeout=60)
    answering = rospy.ServiceProxy(answering_name, SetBool)
    player = LivePlayer(stage, lambda on: answering(on), params)
    started = time.monotonic()
    run = run_protocol(player, order, interactive, test, params, test_every_step=False)
    n = len(scenes)
    result = {"order": order, "order_index": order_index, "seed": params.seed,
              "acc%d" % n: float(np.mean(list(run.accuracy_rows[-1].values()))),
              "cost%d" % n: m.cost({s.scene: s.interactions for s in run.steps}),
              "steps": [vars(s) for s in run.steps], "final_decisions": run.final_decisions,
              "clips": player.clips, "wall_seconds": time.monotonic() - started}
    if offline_file and os.path.exists(offline_file):
        compare_with_offline(result, offline_file, n, order_index)
    os.makedirs(os.path.dirname(os.path.abspath(out_file)), exist_ok=True)
    with open(out_file, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    return result


def main():
    """Private parameters: ~interactive and ~test (corpus folders whose index.json names the
    clips' scenes and seeds), ~scenes ("paper4", "all" or a list), ~orders and ~seed (the
    offline evaluation's, to replay its order ~order_index), ~interactive_clips and
    ~test_clips (0 = all), ~out (result file), ~offline (the offline eval.json to compare)."""
    from bala.evaluation.cli import PAPER_SCENES
    from bala.perception.corpus import Corpus

    folders = {name: rospy.get_param("~" + name, "") for name in ("interactive", "test")}
    missing = [name for name, folder in folders.items() if not folder]
    if missing:
        raise SystemExit("online_evaluation: set ~%s (corpus folders exported by the stand-in, as for make eval)"
                         % " and ~".join(missing))
    interactive_corpus = Corpus(folders["interactive"])
    test_corpus = Corpus(folders["test"])
    scenes = rospy.get_param("~scenes", "paper4")
    if scenes == "paper4":
        scenes = PAPER_SCENES
    elif scenes == "all":
        scenes = sorted(set(c.scene for c in test_corpus.clips))
    elif isinstance(scenes, str):
        scenes = [s.strip() for s in scenes.split(",") if s.strip()]
    interactive = clips_by_scene(interactive_corpus, scenes, rospy.get_param("~interactive_clips", 0))
    test = clips_by_scene(test_corpus, scenes, rospy.get_param("~test_clips", 0))
    result = run_online(interactive, test, scenes, rospy.get_param("~order_index", 0), rospy.get_param("~orders", 5),
                        rospy.get_param("~seed", 0), rospy.get_param("~out", "results/eval_online.json"),
                        rospy.get_param("~offline", ""))
    n = len(scenes)
    line = "online_evaluation: Acc%d %.4f, Cost%d %.1f over order %s" % (n, result["acc%d" % n], n,
                                                                        result["cost%d" % n], result["order"])
    if "agreement" in result:
        line += "; offline Acc%d of the same order %.4f (difference %.4f, %s)" % (
            n, result["offline"]["acc%d" % n], result["agreement"]["acc_difference"],
            "within 0.05" if result["agreement"]["within_0.05"] else "NOT within 0.05")
    print(line)
