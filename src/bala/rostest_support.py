"""Helpers shared by bala's rostest nodes (test/rostest/)."""
import time

import rospy


def wait_for(predicate, timeout=15.0, poll=0.05):
    """True as soon as predicate() holds, polling every `poll` seconds for up to `timeout`
    seconds (or until ROS shuts down); then the predicate's last value."""
    end = time.monotonic() + timeout
    while time.monotonic() < end and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(poll)
    return predicate()
