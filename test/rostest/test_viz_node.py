#!/usr/bin/python3
"""rostest for viz: synthetic belief, interaction, Q matrix view and camera images in; the
overlay (camera size, or a 227x227 frame scaled to 640x640), the confidence plot and the Q
heat map come out as bgr8 images with the stamps of their inputs; the overlay shows the
confidence bars; a malformed image is ignored and the node keeps working."""
import os
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import Image

from bala.msg import Interaction, QMatrixView, SceneBelief
from bala.viz.images import to_bgr
from bala.viz.overlay import OverlayState, bar_geometry
from bala.viz.palette import ScenePalette

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import wait_for  # noqa: E402

SCENES = ["wipe_table", "do_nothing", "open_door"]
CONFIDENCES = [0.8, 0.1, 0.4]


class Latest:
    def __init__(self, topic):
        self.lock, self.messages = threading.Lock(), []
        self.sub = rospy.Subscriber(topic, Image, self.callback, queue_size=10)

    def callback(self, msg):
        with self.lock:
            self.messages.append(msg)

    def where(self, predicate):
        with self.lock:
            return [m for m in self.messages if predicate(m)]



def image(width, height, stamp, encoding="rgb8", value=100):
    msg = Image()
    msg.header.stamp, msg.header.frame_id = stamp, "head_camera"
    msg.width, msg.height, msg.encoding, msg.step = width, height, encoding, width * 3
    msg.data = bytes([value]) * (width * height * 3)
    return msg


class VizNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_viz")
        cls.camera = rospy.Publisher("/cameras/head_camera/image", Image, queue_size=5)
        cls.frame = rospy.Publisher("/bala/frame", Image, queue_size=5)
        cls.belief = rospy.Publisher("/bala/belief", SceneBelief, queue_size=50)
        cls.interactions = rospy.Publisher("/bala/interactions", Interaction, queue_size=5)
        cls.view = rospy.Publisher("/bala/q_matrix_view", QMatrixView, queue_size=5)
        cls.out = {name: Latest("/bala/" + name) for name in
                   ("overlay", "confidence_plot", "q_matrix", "frame_overlay", "frame_confidence_plot")}
        publishers = (cls.camera, cls.frame, cls.belief, cls.interactions, cls.view)
        assert wait_for(lambda: all(p.get_num_connections() for p in publishers)
                        and all(o.sub.get_num_connections() for o in cls.out.values()), 30.0)
        cls.t0 = rospy.Time.now()
        for k in range(30):  # three seconds of beliefs at 10 Hz
            cls.last_belief = cls.t0 + rospy.Duration(k * 0.1)
            cls.send_belief(cls.last_belief)
        interaction = Interaction()
        interaction.header.stamp = cls.t0 + rospy.Duration(2.0)
        interaction.question_stamp = cls.t0 + rospy.Duration(1.5)
        interaction.text, interaction.answer, interaction.scene_name = "Is this wipe_table?", 1, ""
        cls.interactions.publish(interaction)

    @classmethod
    def send_belief(cls, stamp):
        msg = SceneBelief()
        msg.header.stamp = stamp
        msg.scenes, msg.confidences, msg.stable = SCENES, CONFIDENCES, [True, False, False]
        msg.decision, msg.decision_confidence, msg.novelty = "wipe_table", 0.8, 0.2
        cls.belief.publish(msg)
        time.sleep(0.005)

    def test_overlay_has_the_camera_size_stamp_and_bars(self):
        stamp = self.t0 + rospy.Duration(3.0)
        self.camera.publish(image(640, 400, stamp))
        self.assertTrue(wait_for(lambda: self.out["overlay"].where(lambda m: m.header.stamp == stamp)))
        msg = self.out["overlay"].where(lambda m: m.header.stamp == stamp)[0]
        self.assertEqual((msg.width, msg.height, msg.encoding, msg.header.frame_id), (640, 400, "bgr8", "head_camera"))
        pixels = to_bgr(msg.encoding, msg.height, msg.width, msg.step, msg.data)
        palette = ScenePalette()
        for bar, confidence in zip(bar_geometry(OverlayState(scenes=SCENES, confidences=CONFIDENCES), 640, 400),
                                   CONFIDENCES):
            y = (bar.y0 + bar.y1) // 2
            self.assertEqual(tuple(pixels[y, bar.x_value - 2]), palette.colour(bar.label))  # filled to the value
            self.assertNotEqual(tuple(pixels[y, bar.x_value + 3]), palette.colour(bar.label))

    def test_frame_overlay_is_scaled_up(self):
        stamp = self.t0 + rospy.Duration(3.1)
        self.frame.publish(image(227, 227, stamp))
        self.assertTrue(wait_for(lambda: self.out["frame_overlay"].where(lambda m: m.header.stamp == stamp)))
        msg = self.out["frame_overlay"].where(lambda m: m.header.stamp == stamp)[0]
        self.assertEqual((msg.width, msg.height, msg.encoding), (640, 640, "bgr8"))

    def test_malformed_image_is_ignored_and_the_next_one_drawn(self):
        bad_stamp, good_stamp = self.t0 + rospy.Duration(3.2), self.t0 + rospy.Duration(3.3)
        bad = image(640, 400, bad_stamp)
        bad.data = bad.data[:100]
        self.camera.publish(bad)
        time.sleep(0.5)
        self.camera.publish(image(640, 400, good_stamp))
        self.assertTrue(wait_for(lambda: self.out["overlay"].where(lambda m: m.header.stamp == good_stamp)))
        self.assertFalse(self.out["overlay"].where(lambda m: m.header.stamp == bad_stamp))

    def test_confidence_plots_carry_the_latest_belief_stamp(self):
        for name, size in (("confidence_plot", (640, 360)), ("frame_confidence_plot", (400, 200))):
            self.assertTrue(wait_for(lambda: self.out[name].where(lambda m: m.header.stamp == self.last_belief)), name)
            msg = self.out[name].where(lambda m: m.header.stamp == self.last_belief)[-1]
            self.assertEqual((msg.width, msg.height, msg.encoding), size + ("bgr8",))
            pixels = to_bgr(msg.encoding, msg.height, msg.width, msg.step, msg.data)
            palette = ScenePalette()
            for scene in SCENES:  # one coloured line per scene
                colour = np.array(palette.colour(scene), dtype=np.uint8)
                self.assertGreater((pixels == colour).all(axis=2).sum(), 20, scene)

    def test_q_matrix_heat_map_has_the_view_stamp(self):
        view = QMatrixView()
        view.header.stamp = self.t0 + rospy.Duration(5.0)
        view.scenes, view.ids, view.words = SCENES, [1, 2], ["wipe", "table"]
        view.activations, view.values, view.total_states = [0.9, 0.0], [0.9, 0.0, 0.1, 0.2, 0.5, 0.3], 40
        self.view.publish(view)
        self.assertTrue(wait_for(lambda: self.out["q_matrix"].where(lambda m: m.header.stamp == view.header.stamp)))
        msg = self.out["q_matrix"].where(lambda m: m.header.stamp == view.header.stamp)[0]
        self.assertEqual((msg.width, msg.height, msg.encoding), (640, 480, "bgr8"))


if __name__ == "__main__":
    rostest.rosrun("bala", "test_viz", VizNodeTest)
