#!/usr/bin/python3
"""rostest for q_learner: learns two synthetic scenes from a ground-truth teacher within a few
interactions and then stops asking; a bad /bala/label is refused and changes nothing; a teacher
that never answers changes nothing and the beliefs keep their rate; after kill -9 the respawned
q_learner still has every learned scene; non-finite verb vectors cost their frames' memory
signal, not the beliefs; a misspelt private parameter, or a setting out of its range or of the
wrong kind, stops the node with its name; a memory that fails its checks stops the node naming
the file, is left untouched, and repair_memory then recovers every scene."""
import os
import random
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import threading
import time
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospy
import rostest

from bala.msg import FeatureVector, SceneBelief, SceneEvent, SceneWords
from bala.srv import AskHuman, AskHumanResponse, Forget, Label, ListScenes, Reset
from std_srvs.srv import Trigger

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import run_to_exit  # noqa: E402

NOUN, VERB, ASSOCIATED = SceneWords.NOUN, SceneWords.VERB, SceneWords.ASSOCIATED
# (id, lemma, kind, weight): the knowledge node's bag of words for each synthetic scene.
SCENES = {
    "wipe_table": [(1, "person", NOUN, 1.0), (2, "table", NOUN, 0.9), (3, "cloth", NOUN, 0.8),
                   (10, "wipe", VERB, 1.0), (11, "clean", VERB, 0.7), (20, "sponge", ASSOCIATED, 0.6)],
    "do_nothing": [(1, "person", NOUN, 1.0), (2, "table", NOUN, 0.8), (5, "chair", NOUN, 0.7),
                   (12, "stand", VERB, 0.9), (13, "sit", VERB, 0.6), (22, "room", ASSOCIATED, 0.5)],
    "take_phone": [(1, "person", NOUN, 1.0), (8, "phone", NOUN, 0.9), (9, "hand", NOUN, 0.7),
                   (16, "take", VERB, 1.0), (17, "pick", VERB, 0.7), (24, "call", ASSOCIATED, 0.5)],
}
NODE = "/bala/q_learner"
# lstm_node's 80-d verb vector for each scene: one direction each (the episodic memory's input).
DIRECTION = {"wipe_table": 0, "do_nothing": 1, "take_phone": 2, "unseen": 3}


class Player(threading.Thread):
    """Publishes /bala/words at 10 Hz: the current scene's words with noisy weights, blended
    over one second into the next scene (like a sliding bag-of-words window), each just after a
    /bala/verb_vector with the same stamp (the scene's direction, blended alike, plus noise)."""

    def __init__(self):
        super().__init__(daemon=True)
        self.pub = rospy.Publisher("/bala/words", SceneWords, queue_size=10)
        self.vector_pub = rospy.Publisher("/bala/verb_vector", FeatureVector, queue_size=10)
        self.vector_scene = None  # set: publish this scene's direction whatever is played
        self.poison_vectors = False  # True: every verb vector holds a NaN
        self.lock = threading.Lock()
        self.scene, self.previous, self.blend = "wipe_table", None, 1.0
        self.switched_at = time.monotonic()
        self.published = 0
        self.rng = random.Random(5)

    def play(self, scene):
        with self.lock:
            if scene != self.scene:
                self.previous, self.scene, self.blend = self.scene, scene, 0.0
                self.switched_at = time.monotonic()

    def truth(self):
        with self.lock:
            return self.scene

    def settled(self):
        """The window has slid fully into the current scene."""
        with self.lock:
            return time.monotonic() - self.switched_at > 1.5

    def message(self):
        with self.lock:
            self.blend = min(1.0, self.blend + 0.1)
            parts = [(self.scene, self.blend)] + ([(self.previous, 1.0 - self.blend)] if self.previous else [])
        words = {}
        for scene, share in parts:
            for wid, lemma, kind, weight in SCENES[scene]:
                w = max(0.0, min(1.0, (weight + self.rng.uniform(-0.1, 0.1)) * share))
                if w > 0 and (wid not in words or words[wid][2] < w):
                    words[wid] = (lemma, kind, w)
        msg = SceneWords()
        now = rospy.Time.now()
        vector = [self.rng.uniform(-0.02, 0.02) for _ in range(80)]
        with self.lock:
            override, poison = self.vector_scene, self.poison_vectors
        for scene, share in ([(override, 1.0)] if override else parts):
            vector[DIRECTION[scene]] += share
        if poison:
            vector[7] = float("nan")
        self.vector_pub.publish(FeatureVector(header=rospy.Header(stamp=now), model="test", data=vector))
        msg.header.stamp = now
        msg.window_start, msg.window_end = now - rospy.Duration(1.0), now
        ids = sorted(words)
        msg.ids = ids
        msg.words = [words[i][0] for i in ids]
        msg.kinds = bytes(words[i][1] for i in ids)  # rospy: uint8[] is bytes
        msg.weights = [words[i][2] for i in ids]
        return msg

    def run(self):
        rate = rospy.Rate(10)
        while not rospy.is_shutdown():
            self.pub.publish(self.message())
            self.published += 1
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                return


