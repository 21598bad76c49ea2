#!/usr/bin/python3
"""rostest of baxter_standin's IK services (see standin_ik.test)."""
import math
import os
import sys
import struct
import time
import unittest

import rospy
import rostest
from baxter_core_msgs.msg import AssemblyState, EndpointState, JointCommand
from baxter_core_msgs.srv import SolvePositionIK, SolvePositionIKRequest
from geometry_msgs.msg import Point, Pose, PoseStamped, Quaternion
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool, Header

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from rostest_support import Latest  # noqa: E402

SIDES = ("left", "right")
JOINTS = ("s0", "s1", "e0", "e1", "w0", "w1", "w2")
# The solver's tolerances (include/bala/standin/position_ik.h); commanding the answer adds the
# controller's residual, hence the looser bounds on endpoint_state.
POSITION_TOLERANCE, ORIENTATION_TOLERANCE = 1e-3, 1e-2


def service_name(side):
    return "/ExternalTools/%s/PositionKinematicsNode/IKService" % side


def result_types(resp):
    # As ik_service_client.py reads them: rospy gives uint8[] as bytes.
    return struct.unpack("<%dB" % len(resp.result_type), resp.result_type)


def angle_between(a, b):
    dot = abs(a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w)
    return 2.0 * math.acos(min(1.0, dot))


def distance(a, b):
    return math.sqrt((a.x - b.x) ** 2 + (a.y - b.y) ** 2 + (a.z - b.z) ** 2)


