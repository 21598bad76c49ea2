"""Helpers shared by bala's rostest nodes (test/rostest/)."""
import subprocess
import threading
import time
import types

import rospy


def run_to_exit(command, timeout=30.0):
    """Runs `command` (a node that is to refuse to start) -> (exit status, its output); the status
    is None when it was still running after `timeout` seconds (it is then killed)."""
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        output, _ = proc.communicate(timeout=timeout)
        return proc.returncode, output
    except subprocess.TimeoutExpired:
        proc.kill()
        return None, proc.communicate()[0]


def wait_for(predicate, timeout=15.0, poll=0.05):
    """True as soon as predicate() holds, polling every `poll` seconds for up to `timeout`
    seconds (or until ROS shuts down); then the predicate's last value."""
    end = time.monotonic() + timeout
    while time.monotonic() < end and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(poll)
    return predicate()


class StampedLog:
    """Every message of a topic in arrival order (thread-safe), for tests that match messages
    of several topics by their header stamps (camera frames and the stand-in's ground truth)."""

    def __init__(self, topic, kind, headers_only=False, **subscriber_args):
        """headers_only: keep only each message's header (for images)."""
        self._lock = threading.Lock()
        self._messages = []
        self._headers_only = headers_only
        self.subscriber = rospy.Subscriber(topic, kind, self._add, **subscriber_args)

    def _add(self, msg):
        if self._headers_only:
            msg = types.SimpleNamespace(header=msg.header)
        with self._lock:
            self._messages.append(msg)

    def messages(self):
        with self._lock:
            return list(self._messages)

    def latest(self):
        with self._lock:
            return self._messages[-1] if self._messages else None

    def stamped_after(self, stamp):
        """Messages stamped later than stamp (a rospy.Time), in arrival order."""
        return [m for m in self.messages() if m.header.stamp > stamp]

    def by_stamp(self):
        """{stamp in nanoseconds: message}."""
        return {m.header.stamp.to_nsec(): m for m in self.messages()}

    def at(self, stamp, tolerance_s=0.0):
        """The message whose stamp is nearest to stamp, if within tolerance_s, else None (tf2's
        Python buffer hands back stamps rounded to about a microsecond)."""
        best = min(self.messages(), key=lambda m: abs((m.header.stamp - stamp).to_sec()), default=None)
        if best is None or abs((best.header.stamp - stamp).to_sec()) > tolerance_s:
            return None
        return best

    def wait(self, predicate, timeout=15.0):
        """The first message (in arrival order, from now on or already here) for which
        predicate(msg) holds, or None after timeout seconds."""
        found = []

        def check():
            for m in self.messages():
                if predicate(m):
                    found.append(m)
                    return True
            return False
        return found[0] if wait_for(check, timeout) else None


def refuse_unknown_scene(test, truth, call):
    """Checks that a stand-in scene service refuses an unknown scene and changes nothing:
    early in a performance (so that the schedule does not move on meanwhile), call(scene=...)
    with 'juggle' must fail with a message naming the known scenes, and the ground truth
    (truth: a StampedLog of /standin/scene) stamped after the answer keeps the performance and
    its plan (assert_same_plan). Returns (the answer's time, the ground truth before the call)."""
    before = truth.wait(lambda m: m.phase != "transition" and (m.end - m.header.stamp).to_sec() > 2.0, 20)
    test.assertIsNotNone(before, "no performance with 2 s left")
    result = call(scene="juggle", seed=7)
    answered = rospy.Time.now()
    test.assertFalse(result.success)
    test.assertIn("unknown scene 'juggle'", result.message)
    test.assertIn("wave_hand", result.message)  # names the known scenes
    after = truth.wait(lambda m: m.header.stamp > answered, 2.0)
    test.assertIsNotNone(after, "no ground truth after the call")
    assert_same_plan(test, after, before)
    return answered, before


def assert_same_plan(test, truth, reference):
    """Two ground-truth messages of the same performance with the same plan. Their planned
    stamps may move together when the stand-in re-anchors its stream clock after falling more
    than 0.1 s behind (baxter_standin.cpp; 0.11-0.13 s measured on 2026-12-21 on a fresh
    machine), which changes no plan: the clip and its duration must stay exact."""
    test.assertEqual(truth.clip_id, reference.clip_id)
    test.assertAlmostEqual((truth.end - truth.start).to_sec(), (reference.end - reference.start).to_sec(), delta=1e-3)
    test.assertLess(abs((truth.start - reference.start).to_sec()), 1.0, (truth.start, reference.start))


class Latest:
    """Keeps the latest message of a topic (and optionally all of them)."""

    def __init__(self, topic, kind, keep=False, **kwargs):
        self.msg, self.all, self.lock, self.keep = None, [], threading.Lock(), keep
        self.sub = rospy.Subscriber(topic, kind, self._cb, **kwargs)

    def _cb(self, msg):
        with self.lock:
            self.msg = msg
            if self.keep:
                self.all.append(msg)

    def get(self, timeout=10.0, predicate=None):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not rospy.is_shutdown():
            with self.lock:
                msg = self.msg
            if msg is not None and (predicate is None or predicate(msg)):
                return msg
            time.sleep(0.02)
        raise AssertionError("no (matching) message on %s within %.1f s" % (self.sub.name, timeout))
