#!/usr/bin/python3
"""rostest for q_learner's QMatrixView: no scenes before a label; after labelling a window,
the view lists the scene, the window's states first (by activation) with their words, and
the labelled states' Q values in row-major order; at most ~q_matrix_rows rows."""
import os
import sys
import threading
import time
import unittest

import rospy
import rostest

from bala.msg import QMatrixView, SceneWords
from bala.srv import Label

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import wait_for  # noqa: E402

WORDS = [(1, "person", SceneWords.NOUN, 0.5), (2, "table", SceneWords.NOUN, 0.9), (10, "wipe", SceneWords.VERB, 1.0),
         (11, "clean", SceneWords.VERB, 0.7), (20, "sponge", SceneWords.ASSOCIATED, 0.6)]



class QMatrixViewTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("test_q_matrix_view")
        self.lock, self.views = threading.Lock(), []
        self.sub = rospy.Subscriber("/bala/q_matrix_view", QMatrixView, self.on_view)
        self.words = rospy.Publisher("/bala/words", SceneWords, queue_size=10)
        rospy.wait_for_service("/bala/label", timeout=30)
        self.label = rospy.ServiceProxy("/bala/label", Label)
        self.assertTrue(wait_for(lambda: self.words.get_num_connections() and self.sub.get_num_connections()))

    def on_view(self, msg):
        with self.lock:
            self.views.append(msg)

    def latest(self):
        with self.lock:
            return self.views[-1] if self.views else None

    def send_words(self, count):
        for _ in range(count):
            msg = SceneWords()
            now = rospy.Time.now()
            msg.header.stamp, msg.window_start, msg.window_end = now, now - rospy.Duration(1.0), now
            msg.ids = [w[0] for w in WORDS]
            msg.words = [w[1] for w in WORDS]
            msg.kinds = [w[2] for w in WORDS]
            msg.weights = [w[3] for w in WORDS]
            self.words.publish(msg)
            time.sleep(0.05)

    def test_view_follows_the_learned_matrix(self):
        self.assertTrue(wait_for(lambda: self.latest() is not None))
        self.assertEqual(list(self.latest().scenes), [])
        self.send_words(10)
        self.assertTrue(self.label("wipe_table").success)
        start = rospy.Time.now()
        self.assertTrue(wait_for(lambda: self.latest().header.stamp > start and list(self.latest().scenes)))
        view = self.latest()
        self.assertEqual(list(view.scenes), ["wipe_table"])
        # The window's states by activation (ASSOCIATED counts half: sponge 0.3), at most 4 rows.
        self.assertEqual(list(view.ids), [10, 2, 11, 1])
        self.assertEqual(list(view.words), ["wipe", "table", "clean", "person"])
        self.assertAlmostEqual(view.activations[0], 1.0, places=5)
        self.assertEqual(len(view.values), 4)
        self.assertTrue(all(v > 0.0 for v in view.values), view.values)
        self.assertGreaterEqual(view.total_states, 5)

    def tearDown(self):
        path = rospy.get_param("/bala/q_learner/database_path", "")
        for suffix in ("", "-wal", "-shm"):
            if path and os.path.exists(path + suffix):
                os.remove(path + suffix)


if __name__ == "__main__":
    rostest.rosrun("bala", "test_q_matrix_view", QMatrixViewTest)