class StandinIk(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rosout = Latest("/rosout", Log, keep=True, queue_size=100)
        cls.state = Latest("/robot/state", AssemblyState)
        cls.joints = Latest("/robot/joint_states", JointState)
        cls.endpoint = {s: Latest("/robot/limb/%s/endpoint_state" % s, EndpointState) for s in SIDES}
        cls.cmd = {s: rospy.Publisher("/robot/limb/%s/joint_command" % s, JointCommand, queue_size=10)
                   for s in SIDES}
        cls.enable = rospy.Publisher("/robot/set_super_enable", Bool, queue_size=1, latch=True)
        cls.ik = {}
        for side in SIDES:
            rospy.wait_for_service(service_name(side), timeout=30)
            cls.ik[side] = rospy.ServiceProxy(service_name(side), SolvePositionIK)
        for side in SIDES:
            cls.endpoint[side].get(30)
            end = time.monotonic() + 5
            while cls.cmd[side].get_num_connections() == 0 and time.monotonic() < end:
                time.sleep(0.05)

    def request(self, poses, seeds=(), mode=SolvePositionIKRequest.SEED_AUTO, frame="base"):
        req = SolvePositionIKRequest()
        hdr = Header(stamp=rospy.Time.now(), frame_id=frame)
        for pose in poses:
            req.pose_stamp.append(PoseStamped(header=hdr, pose=pose))
        req.seed_angles.extend(seeds)
        req.seed_mode = mode
        return req

    def shifted(self, side, dx=0.03, dy=0.0, dz=0.04):
        now = self.endpoint[side].get().pose
        return Pose(position=Point(now.position.x + dx, now.position.y + dy, now.position.z + dz),
                    orientation=now.orientation)

    def warnings_since(self, t0, text):
        with self.rosout.lock:
            logs = [m for m in self.rosout.all if m.level >= Log.WARN and m.header.stamp.to_sec() >= t0]
        return [m.msg for m in logs if text in m.msg]

    def test_reachable_pose_is_solved_and_commanding_it_reaches_the_pose(self):
        self.enable.publish(Bool(True))
        self.state.get(5, lambda m: m.enabled)
        for side in SIDES:
            target = self.shifted(side)
            resp = self.ik[side](self.request([target]))
            self.assertEqual(len(resp.joints), 1)
            self.assertEqual(list(resp.isValid), [True], side)
            seeds = result_types(resp)
            self.assertNotEqual(seeds[0], resp.RESULT_INVALID, side)
            self.assertIn(seeds[0], (SolvePositionIKRequest.SEED_USER, SolvePositionIKRequest.SEED_CURRENT,
                                     SolvePositionIKRequest.SEED_NS_MAP))
            solution = resp.joints[0]
            self.assertEqual(list(solution.name), ["%s_%s" % (side, j) for j in JOINTS])
            self.assertEqual(len(solution.position), 7)
            self.assertTrue(all(math.isfinite(a) for a in solution.position))
            # Command the answer (as Limb.move_to_joint_positions would) and read endpoint_state.
            msg = JointCommand(mode=JointCommand.POSITION_MODE, names=list(solution.name),
                               command=list(solution.position))
            end = time.monotonic() + 10.0
            reached = None
            while time.monotonic() < end and reached is None:
                self.cmd[side].publish(msg)
                now = self.endpoint[side].get().pose
                if distance(now.position, target.position) < 2e-3 and \
                        angle_between(now.orientation, target.orientation) < 2e-2:
                    reached = now
                time.sleep(0.02)
            self.assertIsNotNone(reached, "%s endpoint_state did not reach the IK pose: %s vs %s" %
                                 (side, self.endpoint[side].get().pose, target))
            # Settled there, the endpoint is within the solver's tolerances (plus a little controller residual).
            for _ in range(100):
                self.cmd[side].publish(msg)
                time.sleep(0.02)
            settled = self.endpoint[side].get().pose
            self.assertLess(distance(settled.position, target.position), POSITION_TOLERANCE + 5e-4, side)
            self.assertLess(angle_between(settled.orientation, target.orientation), ORIENTATION_TOLERANCE + 5e-3, side)
            # Now at the answer: SEED_CURRENT succeeds from the current angles; SEED_USER from the answer.
            resp = self.ik[side](self.request([target], mode=SolvePositionIKRequest.SEED_CURRENT))
            self.assertEqual((list(resp.isValid), result_types(resp)), ([True], (SolvePositionIKRequest.SEED_CURRENT,)))
            resp = self.ik[side](self.request([target], seeds=[solution], mode=SolvePositionIKRequest.SEED_USER))
            self.assertEqual((list(resp.isValid), result_types(resp)), ([True], (SolvePositionIKRequest.SEED_USER,)))
            for a, b in zip(resp.joints[0].position, solution.position):
                self.assertAlmostEqual(a, b, delta=1e-3)

    def test_unreachable_pose_is_invalid(self):
        for side in SIDES:
            far = self.shifted(side, dx=3.0, dz=0.0)
            resp = self.ik[side](self.request([far]))
            self.assertEqual(list(resp.isValid), [False], side)
            self.assertEqual(result_types(resp), (resp.RESULT_INVALID,), side)
            self.assertEqual(list(resp.joints[0].name), ["%s_%s" % (side, j) for j in JOINTS])

    def test_malformed_poses_and_unknown_frames_are_invalid_with_a_warning(self):
        t0 = rospy.Time.now().to_sec()
        good = self.shifted("left", dx=0.02, dz=0.02)
        nan = Pose(position=Point(float("nan"), 0.0, 0.0), orientation=Quaternion(0, 0, 0, 1))
        zero = Pose(position=good.position, orientation=Quaternion(0, 0, 0, 0))
        resp = self.ik["left"](self.request([nan, zero, good]))
        self.assertEqual(list(resp.isValid), [False, False, True])
        self.assertEqual(result_types(resp)[:2], (resp.RESULT_INVALID, resp.RESULT_INVALID))
        resp = self.ik["left"](self.request([good], frame="nowhere"))
        self.assertEqual(list(resp.isValid), [False])
        resp = self.ik["left"](self.request([good], mode=SolvePositionIKRequest.SEED_USER))  # no seed given
        self.assertEqual(list(resp.isValid), [False])
        # A pose in another frame of the robot: the identity in left_gripper is where that endpoint is now.
        here = Pose(position=Point(0.0, 0.0, 0.0), orientation=Quaternion(0, 0, 0, 1))
        resp = self.ik["left"](self.request([here], frame="left_gripper", mode=SolvePositionIKRequest.SEED_CURRENT))
        self.assertEqual((list(resp.isValid), result_types(resp)), ([True], (SolvePositionIKRequest.SEED_CURRENT,)))
        # An empty request gets an empty answer.
        resp = self.ik["left"](self.request([], frame="base"))
        self.assertEqual((len(resp.joints), len(resp.isValid), len(resp.result_type)), (0, 0, 0))
        end = time.monotonic() + 5
        while time.monotonic() < end and not (self.warnings_since(t0, "malformed") and
                                               self.warnings_since(t0, "nowhere") and
                                               self.warnings_since(t0, "SEED_USER without")):
            time.sleep(0.05)
        self.assertTrue(self.warnings_since(t0, "malformed"), "no warning about the malformed poses")
        self.assertTrue(self.warnings_since(t0, "'nowhere'"), "no warning about the unknown frame")
        self.assertTrue(self.warnings_since(t0, "SEED_USER without"), "no warning about SEED_USER without a seed")
        # The node is still there.
        self.assertEqual(list(self.ik["right"](self.request([self.shifted("right", dx=0.01)])).isValid), [True])


if __name__ == "__main__":
    rospy.init_node("test_standin_ik")
    rostest.rosrun("bala", "standin_ik", StandinIk)
