"""ROS wrapper of SimulatedCooperator: serves ask_human from /standin/scene ground truth."""
import threading

import rospy

from bala.msg import StandinScene
from bala.srv import AskHumanResponse, Demonstrate
from bala.teachers.answers import Question
from bala.teachers.ros_common import TeacherService
from bala.teachers.simulated import GroundTruthHistory, SimulatedCooperator
from std_srvs.srv import SetBool, SetBoolResponse


class SimulatedCooperatorNode:
    def __init__(self):
        self.error_rate = rospy.get_param("~error_rate", 0.0)
        self.refusal_rate = rospy.get_param("~refusal_rate", 0.0)
        self.delay = rospy.get_param("~delay", 0.5)
        demonstrate = rospy.get_param("~demonstrate", False)
        seed = rospy.get_param("~seed", 0)
        ground_truth_topic = rospy.get_param("~ground_truth_topic", "/standin/scene")
        self.demonstrate_service = rospy.get_param("~demonstrate_service", "/standin/demonstrate")
        self.cooperator = SimulatedCooperator(self.error_rate, self.refusal_rate, demonstrate, seed)
        self.history = GroundTruthHistory(rospy.get_param("~history", 300.0))
        self.lock = threading.Lock()
        self.answered = 0
        # The evaluation freezes learning during its test passes: while not answering, every
        # question gets UNKNOWN (which changes nothing in the learner), as offline.
        self.answering = True
        rospy.Service("~set_answering", SetBool, self.on_set_answering)
        rospy.Subscriber(ground_truth_topic, StandinScene, self.on_truth, queue_size=100)
        self.service = TeacherService("simulated_cooperator", self.on_question)
        rospy.loginfo("simulated_cooperator: answering %s from %s (error rate %.2f, refusal rate %.2f, delay %.1f s)",
                      self.service.resolved_name, ground_truth_topic, self.error_rate, self.refusal_rate, self.delay)

    def on_truth(self, msg):
        with self.lock:
            self.history.add(msg.header.stamp.to_sec(), msg.scene, msg.clip_id, msg.phase)

    def on_question(self, request):
        question = Question(request.question_id, request.stamp.to_sec(), request.text, request.proposed_scene,
                            tuple(request.candidates), request.timeout)
        with self.lock:
            if not self.answering:
                rospy.loginfo("simulated_cooperator: Q%d '%s' -> UNKNOWN (not answering: learning is frozen)",
                              question.question_id, question.text)
                return AskHumanResponse(question_id=question.question_id, answer=AskHumanResponse.UNKNOWN)
            truth = self.history.at(question.stamp if question.stamp > 0 else rospy.get_time())
            reply = self.cooperator.answer(question, truth)
        # A human needs a moment; never longer than the learner waits.
        delay = min(self.delay, max(0.0, question.timeout - 0.2)) if question.timeout > 0 else self.delay
        if delay > 0:
            rospy.sleep(delay)
        if reply.will_demonstrate:
            reply.will_demonstrate = self.start_demonstration(reply.scene_name)
        self.answered += 1
        rospy.loginfo("simulated_cooperator: Q%d '%s' -> %s (truth: %s)", question.question_id, question.text,
                      reply.describe(), truth[0] if truth else "unknown")
        return AskHumanResponse(question_id=reply.question_id, answer=reply.answer, scene_name=reply.scene_name,
                                will_demonstrate=reply.will_demonstrate)

    def on_set_answering(self, request):
        with self.lock:
            self.answering = bool(request.data)
        return SetBoolResponse(success=True, message="answering" if request.data else "not answering (UNKNOWN)")

    def start_demonstration(self, scene):
        try:
            rospy.wait_for_service(self.demonstrate_service, timeout=1.0)
            result = rospy.ServiceProxy(self.demonstrate_service, Demonstrate)(scene=scene, seed=0)
        except (rospy.ROSException, rospy.ServiceException) as error:
            rospy.logwarn("simulated_cooperator: cannot demonstrate %s: %s", scene, error)
            return False
        if not result.success:
            rospy.logwarn("simulated_cooperator: demonstration of %s refused: %s", scene, result.message)
        return result.success


