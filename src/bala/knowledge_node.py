"""knowledge_node: the rospy wrapper over bala.knowledge (doc/knowledge_graph.md, "knowledge_node").

Subscribes noun_candidates and verb_candidates (bala/WordCandidates), publishes words
(bala/SceneWords) once per frame and graph_markers (visualization_msgs/MarkerArray), and
serves learn_scene (bala/LearnScene), forget_scene (bala/Forget) and associate
(bala/Associate). Parameters: config/knowledge_node.yaml.
"""
import threading
import time

import rospy
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from bala.knowledge import build
from bala.knowledge.graph import AssociationParams
from bala.knowledge.scene_words import ASSOCIATED, BadInput, SceneWordsCore, SceneWordsParams, node_position
from bala.knowledge.store import (NOUN, ON_CORRUPT, SCENE, VERB, CorruptGraphError, StoreError,
                                  default_database_path)
from bala.msg import SceneEvent, SceneWords, WordCandidates
from bala.srv import (Associate, AssociateResponse, Forget, ForgetResponse, LearnScene, LearnSceneResponse,
                      ListScenes)

# How long a FORGOTTEN or RESET scene event waits for q_learner's list_scenes to confirm it, s.
CONFIRM_TIMEOUT_S = 2.0

_COLOURS = {NOUN: (0.2, 0.45, 1.0), VERB: (0.2, 0.8, 0.25), ASSOCIATED: (1.0, 0.6, 0.1), SCENE: (0.7, 0.3, 0.9)}


def _param(name, default):
    return rospy.get_param("~" + name, default)


