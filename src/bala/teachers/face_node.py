"""ROS wrapper of the face teacher: the question on Baxter's face screen (/robot/xdisplay,
latched), answered with the navigator buttons; navigator lights on while it waits.
Works on a real Baxter and on baxter_standin (same topics)."""
import threading

import rospy
from cv_bridge import CvBridge
from sensor_msgs.msg import Image

from baxter_core_msgs.msg import DigitalOutputCommand, NavigatorState
from bala.srv import AskHumanResponse
from bala.teachers.answers import ANSWER_NAMES, UNKNOWN
from bala.teachers.face import ButtonEdges, answer_for_press, render_idle, render_question
from bala.teachers.ros_common import TeacherService

DEFAULT_NAVIGATORS = ["left_navigator", "right_navigator", "torso_left_navigator", "torso_right_navigator"]
DEFAULT_LIGHTS = ["left_inner_light", "right_inner_light", "torso_left_inner_light", "torso_right_inner_light"]


class BaxterFaceNode:
    def __init__(self):
        self.bridge = CvBridge()
        self.idle_message = rospy.get_param("~idle_message", "bala is watching")
        navigators = rospy.get_param("~navigators", DEFAULT_NAVIGATORS)
        topic_format = rospy.get_param("~navigator_topic_format", "/robot/navigators/{}/state")
        self.lights = rospy.get_param("~lights", DEFAULT_LIGHTS)
        self.display = rospy.Publisher(rospy.get_param("~display_topic", "/robot/xdisplay"), Image,
                                       queue_size=1, latch=True)
        self.light_pub = rospy.Publisher(rospy.get_param("~light_topic", "/robot/digital_io/command"),
                                         DigitalOutputCommand, queue_size=10)
        self.edges = ButtonEdges()
        self.cond = threading.Condition()
        self.waiting_for = None  # question id while a question is on screen
        self.pressed = None
        for name in navigators:
            rospy.Subscriber(topic_format.format(name), NavigatorState, self.on_navigator, callback_args=name,
                             queue_size=10)
        self.show(render_idle(self.idle_message))
        self.service = TeacherService("baxter_face", self.on_question)
        rospy.loginfo("baxter_face: answering %s on the face screen; OK = yes, back = no", self.service.resolved_name)

    def show(self, bgr):
        self.display.publish(self.bridge.cv2_to_imgmsg(bgr, "bgr8"))

    def set_lights(self, on):
        for name in self.lights:
            self.light_pub.publish(DigitalOutputCommand(name=name, value=on))

    def on_navigator(self, msg, name):
        if len(msg.buttons) == 0:
            return
        presses = self.edges.presses(name, list(msg.buttons))
        with self.cond:
            for button in presses:
                answer = answer_for_press(button)
                if self.waiting_for is not None and answer != UNKNOWN and self.pressed is None:
                    self.pressed = answer
                    self.cond.notify_all()

    def on_question(self, request):
        timeout = request.timeout if request.timeout > 0 else 30.0
        deadline = rospy.get_time() + timeout
        with self.cond:
            if self.waiting_for is not None:
                rospy.logwarn("baxter_face: Q%d arrived while Q%d is on screen; not answered",
                              request.question_id, self.waiting_for)
                return AskHumanResponse(question_id=request.question_id, answer=UNKNOWN)
            self.waiting_for = request.question_id
            self.pressed = None
        self.set_lights(True)
        try:
            with self.cond:
                while self.pressed is None and not rospy.is_shutdown():
                    left = deadline - rospy.get_time()
                    if left <= 0:
                        break
                    self.show(render_question(request.text, list(request.candidates), left))
                    self.cond.wait(min(1.0, left))
                answer = self.pressed if self.pressed is not None else UNKNOWN
                self.waiting_for = None
        finally:
            self.set_lights(False)
            self.show(render_idle(self.idle_message))
        rospy.loginfo("baxter_face: Q%d '%s' -> %s", request.question_id, request.text, ANSWER_NAMES[answer])
        return AskHumanResponse(question_id=request.question_id, answer=answer)
