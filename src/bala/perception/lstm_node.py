"""lstm_node: noun vectors over time -> 80-d verb vector + top-k verb candidates (thin rospy wrapper).

Subscribes `noun_vector` (bala/FeatureVector from cnn_node); once the sliding window holds W
frames, publishes per frame `verb_vector` (bala/FeatureVector, the newest frame's header) and
`verb_candidates` (bala/WordCandidates, kind VERB). Window policy: bala.perception.streams.
Noun vectors that cannot be true (NaN, inf, a value beyond ~max_noun_value) are dropped with a
throttled warning, and no verb vector that is not finite is published.
Parameters are private and documented in config/lstm_node.yaml.
"""
import numpy as np
import rospy
from rospy.numpy_msg import numpy_msg

from bala.msg import FeatureVector, WordCandidates
from bala.perception.cnn_node import default_model_dir
from bala.perception.model_files import ModelSet
from bala.perception.runtime import select_device, set_threads
from bala.perception.lstm import MAX_NOUN_VALUE, SETTLE_DEFAULTS, SettleRestart
from bala.perception.streams import VerbStream


class LstmNode:
    def __init__(self):
        model_dir = rospy.get_param("~model_dir", "") or default_model_dir()
        threads = rospy.get_param("~threads", 1)
        device = select_device(rospy.get_param("~device", "auto"))
        self.warn_throttle = float(rospy.get_param("~warn_throttle", 5.0))
        self.check_feature_model = bool(rospy.get_param("~check_feature_model", True))
        rospy.loginfo("lstm_node: %s; device %s", set_threads(threads), device)
        models = ModelSet(model_dir, ("lstm", "verbs"))  # raises ModelFileError naming the file
        settle = SettleRestart(float(rospy.get_param("~settle_still", SETTLE_DEFAULTS["still"])),
                               int(rospy.get_param("~settle_frames", SETTLE_DEFAULTS["frames"])),
                               float(rospy.get_param("~settle_motion", SETTLE_DEFAULTS["motion"])),
                               int(rospy.get_param("~settle_lag", SETTLE_DEFAULTS["lag"])))
        self.stream = VerbStream(models, device, rospy.get_param("~window", 0), rospy.get_param("~max_gap", 1.0),
                                 rospy.get_param("~top_k", 5), rospy.get_param("~ranking", "evidence"), settle,
                                 float(rospy.get_param("~max_noun_value", MAX_NOUN_VALUE)))
        if not self.check_feature_model:
            self.stream.feature_sha = ""
        rospy.loginfo("lstm_node: model %s, window %d frames, %d verbs, from %s", self.stream.model_id,
                      self.stream.window.window, len(models.verbs), model_dir)
        self.rejected = 0
        queue = rospy.get_param("~publish_queue_size", 10)
        self.vector_pub = rospy.Publisher(rospy.get_param("~vector_topic", "verb_vector"), numpy_msg(FeatureVector),
                                          queue_size=queue)
        self.candidates_pub = rospy.Publisher(rospy.get_param("~candidates_topic", "verb_candidates"), WordCandidates,
                                              queue_size=queue)
        self.sub = rospy.Subscriber(rospy.get_param("~input_topic", "noun_vector"), numpy_msg(FeatureVector),
                                    self.on_vector, queue_size=rospy.get_param("~queue_size", 10))

    def on_vector(self, msg):
        data = np.asarray(msg.data, np.float32)
        problem = self.stream.vector_problem(data, msg.model)
        if problem:
            self.rejected += 1
            rospy.logwarn_throttle(self.warn_throttle, "lstm_node: dropped a noun vector (%s); %d dropped so far"
                                   % (problem, self.rejected))
            return
        result = self.stream.push(msg.header.stamp.to_sec(), data)
        if self.stream.reset == "backwards":
            rospy.logwarn_throttle(self.warn_throttle, "lstm_node: stamp went backwards (a looped bag or a time "
                                   "reset?); window cleared")
        elif self.stream.reset == "gap":
            rospy.loginfo_throttle(self.warn_throttle, "lstm_node: more than %.2f s between frames; window cleared"
                                   % self.stream.max_gap)
        elif self.stream.reset == "non_finite":
            rospy.logwarn_throttle(self.warn_throttle, "lstm_node: the LSTM gave a NaN or infinite value; window and "
                                   "running baseline cleared, no verb vector for this frame (%d times so far)"
                                   % self.stream.resets["non_finite"])
        if result is None:
            return
        verb, ids, words, confidences = result
        self.vector_pub.publish(FeatureVector(header=msg.header, model=self.stream.model_id, data=verb))
        self.candidates_pub.publish(WordCandidates(header=msg.header, kind=WordCandidates.VERB, ids=ids, words=words,
                                                   confidences=confidences))
