"""Teachers' ROS-free logic: scene names, the simulated cooperator, console parsing, the face."""
import numpy as np
import pytest

from bala.names import normalize_scene_name, scene_name_problem
from bala.teachers.answers import NO, UNKNOWN, YES, Question, question_text
from bala.teachers.console import parse_reply
from bala.teachers.face import ButtonEdges, answer_for_press, render_question
from bala.teachers.simulated import GroundTruthHistory, SimulatedCooperator


@pytest.mark.parametrize("name", ["wipe_table", "scene 2", "a", "x" * 64])
def test_valid_scene_names(name):
    assert scene_name_problem(name) is None


@pytest.mark.parametrize("name,why", [
    ("", "empty"), ("   ", "empty"), ("x" * 65, "65 characters"), ("Wipe", "outside"),
    ("wipe;drop table", "outside"), ("caf\u00e9", "outside"), (None, "string")])
def test_invalid_scene_names(name, why):
    assert why in scene_name_problem(name)


def test_normalize_scene_name():
    assert normalize_scene_name("  Wipe the Table ") == "wipe_the_table"


def test_question_text():
    assert question_text("wipe_table") == "Is this wipe table?"
    assert "new" in question_text("")


def test_history_looks_up_by_stamp():
    history = GroundTruthHistory(horizon_s=10)
    for i in range(100):  # 10 Hz, scene changes at t = 5
        history.add(i * 0.1, "a" if i < 50 else "b", "clip", "act")
    assert history.at(4.95)[0] == "a"
    assert history.at(5.0)[0] == "b"
    assert history.at(-1.0) is None            # before the history
    assert history.at(9.9 + 2.0) is None       # far after the last state
    history.add(0.0, "c")                      # time went backwards: start over
    assert len(history) == 1 and history.at(0.0)[0] == "c"


def test_history_forgets_beyond_horizon():
    history = GroundTruthHistory(horizon_s=10)
    for i in range(1000):
        history.add(i * 0.1, "a")
    assert len(history) <= 151
    assert history.at(1.0) is None


def q(proposed, qid=1):
    return Question(qid, 1.0, "?", proposed)


def test_cooperator_answers_truthfully():
    coop = SimulatedCooperator()
    truth = ("wipe_table", "wipe_table-1", "act")
    assert coop.answer(q("wipe_table"), truth).answer == YES
    wrong = coop.answer(q("open_door"), truth)
    assert (wrong.answer, wrong.scene_name) == (NO, "wipe_table")
    new = coop.answer(q(""), truth)
    assert (new.answer, new.scene_name) == (NO, "wipe_table")


def test_cooperator_cannot_tell_transitions_or_missing_truth():
    coop = SimulatedCooperator()
    assert coop.answer(q("a"), None).answer == UNKNOWN
    assert coop.answer(q("a"), ("a", "c", "transition")).answer == UNKNOWN


def test_cooperator_error_and_refusal_rates():
    truth = ("a", "c", "act")
    coop = SimulatedCooperator(error_rate=0.1, seed=3)
    answers = [coop.answer(q("a", i), truth).answer for i in range(4000)]
    assert abs(answers.count(NO) / 4000.0 - 0.1) < 0.02
    coop = SimulatedCooperator(refusal_rate=0.2, seed=4)
    answers = [coop.answer(q("a", i), truth).answer for i in range(4000)]
    assert abs(answers.count(UNKNOWN) / 4000.0 - 0.2) < 0.02
    with pytest.raises(ValueError):
        SimulatedCooperator(error_rate=1.5)


def test_cooperator_demonstrates_each_new_scene_once():
    coop = SimulatedCooperator(demonstrate=True)
    truth = ("take_phone", "c", "act")
    assert coop.answer(q(""), truth).will_demonstrate
    assert not coop.answer(q(""), truth).will_demonstrate


@pytest.mark.parametrize("line,answer,name,demo", [
    ("y", YES, "", False), ("Yes\n", YES, "", False), ("n", NO, "", False), ("", UNKNOWN, "", False),
    ("?", UNKNOWN, "", False), ("Take Phone", NO, "take_phone", False), ("d open door", NO, "open_door", True)])
def test_console_parsing(line, answer, name, demo):
    reply, problem = parse_reply(7, line)
    assert problem is None
    assert (reply.question_id, reply.answer, reply.scene_name, reply.will_demonstrate) == (7, answer, name, demo)


def test_console_refuses_bad_names():
    reply, problem = parse_reply(7, "drop;table")
    assert reply.answer == UNKNOWN and "outside" in problem


def test_face_renders_within_xdisplay_limits():
    image = render_question("Is this wipe table?", ["open_door"], 9.5)
    assert image.shape == (600, 1024, 3) and image.dtype == np.uint8
    assert image.std() > 10  # text was drawn


def test_face_buttons_count_rising_edges_only():
    edges = ButtonEdges()
    assert edges.presses("left", [True, False, False]) == [0]
    assert edges.presses("left", [True, False, False]) == []   # still held
    assert edges.presses("left", [False, True, False]) == [1]
    assert edges.presses("right", [True, False, False]) == [0]  # navigators are independent
    assert (answer_for_press(0), answer_for_press(1), answer_for_press(2)) == (YES, NO, UNKNOWN)


def test_replay_teacher_answers_from_recorded_labels():
    from bala.teachers.replay import RecordedLabels
    labels = RecordedLabels(tolerance_s=2.0)
    assert labels.add(10.0, "wipe_table", YES, "")
    assert labels.add(20.0, "wipe_table", NO, "open_door")
    assert labels.add(30.0, "do_nothing", NO, "")
    assert not labels.add(40.0, "x", UNKNOWN, "")
    assert labels.answer(Question(1, 10.5, "?", "wipe_table")).answer == YES
    reply = labels.answer(Question(2, 19.0, "?", ""))
    assert (reply.answer, reply.scene_name) == (NO, "open_door")
    assert labels.answer(Question(3, 30.2, "?", "do_nothing")).answer == NO
    assert labels.answer(Question(4, 30.2, "?", "wipe_table")).answer == UNKNOWN
    assert labels.answer(Question(5, 15.0, "?", "wipe_table")).answer == UNKNOWN  # nothing near


def test_replay_teacher_knows_which_recorded_moments_went_unasked():
    from bala.teachers.replay import RecordedLabels
    labels = RecordedLabels(tolerance_s=2.0)
    assert labels.recorded_label("wipe_table", YES, "") == ("wipe_table", None)
    assert labels.recorded_label("", NO, "open_door") == ("open_door", None)
    assert labels.recorded_label("do_nothing", NO, "") == (None, "do_nothing")
    assert labels.recorded_label("x", UNKNOWN, "") is None
    # A replayed question about the moment that came before the recording's answer arrived got
    # nothing, so the recorded answer still counts as unasked (it is then given as a label).
    assert labels.answer(Question(1, 9.0, "?", "")).answer == 0
    assert labels.add(10.0, "wipe_table", YES, "")
    assert labels.add(12.5, "", NO, "open_door")
    assert labels.unasked(10.0) and labels.unasked(12.5)
    assert labels.answer(Question(2, 11.0, "?", "wipe_table")).answer == YES  # the nearer one, 10.0
    assert not labels.unasked(10.0)
    assert labels.unasked(12.5), "a nearby question answered from another recorded answer leaves this one"
    assert labels.answer(Question(3, 5.0, "?", "")).answer == 0  # nothing near
    assert labels.unasked(12.5)
    reply = labels.answer(Question(4, 13.0, "?", "wipe_table"))
    assert (reply.answer, reply.scene_name) == (NO, "open_door") and not labels.unasked(12.5)
