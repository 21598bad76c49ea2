"""viz: the rospy wrapper over bala.viz (doc/viz.md).

Subscribes the camera image (camera_image, or frame), belief (bala/SceneBelief),
interactions (bala/Interaction) and q_matrix_view (bala/QMatrixView); publishes overlay,
confidence_plot and q_matrix (sensor_msgs/Image bgr8), each only while someone
subscribes and at most at its rate. Parameters: config/viz.yaml.
"""
import threading

import rospy
from sensor_msgs.msg import Image

from bala.msg import Interaction, QMatrixView, SceneBelief
from bala.viz.confidence_plot import NO, NO_ANSWER, QUESTION, YES, ConfidenceHistory, render_plot
from bala.viz.images import BadImage, bgr_fields, to_bgr
from bala.viz.overlay import OverlayState, answer_phrase, draw_overlay
from bala.viz.palette import ScenePalette
from bala.viz.q_heatmap import render_heatmap

_MARK_OF_ANSWER = {0: NO_ANSWER, 1: YES, 2: NO}
SOURCES = {"camera": "camera_image", "frame": "frame"}


def _param(name, default):
    return rospy.get_param("~" + name, default)


def _positive(name, default):
    value = float(_param(name, default))
    if not value > 0:
        raise ValueError("~%s must be > 0, not %r (see config/viz.yaml)" % (name, value))
    return value


def image_message(image, header):
    msg = Image()
    msg.header.stamp, msg.header.frame_id = header.stamp, header.frame_id
    msg.height, msg.width, msg.step, msg.data = bgr_fields(image)
    msg.encoding, msg.is_bigendian = "bgr8", 0
    return msg


