"""The offline protocol end to end on synthetic word streams, with the real BALA cores."""
import random

import pytest

from bala.evaluation.learner import BalaLearner
from bala.evaluation.metrics import auroc, forgetting, accuracy_matrix
from bala.evaluation.protocol import ProtocolParams, clip_verb_vectors, run_order
from bala.knowledge.scene_words import SceneWordsParams

SCENE_WORDS = {
    "wipe_table": (["table", "cloth", "person"], ["wipe", "clean"]),
    "open_door": (["door", "handle", "person"], ["open", "pull"]),
    "take_phone": (["phone", "table", "person"], ["take", "lift"]),
    "do_nothing": (["room", "floor", "wall"], ["stand"]),
}
DISTRACTORS = (["chair", "lamp", "window"], ["walk", "look"])
# This synthetic perception drops every verb of do_nothing in a fifth of the frames (the stand-in's
# LSTM names its verbs in every frame). With knowledge_node's shipped one-frame window each such
# frame is an empty window, which breaks the 2.5-s streak a question needs, and do_nothing is never
# asked about (README "Per-frame words, averaged scores"); a window of a few frames bridges the gaps.
SYNTHETIC_WORDS = SceneWordsParams(window=0.5)


def synthetic_clip(scene, seed, frames=60, window=5):
    rng = random.Random("%s-%d" % (scene, seed))
    nouns, verbs = SCENE_WORDS[scene]
    clip = {"clip_id": "%s-%d" % (scene, seed), "scene": scene, "frames": frames, "nouns": [], "verbs": []}
    for i in range(frames):
        chosen = [(w, rng.uniform(0.5, 0.95)) for w in nouns if rng.random() < 0.85]
        if rng.random() < 0.3:
            chosen.append((rng.choice(DISTRACTORS[0]), rng.uniform(0.2, 0.6)))
        clip["nouns"].append((list(range(len(chosen))), [w for w, _ in chosen], [c for _, c in chosen]))
        if i + 1 < window:
            clip["verbs"].append(None)
            continue
        vchosen = [(w, rng.uniform(0.5, 0.95)) for w in verbs if rng.random() < 0.8]
        if rng.random() < 0.3:
            vchosen.append((rng.choice(DISTRACTORS[1]), rng.uniform(0.2, 0.6)))
        clip["verbs"].append((list(range(len(vchosen))), [w for w, _ in vchosen], [c for _, c in vchosen]))
    return clip


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    order = ["do_nothing", "wipe_table", "open_door", "take_phone"]
    interactive = {s: [synthetic_clip(s, 200000 + i) for i in range(6)] for s in order}
    test = {s: [synthetic_clip(s, 300000 + i) for i in range(3)] for s in order}
    workdir = str(tmp_path_factory.mktemp("bala"))
    return run_order(lambda: BalaLearner(None, workdir, {"cooldown": 1.0}, SYNTHETIC_WORDS), order, interactive, test,
                     ProtocolParams(seed=1, stream="clips"))


def test_every_scene_is_learned_stably_with_few_interactions(run):
    assert [s.scene for s in run.steps] == run.order
    for step in run.steps:
        assert step.stable, step
        assert 1 <= step.interactions <= 10, step


def test_final_accuracy_and_no_forgetting(run):
    final = run.accuracy_rows[-1]
    assert set(final) == set(run.order)
    assert sum(final.values()) / len(final) >= 0.9
    _, matrix = accuracy_matrix(run.accuracy_rows)
    assert forgetting(matrix) <= 0.1


def test_unlearned_scenes_look_novel(run):
    assert run.novelty_positive and run.novelty_negative
    assert auroc(run.novelty_positive, run.novelty_negative) > 0.8



