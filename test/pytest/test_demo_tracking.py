"""Run bookkeeping of the demo / online evaluation: clips, decisions, interactions."""
from types import SimpleNamespace

from bala.demo.tracking import RunTracker


def feed_clip(tracker, clip_id, scene, t0, seconds, belief_fn):
    for i in range(int(seconds * 10)):
        t = t0 + i * 0.1
        tracker.on_truth(t, scene, clip_id, "act")
        scenes, conf = belief_fn(t)
        tracker.on_belief(t, scenes, conf, 0.1, "")


def test_clips_are_decided_by_mean_confidence_after_the_window():
    tracker = RunTracker(skip_s=3.0)
    # first 3 s look like "a", the rest like "b": the decision ignores the window-filling part
    feed_clip(tracker, "b-1", "b", 0.0, 10.0,
              lambda t: (["a", "b"], [0.9, 0.1] if t < 3.0 else [0.3, 0.7]))
    feed_clip(tracker, "a-2", "a", 10.0, 10.0, lambda t: (["a", "b"], [0.8, 0.2]))
    tracker.finish(20.0)
    assert [(c.scene, c.decision) for c in tracker.clips] == [("b", "b"), ("a", "a")]
    assert tracker.learned == ["a", "b"]
    assert tracker.accuracy(tracker.clips) == 1.0
    assert [c.scene for c in tracker.known_clips()] == ["a"]  # "b" was not yet learned at its start


def test_transitions_do_not_open_clips_and_interactions_are_attributed_by_stamp():
    tracker = RunTracker()
    tracker.on_truth(0.0, "a", "a-1", "act")
    tracker.on_truth(5.0, "a", "a-1", "transition")
    tracker.on_truth(6.0, "b", "b-1", "act")
    tracker.on_interaction(1.0, SimpleNamespace())
    tracker.on_interaction(6.5, SimpleNamespace())
    tracker.on_interaction(6.6, SimpleNamespace())
    tracker.on_interaction(5.5, SimpleNamespace())  # the walk between a and b: about no scene
    assert tracker.interactions_per_scene() == {"a": 1, "b": 2, None: 1}
    assert [c.clip_id for c in tracker.clips] == ["a-1"]


def test_a_scene_learned_from_the_answer_was_new_when_asked():
    """The answer to "this looks new, what is it?" can teach the scene before the Interaction
    message arrives; whether the scene was new is decided by stamps."""
    tracker = RunTracker()
    tracker.on_belief(1.0, ["a"], [0.9], 0.1, "a")
    tracker.on_belief(4.0, ["a", "b"], [0.2, 0.9], 0.1, "b")  # learned from the answer about 3.5
    assert tracker.learned == ["a", "b"]
    assert tracker.learned_before("a", 3.5) and not tracker.learned_before("b", 3.5)
    assert tracker.learned_before("b", 4.0) and not tracker.learned_before("c", 9.0)


def test_new_scene_flags_only_count_scenes_not_yet_learned():
    from bala.demo.tracking import NewSceneFlags
    flags = NewSceneFlags(threshold=0.5)
    flags.on_belief("take_phone", {"do_nothing"}, 0.49)
    assert flags.flagged == {}
    flags.on_belief("do_nothing", {"do_nothing"}, 0.9)  # known: novelty on it is a false alarm, not a flag
    flags.on_question("wipe_table", "do_nothing", False)  # "Is this do_nothing?" does not say "new"
    flags.on_question("open_door", "", True)  # already learned when asked
    assert flags.flagged == {}
    flags.on_belief("take_phone", {"do_nothing"}, 0.61)
    flags.on_question("wipe_table", "", False)
    flags.on_question("take_phone", "", False)  # the first way a scene was flagged is kept
    assert flags.flagged == {"take_phone": "novelty 0.61", "wipe_table": "asked 'what is it?'"}


def test_a_walk_between_scenes_performs_no_scene_and_flags_none():
    """While the person walks to the next scene (phase "transition") the truth already names it;
    novelty or a "what is it?" then is about no scene, so neither flags the scene ahead."""
    from bala.demo.tracking import NewSceneFlags
    from bala.teachers.simulated import performed_scene
    assert performed_scene("take_phone", "transition") is None
    assert performed_scene("take_phone", "reach") == "take_phone"
    assert performed_scene("", "reach") is None
    tracker = RunTracker()
    tracker.on_truth(0.0, "take_phone", "take_phone-1", "transition")
    tracker.on_truth(2.0, "take_phone", "take_phone-1", "reach")
    assert tracker.scene_at(1.0) is None and tracker.scene_at(2.5) == "take_phone"
    assert tracker.scene_at(-1.0) is None  # before any truth
    flags = NewSceneFlags(threshold=0.5)
    flags.on_belief(performed_scene("take_phone", "transition"), {"do_nothing"}, 0.9)
    flags.on_question(tracker.scene_at(1.0), "", False)
    assert flags.flagged == {}
    flags.on_belief(performed_scene("take_phone", "reach"), {"do_nothing"}, 0.7)
    assert flags.flagged == {"take_phone": "novelty 0.70"}


def test_settled_follows_the_latest_beliefs_stable_flags():
    tracker = RunTracker()
    assert not tracker.settled(["a"]) and tracker.settled([])
    tracker.on_belief(0.0, ["a", "b"], [0.8, 0.2], 0.1, "a", [True, False])
    assert tracker.settled(["a"]) and not tracker.settled(["a", "b"])
    tracker.on_belief(0.1, ["a", "b"], [0.8, 0.2], 0.1, "a")  # a belief without flags changes nothing
    assert tracker.settled(["a"])
    tracker.on_belief(0.2, ["a", "b", "c"], [0.3, 0.7, 0.1], 0.1, "b", [False, True, True])  # a NO undid "a"
    assert not tracker.settled(["a"]) and tracker.settled(["b", "c"])
