#!/usr/bin/python3
"""Screenshots of the viz node and rviz with the real knowledge_node and q_learner.

Starts tools/viz_screenshot.launch on a free port (stand-in, knowledge_node, q_learner, viz),
plays synthetic word candidates for the paper's story (wipe the table vs do nothing, then open
the door, then take the phone, unlearned), answers q_learner's questions from that ground
truth (publishing each on /bala/interactions, as the teachers do), then starts rviz with
config/bala.rviz under Xvfb and writes doc/rviz.png, doc/viz_overlay.png,
doc/viz_confidence_plot.png and doc/viz_q_matrix.png.
Usage (after make build):  source devel/setup.bash && /usr/bin/python3 tools/viz_screenshot.py [--out doc]
"""
import argparse
import os
import random
import shutil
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

# (nouns, verbs) with confidences: what the CNN and LSTM would name in each scene.
WORDS = {
    "wipe_table": ({"table": 0.9, "cloth": 0.7, "man": 0.6}, {"wipe": 0.9, "clean": 0.6}),
    "do_nothing": ({"man": 0.8, "room": 0.6, "chair": 0.5}, {"stand": 0.8, "wait": 0.5}),
    "open_door": ({"door": 0.9, "handle": 0.6, "man": 0.6}, {"open": 0.9, "push": 0.5}),
    "take_phone": ({"phone": 0.9, "hand": 0.7, "man": 0.6}, {"take": 0.9, "pick": 0.6}),
}
# The story: (scene, seconds). Labels at the start teach the first two scenes; the rest is asked.
STORY = [("wipe_table", 6), ("do_nothing", 6), ("wipe_table", 5), ("do_nothing", 5), ("open_door", 8),
         ("wipe_table", 4), ("take_phone", 9)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(ROOT, "doc"), help="folder of the PNGs (default doc/)")
    parser.add_argument("--width", type=int, default=1600)
    parser.add_argument("--height", type=int, default=1000)
    args = parser.parse_args()

    port = free_port()
    os.environ["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    work = tempfile.mkdtemp(prefix="bala_viz_screenshot_")
    launch = subprocess.Popen(["roslaunch", "-p", str(port), os.path.join(HERE, "viz_screenshot.launch"),
                               "work_dir:=" + work], stdout=open(os.path.join(work, "launch.log"), "w"),
                              stderr=subprocess.STDOUT, start_new_session=True)
    try:
        return run(args, work)
    finally:
        launch.send_signal(2)
        try:
            launch.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, 9)
        shutil.rmtree(work, ignore_errors=True)


