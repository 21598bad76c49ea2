"""The stand-in's stage seen from the evaluation side, for the demo director and the online
evaluation: it asks the stand-in's person to perform a clip (scene, seed) and follows what a
spectator sees (ground truth, the learner's beliefs, the questions and answers) in a
RunTracker. It never talks to the learner."""
import threading
import time

import rospy

from bala.demo.tracking import RunTracker
from bala.msg import Interaction, SceneBelief, StandinScene
from bala.srv import SetScene


class LiveStage:
    """hooks: on_clip(ClipRecord) when a clip closes; on_belief(msg, learned_before);
    on_interaction(msg). Hooks run under the stage's lock."""

    def __init__(self, skip_s=3.0, on_clip=None, on_belief=None, on_interaction=None):
        self.tracker = RunTracker(skip_s)
        self.lock = threading.RLock()
        self.changed = threading.Condition(self.lock)
        self.last_truth = None
        self.hooks = {"clip": on_clip, "belief": on_belief, "interaction": on_interaction}
        self.set_scene = rospy.ServiceProxy(rospy.get_param("~set_scene_service", "/standin/set_scene"), SetScene)
        rospy.Subscriber(rospy.get_param("~ground_truth_topic", "/standin/scene"), StandinScene, self._on_truth,
                         queue_size=50)
        rospy.Subscriber("belief", SceneBelief, self._on_belief, queue_size=50)
        rospy.Subscriber("interactions", Interaction, self._on_interaction, queue_size=50)

    def _hook(self, name, *args):
        if self.hooks[name] is not None:
            self.hooks[name](*args)

    def _on_truth(self, msg):
        with self.lock:
            self.last_truth = msg
            closed = self.tracker.on_truth(msg.header.stamp.to_sec(), msg.scene, msg.clip_id, msg.phase)
            if closed is not None:
                self._hook("clip", closed)
            self.changed.notify_all()

    def _on_belief(self, msg):
        with self.lock:
            learned_before = list(self.tracker.learned)
            self.tracker.on_belief(msg.header.stamp.to_sec(), list(msg.scenes), list(msg.confidences),
                                   msg.novelty, msg.decision, [bool(b) for b in msg.stable])
            self._hook("belief", msg, learned_before)

    def _on_interaction(self, msg):
        with self.lock:
            self.tracker.on_interaction(msg.question_stamp.to_sec(), msg)
            self._hook("interaction", msg)

    def wait_ready(self, timeout_s=60.0):
        rospy.wait_for_service(self.set_scene.resolved_name, timeout=timeout_s)

    def show(self, scene, seed=0, timeout_s=60.0):
        """Has the person perform scene (its clip of that seed) now and waits until it is over;
        returns the clip's ClipRecord (decided), or None when no such clip was seen."""
        try:
            result = self.set_scene(scene=scene, seed=seed)
        except rospy.ServiceException as error:
            raise RuntimeError("stand-in refused scene %s: %s" % (scene, error))
        if not result.success:
            raise RuntimeError("stand-in refused scene %s: %s" % (scene, result.message))
        deadline = time.monotonic() + timeout_s
        with self.lock:
            closed_before = len(self.tracker.clips)
            # wait for the clip to start, then for the stand-in's planned end
            while not rospy.is_shutdown() and time.monotonic() < deadline:
                truth = self.last_truth
                if truth is not None and truth.scene == scene and truth.phase != "transition" and \
                        self.tracker.current is not None and self.tracker.current.scene == scene:
                    break
                self.changed.wait(0.1)
            end = self.last_truth.end.to_sec() if self.last_truth is not None else 0.0
        while not rospy.is_shutdown() and rospy.get_time() < end and time.monotonic() < deadline:
            rospy.sleep(0.1)
        with self.lock:
            closed = self.tracker.finish(rospy.get_time())
            if closed is not None:
                self._hook("clip", closed)
            if len(self.tracker.clips) > closed_before and self.tracker.clips[-1].scene == scene:
                return self.tracker.clips[-1]
            return None
