"""A recorded live run, replayed in-process: how the learner and its asking policy behave on
the live stream (tools/live_replay.py is the command).

A bag from record.launch (make e2e and make demo record one) holds the frames the learner saw
(/bala/frame) and the stand-in's ground truth (/standin/scene). extract() sends each frame
through the nodes' own per-message code (bala.perception.streams: cnn_node's NounStream,
lstm_node's VerbStream, one stream across clips and the walks between them, as live) and caches
the candidates per bag and model set. replay() plays them into the in-process learner
(bala.evaluation.learner.BalaLearner: knowledge_node's and q_learner's cores) with the simulated
cooperator answering from the ground truth at each question's stamp after ANSWER_DELAY_S, as
simulated_cooperator does live (during walks between scenes: no answer). Ground truth reaches
the cooperator and the figures only, never the learner.

The stream is the recorded one: scenes come when the recording's story showed them, whatever
this learner learns."""
import hashlib
import json
import os
import sys

import numpy as np
import torch

from bala.demo.tracking import NewSceneFlags, RunTracker
from bala.evaluation.learner import BalaLearner
from bala.evaluation.protocol import teacher_question
from bala.perception.lstm import SETTLE_DEFAULTS, SettleRestart
from bala.perception.streams import NounStream, VerbStream
from bala.teachers.answers import ANSWER_NAMES
from bala.teachers.simulated import TRANSITION_PHASE, GroundTruthHistory, SimulatedCooperator, performed_scene

ANSWER_DELAY_S = 0.5   # the cooperator's response time in the recorded runs
NOVELTY_FLAG = 0.5     # the demo story's novelty_threshold (config/demo.yaml)


def extract(bag_path, models, cache_dir):
    """The bag's frames through cnn_node's and lstm_node's stream code -> a list of
    (stamp, noun candidates, verb candidates or None) and the ground truth, cached."""
    key = hashlib.sha256("|".join([os.path.abspath(bag_path), str(os.path.getsize(bag_path)), models.id("cnn"),
                                   models.id("lstm"), models.id("nouns"), models.id("verbs"),
                                   "settle %r" % sorted(SETTLE_DEFAULTS.items()), "verb vectors"]).encode()).hexdigest()[:16]
    path = os.path.join(cache_dir, "%s-%s.json" % (os.path.basename(bag_path), key))
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    import rosbag  # ROS only for reading the bag
    nouns, verbs = NounStream(models), VerbStream(models, settle=SettleRestart())  # lstm_node's defaults
    frames, truth = [], []
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/bala/frame", "/standin/scene"]):
            stamp = msg.header.stamp.to_sec()
            if topic == "/standin/scene":
                truth.append((stamp, msg.scene, msg.clip_id, msg.phase))
                continue
            rgb = np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.width, 3)
            with torch.no_grad():
                vector, ids, words, confidences = nouns.process(rgb)
                verb = verbs.push(stamp, vector)
            frames.append((stamp, (list(ids), list(words), [float(c) for c in confidences]),
                           None if verb is None else (list(verb[1]), list(verb[2]), [float(c) for c in verb[3]]),
                           None if verb is None else [float(v) for v in verb[0]]))
            if len(frames) % 200 == 0:
                print("  %s: %d frames" % (os.path.basename(bag_path), len(frames)), file=sys.stderr)
    frames.sort(key=lambda f: f[0])
    truth.sort(key=lambda t: t[0])
    data = {"bag": bag_path, "frames": frames, "truth": truth}
    os.makedirs(cache_dir, exist_ok=True)
    with open(path + ".tmp", "w") as f:
        json.dump(data, f)
    os.replace(path + ".tmp", path)
    return json.loads(json.dumps(data))  # as a cached extract reads (lists, not tuples)


