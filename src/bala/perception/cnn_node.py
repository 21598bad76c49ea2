"""cnn_node: camera frame -> 4096-d noun vector + top-k noun candidates (thin rospy wrapper).

Subscribes `frame` (sensor_msgs/Image, rgb8 227x227); publishes `noun_vector` (bala/FeatureVector,
the frame's header) and `noun_candidates` (bala/WordCandidates, kind NOUN). Parameters are private
and documented in config/cnn_node.yaml. A model file that is missing, corrupt or mismatched stops
the node (ModelFileError, naming the file); a malformed frame gets a throttled warning and is dropped,
and so does a frame whose noun vector comes out NaN or infinite (nothing of it is published).
"""
import os

import numpy as np
import rospy
from rospy.numpy_msg import numpy_msg
from sensor_msgs.msg import Image

from bala.msg import FeatureVector, WordCandidates
from bala.perception.model_files import ModelSet
from bala.perception.runtime import select_device, set_threads
from bala.perception.streams import NounStream, frame_problem


def default_model_dir():
    import rospkg
    return os.path.join(rospkg.RosPack().get_path("bala"), "models")


class CnnNode:
    def __init__(self):
        model_dir = rospy.get_param("~model_dir", "") or default_model_dir()
        threads = rospy.get_param("~threads", 2)
        device = select_device(rospy.get_param("~device", "auto"))
        backend = rospy.get_param("~cpu_backend", "mkldnn")
        top_k = rospy.get_param("~top_k", 5)
        self.warn_throttle = float(rospy.get_param("~warn_throttle", 5.0))
        rospy.loginfo("cnn_node: %s; device %s", set_threads(threads), device)
        models = ModelSet(model_dir, ("cnn", "nouns"))  # raises ModelFileError naming the file
        self.stream = NounStream(models, device, backend, top_k, rospy.get_param("~ranking", "evidence"))
        rospy.loginfo("cnn_node: model %s (%s CNN, %s backend), %d nouns, from %s", self.stream.model_id,
                      models.cnn.variant, self.stream.encoder.backend, len(models.nouns), model_dir)
        self.rejected = 0
        self.non_finite = 0  # frames whose noun vector came out NaN or infinite (not published)
        self.vector_pub = rospy.Publisher(rospy.get_param("~vector_topic", "noun_vector"),
                                          numpy_msg(FeatureVector), queue_size=rospy.get_param("~publish_queue_size", 10))
        self.candidates_pub = rospy.Publisher(rospy.get_param("~candidates_topic", "noun_candidates"),
                                              WordCandidates, queue_size=rospy.get_param("~publish_queue_size", 10))
        self.sub = rospy.Subscriber(rospy.get_param("~input_topic", "frame"), Image, self.on_frame,
                                    queue_size=rospy.get_param("~queue_size", 1),
                                    buff_size=rospy.get_param("~buff_size", 4 * 1024 * 1024))

    def on_frame(self, msg):
        problem = frame_problem(msg.width, msg.height, msg.encoding, msg.step, len(msg.data))
        if problem:
            self.rejected += 1
            rospy.logwarn_throttle(self.warn_throttle, "cnn_node: dropped a malformed frame (%s); %d dropped so far"
                                   % (problem, self.rejected))
            return
        rgb = np.frombuffer(msg.data, np.uint8).reshape(msg.height, msg.width, 3)
        vector = self.stream.vector(rgb)
        problem = self.stream.vector_problem(vector)
        if problem:
            self.non_finite += 1
            rospy.logwarn_throttle(self.warn_throttle, "cnn_node: %s for the frame stamped %.3f s; not published "
                                   "(%d such frames so far)" % (problem, msg.header.stamp.to_sec(), self.non_finite))
            return
        # The vector first: lstm_node waits for it; the candidates follow within a fraction of a ms.
        self.vector_pub.publish(FeatureVector(header=msg.header, model=self.stream.model_id, data=vector.numpy()))
        ids, words, confidences = self.stream.candidates(vector)
        self.candidates_pub.publish(WordCandidates(header=msg.header, kind=WordCandidates.NOUN, ids=ids, words=words,
                                                   confidences=confidences))
