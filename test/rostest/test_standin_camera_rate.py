#!/usr/bin/python3
"""rostest: /cameras/head_camera/image arrives at >= 25 Hz, 640x400 bgra8, with camera_info, while the
person performs (it is on by default); every frame has its ground truth on /standin/scene with
the same stamp."""
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image

from bala.msg import StandinScene

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import StampedLog, wait_for  # noqa: E402

BUFF = 16 * 1024 * 1024


class HeadCameraRate(unittest.TestCase):
    def test_head_camera_streams_at_25_hz_or_more(self):
        stamps, infos, lock = [], [], threading.Lock()
        last = {}

        def on_image(msg):
            with lock:
                stamps.append((time.monotonic(), msg.header.stamp))
                last["image"] = msg

        def on_info(msg):
            with lock:
                infos.append(msg)

        truth = StampedLog("/standin/scene", StandinScene, queue_size=500)
        rospy.Subscriber("/cameras/head_camera/image", Image, on_image, queue_size=1, buff_size=BUFF, tcp_nodelay=True)
        rospy.Subscriber("/cameras/head_camera/camera_info", CameraInfo, on_info, queue_size=5)
        rospy.wait_for_message("/cameras/head_camera/image", Image, timeout=30)
        time.sleep(1.0)  # let the stream settle
        with lock:
            del stamps[:]
        time.sleep(4.0)
        with lock:
            n = len(stamps)
            span = stamps[-1][0] - stamps[0][0] if n > 1 else 0.0
            frame_stamps = [s for _, s in stamps]
            image = last["image"]
            info = infos[-1]
        rate = (n - 1) / span if span > 0 else 0.0
        rospy.loginfo("head camera with the person: %d frames in %.2f s = %.1f Hz", n, span, rate)
        self.assertGreaterEqual(rate, 25.0, "head camera at %.1f Hz" % rate)
        self.assertEqual((image.width, image.height, image.encoding), (640, 400, "bgra8"))
        self.assertEqual(image.step, 640 * 4)
        self.assertEqual(image.header.frame_id, "head_camera")
        self.assertEqual((info.width, info.height), (640, 400))
        self.assertEqual(info.header.frame_id, "head_camera")
        self.assertAlmostEqual(info.K[2], 319.5, places=3)
        # The person is there, and each frame's ground truth carries the frame's stamp.
        self.assertTrue(wait_for(lambda: all(s.to_nsec() in truth.by_stamp() for s in frame_stamps), 2.0),
                        "%d of %d frames without ground truth of the same stamp"
                        % (sum(s.to_nsec() not in truth.by_stamp() for s in frame_stamps), n))
        scenes = {truth.by_stamp()[s.to_nsec()].clip_id for s in frame_stamps}
        rospy.loginfo("ground truth of the measured frames: %s", sorted(scenes))
        self.assertTrue(all(scenes))


if __name__ == "__main__":
    rospy.init_node("test_standin_camera_rate")
    rostest.rosrun("bala", "standin_camera_rate", HeadCameraRate)