class KnowledgeNode:
    def __init__(self):
        self.warn_throttle = float(_param("warn_throttle", 5.0))
        self._last_warning = {}
        self.rejected = 0
        association = AssociationParams(
            hops=int(_param("hops", 2)), decay=float(_param("hop_decay", 0.8)),
            fanout=int(_param("fanout", 32)), hop2_sources=int(_param("hop2_sources", 16)),
            min_weight=float(_param("min_association", 0.05)), max_results=int(_param("max_associated", 10)))
        defaults = SceneWordsParams()  # one place for the defaults (= config/knowledge_node.yaml)
        params = SceneWordsParams(
            window=float(_param("window", defaults.window)),
            min_confidence=float(_param("min_confidence", defaults.min_confidence)),
            min_score=float(_param("min_score", defaults.min_score)),
            max_nouns=int(_param("max_nouns", defaults.max_nouns)),
            max_verbs=int(_param("max_verbs", defaults.max_verbs)),
            max_associated=int(_param("max_associated", defaults.max_associated)),
            require_verbs=bool(_param("require_verbs", defaults.require_verbs)),
            add_unknown_words=bool(_param("add_unknown_words", defaults.add_unknown_words)),
            label_word_weight=float(_param("label_word_weight", defaults.label_word_weight)),
            relearn_rate=float(_param("relearn_rate", defaults.relearn_rate)), association=association)
        build_params = build.BuildParams(senses=int(_param("wordnet_senses", 3)),
                                         max_group=int(_param("wordnet_max_group", 40)))
        path = _param("database", "") or default_database_path()
        on_corrupt = _param("on_corrupt_graph", "refuse")
        if on_corrupt not in ON_CORRUPT:
            raise ValueError("~on_corrupt_graph must be 'refuse' or 'start_empty', not %r "
                             "(see config/knowledge_node.yaml)" % (on_corrupt,))
        started = time.monotonic()
        try:
            self.graph, notes = build.open_graph(path, _param("initial_graph", ""), build_params, association,
                                                 on_corrupt=on_corrupt)
        except CorruptGraphError as e:
            raise StoreError("%s. To start an empty graph instead (the file is kept, moved aside to "
                             "<path>.corrupt-<time>, and ~initial_graph fills the new one), set "
                             "~on_corrupt_graph: start_empty (see doc/knowledge_graph.md)" % e) from None
        for level, note in notes:
            {"error": rospy.logerr, "warn": rospy.logwarn, "info": rospy.loginfo}[level]("knowledge_node: %s", note)
        counts = self.graph.counts()
        rospy.loginfo("knowledge_node: graph %s: %d nouns, %d verbs, %d scenes, %d edges (loaded in %.2f s)",
                      path, counts["nouns"], counts["verbs"], counts["scenes"], counts["edges"],
                      time.monotonic() - started)
        self.core = SceneWordsCore(self.graph, params, build.wordnet_links_for(build_params))
        self.core.resolve_text("warm up wordnet")  # loads WordNet now, not in the first callback

        self.marker_frame = _param("marker_frame", "base")
        self.marker_origin = [float(v) for v in _param("marker_origin", [0.0, 1.5, 0.5])]
        self.marker_radius = float(_param("marker_radius", 1.0))
        rate = float(_param("marker_rate", 2.0))
        self.marker_period = rospy.Duration(1.0 / rate) if rate > 0 else rospy.Duration(0)
        self._last_markers = None

        self._publish_lock = threading.Lock()
        self.words_pub = rospy.Publisher("words", SceneWords, queue_size=10)
        self.markers_pub = rospy.Publisher("graph_markers", MarkerArray, queue_size=2)
        self.services = [
            rospy.Service("learn_scene", LearnScene, self.on_learn_scene),
            rospy.Service("forget_scene", Forget, self.on_forget_scene),
            rospy.Service("associate", Associate, self.on_associate)]
        self.subscribers = [
            rospy.Subscriber("noun_candidates", WordCandidates, self.on_candidates, NOUN, queue_size=20),
            rospy.Subscriber("verb_candidates", WordCandidates, self.on_candidates, VERB, queue_size=20),
            rospy.Subscriber("scene_events", SceneEvent, self.on_scene_event, queue_size=20)]

    # ------------------------------------------------------------------ helpers
    def warn(self, key, text):
        """A warning at most once per warn_throttle seconds per kind of problem."""
        now = time.monotonic()
        if now - self._last_warning.get(key, -1e9) >= self.warn_throttle:
            self._last_warning[key] = now
            rospy.logwarn("knowledge_node: %s", text)

    # ------------------------------------------------------------------ candidates -> words
    def on_candidates(self, msg, topic_kind):
        topic = "noun_candidates" if topic_kind == NOUN else "verb_candidates"
        if msg.kind != topic_kind:
            self.rejected += 1
            self.warn(topic, "ignored a message on %s with kind %d" % (topic, msg.kind))
            return
        with self._publish_lock:
            try:
                outputs, reset = self.core.on_candidates(
                    topic_kind, msg.header.stamp.to_nsec(), list(msg.ids), list(msg.words), list(msg.confidences))
            except BadInput as e:
                self.rejected += 1
                self.warn(topic, "ignored a message on %s: %s" % (topic, e))
                return
            if reset:
                self.warn("reset", "frame stamps went back by more than the window: restarted the window")
            for output in outputs:
                self.words_pub.publish(self.to_message(output, msg.header.frame_id))
            if outputs:
                self.maybe_publish_markers(outputs[-1])

    @staticmethod
    def to_message(output, frame_id):
        msg = SceneWords()
        msg.header.stamp = rospy.Time(nsecs=output.stamp)
        msg.header.frame_id = frame_id
        msg.window_start = rospy.Time(nsecs=output.window_start)
        msg.window_end = rospy.Time(nsecs=output.window_end)
        msg.ids = [e.id for e in output.entries]
        msg.words = [e.word for e in output.entries]
        msg.kinds = [e.kind for e in output.entries]
        msg.weights = [e.weight for e in output.entries]
        return msg

    # ------------------------------------------------------------------ markers
    def maybe_publish_markers(self, output):
        if self.markers_pub.get_num_connections() == 0:
            return
        stamp = rospy.Time(nsecs=output.stamp)
        if self._last_markers is not None and stamp - self._last_markers < self.marker_period \
                and stamp >= self._last_markers:
            return
        self._last_markers = stamp
        self.markers_pub.publish(self.markers(output, stamp))

    def _place(self, node_id, kind):
        x, y, z = node_position(node_id, kind, self.marker_radius)
        ox, oy, oz = self.marker_origin
        return Point(x + ox, y + oy, z + oz)

    def _marker(self, kind, marker_id, stamp, ns):
        m = Marker(type=kind, action=Marker.ADD, id=marker_id, ns=ns)
        m.header.frame_id = self.marker_frame
        m.header.stamp = stamp
        m.pose.orientation.w = 1.0
        return m

    def markers(self, output, stamp):
        """Spheres for active words (size and opacity by weight), a line from each association
        to the node that activated it most, and a label per word."""
        array = MarkerArray()
        clear = Marker(action=Marker.DELETEALL)
        clear.header.frame_id = self.marker_frame
        array.markers.append(clear)
        places = {}
        for k, e in enumerate(output.entries):
            node_kind = self.graph.node(e.id).kind
            colour = _COLOURS[SCENE if node_kind == SCENE else e.kind]
            places[e.id] = self._place(e.id, node_kind)
            sphere = self._marker(Marker.SPHERE, k, stamp, "words")
            sphere.pose.position = places[e.id]
            size = 0.04 + 0.12 * e.weight
            sphere.scale.x = sphere.scale.y = sphere.scale.z = size
            sphere.color = ColorRGBA(colour[0], colour[1], colour[2], 0.35 + 0.65 * e.weight)
            label = self._marker(Marker.TEXT_VIEW_FACING, k, stamp, "labels")
            label.pose.position = Point(places[e.id].x, places[e.id].y, places[e.id].z + size / 2 + 0.04)
            label.scale.z = 0.05
            label.color = ColorRGBA(1.0, 1.0, 1.0, 0.9)
            label.text = "%s %.2f" % (e.word, e.weight)
            array.markers += [sphere, label]
        lines = self._marker(Marker.LINE_LIST, 0, stamp, "associations")
        lines.scale.x = 0.008
        for e in output.entries:
            if e.kind == ASSOCIATED and e.via is not None and self.graph.has(e.via):
                start = places.get(e.via) or self._place(e.via, self.graph.node(e.via).kind)
                lines.points += [start, places[e.id]]
                c = _COLOURS[ASSOCIATED]
                lines.colors += [ColorRGBA(c[0], c[1], c[2], 0.3 + 0.7 * e.weight)] * 2
        if lines.points:
            array.markers.append(lines)
        return array

    # ------------------------------------------------------------------ the learner's scene changes
    def on_scene_event(self, msg):
        """Keeps the graph's scene nodes in step with q_learner's columns (its scene_events). A
        FORGOTTEN or RESET event is checked against the learner's own list of scenes first
        (its list_scenes service): anyone may publish on the topic."""
        learner_scenes = None
        if msg.event in (SceneEvent.FORGOTTEN, SceneEvent.RESET):
            try:
                rospy.wait_for_service("list_scenes", timeout=CONFIRM_TIMEOUT_S)
                learner_scenes = list(rospy.ServiceProxy("list_scenes", ListScenes)().scenes)
            except (rospy.ROSException, rospy.ServiceException) as e:
                self.warn("scene_events", "scene event %d for %r not applied: the learner's list_scenes did not "
                                          "answer (%s), so it cannot be confirmed" % (msg.event, msg.scene_name, e))
                return
        try:
            note = self.core.apply_scene_event(msg.event, msg.scene_name, list(msg.ids), list(msg.weights),
                                               learner_scenes)
            if note and msg.event != SceneEvent.REINFORCED:
                rospy.loginfo("knowledge_node: %s", note)
        except BadInput as e:
            self.warn("scene_events", "scene event %d for %r not applied: %s" % (msg.event, msg.scene_name, e))
        except Exception as e:  # the database failed: nothing was applied
            rospy.logerr("knowledge_node: scene event for %r failed: %s", msg.scene_name, e)

    # ------------------------------------------------------------------ services
    def on_learn_scene(self, req):
        try:
            scene_id, links, note = self.core.learn_scene(req.scene_name, list(req.word_ids), list(req.weights))
        except BadInput as e:
            return LearnSceneResponse(success=False, message=str(e))
        except Exception as e:  # the database failed: nothing was applied
            rospy.logerr("knowledge_node: learn_scene %r failed: %s", req.scene_name, e)
            return LearnSceneResponse(success=False, message="database error: %s" % e)
        rospy.loginfo("knowledge_node: %s (scene id %d)", note, scene_id)
        ordered = sorted(links.items(), key=lambda kv: (-kv[1], kv[0]))
        return LearnSceneResponse(success=True, message=note, scene_id=scene_id,
                                  linked_ids=[i for i, _ in ordered], linked_weights=[w for _, w in ordered])

    def on_forget_scene(self, req):
        try:
            scene_id = self.core.forget_scene(req.scene_name)
        except BadInput as e:
            return ForgetResponse(success=False, message=str(e))
        except Exception as e:  # the database failed: nothing was applied
            rospy.logerr("knowledge_node: forget_scene %r failed: %s", req.scene_name, e)
            return ForgetResponse(success=False, message="database error: %s" % e)
        rospy.loginfo("knowledge_node: forgot scene %r (id %d)", req.scene_name, scene_id)
        return ForgetResponse(success=True, message="forgot scene %r (id %d, never reused)" % (req.scene_name, scene_id))

    def on_associate(self, req):
        try:
            seeds, associations, missing = self.core.associate(req.text, list(req.ids), list(req.weights))
        except BadInput as e:
            return AssociateResponse(success=False, message=str(e))
        response = AssociateResponse(success=True)
        if missing:
            response.message = "not in the knowledge graph: %s" % ", ".join(missing)
        nodes = [self.graph.node(node_id) for node_id, _ in seeds]
        response.seed_ids = [n.id for n in nodes]
        response.seed_names = [n.name for n in nodes]
        response.seed_kinds = [n.kind for n in nodes]  # uint8[]: assigned whole (rospy keeps bytes)
        response.seed_weights = [w for _, w in seeds]
        response.ids = [a.id for a in associations]
        response.names = [a.name for a in associations]
        response.kinds = [a.kind for a in associations]
        response.weights = [a.weight for a in associations]
        return response


def main():
    rospy.init_node("knowledge_node")
    try:
        KnowledgeNode()
    except (StoreError, build.CorpusError, ValueError) as e:
        rospy.logfatal("knowledge_node: %s", e)
        raise SystemExit(1)
    rospy.spin()