def replay(data, graph_db, workdir, q_settings, verbose=False, words_params=None):
    """Plays one extracted stream into a fresh learner; returns the run's figures.
    words_params: knowledge_node's SceneWordsParams (None: its defaults)."""
    learner = BalaLearner(graph_db, workdir, q_settings, words_params)
    cooperator = SimulatedCooperator()
    history = GroundTruthHistory(horizon_s=1e6)
    tracker = RunTracker()
    truth = data["truth"]
    ti = 0
    pending = []            # (due, question dict, truth at its stamp)
    questions = []          # (question stamp, truth scene, truth phase, proposed scene or "?", answer, named scene)
    flags = NewSceneFlags(NOVELTY_FLAG)
    first_seen = {}         # scene -> stamp of its first non-walk truth
    try:
        for stamp, nouns, verbs, verb_vector in data["frames"]:
            while ti < len(truth) and truth[ti][0] <= stamp:
                s, scene, clip_id, phase = truth[ti]
                history.add(s, scene, clip_id, phase)
                tracker.on_truth(s, scene, clip_id, phase)
                if phase != TRANSITION_PHASE:
                    first_seen.setdefault(scene, s)
                ti += 1
            keep = []
            for due, q, at in pending:
                if due > stamp:
                    keep.append((due, q, at))
                    continue
                reply = cooperator.answer(teacher_question(q), at)
                learner.answer(q, reply, due)
                questions.append((q["stamp"], at[0] if at else None, at[2] if at else None,
                                  q["proposed_scene"] or "?", ANSWER_NAMES[reply.answer], reply.scene_name))
                if verbose:
                    print("    t=%7.1f  %-36s truth %-14s %-9s -> %s %s" % (
                        q["stamp"] - data["frames"][0][0], q["text"][:36], at[0] if at else "-",
                        at[2] if at else "-", ANSWER_NAMES[reply.answer], reply.scene_name))
            pending = keep
            known_before = set(learner.scenes())
            for belief in learner.frame(stamp, nouns, verbs, verb_vector):
                tracker.on_belief(stamp, belief["scenes"], belief["confidences"], belief["novelty"], belief["decision"])
                now = history.at(stamp)
                if now:
                    flags.on_belief(performed_scene(now[0], now[2]), known_before, belief["novelty"])
                q = belief["question"]
                if q is not None:
                    at = history.at(q["stamp"])
                    asked_about = performed_scene(at[0], at[2]) if at else None
                    if asked_about:
                        flags.on_question(asked_about, q["proposed_scene"], tracker.learned_before(asked_about, q["stamp"]))
                    pending.append((stamp + ANSWER_DELAY_S, q, at))
        tracker.finish(data["frames"][-1][0])
        learned = learner.scenes()
    finally:
        learner.close()
    order = sorted(first_seen, key=first_seen.get)
    known = tracker.known_clips()
    return {"question_list": questions, "first_seen": first_seen, "questions": len(questions),
            "walk_questions": sum(1 for q in questions if q[2] == TRANSITION_PHASE or q[1] is None),
            "no_answer": sum(1 for q in questions if q[4] == "UNKNOWN"),
            "per_scene": {s: sum(1 for q in questions if q[1] == s and q[2] != TRANSITION_PHASE) for s in order},
            "flagged": {s: flags.flagged.get(s, "") for s in order},
            "learned": learned,
            "known_clip_accuracy": RunTracker.accuracy(known), "known_clips": len(known),
            "wrong_clips": [(c.scene, c.decision) for c in known if c.decision != c.scene]}


def story_checks(run, first=("do_nothing", "wipe_table"), next_scene="open_door", novel="take_phone"):
    """The e2e test's paper-figure checks on a replayed run of the demo story (test/integration):
    questions before `next_scene` first appeared (phase 1, walks included; target <= 10), questions
    asked while one of the `first` scenes was performed after it (a question during a walk is
    about no scene: the demo director counts it "(between scenes)", and so does the test; target
    0), and whether `novel` was flagged as new."""
    start = run["first_seen"].get(next_scene, float("inf"))
    questions = run["question_list"]
    return {"phase1": sum(1 for q in questions if q[0] < start),
            "asked_again": sum(1 for q in questions
                               if q[0] >= start and performed_scene(q[1], q[2]) in first),
            "flagged": bool(run["flagged"].get(novel))}

