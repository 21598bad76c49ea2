#!/usr/bin/python3
"""rostest: rviz loads config/bala.rviz on a virtual display (xvfb-run): within a minute it
subscribes to the topics of all its displays (robot tf, the viz node's three images, the face
screen, the knowledge graph's markers), keeps running, draws a window, and prints no error.
A configuration naming a display class that does not exist is reported (the check can fail)."""
import os
import tempfile
import time
import unittest

import rospkg
import rospy
import rostest

from bala.rviz_xvfb import RvizUnderXvfb

TOPICS = ["/tf", "/tf_static", "/bala/overlay", "/bala/confidence_plot", "/bala/q_matrix", "/robot/xdisplay",
          "/bala/graph_markers"]
CONFIG = os.path.join(rospkg.RosPack().get_path("bala"), "config", "bala.rviz")


class RvizConfigTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_rviz_config")

    def test_bala_rviz_loads_without_errors(self):
        with RvizUnderXvfb(CONFIG, 1280, 800) as rviz:
            self.assertTrue(rviz.wait_for_topics(TOPICS, timeout=60.0),
                            "rviz did not subscribe to %s:\n%s" % (TOPICS, rviz.log_text()))
            time.sleep(2.0)  # displays report load problems right after they start
            self.assertTrue(rviz.alive(), "rviz exited:\n" + rviz.log_text())
            screen = rviz.screenshot()
            self.assertEqual(screen.shape, (800, 1280, 3))
            self.assertGreater(len({tuple(p) for p in screen[::20, ::20].reshape(-1, 3)}), 10, "blank screen")
        self.assertEqual(rviz.log_problems(), [], rviz.log_text())

    def test_an_unknown_display_class_is_reported(self):
        with open(CONFIG) as f:
            text = f.read().replace("Class: rviz/MarkerArray", "Class: rviz/NoSuchDisplay", 1)
        with tempfile.NamedTemporaryFile("w", suffix=".rviz", delete=False) as f:
            f.write(text)
        try:
            with RvizUnderXvfb(f.name, 800, 600) as rviz:
                rviz.wait_for_topics(["/bala/overlay"], timeout=60.0)
                time.sleep(2.0)
            self.assertTrue([line for line in rviz.log_problems() if "rviz/NoSuchDisplay" in line],
                            "no error reported for rviz/NoSuchDisplay:\n" + rviz.log_text())
        finally:
            os.remove(f.name)


if __name__ == "__main__":
    rostest.rosrun("bala", "test_rviz_config", RvizConfigTest)