class Teacher:
    """Serves /bala/ask_human from the player's ground truth, or hangs (a person who is not there)."""

    def __init__(self, player):
        self.player = player
        self.lock = threading.Lock()
        self.questions = []  # (time, request, truth)
        self.hang = False
        self.srv = rospy.Service("/bala/ask_human", AskHuman, self.handle)

    def handle(self, req):
        truth = self.player.truth()
        with self.lock:
            self.questions.append((time.monotonic(), req, truth))
            hang = self.hang
        if hang:
            # A real answer, but long after the learner stopped waiting: it must be refused.
            time.sleep(req.timeout + 3.0)
            return AskHumanResponse(question_id=req.question_id, answer=AskHumanResponse.NO, scene_name=truth)
        if req.proposed_scene == truth:
            return AskHumanResponse(question_id=req.question_id, answer=AskHumanResponse.YES)
        return AskHumanResponse(question_id=req.question_id, answer=AskHumanResponse.NO, scene_name=truth)

    def count(self):
        with self.lock:
            return len(self.questions)


class Recorder:
    def __init__(self, topic, msg_type):
        self.lock = threading.Lock()
        self.items = []
        self.sub = rospy.Subscriber(topic, msg_type, self.callback, queue_size=100)

    def callback(self, msg):
        with self.lock:
            self.items.append((time.monotonic(), msg))

    def since(self, t0):
        with self.lock:
            return [m for t, m in self.items if t >= t0]


def scenes_now(timeout=10.0):
    rospy.wait_for_service("/bala/list_scenes", timeout=timeout)
    res = rospy.ServiceProxy("/bala/list_scenes", ListScenes)()
    return {name: (i, p, n, s) for name, i, p, n, s in
            zip(res.scenes, res.interactions, res.positives, res.negatives, res.stable)}


def node_pid():
    uri = rosnode.get_api_uri(rosgraph.Master("/test_q_learner"), NODE, skip_cache=True)
    if not uri:
        return None
    try:
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/test_q_learner")
        return pid if code == 1 else None
    except (OSError, xmlrpc.client.Error):
        return None


