#!/usr/bin/python3
"""rostest: /standin/set_scene and the ground truth of the frames after it (standin_set_scene.test)."""
import os
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import Image

from bala.msg import StandinScene
from bala.srv import SetScene

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import StampedLog, assert_same_plan, refuse_unknown_scene, wait_for  # noqa: E402

BUFF = 16 * 1024 * 1024


class SetSceneTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.truth = StampedLog("/standin/scene", StandinScene, queue_size=500)
        cls.images = StampedLog("/cameras/head_camera/image", Image, headers_only=True, queue_size=30, buff_size=BUFF)
        rospy.wait_for_service("/standin/set_scene", timeout=30)
        cls.set_scene = rospy.ServiceProxy("/standin/set_scene", SetScene)
        cls.brightness = []  # (stamp, mean pixel value) of every head-camera frame
        cls.brightness_lock = threading.Lock()
        rospy.Subscriber("/cameras/head_camera/image", Image, cls._on_image, queue_size=5, buff_size=BUFF)
        assert wait_for(lambda: cls.truth.latest() is not None and cls.images.latest() is not None, 30)

    @classmethod
    def _on_image(cls, msg):
        pixels = np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.width, -1)[:, :, :3]
        with cls.brightness_lock:
            cls.brightness.append((msg.header.stamp, float(pixels.mean())))

    def brightness_after(self, stamp, count, timeout=5.0):
        """Mean pixel value of the first `count` head-camera frames stamped after stamp."""
        def after():
            with self.brightness_lock:
                return [m for t, m in self.brightness if t > stamp]
        self.assertTrue(wait_for(lambda: len(after()) >= count, timeout), "fewer than %d frames" % count)
        return float(np.mean(after()[:count]))

    def frames_after(self, stamp, count, timeout=5.0):
        """The first `count` head-camera frames stamped after stamp, and the ground truth of each
        (the /standin/scene message with exactly the frame's stamp)."""
        self.assertTrue(wait_for(lambda: len(self.images.stamped_after(stamp)) >= count, timeout),
                        "fewer than %d head-camera frames after the call" % count)
        frames = self.images.stamped_after(stamp)[:count]
        self.assertTrue(wait_for(lambda: all(f.header.stamp.to_nsec() in self.truth.by_stamp() for f in frames), 2.0),
                        "a head-camera frame without ground truth of the same stamp")
        truth = self.truth.by_stamp()
        return [(f, truth[f.header.stamp.to_nsec()]) for f in frames]

    def test_1_unknown_scene_is_refused_and_changes_nothing(self):
        answered, before = refuse_unknown_scene(self, self.truth, self.set_scene)
        for _, truth in self.frames_after(answered, 10):  # every frame after it: the same performance and plan
            assert_same_plan(self, truth, before)
        self.assertNotIn("juggle", {m.scene for m in self.truth.messages()})

    def test_2_set_scene_switches_within_one_frame(self):
        result = self.set_scene(scene="open_door", seed=250123)
        answered = rospy.Time.now()
        self.assertTrue(result.success, result.message)
        pairs = self.frames_after(answered, 15)
        frame, truth = pairs[0]
        rospy.loginfo("set_scene answered at %.3f; first frame %.3f carries %s (%s)", answered.to_sec(),
                      frame.header.stamp.to_sec(), truth.clip_id, truth.phase)
        self.assertEqual((truth.scene, truth.clip_id, truth.seed), ("open_door", "open_door-250123", 250123))
        self.assertEqual(truth.phase, "transition")  # walking over to the door
        self.assertGreater(truth.start, frame.header.stamp)  # the performance starts after the walk
        self.assertGreater(truth.end, truth.start)
        self.assertEqual(truth.header.stamp, frame.header.stamp)
        for _, t in pairs[1:]:
            self.assertEqual(t.clip_id, "open_door-250123")

        # Seed 0: the schedule's next seed (the director's and the cooperator's call).
        result = self.set_scene(scene="wave_hand", seed=0)
        answered = rospy.Time.now()
        self.assertTrue(result.success, result.message)
        _, truth = self.frames_after(answered, 1)[0]
        self.assertEqual(truth.scene, "wave_hand")
        self.assertGreaterEqual(truth.seed, 200000)
        self.assertEqual(truth.clip_id, "wave_hand-%06d" % truth.seed)

    def test_3_the_room_and_view_follow_world_variation(self):
        # ~person/world_variation as the launch file gives it (this test's ~world_variation).
        # Of 300 seeds of config/variations.yaml, 260191 gives the darkest empty-room view (mean
        # pixel 72 at 160x100) and 260066 the brightest (152) as performance seeds; the world
        # file's room alone would look the same for both.
        mode = rospy.get_param("~world_variation", "stream")
        means = {}
        for seed in (260191, 260066, 260191):
            result = self.set_scene(scene="do_nothing", seed=seed)
            answered = rospy.Time.now()
            self.assertTrue(result.success, result.message)
            means.setdefault(seed, []).append(self.brightness_after(answered, 10))
        rospy.loginfo("world_variation %s: head camera mean pixel value: seed 260191 %s, seed 260066 %s", mode,
                      means[260191], means[260066])
        if mode == "performance":
            # From the first frame after the call the head camera films the room under the
            # performance's variation, as the exporter's clip of that seed: the picture jumps.
            self.assertGreater(means[260066][0] - means[260191][0], 30.0)
        else:
            # stream: the room keeps the stream's one look whatever the performance's seed; only
            # the person, walking over, differs.
            self.assertEqual(mode, "stream")
            self.assertLess(abs(means[260066][0] - means[260191][0]), 8.0)
        # The same seed again: the same room (from the nominal world, nothing accumulates); only
        # the person, walking over from elsewhere, differs.
        self.assertLess(abs(means[260191][1] - means[260191][0]), 8.0)

if __name__ == "__main__":
    rospy.init_node("test_standin_set_scene")
    rostest.rosrun("bala", "standin_set_scene", SetSceneTest)
