"""The verb-code probe (bala.evaluation.verb_codes, tools/verb_code_probe.py): the codebook, the
states a verb vector gives, and the learner that sees them next to the bag of words."""
import os

import numpy as np
import pytest
import torch

from bala.evaluation import learner as learner_module
from bala.evaluation import protocol
from bala.evaluation import verb_codes
from bala.knowledge.scene_words import SceneWordsCore
from bala.knowledge.store import VERB

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODELS = os.path.join(ROOT, "models")
shipped = pytest.mark.skipif(not os.path.exists(os.path.join(MODELS, "manifest.json")),
                             reason="no shipped model set in models/ yet (make pretrain)")


def test_code_states_are_the_nearest_codewords_weighted_by_their_cosine():
    mean = np.zeros(80, np.float32)
    centres = np.eye(4, 80, dtype=np.float32)
    vector = np.zeros(80, np.float32)
    vector[:3] = [0.8, 0.6, -0.1]
    states = verb_codes.code_states(vector, mean, centres, top=3, factor=0.5)
    ids = [i for i, _ in states]
    assert ids == [verb_codes.CODE_ID_BASE + c for c in (0, 1, 3)]  # codeword 2 points away (cosine < 0)
    norm = np.linalg.norm(vector)
    assert states[0][1] == pytest.approx(0.5 * 0.8 / norm) and states[1][1] == pytest.approx(0.5 * 0.6 / norm)
    assert states[2][1] == 0.0
    assert verb_codes.code_states(np.full(80, np.nan, np.float32), mean, centres, 2, 1.0) == []  # window not full
    assert verb_codes.code_states(None, mean, centres, 2, 1.0) == []


@shipped
def test_the_codebook_is_deterministic_and_made_of_unit_directions(tmp_path):
    from bala.perception.model_files import ModelSet
    models = ModelSet(MODELS)
    folder = tmp_path / "features" / "abc" / "train"
    folder.mkdir(parents=True)
    generator = torch.Generator().manual_seed(1)
    for clip in range(3):
        torch.save(torch.rand(models.window + 10, 4096, generator=generator).half(), str(folder / ("c%d.pt" % clip)))
    mean, centres = verb_codes.build_codebook(models, str(tmp_path / "features"), k=4)
    again_mean, again_centres = verb_codes.build_codebook(models, str(tmp_path / "features"), k=4)
    assert mean.shape == (80,) and centres.shape == (4, 80)
    np.testing.assert_array_equal(centres, again_centres)
    np.testing.assert_array_equal(mean, again_mean)
    np.testing.assert_allclose(np.linalg.norm(centres, axis=1), 1.0, rtol=1e-5)
    with pytest.raises(FileNotFoundError, match="no cached pretraining noun vectors"):
        verb_codes.build_codebook(models, str(tmp_path / "nothing"), k=4)


@shipped
def test_the_learner_sees_the_code_states_and_the_graph_only_words(tmp_path, monkeypatch):
    monkeypatch.setattr(learner_module, "BalaLearner", learner_module.BalaLearner)  # undone after the test
    monkeypatch.setattr(protocol.StreamPlayer, "play", protocol.StreamPlayer.play)
    seen = []  # the ids of every scene event that reaches the knowledge graph
    apply_scene_event = SceneWordsCore.apply_scene_event

    def recording(core, kind, scene, ids, weights):
        seen.append(list(ids))
        return apply_scene_event(core, kind, scene, ids, weights)
    monkeypatch.setattr(SceneWordsCore, "apply_scene_event", recording)
    centres = np.eye(4, 80, dtype=np.float32)
    verb_codes.install(np.zeros(80, np.float32), centres, top=2, factor=1.0)
    learner = learner_module.BalaLearner(os.path.join(MODELS, "knowledge.db"), str(tmp_path))
    try:
        vector = np.zeros(80, np.float32)
        vector[1] = 1.0
        wipe = learner.graph.lookup(VERB, "wipe")
        assert wipe is not None
        for i in range(10):
            learner.frame(1.0 + 0.1 * i, ([], [], []), ([wipe], ["wipe"], [0.9]), vector)
        ok, message = learner.q.label("wipe_table", [], 2.0)
        assert ok, message
        events = learner.q.take_events()
        window = dict(events[-1]["window"])
        assert window.get(verb_codes.CODE_ID_BASE + 1, 0.0) > 0.0, "the nearest codeword is a state of the window"
        assert wipe in window
        ok, message = learner.q.label("wipe_table", [], 2.1)
        assert ok, message
        learner._sync_events()
        assert seen and all(i < verb_codes.CODE_ID_BASE for ids in seen for i in ids), "codewords reached the graph"
    finally:
        learner.close()
