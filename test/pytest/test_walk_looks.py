"""bala.evaluation.live_replay.walk_looks (tools/walk_looks.py) on a synthetic extracted stream."""
import numpy as np

from bala.evaluation.live_replay import walk_looks


def frame(stamp, words, vector):
    return [stamp, [[0], ["person"], [0.9]], None if words is None else [list(range(len(words))), words, [0.9] * len(words)],
            vector]


def test_groups_walks_apart_and_measures_later_looks_against_the_first_ones():
    walk, wipe, other = [1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]
    truth = [[0.0, "wipe_table", "wipe_table-200001", "transition"],
             [1.0, "wipe_table", "wipe_table-200001", "wipe"],
             [10.0, "wipe_table", "wipe_table-200002", "approach"],
             [11.0, "wipe_table", "wipe_table-200002", "wipe"]]
    frames = [frame(0.0, ["walk", "go"], walk),
              frame(0.5, None, None),                        # no verbs yet: left out
              frame(1.0, ["wipe", "scrub", "clean", "polish"], wipe),
              frame(10.0, ["toss", "throw"], [2.0, 0.0, 0.0]),  # the same walk look, another length
              frame(11.0, ["wipe"], other)]
    verbs, distances = walk_looks([{"bag": "x.bag", "frames": frames, "truth": truth}], first_seconds=5.0)
    assert verbs["transition"][0] == 1 and verbs["approach"][0] == 1 and verbs["wipe_table"][0] == 2
    assert verbs["wipe_table"][1]["wipe"] == 2 and "polish" not in verbs["wipe_table"][1]  # top 3 only
    assert np.allclose(distances[("walk to", "wipe_table")], [0.0], atol=1e-6)  # an approach against a transition
    assert np.allclose(distances[("wipe_table", "wipe")], [1.0], atol=1e-6)
    assert set(distances) == {("walk to", "wipe_table"), ("wipe_table", "wipe")}
