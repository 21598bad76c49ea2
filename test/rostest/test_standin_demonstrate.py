#!/usr/bin/python3
"""rostest: /standin/demonstrate performs a scene now, then the schedule resumes (standin_demonstrate.test)."""
import os
import sys
import unittest

import rospy
import rostest

from bala.msg import StandinScene
from bala.srv import Demonstrate

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import StampedLog, refuse_unknown_scene, wait_for  # noqa: E402


class DemonstrateTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.truth = StampedLog("/standin/scene", StandinScene, queue_size=500)
        rospy.wait_for_service("/standin/demonstrate", timeout=30)
        cls.demonstrate = rospy.ServiceProxy("/standin/demonstrate", Demonstrate)
        assert wait_for(lambda: cls.truth.latest() is not None, 30)

    def test_1_unknown_scene_is_refused(self):
        refuse_unknown_scene(self, self.truth, self.demonstrate)

    def test_2_demonstration_then_the_schedule_resumes(self):
        interrupted = self.truth.wait(lambda m: m.scene == "wave_hand", 20)
        self.assertIsNotNone(interrupted)
        result = self.demonstrate(scene="answer_phone", seed=261000)
        answered = rospy.Time.now()
        self.assertTrue(result.success, result.message)
        self.assertGreater(result.start, answered)  # after walking over
        self.assertGreater((result.end - result.start).to_sec(), 5.0)
        first = self.truth.wait(lambda m: m.header.stamp > answered, 2.0)
        self.assertEqual(first.clip_id, "answer_phone-261000")
        self.assertEqual(first.phase, "transition")
        # The truth follows the demonstration to its end; then the list resumes after the
        # interrupted wave_hand: walk_across, not wave_hand again.
        wait = (result.end - answered).to_sec() + 10.0
        resumed = self.truth.wait(lambda m: m.header.stamp > answered and m.clip_id != "answer_phone-261000", wait)
        self.assertIsNotNone(resumed, "the demonstration never ended")
        demo = [m for m in self.truth.stamped_after(answered) if m.header.stamp < resumed.header.stamp]
        scripted = [m for m in demo if m.phase != "transition"]
        self.assertTrue(scripted, "answer_phone was never performed")
        self.assertTrue(all(m.clip_id == "answer_phone-261000" for m in demo))
        rospy.loginfo("demonstration: answered start %.2f end %.2f; performed %.2f .. %.2f; then %s",
                      result.start.to_sec(), result.end.to_sec(), scripted[0].header.stamp.to_sec(),
                      scripted[-1].header.stamp.to_sec(), resumed.clip_id)
        self.assertLess(abs((scripted[0].header.stamp - result.start).to_sec()), 0.3)
        self.assertLess(abs((scripted[-1].header.stamp - result.end).to_sec()), 1.0)  # the physics may lag a little
        self.assertEqual(resumed.scene, "walk_across")
        self.assertNotEqual(resumed.clip_id, interrupted.clip_id)


if __name__ == "__main__":
    rospy.init_node("test_standin_demonstrate")
    rostest.rosrun("bala", "standin_demonstrate", DemonstrateTest)