class VizNode:
    def __init__(self):
        source = _param("overlay_source", "camera")
        if source not in SOURCES:
            raise ValueError("~overlay_source must be 'camera' or 'frame', not '%s' (see config/viz.yaml)" % source)
        self.overlay_min_width = int(_param("overlay_min_width", 640))
        self.plot_size = (int(_positive("plot_width", 640)), int(_positive("plot_height", 360)))
        self.heatmap_size = (int(_positive("q_matrix_width", 640)), int(_positive("q_matrix_height", 480)))
        self.threshold = float(_param("decision_threshold", 0.5))
        self.novelty_threshold = float(_param("novelty_threshold", 0.4))
        self.answer_hold = float(_param("answer_hold", 10.0))
        self.warn_throttle = float(_param("warn_throttle", 5.0))
        self.history = ConfidenceHistory(window_s=_positive("plot_window", 60.0))
        self.palette = ScenePalette()

        self.lock = threading.Lock()
        self.camera = None         # latest image message (not yet converted)
        self.camera_drawn = None   # the message last drawn on: draw each camera image once
        self.belief = None
        self.interaction = None    # (message, rospy time received)
        self.view = None
        self.plot_dirty = self.view_dirty = False

        self.overlay_pub = rospy.Publisher("overlay", Image, queue_size=1)
        self.plot_pub = rospy.Publisher("confidence_plot", Image, queue_size=1)
        self.heatmap_pub = rospy.Publisher("q_matrix", Image, queue_size=1)
        self.subscribers = [
            rospy.Subscriber(SOURCES[source], Image, self.on_image, queue_size=1, buff_size=2 ** 24),
            rospy.Subscriber("belief", SceneBelief, self.on_belief, queue_size=20),
            rospy.Subscriber("interactions", Interaction, self.on_interaction, queue_size=20),
            rospy.Subscriber("q_matrix_view", QMatrixView, self.on_view, queue_size=2)]
        self.timers = [
            rospy.Timer(rospy.Duration(1.0 / _positive("overlay_rate", 10.0)), self.publish_overlay),
            rospy.Timer(rospy.Duration(1.0 / _positive("plot_rate", 4.0)), self.publish_plot),
            rospy.Timer(rospy.Duration(1.0 / _positive("q_matrix_rate", 1.0)), self.publish_heatmap)]
        rospy.loginfo("viz: overlay on %s, plot of the last %.0f s", rospy.resolve_name(SOURCES[source]),
                      self.history.window_s)

    # ------------------------------------------------------------------ inputs
    def on_image(self, msg):
        with self.lock:
            self.camera = msg

    def on_belief(self, msg):
        t = msg.header.stamp.to_sec()
        with self.lock:
            try:
                self.history.add_belief(t, list(msg.scenes), list(msg.confidences), msg.novelty)
            except ValueError as e:
                rospy.logwarn_throttle(self.warn_throttle, "viz: belief ignored: %s", e)
                return
            self.history.prune(t)
            self.belief = msg
            self.plot_dirty = True

    def on_interaction(self, msg):
        with self.lock:
            if msg.question_stamp.to_sec() > 0:
                self.history.add_mark(msg.question_stamp.to_sec(), QUESTION)
            self.history.add_mark(msg.header.stamp.to_sec(), _MARK_OF_ANSWER.get(int(msg.answer), NO_ANSWER))
            self.interaction = (msg, rospy.get_rostime())
            self.plot_dirty = True

    def on_view(self, msg):
        if len(msg.values) != len(msg.ids) * len(msg.scenes) or len(msg.words) != len(msg.ids):
            rospy.logwarn_throttle(self.warn_throttle, "viz: q_matrix view ignored: %d values, %d words for %d rows"
                                   " x %d scenes", len(msg.values), len(msg.words), len(msg.ids), len(msg.scenes))
            return
        with self.lock:
            self.view = msg
            self.view_dirty = True

    # ------------------------------------------------------------------ outputs
    def overlay_state(self):
        state = OverlayState(threshold=self.threshold, novelty_threshold=self.novelty_threshold)
        belief = self.belief
        if belief is not None and len(belief.confidences) == len(belief.scenes):
            state.scenes, state.confidences = list(belief.scenes), list(belief.confidences)
            state.stable = list(belief.stable)
            state.decision, state.decision_confidence = belief.decision, belief.decision_confidence
            state.novelty, state.waiting_for = belief.novelty, belief.waiting_for
            state.interactions = belief.interactions
        if self.interaction is not None:
            msg, received = self.interaction
            if (rospy.get_rostime() - received).to_sec() <= self.answer_hold:
                state.question = msg.text
                state.answer = answer_phrase(msg.answer, msg.scene_name, msg.will_demonstrate)
        return state

    def publish_overlay(self, _event):
        if self.overlay_pub.get_num_connections() == 0:
            return
        with self.lock:
            msg = self.camera
            if msg is None or msg is self.camera_drawn:
                return
            self.camera_drawn = msg
            state = self.overlay_state()
        try:
            image = to_bgr(msg.encoding, msg.height, msg.width, msg.step, msg.data)
        except BadImage as e:
            rospy.logwarn_throttle(self.warn_throttle, "viz: camera image ignored: %s", e)
            return
        self.overlay_pub.publish(image_message(draw_overlay(image, state, self.palette, self.overlay_min_width),
                                               msg.header))

    def publish_plot(self, _event):
        if self.plot_pub.get_num_connections() == 0:
            return
        with self.lock:
            if self.belief is None:
                return
            header = self.belief.header
            image = render_plot(self.history, self.palette, now=header.stamp.to_sec(), width=self.plot_size[0],
                                height=self.plot_size[1], threshold=self.threshold,
                                novelty_threshold=self.novelty_threshold)
        self.plot_pub.publish(image_message(image, header))

    def publish_heatmap(self, _event):
        if self.heatmap_pub.get_num_connections() == 0:
            return
        with self.lock:
            view = self.view
        if view is None:
            return
        labels = [word or "#%d" % i for word, i in zip(view.words, view.ids)]
        image = render_heatmap(list(view.scenes), labels, list(view.values), width=self.heatmap_size[0],
                               height=self.heatmap_size[1], palette=self.palette, activations=list(view.activations),
                               title="Q matrix (%d states in all)" % view.total_states)
        self.heatmap_pub.publish(image_message(image, view.header))


def main():
    rospy.init_node("viz")
    try:
        VizNode()
    except ValueError as e:
        rospy.logfatal("viz: %s", e)
        raise SystemExit(1)
    rospy.spin()
