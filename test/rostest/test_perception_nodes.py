#!/usr/bin/python3
"""rostest of cnn_node and lstm_node: a frame in gives a noun vector with the frame's stamp and
noun candidates; once the window (5 frames) fills, a verb vector with the newest frame's stamp;
malformed frames change nothing; a missing model stops the node with a message naming the file;
a noun vector of +-1e38 gives no verb vector, no non-finite one follows, and good vectors go on
giving verb vectors."""
import os
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from rospy.numpy_msg import numpy_msg
from sensor_msgs.msg import Image

from bala.msg import FeatureVector, WordCandidates
from bala.perception.bench import package_command
from bala.perception.synthetic import render_clip, write_untrained_model_set

WINDOW = 5
TOPICS = {"noun_vector": numpy_msg(FeatureVector), "noun_candidates": WordCandidates,
          "verb_vector": numpy_msg(FeatureVector), "verb_candidates": WordCandidates}


class Recorder:
    def __init__(self):
        self.lock = threading.Condition()
        self.messages = {name: [] for name in TOPICS}
        self.subs = [rospy.Subscriber("/bala/" + name, kind, self.callback, callback_args=name, queue_size=100)
                     for name, kind in TOPICS.items()]

    def callback(self, msg, name):
        with self.lock:
            self.messages[name].append(msg)
            self.lock.notify_all()

    def stamps(self, name):
        with self.lock:
            return [m.header.stamp for m in self.messages[name]]

    def wait_for(self, name, stamp, timeout=10.0):
        deadline = time.monotonic() + timeout
        with self.lock:
            while stamp not in [m.header.stamp for m in self.messages[name]]:
                left = deadline - time.monotonic()
                if left <= 0:
                    return None
                self.lock.wait(left)
            return [m for m in self.messages[name] if m.header.stamp == stamp][0]


def frame_msg(rgb, stamp, encoding="rgb8"):
    msg = Image(height=rgb.shape[0], width=rgb.shape[1], encoding=encoding, step=rgb.shape[1] * 3,
                data=rgb.tobytes())
    msg.header.stamp = stamp
    msg.header.frame_id = "head_camera"
    return msg


