#!/usr/bin/python3
"""rostest: the person's skeleton on tf follows the person (standin_skeleton.test)."""
import os
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import CameraInfo
from tf2_msgs.msg import TFMessage

from bala.msg import StandinScene

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import StampedLog, wait_for  # noqa: E402

JOINTS = ["head", "neck", "torso", "left_shoulder", "left_elbow", "left_hand", "right_shoulder", "right_elbow",
          "right_hand", "left_hip", "left_knee", "left_foot", "right_hip", "right_knee", "right_foot"]
WALKING = ("walk", "walk_back")  # walk_across's phases in which the person walks
ROUNDING = 2e-6  # s: tf2's Python buffer returns stamps rounded to about a microsecond


def position(transform):
    t = transform.transform.translation
    return np.array([t.x, t.y, t.z])


class SkeletonTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.truth = StampedLog("/standin/scene", StandinScene, queue_size=500)
        cls.raw_tf = StampedLog("/tf", TFMessage, queue_size=500)  # messages() only: TFMessage has no header
        cls.tf = tf2_ros.Buffer(cache_time=rospy.Duration(30.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        assert wait_for(lambda: cls.truth.latest() is not None, 30)
        assert wait_for(lambda: cls.tf.can_transform("base", "person/head", rospy.Time(0)), 15)

    def test_frames_are_named_parented_and_stamped_like_the_camera_frames(self):
        for joint in JOINTS:
            t = self.tf.lookup_transform("world", "person/" + joint, rospy.Time(0))
            self.assertEqual(t.header.frame_id, "world")
            self.assertTrue(np.all(np.isfinite(position(t))))
        # person/head is not the robot's head link (robot_state_publisher's), which is ~1.5 m away.
        # Wait for the lookup itself: "world" -> "head" alone may hold one robot_state_publisher
        # sample, which the two chains' latest common time can miss (extrapolation error).
        self.assertTrue(wait_for(lambda: self.tf.can_transform("head", "person/head", rospy.Time(0)), 10))
        gap = position(self.tf.lookup_transform("head", "person/head", rospy.Time(0)))
        self.assertGreater(np.linalg.norm(gap), 0.5)
        # Every skeleton on /tf carries exactly the stamp of a ground-truth message, i.e. of a
        # head-camera frame, all 15 joints in one message. Only skeletons stamped after the first
        # ground truth this test received count: /tf may have connected earlier than /standin/scene.
        first_truth = self.truth.messages()[0].header.stamp

        def skeletons():
            return [m for m in self.raw_tf.messages()
                    if any(t.child_frame_id == "person/head" and t.header.stamp > first_truth for t in m.transforms)]
        self.assertTrue(wait_for(lambda: len(skeletons()) >= 10, 5.0), "fewer than 10 skeletons on /tf")
        for m in skeletons()[-10:]:
            self.assertEqual(sorted(t.child_frame_id for t in m.transforms), sorted("person/" + j for j in JOINTS))
            stamps = {t.header.stamp.to_nsec() for t in m.transforms}
            self.assertEqual(len(stamps), 1)
            found = wait_for(lambda: stamps <= set(self.truth.by_stamp()), 2.0)
            truth = sorted(self.truth.by_stamp())
            self.assertTrue(found, "a skeleton stamped %d ns unlike every head-camera frame (%d ground truths, "
                            "%d..%d ns)" % (min(stamps), len(truth), truth[0], truth[-1]))

    def sample(self):
        """(ground truth with the stamp of the latest skeleton, joint positions in the base frame)."""
        stamp = self.tf.lookup_transform("base", "person/head", rospy.Time(0)).header.stamp
        parts = {j: position(self.tf.lookup_transform("base", "person/" + j, stamp)) for j in JOINTS}
        self.assertTrue(wait_for(lambda: self.truth.at(stamp, ROUNDING) is not None, 2.0),
                        "no ground truth with the skeleton's stamp")
        return self.truth.at(stamp, ROUNDING), parts

    def test_skeleton_moves_as_the_ground_truth_says(self):
        # Sample every 0.1 s until 1 s of one walking phase of walk_across has been seen (the
        # list walk_across, wave_hand cycles, so one comes within a performance or two).
        samples, walk = [], []
        end = time.monotonic() + 30.0
        while time.monotonic() < end and len(walk) < 10:
            truth, parts = self.sample()
            samples.append((truth, parts))
            key = (truth.clip_id, truth.phase)
            walking = truth.scene == "walk_across" and truth.phase in WALKING
            walk = (walk if walk and walk[0][0] == key else []) + [(key, parts)] if walking else []
            time.sleep(0.1)
        rospy.loginfo("%d samples: %s", len(samples), sorted({(t.clip_id, t.phase) for t, _ in samples}))
        self.assertGreaterEqual(len(walk), 10, "never 1 s of walking in the ground truth")
        travel = np.linalg.norm(walk[-1][1]["head"][:2] - walk[0][1]["head"][:2])
        hand_travel = np.linalg.norm(walk[-1][1]["left_hand"] - walk[0][1]["left_hand"])
        rospy.loginfo("%s: head %.2f m, left hand %.2f m in %d samples", walk[0][0], travel, hand_travel, len(walk))
        self.assertGreater(travel, 0.25)  # a walking person, ~1 m/s
        self.assertGreater(hand_travel, 0.1)
        for _, p in samples:  # a human body, upright
            self.assertGreater(p["head"][2] - p["left_foot"][2], 1.2)
            self.assertGreater(p["head"][2], p["neck"][2])
            self.assertGreater(p["neck"][2], p["torso"][2])
            for side in ("left", "right"):
                self.assertLess(np.linalg.norm(p[side + "_hand"] - p[side + "_shoulder"]), 0.85)
                self.assertLess(np.linalg.norm(p[side + "_foot"] - p[side + "_hip"]), 1.15)

    def test_the_head_camera_sees_the_person(self):
        info = rospy.wait_for_message("/cameras/head_camera/camera_info", CameraInfo, timeout=10)
        self.assertTrue(wait_for(lambda: self.tf.can_transform("head_camera", "person/torso", rospy.Time(0)), 10))
        seen = 0
        for _ in range(10):
            p = position(self.tf.lookup_transform("head_camera", "person/torso", rospy.Time(0)))
            if p[2] > 0.3:
                u = info.K[0] * p[0] / p[2] + info.K[2]
                v = info.K[4] * p[1] / p[2] + info.K[5]
                seen += 0 <= u < info.width and 0 <= v < info.height
            time.sleep(0.1)
        self.assertGreater(seen, 0, "the person's torso never projects into the head camera's image")


if __name__ == "__main__":
    rospy.init_node("test_standin_skeleton")
    rostest.rosrun("bala", "standin_skeleton", SkeletonTest)