def test_a_continuous_stream_plays_the_verbs_its_lstm_gives(tmp_path):
    """stream "continuous": each clip's verbs come from make_verbs()'s stream, in the order played."""
    class Recorder:
        def __init__(self):
            self.played = []

        def clip_with_vectors(self, features):
            self.played.append(features["clip_id"])
            # the clip's own verbs and vectors: the run must equal the "clips" one
            return features["verbs"], clip_verb_vectors(features)

    order = ["do_nothing", "wipe_table"]
    interactive = {s: [synthetic_clip(s, 200000 + i) for i in range(4)] for s in order}
    test = {s: [synthetic_clip(s, 300000 + i) for i in range(2)] for s in order}
    recorders = []

    def make_verbs():
        recorders.append(Recorder())
        return recorders[-1]
    learner = lambda: BalaLearner(None, str(tmp_path), {"cooldown": 1.0})
    continuous = run_order(learner, order, interactive, test, ProtocolParams(seed=1, stream="continuous"), make_verbs)
    clips = run_order(learner, order, interactive, test, ProtocolParams(seed=1, stream="clips"))
    assert len(recorders) == 1 and len(recorders[0].played) >= 2 * (len(order) + 1)
    assert continuous.accuracy_rows == clips.accuracy_rows
    assert [s.interactions for s in continuous.steps] == [s.interactions for s in clips.steps]


def test_frames_without_evidence_are_left_out_of_the_novelty_measurement(tmp_path):
    """The first frames of a clip before its LSTM window fills show the learner nothing (no verbs,
    and nouns weigh 0): a tie for any detector. The novelty lists keep the frames with evidence;
    the _all_frames lists keep every frame after skip_s."""
    order = ["do_nothing", "wipe_table"]
    late = 40  # verbs from frame 39 on (synthetic_clip's window); the protocol scores frames from 30 (skip_s 3 s)
    interactive = {s: [synthetic_clip(s, 200000 + i, window=late) for i in range(6)] for s in order}
    test = {s: [synthetic_clip(s, 300000 + i, window=late) for i in range(2)] for s in order}
    run = run_order(lambda: BalaLearner(None, str(tmp_path), {"cooldown": 1.0, "ask_after_frames": 10}, SYNTHETIC_WORDS),
                    order, interactive, test, ProtocolParams(seed=1, stream="clips"))
    negative_plays, positive_plays = 2 + 4, 2  # after step 1: do_nothing's; after step 2: both; positives: wipe_table's
    scored = len(run.novelty_positive_all_frames) // positive_plays  # frames per clip after skip_s (float stamps: 30 or 31)
    assert scored in (30, 31) and len(run.novelty_negative_all_frames) == negative_plays * scored
    assert len(run.novelty_positive) == positive_plays * (60 - late + 1)
    assert len(run.novelty_negative) == negative_plays * (60 - late + 1)
    assert auroc(run.novelty_positive, run.novelty_negative) > 0.8


def test_a_human_act_is_an_answer_a_name_or_a_demonstration():
    from bala.evaluation.protocol import human_acts
    from bala.teachers.answers import NO, UNKNOWN, YES, Answer

    def reply(answer, name="", demonstrate=False):
        a = Answer(1)
        a.answer, a.scene_name, a.will_demonstrate = answer, name, demonstrate
        return a
    assert human_acts(reply(UNKNOWN)) == 0
    assert human_acts(reply(YES)) == 1
    assert human_acts(reply(NO)) == 1
    assert human_acts(reply(NO, "wipe_table")) == 2
    assert human_acts(reply(NO, "wipe_table", True)) == 3


def test_a_step_costs_every_answer_given_during_it(run):
    for step in run.steps:
        assert step.acts >= step.interactions  # every question was answered, names cost one act more
    assert sum(s.acts for s in run.steps) > sum(s.interactions for s in run.steps)  # a new scene is named


def test_decisions_made_without_asking_are_counted_with_their_errors(run):
    """Every frame is either asked about, waiting for an answer, undecided, or an unasked decision;
    the test passes play every learned scene's test clips (and the next scene's), 60 frames each,
    and decide most of their frames without asking, nearly always right on these separable words."""
    learning, test = run.unasked["learning"], run.unasked["test"]
    assert 0 < learning[0] and 0 <= learning[1] <= learning[0]
    played = 60 * 3 * (sum(range(1, 5)) + 3)  # rows of 1..4 learned scenes, 3 unseen-scene passes
    assert played // 2 < test[0] <= played
    assert test[1] / test[0] < 0.1
