#!/usr/bin/python3
"""rostest for knowledge_node: SceneWords per frame with exact window stamps and graph
associations, markers, bad input ignored, learn / associate / forget services; a FORGOTTEN or
RESET scene event takes only what the learner's list_scenes no longer holds; a corrupt graph
stops the node naming the file, and is left untouched."""
import functools
import os
import shutil
import sys
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from visualization_msgs.msg import Marker, MarkerArray

from bala.msg import SceneEvent, SceneWords, WordCandidates
from bala.srv import Associate, Forget, LearnScene, ListScenes, ListScenesResponse

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import run_to_exit, wait_for as _wait_for  # noqa: E402

wait_for = functools.partial(_wait_for, timeout=10.0, poll=0.02)  # this test's own pace

FRAME = rospy.Duration(0.1)
WINDOW = rospy.Duration(1.0)


class Collector:
    def __init__(self, topic, kind):
        self.messages, self.lock = [], threading.Lock()
        self.sub = rospy.Subscriber(topic, kind, self.callback, queue_size=100)

    def callback(self, msg):
        with self.lock:
            self.messages.append(msg)

    def take(self):
        with self.lock:
            taken, self.messages = self.messages, []
        return taken



class KnowledgeNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_knowledge_node")
        for name in ("/bala/associate", "/bala/learn_scene", "/bala/forget_scene"):
            rospy.wait_for_service(name, timeout=60)
        cls.associate = rospy.ServiceProxy("/bala/associate", Associate)
        cls.learn = rospy.ServiceProxy("/bala/learn_scene", LearnScene)
        cls.forget = rospy.ServiceProxy("/bala/forget_scene", Forget)
        cls.nouns = rospy.Publisher("/bala/noun_candidates", WordCandidates, queue_size=50)
        cls.verbs = rospy.Publisher("/bala/verb_candidates", WordCandidates, queue_size=50)
        cls.words = Collector("/bala/words", SceneWords)
        cls.markers = Collector("/bala/graph_markers", MarkerArray)
        assert wait_for(lambda: cls.nouns.get_num_connections() and cls.verbs.get_num_connections()
                        and cls.words.sub.get_num_connections() and cls.markers.sub.get_num_connections())
        cls.t0 = rospy.Time.now() + rospy.Duration(100)  # frame stamps of this test, ahead of the clock

    def send(self, stamp, kind, words, confidences=None):
        msg = WordCandidates(kind=kind, ids=list(range(len(words))), words=list(words),
                             confidences=list(confidences if confidences is not None else words.values()))
        msg.header.stamp = stamp
        msg.header.frame_id = "head_camera"
        (self.nouns if kind == WordCandidates.NOUN else self.verbs).publish(msg)

    def frame(self, stamp, nouns, verbs):
        self.send(stamp, WordCandidates.NOUN, nouns)
        self.send(stamp, WordCandidates.VERB, verbs)
        time.sleep(0.01)

    def test_1_words_per_frame_with_window_and_associations(self):
        self.words.take()
        stamps = [self.t0 + FRAME * k for k in range(15)]
        for stamp in stamps:
            self.frame(stamp, {"table": 0.9, "cloth": 0.6}, {"wipe": 0.8})
        self.assertTrue(wait_for(lambda: len(self.words.messages) >= 15))
        time.sleep(0.3)
        out = self.words.take()
        self.assertEqual([m.header.stamp for m in out], stamps)  # one per frame, in order
        for k, msg in enumerate(out):
            self.assertEqual(msg.window_end, stamps[k])
            self.assertEqual(msg.window_start, stamps[max(0, k - 9)])  # frames in (end - 1 s, end]
            self.assertEqual(msg.header.frame_id, "head_camera")
            self.assertEqual(len(set(map(len, (msg.ids, msg.words, msg.kinds, msg.weights)))), 1)
        last = out[-1]
        entries = {(w, k): (i, x) for i, w, k, x in zip(last.ids, last.words, last.kinds, last.weights)}
        self.assertAlmostEqual(entries[("table", SceneWords.NOUN)][1], 0.9, places=5)
        self.assertAlmostEqual(entries[("wipe", SceneWords.VERB)][1], 0.8, places=5)
        associated = [w for (w, k) in entries if k == SceneWords.ASSOCIATED]
        self.assertIn("clean", associated)
        self.assertIn("desk", associated)
        self.assertTrue(all(0.0 < x <= 1.0 for x in last.weights))
        # the ids are the graph's: the associate service resolves the same words to them
        reply = self.associate(text="table wipe", ids=[], weights=[])
        self.assertTrue(reply.success)
        self.assertEqual(sorted(reply.seed_ids), sorted([entries[("table", 0)][0], entries[("wipe", 1)][0]]))

    def test_2_markers_for_the_active_subgraph(self):
        self.markers.take()
        self.frame(self.t0 + FRAME * 20, {"table": 0.9, "cloth": 0.6}, {"wipe": 0.8})
        self.assertTrue(wait_for(lambda: self.markers.messages))
        array = self.markers.take()[-1]
        types = [m.type for m in array.markers if m.action == Marker.ADD]
        self.assertEqual(array.markers[0].action, Marker.DELETEALL)
        self.assertIn(Marker.SPHERE, types)
        self.assertIn(Marker.LINE_LIST, types)
        self.assertIn(Marker.TEXT_VIEW_FACING, types)
        labels = [m.text for m in array.markers if m.type == Marker.TEXT_VIEW_FACING]
        self.assertTrue(any(t.startswith("table ") for t in labels))
        self.assertTrue(all(m.header.frame_id == "test_frame" for m in array.markers))

    def test_3_bad_input_is_ignored(self):
        self.words.take()
        base = self.t0 + FRAME * 30
        self.send(base, WordCandidates.NOUN, {"table": 0.9}, [float("nan")])
        self.send(base, WordCandidates.NOUN, {"table": 0.9, "cloth": 0.5}, [0.5])   # lengths differ
        bad_kind = WordCandidates(kind=WordCandidates.VERB, ids=[0], words=["table"], confidences=[0.5])
        bad_kind.header.stamp = base
        self.nouns.publish(bad_kind)                                                # kind != topic
        time.sleep(0.5)
        self.assertEqual(self.words.take(), [])
        self.frame(base + FRAME, {"door": 0.9}, {"open": 0.9})
        self.assertTrue(wait_for(lambda: self.words.messages))
        self.assertEqual(self.words.take()[0].header.stamp, base + FRAME)

    def test_4_learn_associate_forget(self):
        for k in range(12):
            self.frame(self.t0 + FRAME * (40 + k), {"table": 0.9, "cloth": 0.6}, {"wipe": 0.8})
        time.sleep(0.3)
        learned = self.learn(scene_name="wipe_table", word_ids=[], weights=[])
        self.assertTrue(learned.success, learned.message)
        self.assertGreaterEqual(len(learned.linked_ids), 3)
        prior = self.associate(text="clean_floor", ids=[], weights=[])
        self.assertTrue(prior.success)
        self.assertIn("floor", prior.message)  # not in the fixture graph: reported
        self.assertIn(learned.scene_id, list(prior.ids))
        self.assertEqual(prior.kinds[list(prior.ids).index(learned.scene_id)], prior.SCENE)
        refused = self.learn(scene_name="Bad Name!", word_ids=[], weights=[])
        self.assertFalse(refused.success)
        refused = self.associate(text="", ids=[4000000000], weights=[1.0])
        self.assertFalse(refused.success)
        self.assertTrue(self.forget(scene_name="wipe_table").success)
        self.assertFalse(self.forget(scene_name="wipe_table").success)
        again = self.associate(text="clean_floor", ids=[], weights=[])
        self.assertNotIn(learned.scene_id, list(again.ids))

    def test_5_destructive_scene_events_are_checked_with_the_learner(self):
        """A fake q_learner's list_scenes: a RESET published while it holds the scene (a forged or
        stale event) forgets nothing; once the learner no longer lists it, RESET forgets it."""
        held = ["open_door"]
        service = rospy.Service("/bala/list_scenes", ListScenes, lambda req: ListScenesResponse(scenes=list(held)))
        events = rospy.Publisher("/bala/scene_events", SceneEvent, queue_size=10)
        try:
            self.assertTrue(wait_for(lambda: events.get_num_connections()))
            for k in range(12):
                self.frame(self.t0 + FRAME * (80 + k), {"door": 0.9}, {"open": 0.8})
            time.sleep(0.3)
            learned = self.learn(scene_name="open_door", word_ids=[], weights=[])
            self.assertTrue(learned.success, learned.message)

            def scene_known():  # the scene node is among the associations of its own name's words
                return learned.scene_id in list(self.associate(text="open_door", ids=[], weights=[]).ids)
            self.assertTrue(scene_known())
            events.publish(SceneEvent(event=SceneEvent.RESET, scene_name=""))
            events.publish(SceneEvent(event=SceneEvent.FORGOTTEN, scene_name="open_door"))
            time.sleep(1.5)
            self.assertTrue(scene_known(), "a RESET the learner does not confirm took the scene")
            held[:] = []
            events.publish(SceneEvent(event=SceneEvent.RESET, scene_name=""))
            self.assertTrue(wait_for(lambda: not scene_known()), "a confirmed RESET left the scene")
        finally:
            service.shutdown()
            events.unregister()

    def test_6_a_corrupt_graph_stops_the_node_naming_it_and_is_left_untouched(self):
        """A graph file of garbage bytes: knowledge_node refuses to start by default, naming the
        file and ~on_corrupt_graph, and leaves it byte for byte; an unknown value is refused."""
        folder = tempfile.mkdtemp(prefix="bala_corrupt_graph_")
        try:
            path = os.path.join(folder, "knowledge.db")
            garbage = b"this is not an SQLite database, but somebody's graph\n" * 100
            with open(path, "wb") as f:
                f.write(garbage)
            for name, args, expected in [
                    ("knowledge_corrupt", [],
                     [path + " is corrupt", "left untouched", "on_corrupt_graph: start_empty"]),
                    ("knowledge_bad_policy", ["_on_corrupt_graph:=repair"],
                     ["~on_corrupt_graph must be 'refuse' or 'start_empty', not 'repair'"])]:
                status, output = run_to_exit(["rosrun", "bala", "knowledge_node", "__name:=" + name,
                                              "_database:=" + path] + args, timeout=60.0)
                if status is None:
                    self.fail("knowledge_node kept running on a corrupt graph:\n" + output)
                self.assertNotEqual(status, 0, output)
                for text in expected:
                    self.assertIn(text, output)
                with open(path, "rb") as f:
                    self.assertEqual(f.read(), garbage, "the refused graph was changed")
                self.assertEqual(os.listdir(folder), ["knowledge.db"])
        finally:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    rostest.rosrun("bala", "knowledge_node", KnowledgeNodeTest)
