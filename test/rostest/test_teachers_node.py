#!/usr/bin/python3
"""rostest of the teachers: simulated cooperator over ROS, console teacher over a pipe."""
import os
import threading
import time
import unittest

import rospy
import rostest

from bala.msg import Interaction, StandinScene
from bala.srv import AskHuman
from bala.teachers.console_node import ConsoleTeacherNode


class FakeStandin(threading.Thread):
    """Publishes ground truth at 10 Hz: wipe_table until switch_at, then open_door."""

    def __init__(self):
        super().__init__(daemon=True)
        self.pub = rospy.Publisher("/standin/scene", StandinScene, queue_size=10)
        self.t0 = rospy.Time.now()
        self.switch_at = self.t0 + rospy.Duration(3600.0)

    def scene_at(self, stamp):
        return "wipe_table" if stamp < self.switch_at else "open_door"

    def run(self):
        rate = rospy.Rate(10)
        while not rospy.is_shutdown():
            now = rospy.Time.now()
            scene = self.scene_at(now)
            msg = StandinScene(scene=scene, clip_id=scene + "-1", seed=1, phase="act", start=self.t0, end=self.t0)
            msg.header.stamp = now
            self.pub.publish(msg)
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                return


class TestTeachers(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_teachers")
        cls.standin = FakeStandin()
        cls.standin.start()
        rospy.wait_for_service("/bala/ask_human", timeout=20)
        cls.ask = rospy.ServiceProxy("/bala/ask_human", AskHuman)
        cls.logged = []
        rospy.Subscriber("/bala/interactions", Interaction, cls.logged.append)
        time.sleep(1.0)

    def question(self, qid, proposed, stamp=None):
        return self.ask(question_id=qid, stamp=stamp or rospy.Time.now(), text="?", proposed_scene=proposed,
                        candidates=[], timeout=5.0)

    def test_simulated_cooperator_answers_from_ground_truth(self):
        early = rospy.Time.now()
        self.standin.switch_at = early + rospy.Duration(1.5)
        reply = self.question(1, "wipe_table", early)
        self.assertEqual((reply.question_id, reply.answer), (1, 1))
        reply = self.question(2, "open_door", early)
        self.assertEqual((reply.answer, reply.scene_name), (2, "wipe_table"))
        while rospy.Time.now() < self.standin.switch_at + rospy.Duration(0.5):
            time.sleep(0.1)
        reply = self.question(3, "")  # "what is it?" about now: the scene changed
        self.assertEqual((reply.answer, reply.scene_name), (2, "open_door"))
        # A question about an earlier frame is answered about that frame.
        reply = self.question(4, "wipe_table", early)
        self.assertEqual(reply.answer, 1)
        time.sleep(0.5)
        logged = [(i.question_id, i.answer, i.scene_name, i.teacher) for i in self.logged]
        self.assertEqual(logged, [(1, 1, "", "simulated_cooperator"), (2, 2, "wipe_table", "simulated_cooperator"),
                                  (3, 2, "open_door", "simulated_cooperator"), (4, 1, "", "simulated_cooperator")])

    def test_console_teacher_over_a_pipe(self):
        read_fd, write_fd = os.pipe()
        stream_in = os.fdopen(read_fd, "r")
        stream_out = open(os.devnull, "w")
        # In its own namespace so as not to clash with the simulated cooperator's service.
        node = ConsoleTeacherNode(stream_in, stream_out, "/console_check/ask_human")
        ask = rospy.ServiceProxy("/console_check/ask_human", AskHuman)
        rospy.wait_for_service("/console_check/ask_human", timeout=5)
        writer = os.fdopen(write_fd, "w")

        def type_later(text, after):
            time.sleep(after)
            writer.write(text)
            writer.flush()

        threading.Thread(target=type_later, args=("bad;name\nTake Phone\n", 0.3), daemon=True).start()
        reply = ask(question_id=9, stamp=rospy.Time.now(), text="What is it?", proposed_scene="", candidates=[],
                    timeout=5.0)
        self.assertEqual((reply.question_id, reply.answer, reply.scene_name), (9, 2, "take_phone"))
        start = time.monotonic()
        reply = ask(question_id=10, stamp=rospy.Time.now(), text="Is this x?", proposed_scene="x", candidates=[],
                    timeout=1.0)
        self.assertEqual(reply.answer, 0)  # nobody typed: timeout -> UNKNOWN
        self.assertLess(time.monotonic() - start, 3.0)
        node.service.shutdown()


if __name__ == "__main__":
    rostest.rosrun("bala", "teachers", TestTeachers)