class TestPerceptionNodes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_perception_nodes")
        cls.model_dir = tempfile.mkdtemp(prefix="bala-perception-test-")
        write_untrained_model_set(cls.model_dir, seed=3, window=WINDOW)
        cls.launch = subprocess.Popen(["roslaunch", "bala", "perception.launch", "model_dir:=%s" % cls.model_dir,
                                       "cnn_threads:=1", "device:=cpu"])
        cls.pub = rospy.Publisher("/bala/frame", Image, queue_size=10)
        cls.recorder = Recorder()
        deadline = time.monotonic() + 60
        while cls.pub.get_num_connections() == 0 or any(s.get_num_connections() == 0 for s in cls.recorder.subs):
            if time.monotonic() > deadline:
                raise AssertionError("cnn_node / lstm_node did not connect within 60 s")
            time.sleep(0.1)
        frames, _, _ = render_clip("roll_ball", 7, frames=12)
        cls.frames = frames
        cls.t0 = rospy.Time.now()

    @classmethod
    def tearDownClass(cls):
        cls.launch.send_signal(signal.SIGINT)
        try:
            cls.launch.wait(20)
        except subprocess.TimeoutExpired:
            cls.launch.kill()
        shutil.rmtree(cls.model_dir, ignore_errors=True)

    def send(self, index, stamp, **kwargs):
        self.pub.publish(frame_msg(self.frames[index % len(self.frames)], stamp, **kwargs))

    def test_1_noun_vector_then_verb_vector_once_the_window_fills(self):
        stamps = [self.t0 + rospy.Duration(0.1 * i) for i in range(WINDOW + 2)]
        for i, stamp in enumerate(stamps):
            self.send(i, stamp)
            noun = self.recorder.wait_for("noun_vector", stamp)
            self.assertIsNotNone(noun, "no noun vector for frame %d" % i)
            self.assertEqual(noun.data.dtype, np.float32)
            self.assertEqual(noun.data.shape, (4096,))
            self.assertTrue(np.all(np.isfinite(noun.data)) and np.all(noun.data >= 0))  # after ReLU + max pool
            self.assertEqual(noun.header.frame_id, "head_camera")
            self.assertTrue(noun.model.startswith("untrained/cnn@"), noun.model)
            candidates = self.recorder.wait_for("noun_candidates", stamp)
            self.assertEqual(candidates.kind, WordCandidates.NOUN)
            self.assertEqual(len(candidates.words), 3)  # top_k 5, the test vocabulary has 3 nouns
            self.assertEqual(sorted(candidates.words), ["ball", "box", "table"])
            self.assertTrue(all(0.0 <= c <= 1.0 for c in candidates.confidences))
            self.assertEqual(list(candidates.confidences), sorted(candidates.confidences, reverse=True))
            if i < WINDOW - 1:
                time.sleep(0.2)
                self.assertNotIn(stamp, self.recorder.stamps("verb_vector"), "verb vector before the window filled")
            else:
                verb = self.recorder.wait_for("verb_vector", stamp)
                self.assertIsNotNone(verb, "no verb vector for frame %d (window %d)" % (i, WINDOW))
                self.assertEqual(verb.data.shape, (80,))
                self.assertTrue(np.all(np.abs(verb.data) < 1.0))  # LSTM hidden state: o * tanh(c)
                self.assertTrue(verb.model.startswith("untrained/lstm@"), verb.model)
                verbs = self.recorder.wait_for("verb_candidates", stamp)
                self.assertEqual(verbs.kind, WordCandidates.VERB)
                self.assertEqual(len(verbs.words), 4)
        first_verb = min(self.recorder.stamps("verb_vector"))
        self.assertEqual(first_verb, stamps[WINDOW - 1])

    def test_2_malformed_frames_change_nothing(self):
        base = self.t0 + rospy.Duration(100.0)
        good = self.frames[0]
        bad = [frame_msg(good, base, encoding="bgr8"),
               frame_msg(good[:200], base + rospy.Duration(0.1)),  # 227x200
               frame_msg(good, base + rospy.Duration(0.2))]
        bad[2].data = bad[2].data[:-300]  # data shorter than step * height
        for msg in bad:
            self.pub.publish(msg)
        stamp = base + rospy.Duration(0.3)
        self.send(0, stamp)
        self.assertIsNotNone(self.recorder.wait_for("noun_vector", stamp), "a good frame after bad ones got no vector")
        for msg in bad:
            self.assertNotIn(msg.header.stamp, self.recorder.stamps("noun_vector"))
        # The same frame gives the same vector (nothing changed in the node).
        again = base + rospy.Duration(0.4)
        self.send(0, again)
        first = self.recorder.wait_for("noun_vector", stamp).data
        second = self.recorder.wait_for("noun_vector", again).data
        np.testing.assert_allclose(first, second, rtol=1e-5, atol=1e-6)

    def test_3_missing_model_stops_the_node_naming_the_file(self):
        missing = os.path.join(self.model_dir, "nowhere")
        proc = subprocess.run(package_command("cnn_node") + ["__name:=cnn_node_missing", "_model_dir:=" + missing],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn(os.path.join(missing, "manifest.json") + ": missing", proc.stdout)

    def test_4_impossible_noun_vector_gives_no_non_finite_verb_vector(self):
        base = self.t0 + rospy.Duration(200.0)  # far after the other tests' stamps: the window starts here
        self.send(0, base)
        noun = self.recorder.wait_for("noun_vector", base)
        self.assertIsNotNone(noun, "no noun vector from cnn_node")
        pub = rospy.Publisher("/bala/noun_vector", numpy_msg(FeatureVector), queue_size=100)
        deadline = time.monotonic() + 20
        while pub.get_num_connections() < 2 and time.monotonic() < deadline:  # lstm_node and our recorder
            time.sleep(0.05)
        rng = np.random.default_rng(5)
        huge = np.full(4096, 1e38, np.float32)
        huge[::2] = -1e38  # finite, but +inf and -inf in the LSTM's input projection
        bad_at = (WINDOW + 2, WINDOW + 4)
        stamps, bad_stamps = [], []
        for i in range(1, 3 * WINDOW + 4):
            stamp = base + rospy.Duration(0.1 * i)
            if i in bad_at:
                data = huge if i == bad_at[0] else -huge
                bad_stamps.append(stamp)
            else:
                data = (noun.data * rng.uniform(0.9, 1.1, 4096)).astype(np.float32)
                stamps.append(stamp)
            msg = FeatureVector(model=noun.model, data=data)
            msg.header.stamp = stamp
            pub.publish(msg)
            if i >= WINDOW - 1 and i not in bad_at:
                self.assertIsNotNone(self.recorder.wait_for("verb_vector", stamp),
                                     "no verb vector for the good noun vector %d (the bad ones at %s)" % (i, bad_at))
            else:
                time.sleep(0.3)
        pub.unregister()
        time.sleep(0.5)
        verbs = [m for m in self.recorder.messages["verb_vector"] if m.header.stamp >= base]
        self.assertTrue(all(np.all(np.isfinite(m.data)) for m in verbs), "a non-finite verb vector was published")
        published = [m.header.stamp for m in verbs]
        for stamp in bad_stamps:
            self.assertNotIn(stamp, published)
        self.assertEqual(len([s for s in stamps if s in published]), len(stamps) - (WINDOW - 2))


if __name__ == "__main__":
    rostest.rosrun("bala", "perception", TestPerceptionNodes)
