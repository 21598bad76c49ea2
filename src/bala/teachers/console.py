"""A person answers at a terminal: y / n / a scene name (ROS-free parsing)."""
from bala.names import normalize_scene_name, scene_name_problem
from bala.teachers.answers import NO, UNKNOWN, YES, Answer

HELP = "answer: y = yes, n = no, a scene name = 'no, it is <name>', d <name> = I will show you, ? = don't know"


def parse_reply(question_id, line):
    """(Answer, problem) for a line typed by a person; problem is None when the line is valid.

    An invalid name gives (UNKNOWN answer, the reason) so the caller can ask again."""
    text = line.strip()
    lowered = text.lower()
    if lowered in ("", "?"):
        return Answer(question_id, UNKNOWN), None
    if lowered in ("y", "yes"):
        return Answer(question_id, YES), None
    if lowered in ("n", "no"):
        return Answer(question_id, NO), None
    demonstrate = False
    if lowered.startswith("d ") or lowered.startswith("demo "):
        demonstrate = True
        text = text.split(None, 1)[1]
    name = normalize_scene_name(text)
    problem = scene_name_problem(name)
    if problem:
        return Answer(question_id, UNKNOWN), problem
    return Answer(question_id, NO, name, demonstrate), None
