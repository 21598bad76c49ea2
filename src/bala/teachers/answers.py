"""The answer vocabulary of AskHuman.srv, shared by every teacher (ROS-free)."""
from dataclasses import dataclass

UNKNOWN, YES, NO = 0, 1, 2
ANSWER_NAMES = {UNKNOWN: "UNKNOWN", YES: "YES", NO: "NO"}


@dataclass
class Question:
    question_id: int
    stamp: float          # seconds; the newest frame of the window the question is about
    text: str
    proposed_scene: str   # "" = "this looks new to me, what is it?"
    candidates: tuple = ()
    timeout: float = 10.0


@dataclass
class Answer:
    question_id: int
    answer: int = UNKNOWN
    scene_name: str = ""
    will_demonstrate: bool = False

    def describe(self):
        text = ANSWER_NAMES[self.answer]
        if self.scene_name:
            text += " (%s)" % self.scene_name
        if self.will_demonstrate:
            text += " + demonstration"
        return text


def question_text(proposed_scene, candidates=()):
    """The sentence a person sees for a question."""
    if proposed_scene:
        return "Is this %s?" % proposed_scene.replace("_", " ")
    if candidates:
        return "This looks new to me (not %s). What is it?" % " or ".join(c.replace("_", " ") for c in candidates[:2])
    return "This looks new to me. What is it?"
