"""ROS wrapper of the replay teacher: answers ask_human from recorded interactions, and gives a
recorded label that no replayed question came near to the learner's `label` service."""
import threading

import rospy

from bala.msg import Interaction
from bala.srv import AskHumanResponse, Label
from bala.teachers.answers import Question
from bala.teachers.replay import RecordedLabels
from bala.teachers.ros_common import TeacherService


class ReplayTeacherNode:
    def __init__(self):
        recorded_topic = rospy.get_param("~recorded_topic", "recorded_interactions")
        self.labels = RecordedLabels(rospy.get_param("~tolerance", 3.0))
        self.wait = rospy.get_param("~wait", 2.0)
        self.label_unasked = rospy.get_param("~label_unasked", True)
        self.label_after = rospy.get_param("~label_after", 1.0)
        self.label_service = rospy.ServiceProxy(rospy.get_param("~label_service", "label"), Label)
        self.lock = threading.Condition()
        rospy.Subscriber(recorded_topic, Interaction, self.on_recorded, queue_size=100)
        self.service = TeacherService("replay", self.on_question)
        rospy.loginfo("replay_teacher: answering %s from recorded answers on %s%s", self.service.resolved_name,
                      rospy.resolve_name(recorded_topic),
                      ", unasked ones as labels on %s" % self.label_service.resolved_name if self.label_unasked else "")

    def on_recorded(self, msg):
        stamp = msg.question_stamp.to_sec()
        with self.lock:
            found = self.labels.add(stamp, msg.proposed_scene, msg.answer, msg.scene_name)
            if found is None:
                return
            self.lock.notify_all()
        label = found[0]
        if self.label_unasked and label:
            # The replayed learner may ask about the same moment a few frames later than the
            # recorded one did: give it label_after seconds before labelling in its place.
            rospy.Timer(rospy.Duration(self.label_after), lambda _event: self.label_if_unasked(stamp, label, msg),
                        oneshot=True)

    def label_if_unasked(self, stamp, label, msg):
        with self.lock:
            if not self.labels.unasked(stamp):
                return
        try:
            self.label_service.wait_for_service(timeout=2.0)
            result = self.label_service(scene_name=label)
        except (rospy.ROSException, rospy.ServiceException) as e:
            rospy.logwarn("replay_teacher: could not give the recorded label '%s' (question %d): %s",
                          label, msg.question_id, e)
            return
        log = rospy.loginfo if result.success else rospy.logwarn
        log("replay_teacher: no replayed question got the recorded answer about t=%.1f (question %d), so it was given as "
            "label '%s': %s", stamp, msg.question_id, label, result.message)

    def on_question(self, request):
        question = Question(request.question_id, request.stamp.to_sec(), request.text, request.proposed_scene,
                            tuple(request.candidates), request.timeout)
        # The recording's answer to the same moment may be published a little after the question
        # (the human took time to answer): wait for it briefly.
        deadline = rospy.get_time() + min(self.wait, max(0.0, request.timeout - 0.5))
        with self.lock:
            reply = self.labels.answer(question)
            while reply.answer == 0 and rospy.get_time() < deadline and not rospy.is_shutdown():
                self.lock.wait(0.1)
                reply = self.labels.answer(question)
        return AskHumanResponse(question_id=reply.question_id, answer=reply.answer, scene_name=reply.scene_name,
                                will_demonstrate=False)
