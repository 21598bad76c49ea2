"""ROS wrapper of the replay teacher: answers ask_human from recorded interactions."""
import threading

import rospy

from bala.msg import Interaction
from bala.srv import AskHumanResponse
from bala.teachers.answers import Question
from bala.teachers.replay import RecordedLabels
from bala.teachers.ros_common import TeacherService


class ReplayTeacherNode:
    def __init__(self):
        recorded_topic = rospy.get_param("~recorded_topic", "recorded_interactions")
        self.labels = RecordedLabels(rospy.get_param("~tolerance", 3.0))
        self.wait = rospy.get_param("~wait", 2.0)
        self.lock = threading.Condition()
        rospy.Subscriber(recorded_topic, Interaction, self.on_recorded, queue_size=100)
        self.service = TeacherService("replay", self.on_question)
        rospy.loginfo("replay_teacher: answering %s from recorded answers on %s", self.service.resolved_name,
                      rospy.resolve_name(recorded_topic))

    def on_recorded(self, msg):
        with self.lock:
            if self.labels.add(msg.question_stamp.to_sec(), msg.proposed_scene, msg.answer, msg.scene_name):
                self.lock.notify_all()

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