def run(args, work):
    import cv2
    import rospy
    from sensor_msgs.msg import Image

    from bala.msg import Interaction, SceneBelief, WordCandidates
    from bala.rviz_xvfb import RvizUnderXvfb
    from bala.srv import AskHuman, AskHumanResponse, Label
    from bala.viz.images import to_bgr

    init_node_when_master_is_up("viz_screenshot")
    rospy.wait_for_service("/bala/label", timeout=90)
    rospy.wait_for_service("/bala/associate", timeout=90)
    label = rospy.ServiceProxy("/bala/label", Label)
    nouns = rospy.Publisher("/bala/noun_candidates", WordCandidates, queue_size=10)
    verbs = rospy.Publisher("/bala/verb_candidates", WordCandidates, queue_size=10)
    interactions = rospy.Publisher("/bala/interactions", Interaction, queue_size=10)
    state = {"scene": STORY[0][0], "beliefs": 0}
    lock = threading.Lock()
    rng = random.Random(3)

    asking_new = threading.Event()  # the learner asks about the unlearned take_phone scene

    def answer(req):
        with lock:
            truth = state["scene"]
        yes = req.proposed_scene == truth
        if truth == "take_phone" and not yes and not asking_new.is_set():
            asking_new.set()
            time.sleep(4.0)  # the human takes a while: rviz shows the pending question meanwhile
        res = AskHumanResponse(question_id=req.question_id, answer=AskHumanResponse.YES if yes else AskHumanResponse.NO,
                               scene_name="" if yes else truth)
        msg = Interaction(teacher="viz_screenshot", question_id=req.question_id, question_stamp=req.stamp,
                          text=req.text, proposed_scene=req.proposed_scene, candidates=req.candidates,
                          answer=res.answer, scene_name=res.scene_name, response_time=0.3)
        time.sleep(0.3)
        msg.header.stamp = rospy.Time.now()
        interactions.publish(msg)
        print("asked: %s -> %s %s" % (req.text, "YES" if yes else "NO", res.scene_name), flush=True)
        return res

    rospy.Service("/bala/ask_human", AskHuman, answer)

    def on_belief(msg):
        with lock:
            state["beliefs"] += 1
            state["last"] = msg
    rospy.Subscriber("/bala/belief", SceneBelief, on_belief)

    def play(seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end and not rospy.is_shutdown():
            with lock:
                scene = state["scene"]
            stamp = rospy.Time.now()
            for kind, words, pub in ((WordCandidates.NOUN, WORDS[scene][0], nouns),
                                     (WordCandidates.VERB, WORDS[scene][1], verbs)):
                names = list(words)
                msg = WordCandidates(kind=kind, ids=list(range(len(names))), words=names,
                                     confidences=[min(1.0, max(0.0, words[n] + rng.uniform(-0.1, 0.1))) for n in names])
                msg.header.stamp, msg.header.frame_id = stamp, "head_camera"
                pub.publish(msg)
            time.sleep(0.1)

    time.sleep(1.0)
    outputs = {}

    def keep(topic):
        def callback(msg):
            outputs[topic] = msg
        return rospy.Subscriber(topic, Image, callback, queue_size=1, buff_size=2 ** 24)
    subs = [keep(t) for t in ("/bala/overlay", "/bala/confidence_plot", "/bala/q_matrix")]
    def chapter(index, scene, seconds):
        with lock:
            state["scene"] = scene
        print("scene: %s for %d s" % (scene, seconds), flush=True)
        play(2.0)
        if index < 2:  # the human labels the first two scenes while showing them
            print("label %s: %s" % (scene, label(scene).message), flush=True)
        play(seconds - 2.0)

    for index, (scene, seconds) in enumerate(STORY[:-1]):
        chapter(index, scene, seconds)
    with RvizUnderXvfb(os.path.join(ROOT, "config", "bala.rviz"), args.width, args.height,
                       log_path=os.path.join(work, "rviz.log")) as rviz:
        topics = ["/bala/overlay", "/bala/confidence_plot", "/bala/graph_markers", "/bala/q_matrix"]
        if not rviz.wait_for_topics(topics, timeout=60):
            print(rviz.log_text(), file=sys.stderr)
            return 1
        player = threading.Thread(target=chapter, args=(len(STORY) - 1,) + STORY[-1], daemon=True)
        player.start()  # take_phone, unlearned: the learner notices it is new and asks
        if not asking_new.wait(timeout=30):
            print("the learner did not ask about take_phone", file=sys.stderr)
            return 1
        time.sleep(2.5)  # rviz draws the pending question, the novelty and the markers
        screen = rviz.screenshot()
        at_question = dict(outputs)
        player.join()
    os.makedirs(args.out, exist_ok=True)
    cv2.imwrite(os.path.join(args.out, "rviz.png"), screen)
    for topic, name in (("/bala/overlay", "viz_overlay.png"), ("/bala/confidence_plot", "viz_confidence_plot.png"),
                        ("/bala/q_matrix", "viz_q_matrix.png")):
        msg = (at_question if topic == "/bala/overlay" else outputs).get(topic)
        if msg is None:
            print("no image on %s" % topic, file=sys.stderr)
            return 1
        cv2.imwrite(os.path.join(args.out, name), to_bgr(msg.encoding, msg.height, msg.width, msg.step, msg.data))
    del subs
    print("wrote rviz.png, viz_overlay.png, viz_confidence_plot.png, viz_q_matrix.png to %s (%d beliefs)"
          % (args.out, state["beliefs"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
