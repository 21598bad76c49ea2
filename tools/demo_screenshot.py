#!/usr/bin/python3
"""A screenshot of rviz taken during the live demo (the real stand-in, perception, learner, cooperator).

Starts demo.launch (viz:=true, the shipped models, a fresh memory) on a master of its own; once
--after-scenes scenes are learned, starts rviz with config/bala.rviz under Xvfb, waits until rviz
subscribes to the overlay, the confidence plot and the graph markers, then for the learner's next
question, and writes the virtual screen to --out (default doc/rviz_demo.png) and the overlay to
doc/demo_overlay.png. The demo is stopped afterwards.
Usage (after make build):  source devel/setup.bash && /usr/bin/python3 tools/demo_screenshot.py
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "test", "support"))
from private_master import free_port, init_node_when_master_is_up  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
VIZ_TOPICS = ["/bala/overlay", "/bala/confidence_plot", "/bala/graph_markers"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(ROOT, "doc", "rviz_demo.png"))
    parser.add_argument("--models", default=os.path.join(ROOT, "models"))
    parser.add_argument("--after-scenes", type=int, default=2, help="learned scenes before rviz starts (default 2)")
    parser.add_argument("--timeout", type=float, default=300.0, help="seconds for the whole run")
    parser.add_argument("--width", type=int, default=1600)
    parser.add_argument("--height", type=int, default=1000)
    args = parser.parse_args()
    if not os.path.exists(os.path.join(args.models, "manifest.json")):
        print("demo_screenshot: no trained models in %s (make pretrain)" % args.models, file=sys.stderr)
        return 2

    port = free_port()
    os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    work = tempfile.mkdtemp(prefix="bala_demo_screenshot_")
    launch = subprocess.Popen(["roslaunch", "-p", str(port), "bala", "demo.launch", "viz:=true",
                               "memory_dir:=" + os.path.join(work, "memory"), "model_dir:=" + args.models],
                              stdout=open(os.path.join(work, "demo.log"), "w"), stderr=subprocess.STDOUT,
                              start_new_session=True)
    try:
        return run(args, work)
    finally:
        os.killpg(launch.pid, signal.SIGINT)
        try:
            launch.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, signal.SIGKILL)
        shutil.rmtree(work, ignore_errors=True)


def run(args, work):
    import cv2
    import rospy
    from sensor_msgs.msg import Image

    from bala.msg import Interaction, SceneBelief
    from bala.rviz_xvfb import RvizUnderXvfb
    from bala.viz.images import to_bgr

    end = time.monotonic() + args.timeout
    init_node_when_master_is_up("demo_screenshot", timeout=args.timeout)
    learned, asked = set(), threading.Event()
    latest = {}

    def on_belief(msg):
        learned.update(name for name in msg.scenes if name)
    def on_interaction(_msg):
        asked.set()
    def on_overlay(msg):
        latest["overlay"] = msg
    subs = [rospy.Subscriber("/bala/belief", SceneBelief, on_belief, queue_size=10),
            rospy.Subscriber("/bala/interactions", Interaction, on_interaction, queue_size=10),
            rospy.Subscriber("/bala/overlay", Image, on_overlay, queue_size=1, buff_size=2 ** 24)]
    while len(learned) < args.after_scenes:
        if time.monotonic() > end or rospy.is_shutdown():
            print("demo_screenshot: only %s learned in time; demo log: %s" % (sorted(learned), os.path.join(work, "demo.log")),
                  file=sys.stderr)
            return 1
        time.sleep(0.5)
    print("learned %s; starting rviz" % ", ".join(sorted(learned)), flush=True)
    with RvizUnderXvfb(os.path.join(ROOT, "config", "bala.rviz"), args.width, args.height,
                       log_path=os.path.join(work, "rviz.log")) as rviz:
        if not rviz.wait_for_topics(VIZ_TOPICS, timeout=90):
            print(rviz.log_text(), file=sys.stderr)
            return 1
        asked.clear()
        if not asked.wait(timeout=max(1.0, end - time.monotonic())):
            print("demo_screenshot: the learner asked nothing more in time", file=sys.stderr)
            return 1
        time.sleep(2.5)  # rviz draws the question, the confidences and the markers
        screen = rviz.screenshot()
        problems = rviz.log_problems()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    cv2.imwrite(args.out, screen)
    overlay = latest.get("overlay")
    if overlay is not None:
        cv2.imwrite(os.path.join(os.path.dirname(os.path.abspath(args.out)), "demo_overlay.png"),
                    to_bgr(overlay.encoding, overlay.height, overlay.width, overlay.step, overlay.data))
    del subs
    print("wrote %s (learned: %s; rviz problems: %d)" % (args.out, ", ".join(sorted(learned)), len(problems)))
    for line in problems:
        print("  rviz: " + line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
