#!/usr/bin/python3
"""rostest of baxter_standin's Baxter SDK interface (see standin.test)."""
import math
import os
import re
import sys
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from baxter_core_msgs.msg import AssemblyState, HeadPanCommand, HeadState, JointCommand, NavigatorState
from baxter_core_msgs.msg import DigitalIOState, DigitalIOStates, DigitalOutputCommand, EndpointState
from baxter_core_msgs.srv import CloseCamera, ListCameras, OpenCamera
from baxter_core_msgs.msg import CameraSettings
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import CameraInfo, Image, JointState
from std_msgs.msg import Bool, Empty

from bala.srv import Demonstrate, PressNavigatorButton, SetScene

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import Latest  # noqa: E402

BUFF = 16 * 1024 * 1024


def joint(msg, name):
    return msg.position[msg.name.index(name)]


class StandinInterface(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.joints = Latest("/robot/joint_states", JointState)
        cls.state = Latest("/robot/state", AssemblyState)
        cls.head = Latest("/robot/head/head_state", HeadState)
        cls.rosout = Latest("/rosout", Log, keep=True, queue_size=100)
        cls.cmd = {s: rospy.Publisher("/robot/limb/%s/joint_command" % s, JointCommand, queue_size=10)
                   for s in ("left", "right")}
        cls.enable = rospy.Publisher("/robot/set_super_enable", Bool, queue_size=1, latch=True)
        cls.stop = rospy.Publisher("/robot/set_super_stop", Empty, queue_size=1)
        cls.reset = rospy.Publisher("/robot/set_super_reset", Empty, queue_size=1)
        cls.head_pan = rospy.Publisher("/robot/head/command_head_pan", HeadPanCommand, queue_size=1)
        cls.xdisplay = rospy.Publisher("/robot/xdisplay", Image, queue_size=1, latch=True)
        for srv in ("/cameras/list", "/cameras/open", "/cameras/close", "/standin/press_navigator_button"):
            rospy.wait_for_service(srv, timeout=30)
        cls.joints.get(30)
        for pub in list(cls.cmd.values()) + [cls.head_pan]:
            end = time.monotonic() + 5
            while pub.get_num_connections() == 0 and time.monotonic() < end:
                time.sleep(0.05)

    def set_enabled(self, on):
        self.enable.publish(Bool(on))
        self.state.get(5, lambda m: m.enabled == on)

    def command(self, side, names, values, mode=JointCommand.POSITION_MODE, duration=0.0, rate=50.0):
        msg = JointCommand(mode=mode, names=names, command=values)
        end = time.monotonic() + duration
        while True:
            self.cmd[side].publish(msg)
            if time.monotonic() >= end:
                return
            time.sleep(1.0 / rate)

    def warnings_since(self, t0, text):
        with self.rosout.lock:
            logs = [m for m in self.rosout.all if m.level >= Log.WARN and m.header.stamp.to_sec() >= t0]
        return [m.msg for m in logs if text in m.msg]

    # ---------------------------------------------------------------- cameras
    def test_cameras_open_close_and_at_most_two(self):
        cameras = rospy.ServiceProxy("/cameras/list", ListCameras)().cameras
        self.assertEqual(sorted(cameras), ["head_camera", "left_hand_camera", "right_hand_camera"])
        open_camera = rospy.ServiceProxy("/cameras/open", OpenCamera)
        close_camera = rospy.ServiceProxy("/cameras/close", CloseCamera)
        image = Latest("/cameras/head_camera/image", Image, queue_size=1, buff_size=BUFF)
        self.assertEqual(image.get(15).width, 640)
        self.assertEqual(open_camera("head_camera", CameraSettings(width=320, height=200, fps=30)).err, 0)
        small = image.get(5, lambda m: m.width == 320)
        self.assertEqual((small.width, small.height, small.step), (320, 200, 320 * 4))
        info = rospy.wait_for_message("/cameras/head_camera/camera_info", CameraInfo, timeout=5)
        self.assertEqual((info.width, info.height), (320, 200))
        self.assertNotEqual(open_camera("head_camera", CameraSettings(width=800, height=600, fps=30)).err, 0)
        # Two open (head + left hand); the third fails like on Baxter until one closes.
        self.assertEqual(open_camera("left_hand_camera", CameraSettings(width=640, height=400, fps=30)).err, 0)
        hand = Latest("/cameras/left_hand_camera/image", Image, queue_size=1, buff_size=BUFF)
        self.assertEqual(hand.get(10).header.frame_id, "left_hand_camera")
        self.assertNotEqual(open_camera("right_hand_camera", CameraSettings(width=640, height=400, fps=30)).err, 0)
        self.assertEqual(close_camera("left_hand_camera").err, 0)
        self.assertEqual(open_camera("right_hand_camera", CameraSettings(width=320, height=200, fps=15)).err, 0)
        self.assertEqual(close_camera("right_hand_camera").err, 0)
        self.assertEqual(open_camera("head_camera", CameraSettings(width=640, height=400, fps=30)).err, 0)
        self.assertNotEqual(open_camera("tail_camera", CameraSettings(width=640, height=400, fps=30)).err, 0)
        for sub in (image.sub, hand.sub):
            sub.unregister()

    def test_chest_rgbd_camera(self):
        rgb = rospy.wait_for_message("/camera/rgb/image_raw", Image, timeout=15)
        depth = rospy.wait_for_message("/camera/depth/image_raw", Image, timeout=15)
        self.assertEqual((rgb.width, rgb.height, rgb.encoding), (640, 480, "rgb8"))
        self.assertEqual((depth.width, depth.height, depth.encoding), (640, 480, "32FC1"))
        d = np.frombuffer(depth.data, dtype=np.float32).reshape(480, 640)
        finite = d[np.isfinite(d)]
        self.assertGreater(finite.size, 0.9 * d.size)
        # Metres: the room is a few metres deep.
        self.assertGreater(float(np.median(finite)), 0.5)
        self.assertLess(float(np.max(finite)), 8.0)

    # ---------------------------------------------------------------- arms
    def test_position_command_reaches_target(self):
        self.set_enabled(True)
        start = joint(self.joints.get(), "left_s0")
        target = start + 0.5 if start < 0.5 else start - 0.5
        t0 = time.monotonic()
        publisher_done = threading.Event()

        def publish():
            while not publisher_done.is_set():
                self.command("left", ["left_s0"], [target])
                time.sleep(0.02)

        threading.Thread(target=publish, daemon=True).start()
        try:
            self.joints.get(3.0, lambda m: abs(joint(m, "left_s0") - target) < 0.01)
        finally:
            publisher_done.set()
        self.assertLess(time.monotonic() - t0, 3.0)

    def test_nothing_moves_while_disabled(self):
        self.set_enabled(False)
        try:
            before = self.joints.get()
            self.command("right", ["right_s0", "right_e1"], [0.6, 1.5], duration=1.0)
            self.head_pan.publish(HeadPanCommand(target=0.8, speed_ratio=1.0, enable_pan_request=2))
            time.sleep(0.3)
            after = self.joints.get()
            for name in before.name:
                self.assertAlmostEqual(joint(before, name), joint(after, name), places=9, msg=name)
        finally:
            self.set_enabled(True)

    def test_malformed_commands_are_rejected_with_a_warning(self):
        self.set_enabled(True)
        time.sleep(0.3)
        before = self.joints.get()
        t0 = rospy.Time.now().to_sec() - 0.5
        nan = float("nan")
        cases = [
            (JointCommand(mode=1, names=["left_s9"], command=[0.4]), "unknown joint 'left_s9'"),
            (JointCommand(mode=1, names=["left_s0"], command=[nan]), "not finite"),
            (JointCommand(mode=1, names=["left_s0", "left_s1"], command=[0.4]), "2 joint names but 1 command values"),
            (JointCommand(mode=9, names=["left_s0"], command=[0.4]), "unknown mode 9"),
        ]
        for msg, _ in cases:
            for _ in range(5):
                self.cmd["left"].publish(msg)
                time.sleep(0.05)
        time.sleep(1.0)
        for _, text in cases:
            self.assertTrue(self.warnings_since(t0, text), "no warning containing %r" % text)
        after = self.joints.get()
        for name in before.name:
            if name.startswith("left_"):
                self.assertAlmostEqual(joint(before, name), joint(after, name), places=6, msg=name)

    def test_stop_and_reset(self):
        try:
            self.stop.publish(Empty())
            s = self.state.get(5, lambda m: m.stopped)
            self.assertFalse(s.enabled)
            self.enable.publish(Bool(True))  # refused while stopped
            time.sleep(0.5)
            self.assertFalse(self.state.get().enabled)
            self.reset.publish(Empty())
            self.state.get(5, lambda m: not m.stopped and not m.enabled)
        finally:
            self.set_enabled(True)

    def test_joint_states_at_100_hz(self):
        count = [0]
        sub = rospy.Subscriber("/robot/joint_states", JointState, lambda m: count.__setitem__(0, count[0] + 1),
                               queue_size=200)
        time.sleep(0.5)
        count[0] = 0
        time.sleep(2.0)
        sub.unregister()
        self.assertGreater(count[0] / 2.0, 85.0)
        names = self.joints.get().name
        self.assertEqual(len(names), 15)
        self.assertEqual(names, sorted(names))
        self.assertIn("head_pan", names)

    # ---------------------------------------------------------------- head, navigators, tf
    def test_head_pans(self):
        self.set_enabled(True)
        self.head_pan.publish(HeadPanCommand(target=0.4, speed_ratio=1.0, enable_pan_request=1))
        h = self.head.get(5, lambda m: abs(m.pan - 0.4) < 0.01)
        self.assertTrue(h.isPanEnabled)
        self.joints.get(2, lambda m: abs(joint(m, "head_pan") - 0.4) < 0.01)
        self.head_pan.publish(HeadPanCommand(target=0.0, speed_ratio=1.0, enable_pan_request=2))
        self.head.get(5, lambda m: abs(m.pan) < 0.01)
        nod = rospy.Publisher("/robot/head/command_head_nod", Bool, queue_size=1)
        end = time.monotonic() + 5
        while nod.get_num_connections() == 0 and time.monotonic() < end:
            time.sleep(0.05)
        nod.publish(Bool(True))
        self.head.get(3, lambda m: m.isNodding)
        self.head.get(3, lambda m: not m.isNodding)

    def test_navigator_button_press(self):
        nav = Latest("/robot/navigators/left_navigator/state", NavigatorState)
        self.assertEqual(nav.get(5).button_names[:3], ["OK", "BACK", "SHOW"])
        press = rospy.ServiceProxy("/standin/press_navigator_button", PressNavigatorButton)
        res = press(navigator="left", button=0, duration=0.3, wheel_delta=0)
        self.assertTrue(res.success, res.message)
        nav.get(2, lambda m: m.buttons[0])
        nav.get(2, lambda m: not m.buttons[0])
        self.assertFalse(press(navigator="elbow", button=0, duration=0.3, wheel_delta=0).success)
        nav.sub.unregister()

    def test_tf_for_every_link(self):
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        for frame in ("base", "head_camera", "left_hand_camera", "right_hand_camera", "left_gripper", "display",
                      "camera_rgb_optical_frame", "camera_depth_optical_frame", "pedestal"):
            t = buffer.lookup_transform("world", frame, rospy.Time(0), rospy.Duration(10))
            self.assertTrue(math.isfinite(t.transform.translation.x), frame)
        base = buffer.lookup_transform("world", "base", rospy.Time(0), rospy.Duration(5))
        self.assertAlmostEqual(base.transform.translation.z, 0.93, places=6)

    # ---------------------------------------------------------------- what the SDK waits for at start-up
    def test_software_version_passes_the_sdk_check(self):
        # RobotEnable(versioned=True): the first three numbers of rethink/software_version must be
        # one of the SDK's compatible robot versions, 1.2.0 for SDK 1.2.0.
        version = rospy.get_param("/rethink/software_version")
        match = re.search(r"^([0-9]+)\.([0-9]+)\.([0-9]+)", version)
        self.assertIsNotNone(match, version)
        self.assertEqual(match.string[match.start(1):match.end(3)], "1.2.0")

    def test_endpoint_states(self):
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        for side in ("left", "right"):
            count = [0]
            ep = Latest("/robot/limb/%s/endpoint_state" % side, EndpointState)
            counter = rospy.Subscriber("/robot/limb/%s/endpoint_state" % side, EndpointState,
                                       lambda m: count.__setitem__(0, count[0] + 1), queue_size=200)
            # Limb() waits 1 s (baxter_dataflow.wait_for's default) for a first endpoint state.
            first = ep.get(1.0)
            self.assertEqual(first.header.frame_id, "base")
            w = first.wrench
            self.assertEqual((w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z), (0.0,) * 6)
            time.sleep(0.5)
            count[0] = 0
            time.sleep(1.0)
            self.assertGreater(count[0], 85, "endpoint_state of %s arm below ~100 Hz" % side)
            counter.unregister()
            # A still arm: no twist, and the pose is the gripper frame's (robot_state_publisher's tf).
            still = ep.get(5, lambda m: math.sqrt(m.twist.linear.x ** 2 + m.twist.linear.y ** 2 +
                                                  m.twist.linear.z ** 2 + m.twist.angular.x ** 2 +
                                                  m.twist.angular.y ** 2 + m.twist.angular.z ** 2) < 1e-4)
            o = still.pose.orientation
            self.assertAlmostEqual(o.x ** 2 + o.y ** 2 + o.z ** 2 + o.w ** 2, 1.0, places=6)
            t = buffer.lookup_transform("base", "%s_gripper" % side, rospy.Time(0), rospy.Duration(10))
            p, r = t.transform.translation, t.transform.rotation
            for a, b in ((p.x, still.pose.position.x), (p.y, still.pose.position.y), (p.z, still.pose.position.z)):
                self.assertAlmostEqual(a, b, delta=2e-3, msg="%s endpoint position vs tf" % side)
            dot = abs(r.x * o.x + r.y * o.y + r.z * o.z + r.w * o.w)
            self.assertGreater(dot, 0.9999, "%s endpoint orientation vs tf" % side)
            ep.sub.unregister()

    def test_digital_io_lights_and_buttons(self):
        light = Latest("/robot/digital_io/left_outer_light/state", DigitalIOState)
        cuff = Latest("/robot/digital_io/left_lower_cuff/state", DigitalIOState)
        back = Latest("/robot/digital_io/left_button_back/state", DigitalIOState)
        nav = Latest("/robot/navigators/left_navigator/state", NavigatorState)
        # DigitalIO() waits 2 s for a first state; isInputOnly tells outputs from inputs.
        self.assertFalse(light.get(2.0).isInputOnly)
        self.assertTrue(cuff.get(2.0).isInputOnly)
        self.assertTrue(back.get(2.0).isInputOnly)
        command = rospy.Publisher("/robot/digital_io/command", DigitalOutputCommand, queue_size=10)
        end = time.monotonic() + 5
        while command.get_num_connections() == 0 and time.monotonic() < end:
            time.sleep(0.05)

        def set_output(value):  # as DigitalIO.set_output(): command until the state says so (2 s)
            end = time.monotonic() + 2.0
            while time.monotonic() < end:
                command.publish(DigitalOutputCommand(name="left_outer_light", value=value))
                time.sleep(0.01)
                if light.msg is not None and light.msg.state == (DigitalIOState.ON if value else DigitalIOState.OFF):
                    return
            self.fail("left_outer_light did not turn %s" % ("on" if value else "off"))

        try:
            set_output(True)
            nav.get(2, lambda m: m.lights[m.light_names.index("outer")] and not m.lights[m.light_names.index("inner")])
            all_states = rospy.wait_for_message("/robot/digital_io_states", DigitalIOStates, timeout=2)
            self.assertEqual(all_states.states[all_states.names.index("left_outer_light")].state, DigitalIOState.ON)
            self.assertIn("torso_right_inner_light", all_states.names)
            # Unknown components and inputs are refused with a warning, and nothing changes.
            t0 = rospy.Time.now().to_sec() - 0.5
            for name in ("nose_light", "left_lower_cuff"):
                for _ in range(3):
                    command.publish(DigitalOutputCommand(name=name, value=True))
                    time.sleep(0.05)
            time.sleep(0.5)
            self.assertTrue(self.warnings_since(t0, "unknown digital component 'nose_light'"))
            self.assertTrue(self.warnings_since(t0, "'left_lower_cuff' is an input"))
            self.assertEqual(cuff.get().state, DigitalIOState.OFF)
            self.assertNotIn("/robot/digital_io/nose_light/state", [t for t, _ in rospy.get_published_topics()])
        finally:
            set_output(False)
        nav.get(2, lambda m: not any(m.lights))
        # The navigator's buttons are digital inputs too.
        press = rospy.ServiceProxy("/standin/press_navigator_button", PressNavigatorButton)
        self.assertTrue(press(navigator="left", button=1, duration=0.5, wheel_delta=0).success)
        back.get(1, lambda m: m.state == DigitalIOState.PRESSED)
        back.get(2, lambda m: m.state == DigitalIOState.UNPRESSED)
        for latest in (light, cuff, back, nav):
            latest.sub.unregister()

    # ---------------------------------------------------------------- face screen
    def test_without_a_person_the_scene_services_refuse(self):
        # standin.test runs with person:=false: no ground truth, and a clear refusal.
        for name, kind in (("/standin/set_scene", SetScene), ("/standin/demonstrate", Demonstrate)):
            rospy.wait_for_service(name, timeout=10)
            result = rospy.ServiceProxy(name, kind)(scene="wave_hand", seed=0)
            self.assertFalse(result.success)
            self.assertIn("no person", result.message)
        self.assertNotIn("/standin/scene", [t for t, _ in rospy.get_published_topics()])

    def test_xdisplay_appears_on_the_face_screen(self):
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        observer = Latest("/standin/observer/image", Image, queue_size=1, buff_size=BUFF)
        info = rospy.wait_for_message("/standin/observer/camera_info", CameraInfo, timeout=15)
        t = buffer.lookup_transform("standin_observer_optical", "display", rospy.Time(0), rospy.Duration(10))
        p = t.transform.translation
        u = info.K[0] * p.x / p.z + info.K[2]
        v = info.K[4] * p.y / p.z + info.K[5]
        self.assertTrue(0 <= u < info.width and 0 <= v < info.height)

        def patch(msg):
            a = np.frombuffer(msg.data, dtype=np.uint8).reshape(msg.height, msg.width, 3)
            return a[int(v) - 3:int(v) + 4, int(u) - 3:int(u) + 4].reshape(-1, 3).astype(int)

        def is_green(msg):
            px = patch(msg)
            return bool(np.all(px[:, 1] > 180) and np.all(px[:, 0] < 60) and np.all(px[:, 2] < 60))

        self.assertFalse(is_green(observer.get(10)), "the face is green before any xdisplay image")
        green = np.zeros((600, 1024, 3), np.uint8)
        green[:, :, 1] = 255
        self.xdisplay.publish(Image(width=1024, height=600, encoding="bgr8", step=1024 * 3, data=green.tobytes()))
        observer.get(10, is_green)
        # A malformed image is rejected and the face keeps the last good one.
        t0 = rospy.Time.now().to_sec() - 0.5
        self.xdisplay.publish(Image(width=2048, height=600, encoding="bgr8", step=2048 * 3, data=b"\0" * 10))
        time.sleep(1.0)
        self.assertTrue(self.warnings_since(t0, "/robot/xdisplay image rejected"))
        self.assertTrue(is_green(observer.get(5)))
        observer.sub.unregister()


if __name__ == "__main__":
    rospy.init_node("test_standin_node")
    rostest.rosrun("bala", "standin_interface", StandinInterface)
