"""A teacher that answers from a recording: the answers a human gave during a recorded run
(bala/Interaction on `interactions`, replayed from a rosbag) become a timeline of what the
scene was, and new questions about the same frames are answered from it. ROS-free.

A recorded YES to "is this X?" says the scene was X at the question's frame; a recorded NO
with a name says it was that name; a NO without a name only says it was not X. A new
question about stamp t is answered from the nearest recorded label within tolerance_s.

A replayed learner need not ask at the recorded moments (its frames arrive at other instants,
so one different question makes every later one differ). A recorded label that no replayed
question came near is not lost: `unasked` tells the node to give it as a label instead."""
import bisect

from bala.teachers.answers import NO, UNKNOWN, YES, Answer


class RecordedLabels:
    def __init__(self, tolerance_s=3.0):
        self.tolerance_s = tolerance_s
        self._stamps = []
        self._labels = []   # scene name, or None
        self._not = []      # a scene it was not (from a NO without a name), or None
        self._given = set()  # stamps of recorded answers given to a replayed question

    @staticmethod
    def recorded_label(proposed_scene, answer, scene_name):
        """(label, not_label) that a recorded answer says about its moment, or None (UNKNOWN)."""
        if answer == YES and proposed_scene:
            return proposed_scene, None
        if answer == NO and scene_name:
            return scene_name, None
        if answer == NO and proposed_scene:
            return None, proposed_scene
        return None

    def add(self, question_stamp, proposed_scene, answer, scene_name):
        """Adds a recorded answer; returns its (label, not_label), or None (UNKNOWN says nothing)."""
        found = self.recorded_label(proposed_scene, answer, scene_name)
        if found is None:
            return None
        label, negative = found
        i = bisect.bisect_right(self._stamps, question_stamp)
        self._stamps.insert(i, question_stamp)
        self._labels.insert(i, label)
        self._not.insert(i, negative)
        return found

    def nearest(self, stamp):
        """(label, not_label, its recorded stamp) recorded nearest to stamp within tolerance, or None."""
        if not self._stamps:
            return None
        i = bisect.bisect_left(self._stamps, stamp)
        best = None
        for j in (i - 1, i):
            if 0 <= j < len(self._stamps):
                gap = abs(self._stamps[j] - stamp)
                if gap <= self.tolerance_s and (best is None or gap < best[0]):
                    best = (gap, j)
        if best is None:
            return None
        return self._labels[best[1]], self._not[best[1]], self._stamps[best[1]]

    def unasked(self, stamp):
        """Whether the recorded answer about stamp has not been given to any replayed question.
        A replayed question near it that came before the recording's answer arrived (and so got
        no answer), or that got a nearer recorded answer, leaves it unasked."""
        return stamp not in self._given

    def __len__(self):
        return len(self._stamps)

    def answer(self, question):
        reply = Answer(question.question_id)
        found = self.nearest(question.stamp)
        if found is None:
            return reply
        label, negative, recorded_stamp = found
        self._given.add(recorded_stamp)
        if label is not None:
            if question.proposed_scene == label:
                reply.answer = YES
            else:
                reply.answer, reply.scene_name = NO, label
        elif negative is not None and question.proposed_scene == negative:
            reply.answer = NO
        else:
            reply.answer = UNKNOWN
        return reply