class TestQLearner(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_q_learner")
        cls.player = Player()
        cls.teacher = Teacher(cls.player)
        cls.beliefs = Recorder("/bala/belief", SceneBelief)
        cls.events = Recorder("/bala/scene_events", SceneEvent)
        scenes_now(timeout=30.0)
        cls.player.start()

    @classmethod
    def tearDownClass(cls):
        path = rospy.get_param(NODE + "/database_path", "")
        if "/bala_test/" in path:
            for suffix in ("", "-wal", "-shm"):
                if os.path.exists(path + suffix):
                    os.remove(path + suffix)

    def alternate(self, seconds, until=None, each=4.0):
        """Plays wipe_table and do_nothing in turn, `each` seconds per scene."""
        start = time.monotonic()
        order = ["wipe_table", "do_nothing"]
        while time.monotonic() - start < seconds:
            self.player.play(order[int((time.monotonic() - start) // each) % 2])
            if until and until():
                return True
            time.sleep(0.05)
        return False

    def test_1_learns_two_scenes_then_stops_asking(self):
        def both_stable():
            scenes = scenes_now()
            return all(name in scenes and scenes[name][3] for name in ("wipe_table", "do_nothing"))
        self.assertTrue(self.alternate(60.0, until=both_stable), "not both stable in 60 s: %s" % scenes_now())
        learned_with = self.teacher.count()
        self.assertLessEqual(learned_with, 10, "took %d interactions" % learned_with)
        self.assertGreaterEqual(learned_with, 2)
        # Then it recognises both for the rest of the run without asking.
        t0 = time.monotonic()
        published0 = self.player.published
        correct = counted = 0
        end = t0 + 12.0
        while time.monotonic() < end:
            self.player.play(["wipe_table", "do_nothing"][int((time.monotonic() - t0) // 4.0) % 2])
            time.sleep(0.1)
            if self.player.settled():
                latest = self.beliefs.since(time.monotonic() - 0.15)
                if latest:
                    counted += 1
                    correct += latest[-1].decision == self.player.truth()
        self.assertEqual(self.teacher.count(), learned_with, "asked again after both scenes were stable")
        self.assertGreater(counted, 50)
        self.assertGreaterEqual(correct, 0.9 * counted, "%d of %d decisions right" % (correct, counted))
        beliefs = len(self.beliefs.since(t0))
        published = self.player.published - published0
        self.assertGreaterEqual(beliefs, published - 3, "a belief for every words message")
        learned = [e for e in self.events.since(0) if e.event == SceneEvent.LEARNED]
        self.assertEqual(sorted(e.scene_name for e in learned), ["do_nothing", "wipe_table"])
        wipe = [e for e in learned if e.scene_name == "wipe_table"][0]
        self.assertIn("wipe", wipe.words, "the scene event names the rewarded words")

    def test_2_bad_label_is_refused_and_changes_nothing(self):
        before = scenes_now()
        label = rospy.ServiceProxy("/bala/label", Label)
        for bad in ["Wipe-Table!", "", "x" * 65, " leading", "caf\u00e9"]:
            res = label(bad)
            self.assertFalse(res.success, bad)
            self.assertIn("refused", res.message)
        self.assertEqual(scenes_now(), before)
        # forget of an unknown scene and reset without the exact confirmation are refused too.
        res = rospy.ServiceProxy("/bala/forget", Forget)("open_door")
        self.assertFalse(res.success)
        self.assertIn("no scene named", res.message)
        for confirm in ["", "yes", "erase all scenes!"]:
            res = rospy.ServiceProxy("/bala/reset", Reset)(confirm)
            self.assertFalse(res.success, confirm)
            self.assertIn("erase all scenes", res.message)
        res = rospy.ServiceProxy("/bala/save", Trigger)()
        self.assertTrue(res.success, res.message)
        self.assertIn("2 scenes", res.message)
        self.assertEqual(scenes_now(), before)

    def test_3_unanswered_question_changes_nothing_and_keeps_the_rate(self):
        before = scenes_now()
        asked = self.teacher.count()
        self.teacher.hang = True
        try:
            self.player.play("take_phone")  # not learned: the learner asks what it is
            t0 = time.monotonic()
            while self.teacher.count() == asked and time.monotonic() - t0 < 15.0:
                time.sleep(0.1)
            self.assertGreater(self.teacher.count(), asked, "no question about the unlearned scene")
            with self.teacher.lock:
                asked_at, request, _ = self.teacher.questions[asked]
            self.assertEqual(request.proposed_scene, "", "asked as a new scene")
            t1 = time.monotonic()
            # Past the learner's deadline (timeout + grace) and past the late answer (timeout + 3 s).
            time.sleep(max(0.0, asked_at + request.timeout + 4.0 - t1))
            rate = len(self.beliefs.since(t1)) / (time.monotonic() - t1)
            self.assertGreaterEqual(rate, 9.0, "beliefs slowed to %.1f Hz while the teacher hung" % rate)
            self.assertEqual(scenes_now(), before, "an unanswered or late-answered question changed the memory")
            self.assertNotIn("take_phone", scenes_now())
        finally:
            self.teacher.hang = False
            self.player.play("wipe_table")
        # A second hung call may still be in flight: its late answer is refused whenever it comes.
        time.sleep(2.5)  # let the window settle on wipe_table again

    def test_4_kill_9_and_respawn_keeps_every_scene(self):
        before = scenes_now()
        self.assertIn("wipe_table", before)
        pid = node_pid()
        self.assertIsNotNone(pid)
        os.kill(pid, signal.SIGKILL)
        t0 = time.monotonic()
        new_pid = None
        while time.monotonic() - t0 < 30.0:
            new_pid = node_pid()
            if new_pid and new_pid != pid:
                break
            time.sleep(0.2)
        self.assertTrue(new_pid and new_pid != pid, "q_learner was not respawned")
        after = scenes_now(timeout=20.0)
        self.assertEqual(after, before, "learned scenes changed across kill -9")
        # And it still recognises them.
        self.player.play("do_nothing")
        time.sleep(2.5)
        decisions = [b.decision for b in self.beliefs.since(time.monotonic() - 1.0)]
        self.assertTrue(decisions)
        self.assertGreaterEqual(decisions.count("do_nothing"), 0.8 * len(decisions), decisions)

    def test_5_verb_vectors_are_remembered_across_the_respawn(self):
        """The episodic memory: the learned scenes' vectors look familiar after test 4's kill -9,
        and a vector unlike any answered one (with known words) looks far from memory."""
        self.player.play("wipe_table")
        time.sleep(2.5)
        familiar = [b.far_from_memory for b in self.beliefs.since(time.monotonic() - 1.0)]
        self.assertTrue(familiar)
        self.assertTrue(all(0.0 <= f < 0.2 for f in familiar), familiar)
        self.teacher.hang = True  # a "what is it?" now must not teach the unseen vector
        with self.player.lock:
            self.player.vector_scene = "unseen"
        try:
            time.sleep(1.0)
            far = [b.far_from_memory for b in self.beliefs.since(time.monotonic() - 0.5)]
            self.assertTrue(far)
            self.assertTrue(all(f > 0.9 for f in far), far)
        finally:
            with self.player.lock:
                self.player.vector_scene = None
            self.teacher.hang = False

    def test_6_non_finite_verb_vectors_cost_the_memory_signal_not_the_belief(self):
        """Every verb vector with a NaN: each words message still gets its belief (without the
        memory's "far from memory" part), at the words' rate."""
        self.player.play("wipe_table")
        time.sleep(2.5)
        self.teacher.hang = True  # whatever is asked now must not teach anything
        with self.player.lock:
            self.player.poison_vectors = True
        try:
            time.sleep(0.5)
            t1 = time.monotonic()
            published0 = self.player.published
            time.sleep(3.0)
            beliefs = self.beliefs.since(t1)
            rate = len(beliefs) / (time.monotonic() - t1)
            self.assertGreaterEqual(rate, 9.0, "beliefs dropped to %.1f Hz with non-finite verb vectors" % rate)
            self.assertGreaterEqual(len(beliefs), self.player.published - published0 - 3)
            decisions = [b.decision for b in beliefs]
            self.assertGreaterEqual(decisions.count("wipe_table"), 0.8 * len(decisions), decisions)
        finally:
            with self.player.lock:
                self.player.poison_vectors = False
            self.teacher.hang = False

    def test_7_a_misspelt_parameter_stops_the_node_naming_it(self):
        """A key that no setting answers to (learnig_rate) is refused, not ignored for its default."""
        status, output = run_to_exit(["rosrun", "bala", "q_learner", "__name:=q_learner_misspelt",
                                      "_learnig_rate:=0.3", "_database_path:="])
        if status is None:
            self.fail("q_learner kept running with the misspelt ~learnig_rate:\n" + output)
        self.assertNotEqual(status, 0, output)
        self.assertIn("unknown parameter ~learnig_rate", output)

    def test_8_a_value_out_of_range_or_of_the_wrong_kind_stops_the_node_naming_it(self):
        """A boolean setting given as a number, a number given as a boolean, and a rate above 1 are
        refused with the key and its range, not converted or clamped."""
        for name, arg, expected in [
                ("q_learner_int_flag", "_same_top_streak:=1", "~same_top_streak must be a boolean, true or false"),
                ("q_learner_flag_rate", "_learning_rate:=true", "~learning_rate must be a number in [0, 1]"),
                ("q_learner_high_rate", "_learning_rate:=1.5",
                 "'learning_rate' = 1.5 is out of range (a number in [0, 1])"),
                ("q_learner_bad_policy", "_on_corrupt_memory:=sometimes",
                 "~on_corrupt_memory must be 'refuse', 'repair' or 'start_empty', not 'sometimes'")]:
            status, output = run_to_exit(["rosrun", "bala", "q_learner", "__name:=" + name, arg, "_database_path:="])
            if status is None:
                self.fail("q_learner kept running with %s:\n%s" % (arg, output))
            self.assertNotEqual(status, 0, output)
            self.assertIn(expected, output)

    def test_9_a_corrupt_memory_stops_the_node_naming_it_and_is_left_untouched(self):
        """A copy of the learned memory with one Q value of 5.0: q_learner refuses to start by
        default, naming the file, the problem and the repair, and leaves the file byte for byte;
        the repair it names then keeps every scene and drops that one cell."""
        folder = tempfile.mkdtemp(prefix="bala_corrupt_memory_")
        try:
            path = os.path.join(folder, "q.sqlite")
            source = sqlite3.connect(rospy.get_param(NODE + "/database_path"))
            copy = sqlite3.connect(path)
            source.backup(copy)  # a consistent snapshot of the running node's memory
            source.close()
            scenes = [row[0] for row in copy.execute("SELECT name FROM scenes ORDER BY column_index")]
            self.assertIn("wipe_table", scenes)
            copy.execute("UPDATE q_values SET value = 5.0 WHERE (state_id, scene_id) = "
                         "(SELECT state_id, scene_id FROM q_values ORDER BY scene_id, state_id LIMIT 1)")
            copy.commit()
            copy.close()
            with open(path, "rb") as f:
                damaged = f.read()
            status, output = run_to_exit(["rosrun", "bala", "q_learner", "__name:=q_learner_corrupt",
                                          "_database_path:=" + path])
            if status is None:
                self.fail("q_learner kept running on a memory with a Q value of 5.0:\n" + output)
            self.assertNotEqual(status, 0, output)
            for expected in (path + " fails its checks", "value 5", "left untouched", "rosrun bala repair_memory",
                             "on_corrupt_memory: start_empty"):
                self.assertIn(expected, output)
            with open(path, "rb") as f:
                self.assertEqual(f.read(), damaged, "the refused memory was changed")
            self.assertEqual(os.listdir(folder), ["q.sqlite"])

            repair = subprocess.run(["rosrun", "bala", "repair_memory", path], stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, text=True, timeout=60)
            self.assertEqual(repair.returncode, 0, repair.stdout)
            self.assertIn("scenes %d kept, 0 dropped" % len(scenes), repair.stdout)
            self.assertRegex(repair.stdout, r"Q cells \d+ kept, 1 dropped")
            repaired = sqlite3.connect(path)
            self.assertEqual([row[0] for row in repaired.execute("SELECT name FROM scenes ORDER BY column_index")],
                             scenes)
            self.assertEqual(repaired.execute("SELECT count(*) FROM q_values WHERE value > 1").fetchone()[0], 0)
            repaired.close()
            aside = [name for name in os.listdir(folder) if ".corrupt-" in name]
            self.assertEqual(len(aside), 1, os.listdir(folder))
            with open(os.path.join(folder, aside[0]), "rb") as f:
                self.assertEqual(f.read(), damaged, "the original was not kept")
        finally:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    rostest.rosrun("bala", "q_learner", TestQLearner)
