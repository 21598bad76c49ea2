#!/usr/bin/python3
"""rostest for frame_capture: rate, size, encoding, stamps, bad input (a frame stamped in the
future among them), lazy subscription, dynamic_reconfigure, the bounds of max_future_stamp.
A publisher thread plays a 640x400 bgr8 camera at 30 Hz."""
import os
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
from dynamic_reconfigure.client import Client as ReconfigureClient
from sensor_msgs.msg import Image

from bala.msg import FrameCaptureStats

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import run_to_exit  # noqa: E402

CAMERA = "/test_camera/image"
BUFF = 8 * 1024 * 1024
FUTURE_STAMP = rospy.Time(4000000000)


class SyntheticCamera(threading.Thread):
    """Publishes 640x400 bgr8 at 30 Hz, stamped with ROS time; optionally also bad images."""

    def __init__(self):
        super().__init__(daemon=True)
        self.pub = rospy.Publisher(CAMERA, Image, queue_size=10)
        self.stamps = set()
        self.lock = threading.Lock()
        self.bad_every = 0  # publish a malformed image after every n-th good one (0 = none)
        self.bad_kinds = ["zero_size", "step_mismatch", "unsupported_encoding"]
        self.bad_sent = {k: 0 for k in self.bad_kinds}
        self.future_pending = threading.Event()  # set: publish one frame stamped FUTURE_STAMP next
        self.future_sent_at = None  # time.monotonic() when it went out
        pixels = np.zeros((400, 640, 3), np.uint8)
        pixels[:, :, 0] = (np.arange(640) * 255 // 639).astype(np.uint8)[None, :]  # blue ramps left to right
        self.good_bytes = pixels.tobytes()

    def make(self, stamp, kind=None):
        msg = Image(height=400, width=640, encoding="bgr8", step=640 * 3, data=self.good_bytes)
        msg.header.stamp = stamp
        msg.header.frame_id = "head_camera"
        if kind == "zero_size":
            msg.width, msg.step, msg.data = 0, 0, b""
        elif kind == "step_mismatch":
            msg.data = self.good_bytes[:-640]
        elif kind == "unsupported_encoding":
            msg.encoding = "bayer_rggb8"
        return msg

    def run(self):
        rate = rospy.Rate(30)
        n = 0
        while not rospy.is_shutdown():
            stamp = rospy.Time.now()
            with self.lock:
                self.stamps.add(stamp.to_nsec())
            self.pub.publish(self.make(stamp))
            n += 1
            if self.future_pending.is_set():  # a good image, stamped far in the future (year 2096)
                self.pub.publish(self.make(FUTURE_STAMP))
                self.future_sent_at = time.monotonic()
                self.future_pending.clear()
            if self.bad_every and n % self.bad_every == 0:
                kind = self.bad_kinds[(n // self.bad_every) % len(self.bad_kinds)]
                self.pub.publish(self.make(stamp + rospy.Duration(0.001), kind))
                self.bad_sent[kind] += 1
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                return


class Collector:
    def __init__(self, topic):
        self.frames = []
        self.lock = threading.Lock()
        self.sub = rospy.Subscriber(topic, Image, self.callback, queue_size=1, buff_size=BUFF)

    def callback(self, msg):
        with self.lock:
            self.frames.append((time.monotonic(), msg))

    def take(self):
        with self.lock:
            frames, self.frames = self.frames, []
        return frames

    def close(self):
        self.sub.unregister()


def latest_stats(topic, timeout=5.0):
    return rospy.wait_for_message(topic, FrameCaptureStats, timeout=timeout)


class TestFrameCapture(unittest.TestCase):
    camera = None

    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_frame_capture")
        cls.camera = SyntheticCamera()
        cls.camera.start()

    def measure(self, topic, seconds):
        collector = Collector(topic)
        deadline = time.monotonic() + 10.0
        while not collector.frames and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertTrue(collector.frames, "no frame on %s within 10 s" % topic)
        collector.take()  # start counting from a running stream
        time.sleep(seconds)
        frames = collector.take()
        collector.close()
        return frames

    def check_stream(self, topic):
        frames = self.measure(topic, 6.0)
        rate = len(frames) / 6.0
        self.assertGreaterEqual(rate, 9.0, "rate %.2f Hz" % rate)
        self.assertLessEqual(rate, 11.0, "rate %.2f Hz" % rate)
        with self.camera.lock:
            sent = set(self.camera.stamps)
        for _, msg in frames:
            self.assertEqual((msg.width, msg.height, msg.encoding), (227, 227, "rgb8"))
            self.assertEqual(msg.step, 227 * 3)
            self.assertEqual(len(msg.data), 227 * 227 * 3)
            self.assertEqual(msg.header.frame_id, "head_camera")
            self.assertIn(msg.header.stamp.to_nsec(), sent, "output stamp is not an input stamp")
        # bgr8 input, blue channel = column index: after the crop the output's blue ramps up.
        pixels = np.frombuffer(frames[-1][1].data, np.uint8).reshape(227, 227, 3)
        self.assertLess(int(pixels[100, 2, 2]), int(pixels[100, 224, 2]))
        stamps = [m.header.stamp.to_sec() for _, m in frames]
        self.assertEqual(stamps, sorted(stamps))
        return frames

    def test_1_lazy_then_rate_size_stamps(self):
        stats = latest_stats("/bala/frame_capture/stats")
        self.assertFalse(stats.subscribed, "subscribed to the camera with nobody listening")
        self.check_stream("/bala/frame")
        self.check_stream("/nodelet_check/frame")  # the same nodelet inside a manager
        time.sleep(2.5)  # the lazy subscription ends when the last subscriber leaves
        self.assertFalse(latest_stats("/bala/frame_capture/stats").subscribed)

    def test_2_malformed_rejected_good_keep_flowing(self):
        collector = Collector("/bala/frame")
        time.sleep(1.5)
        before = latest_stats("/bala/frame_capture/stats")
        self.camera.bad_every = 2
        collector.take()
        time.sleep(6.0)
        self.camera.bad_every = 0
        frames = collector.take()
        time.sleep(1.5)
        after = latest_stats("/bala/frame_capture/stats")
        collector.close()
        rate = len(frames) / 6.0
        self.assertGreaterEqual(rate, 9.0, "good frames stopped flowing: %.2f Hz" % rate)
        self.assertLessEqual(rate, 11.0)
        counts_before = dict(zip(before.reject_reasons, before.reject_counts))
        counts_after = dict(zip(after.reject_reasons, after.reject_counts))
        for kind in self.camera.bad_kinds:
            self.assertGreater(counts_after[kind] - counts_before[kind], 10, kind)
        self.assertEqual(after.rejected, sum(after.reject_counts))
        self.assertEqual(counts_after["stamp_backwards"], counts_before["stamp_backwards"])

    def test_3_reconfigure_period(self):
        client = ReconfigureClient("/bala/frame_capture", timeout=10)
        try:
            client.update_configuration({"period": 0.2})
            frames = self.measure("/bala/frame", 6.0)
            rate = len(frames) / 6.0
            self.assertGreaterEqual(rate, 4.5, "rate %.2f Hz after period 0.2" % rate)
            self.assertLessEqual(rate, 5.5, "rate %.2f Hz after period 0.2" % rate)
            self.assertAlmostEqual(latest_stats("/bala/frame_capture/stats").period, 0.2, places=6)
        finally:
            client.update_configuration({"period": 0.1})
        frames = self.measure("/bala/frame", 4.0)
        self.assertGreaterEqual(len(frames) / 4.0, 9.0)

    def test_4_future_stamp_refused_and_good_frames_flow_on(self):
        collector = Collector("/bala/frame")
        deadline = time.monotonic() + 10.0
        while not collector.frames and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertTrue(collector.frames, "no frame on /bala/frame within 10 s")
        time.sleep(1.5)
        before = latest_stats("/bala/frame_capture/stats")
        collector.take()
        self.camera.future_pending.set()
        deadline = time.monotonic() + 5.0
        while self.camera.future_pending.is_set() and time.monotonic() < deadline:
            time.sleep(0.01)
        self.assertFalse(self.camera.future_pending.is_set(), "the camera did not send the future frame")
        sent_at = self.camera.future_sent_at
        time.sleep(4.0)
        frames = collector.take()
        time.sleep(1.5)
        after = latest_stats("/bala/frame_capture/stats")
        collector.close()
        later = [(t, m) for t, m in frames if t > sent_at]
        self.assertTrue(later, "no frame at all after the one stamped in the future")
        self.assertLess(later[0][0] - sent_at, 0.5, "the output paused after the future frame")
        rate = len([1 for t, _ in later if t <= sent_at + 4.0]) / 4.0
        self.assertGreaterEqual(rate, 9.0, "good frames stopped flowing after a future stamp: %.2f Hz" % rate)
        self.assertNotIn(FUTURE_STAMP, [m.header.stamp for _, m in frames])
        counts_before = dict(zip(before.reject_reasons, before.reject_counts))
        counts_after = dict(zip(after.reject_reasons, after.reject_counts))
        self.assertEqual(counts_after["stamp_future"] - counts_before["stamp_future"], 1)
        self.assertEqual(counts_after["stamp_backwards"], counts_before["stamp_backwards"])
        self.assertEqual(after.rejected, sum(after.reject_counts))

    def test_5_max_future_stamp_out_of_bounds_stops_the_node(self):
        status, output = run_to_exit(["rosrun", "bala", "frame_capture", "__name:=frame_capture_bounds",
                                      "_max_future_stamp:=20.0", "_image_topic:=/nowhere/image"])
        if status is None:
            self.fail("frame_capture kept running with max_future_stamp 20 s (allowed: 0 to 10 s):\n" + output)
        self.assertIn("max_future_stamp 20 s is outside [0, 10] s", output)


if __name__ == "__main__":
    rostest.rosrun("bala", "frame_capture", TestFrameCapture)
