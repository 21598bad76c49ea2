"""A simulated cooperator: answers the learner's questions from the stand-in's ground truth,
like a patient human who watches the same scene, with optional mistakes and refusals.

ROS-free; teachers/simulated_node.py wraps it. Only this teacher and the evaluation may read
ground truth; the learner never sees it."""
import bisect
import random

from bala.teachers.answers import NO, UNKNOWN, YES, Answer

TRANSITION_PHASE = "transition"


def performed_scene(scene, phase):
    """The scene a ground-truth state shows, None while the person walks between two scenes
    (phase "transition") or no scene is named: a walk performs no scene, so nothing asked, answered
    or flagged then is about one."""
    return scene if scene and phase != TRANSITION_PHASE else None


class GroundTruthHistory:
    """Recent ground-truth states by stamp, to answer about the frame a question refers to."""

    def __init__(self, horizon_s=300.0):
        self.horizon_s = horizon_s
        self._stamps = []
        self._states = []

    def add(self, stamp, scene, clip_id="", phase=""):
        if self._stamps and stamp < self._stamps[-1]:
            # time went backwards (a restarted simulation or a looping bag): start over
            self._stamps, self._states = [], []
        self._stamps.append(stamp)
        self._states.append((scene, clip_id, phase))
        if self._stamps[0] < stamp - 1.5 * self.horizon_s:
            keep = bisect.bisect_left(self._stamps, stamp - self.horizon_s)
            del self._stamps[:keep]
            del self._states[:keep]

    def at(self, stamp, tolerance_s=0.5):
        """(scene, clip_id, phase) at stamp: the latest state not after stamp, or None when the
        history does not cover it (older than the history, or newer than its last state by
        more than tolerance_s)."""
        i = bisect.bisect_right(self._stamps, stamp) - 1
        if i < 0:
            return None
        if i == len(self._stamps) - 1 and stamp - self._stamps[i] > tolerance_s:
            return None
        return self._states[i]

    def __len__(self):
        return len(self._stamps)


class SimulatedCooperator:
    """Answers like a human who knows the true scene.

    error_rate:    probability that an answer is wrong (YES <-> NO, no name given);
    refusal_rate:  probability of no answer (UNKNOWN);
    demonstrate:   offer a demonstration when the robot meets a scene it has not learned.
    """

    def __init__(self, error_rate=0.0, refusal_rate=0.0, demonstrate=False, seed=0):
        for name, value in (("error_rate", error_rate), ("refusal_rate", refusal_rate)):
            if not 0.0 <= value <= 1.0:
                raise ValueError("%s must be in [0, 1], not %r" % (name, value))
        self.error_rate = error_rate
        self.refusal_rate = refusal_rate
        self.demonstrate = demonstrate
        self._rng = random.Random(seed)
        self.taught = set()  # scene names this cooperator has already given to the robot

    def answer(self, question, truth):
        """The answer to a Question, given the true (scene, clip_id, phase) or None."""
        reply = Answer(question.question_id)
        if truth is None or performed_scene(truth[0], truth[2]) is None:
            return reply  # cannot tell what the robot is looking at
        if self._rng.random() < self.refusal_rate:
            return reply
        scene = truth[0]
        correct = bool(question.proposed_scene) and question.proposed_scene == scene
        if self._rng.random() < self.error_rate:
            reply.answer = NO if correct else YES
            if reply.answer == YES and not question.proposed_scene:
                reply.answer = NO  # "yes" to "what is it?" means nothing: a silent wrong answer
            return reply
        if correct:
            reply.answer = YES
            return reply
        reply.answer = NO
        reply.scene_name = scene
        reply.will_demonstrate = self.demonstrate and scene not in self.taught
        self.taught.add(scene)
        return reply
