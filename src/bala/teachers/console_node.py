"""ROS wrapper of the console teacher: a person answers ask_human at this terminal."""
import os
import select
import sys
import threading
import time

import rospy

from bala.srv import AskHumanResponse
from bala.teachers.console import HELP, parse_reply
from bala.teachers.ros_common import TeacherService


class ConsoleTeacherNode:
    def __init__(self, stream_in=sys.stdin, stream_out=sys.stdout, service_name="ask_human"):
        self.stream_in = stream_in
        self.stream_out = stream_out
        self.lock = threading.Lock()  # one question on the terminal at a time
        self._pending = b""
        self.service = TeacherService("console_teacher", self.on_question, service_name)
        self.say("console_teacher: answering %s here. %s" % (self.service.resolved_name, HELP))

    def say(self, text):
        self.stream_out.write(text + "\n")
        self.stream_out.flush()

    def read_line(self, seconds):
        """One typed line, or None on timeout or end of input. Reads the file descriptor
        directly: a buffered readline() could swallow lines that select() then never sees."""
        deadline = time.monotonic() + max(0.0, seconds)
        while b"\n" not in self._pending:
            ready, _, _ = select.select([self.stream_in], [], [], max(0.0, deadline - time.monotonic()))
            if not ready:
                return None
            chunk = os.read(self.stream_in.fileno(), 4096)
            if not chunk:
                return None  # end of input: nobody there
            self._pending += chunk
        line, self._pending = self._pending.split(b"\n", 1)
        return line.decode("utf-8", "replace")

    def on_question(self, request):
        with self.lock:
            deadline = time.monotonic() + (request.timeout if request.timeout > 0 else 30.0)
            self.say("\n[Q%d] %s  (%.0f s)" % (request.question_id, request.text, deadline - time.monotonic()))
            while True:
                line = self.read_line(deadline - time.monotonic())
                if line is None:
                    self.say("  (no answer)")
                    return AskHumanResponse(question_id=request.question_id, answer=0)
                reply, problem = parse_reply(request.question_id, line)
                if problem is None:
                    self.say("  -> " + reply.describe())
                    return AskHumanResponse(question_id=reply.question_id, answer=reply.answer,
                                            scene_name=reply.scene_name, will_demonstrate=reply.will_demonstrate)
                self.say("  %s; %s" % (problem, HELP))
