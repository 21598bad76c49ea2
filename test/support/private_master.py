"""Running ROS on a master of one's own (tools/*_screenshot.py, test/integration): a free port
for `roslaunch -p PORT`, and joining that master once roslaunch has brought it up."""
import socket
import time


def free_port():
    """A TCP port free on this machine now (for a private roscore)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def init_node_when_master_is_up(name, timeout=60.0):
    """rospy.init_node(name, anonymous=True), retried every 0.5 s while the master that was just
    launched is not up yet; the last error is raised after `timeout` seconds."""
    import rospy

    deadline = time.monotonic() + timeout
    while True:
        try:
            rospy.init_node(name, anonymous=True)
            return
        except Exception:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.5)
