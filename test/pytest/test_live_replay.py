"""bala.evaluation.live_replay (tools/live_replay.py) on a bag it writes itself, and the offline
protocol's continuous LSTM stream against lstm_node's streaming code. Uses the shipped models."""
import os

import numpy as np
import pytest

from bala.perception.model_files import ModelSet
from bala.perception.streams import VerbStream

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODELS = os.path.join(ROOT, "models")
pytestmark = pytest.mark.skipif(not os.path.exists(os.path.join(MODELS, "manifest.json")),
                                reason="no shipped model set in models/ yet (make pretrain)")
WALK, SCENE = 40, 80  # frames: a walk into the room, then do_nothing


@pytest.fixture(scope="module")
def models():
    return ModelSet(MODELS)


@pytest.fixture(scope="module")
def bag(tmp_path_factory):
    rosbag = pytest.importorskip("rosbag")
    import rospy
    from sensor_msgs.msg import Image
    from bala.msg import StandinScene
    path = str(tmp_path_factory.mktemp("replay") / "run.bag")
    rng = np.random.default_rng(0)
    room = rng.integers(0, 255, (227, 227, 3), dtype=np.uint8)
    with rosbag.Bag(path, "w") as out:
        for i in range(WALK + SCENE):
            stamp = rospy.Time.from_sec(1000.0 + 0.1 * i)
            frame = room.copy()
            frame[:, (i * 3) % 200:(i * 3) % 200 + 27] = 40  # someone moving through the view
            image = Image(width=227, height=227, encoding="rgb8", step=227 * 3, data=frame.tobytes())
            image.header.stamp = stamp
            out.write("/bala/frame", image, stamp)
            truth = StandinScene(scene="do_nothing", clip_id="do_nothing-200001", seed=200001,
                                 phase="transition" if i < WALK else "stand")
            truth.header.stamp = stamp
            out.write("/standin/scene", truth, stamp)
    return path


def test_extract_runs_the_nodes_stream_code_and_caches(models, bag, tmp_path):
    from bala.evaluation.live_replay import extract
    data = extract(bag, models, str(tmp_path))
    frames = data["frames"]
    assert len(frames) == WALK + SCENE and len(data["truth"]) == WALK + SCENE
    window = models.window
    assert all(f[2] is None for f in frames[:window - 1]) and all(f[2] is not None for f in frames[window - 1:])
    assert all(len(f[1][0]) == 5 for f in frames), "top-5 noun candidates per frame"
    assert os.listdir(str(tmp_path)), "cached"
    assert extract(bag, models, str(tmp_path)) == data


def test_replay_answers_from_ground_truth_and_nothing_during_walks(models, bag, tmp_path):
    from bala.evaluation.live_replay import extract, replay
    data = extract(bag, models, str(tmp_path / "cache"))
    eager = {"ask_after_frames": 1, "cooldown": 0.5, "unanswered_cooldown": 0.5}
    run = replay(data, os.path.join(MODELS, "knowledge.db"), str(tmp_path / "work"), eager)
    walk = [q for q in run["question_list"] if q[2] == "transition"]
    scene = [q for q in run["question_list"] if q[2] == "stand"]
    assert walk and all(q[4] == "UNKNOWN" for q in walk), run["question_list"]
    assert scene and all(q[4] in ("YES", "NO") for q in scene), run["question_list"]
    assert run["walk_questions"] == len(walk)
    assert run["learned"] == ["do_nothing"], "learned only from the answered questions"
    assert run["per_scene"] == {"do_nothing": len(scene)}


@pytest.mark.parametrize("settle", [False, True])
def test_the_continuous_stream_equals_lstm_nodes_streaming_window(models, settle):
    """Also with the settle restart: clips that each hold one view still after a cut restart
    the baseline in both, at the same frames."""
    from bala.evaluation.features import ContinuousVerbs
    from bala.perception.lstm import SettleRestart
    rng = np.random.default_rng(1)
    if settle:
        clips = [{"cnn": (np.abs(rng.standard_normal(4096)) + 0.01 * rng.standard_normal((n, 4096))).astype(np.float16)}
                 for n in (25, 60, 33)]
    else:
        clips = [{"cnn": (rng.standard_normal((n, 4096)) * 0.5 + 0.3).astype(np.float16)} for n in (25, 60, 33)]
    continuous = ContinuousVerbs(models, settle=SettleRestart() if settle else None)
    streaming, t = VerbStream(models, max_gap=1e9, settle=SettleRestart() if settle else None), 0.0
    for clip in clips:
        rows = continuous.clip(clip)
        for i, vector in enumerate(clip["cnn"]):
            t += 0.1
            expected = streaming.push(t, vector.astype(np.float32))
            assert (expected is None) == (rows[i] is None), i
            if expected is not None:  # the same candidates (two near-equal ones may swap places)
                mine = dict(zip(rows[i][0], rows[i][2]))
                assert set(mine) == set(expected[1]), i
                assert all(abs(mine[k] - c) < 1e-4 for k, c in zip(expected[1], expected[3])), i
    assert rows[0] is not None, "a later clip has verbs from its first frame: the window carries over"
    if settle:
        assert continuous.settle.restarts == streaming.window.settle.restarts == 2, "after each cut"


def test_the_continuous_stream_needs_its_lstm():
    from bala.evaluation.protocol import ProtocolParams, run_order
    with pytest.raises(ValueError, match="make_verbs"):
        run_order(lambda: None, [], {}, {}, ProtocolParams(stream="continuous"))
    with pytest.raises(ValueError, match="stream"):
        run_order(lambda: None, [], {}, {}, ProtocolParams(stream="sideways"))


def test_story_checks_count_as_the_e2e_test_does():
    from bala.evaluation.live_replay import story_checks
    run = {"first_seen": {"do_nothing": 1.0, "wipe_table": 20.0, "open_door": 60.0, "take_phone": 100.0},
           "flagged": {"take_phone": "novelty 0.61"},
           "question_list": [(5.0, "do_nothing", "stand", "?", "NO", "do_nothing"),
                             (59.0, "open_door", "transition", "wipe_table", "UNKNOWN", ""),
                             # walking to wipe_table: about no scene ("(between scenes)" in the director)
                             (70.0, "wipe_table", "transition", "open_door", "UNKNOWN", ""),
                             (80.0, "wipe_table", "wipe", "wipe_table", "YES", ""),
                             (90.0, "do_nothing", "stand", "do_nothing", "YES", ""),
                             (110.0, "take_phone", "reach", "do_nothing", "NO", "take_phone")]}
    assert story_checks(run) == {"phase1": 2, "asked_again": 2, "flagged": True}
