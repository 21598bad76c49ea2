"""What every teacher node shares: the ask_human service and the `interactions` log."""
import time

import rospy

from bala.msg import Interaction
from bala.srv import AskHuman, AskHumanResponse


class TeacherService:
    """Serves ask_human with answer_fn(request) -> AskHumanResponse and publishes each
    question and answer as a bala/Interaction on `interactions`."""

    def __init__(self, teacher_name, answer_fn, service_name="ask_human", log_topic="interactions"):
        self.teacher_name = teacher_name
        self.answer_fn = answer_fn
        self.log = rospy.Publisher(log_topic, Interaction, queue_size=20)
        self.service = rospy.Service(service_name, AskHuman, self._serve)

    @property
    def resolved_name(self):
        return self.service.resolved_name

    def shutdown(self):
        self.service.shutdown()

    def _serve(self, request):
        start = time.monotonic()
        response = self.answer_fn(request)
        if response.question_id != request.question_id:
            response = AskHumanResponse(question_id=request.question_id)  # never answer another question
        msg = Interaction(teacher=self.teacher_name, question_id=request.question_id, question_stamp=request.stamp,
                          text=request.text, proposed_scene=request.proposed_scene,
                          candidates=list(request.candidates), answer=response.answer,
                          scene_name=response.scene_name, will_demonstrate=response.will_demonstrate,
                          response_time=time.monotonic() - start)
        msg.header.stamp = rospy.Time.now()
        self.log.publish(msg)
        return response
