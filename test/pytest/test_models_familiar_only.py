"""The shipped model set saw the familiar world only (config/scene_types.yaml): no clip of a novel
scene type took part in the CNN, the LSTM, the vocabularies or the knowledge graph's
co-occurrences. Read from what ships: models/manifest.json, the vocabularies' source clips and
knowledge.db's provenance. Clip ids are "<scene>-<seed>" (doc/corpus_format.md)."""
import hashlib
import json
import os
import sqlite3

import pytest

from bala.perception.model_files import ModelSet
from bala.scenes import SCENE_TYPES_FILE, load_scene_types

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODELS = os.environ.get("BALA_MODEL_DIR", os.path.join(ROOT, "models"))

needs_models = pytest.mark.skipif(not os.path.exists(os.path.join(MODELS, "manifest.json")),
                                  reason="no shipped model set in models/ yet (make pretrain)")


def scene_of(clip_id):
    scene, _, seed = clip_id.rpartition("-")
    assert scene and seed.isdigit(), "not a stand-in clip id: %r" % clip_id
    return scene


def novel_clips(clip_ids):
    novel = set(load_scene_types()["novel"])
    return [c for c in clip_ids if scene_of(c) in novel]


@pytest.fixture(scope="module")
def models():
    return ModelSet(MODELS)


@needs_models
def test_the_manifest_records_the_split_it_was_trained_under(models):
    recorded = models.manifest["scene_types"]
    split = load_scene_types()
    assert sorted(recorded["novel"]) == sorted(split["novel"])
    assert sorted(recorded["familiar"]) == sorted(split["familiar"])
    with open(SCENE_TYPES_FILE, "rb") as f:
        assert recorded["sha256"] == hashlib.sha256(f.read()).hexdigest(), \
            "config/scene_types.yaml changed after the models were trained: retrain (make pretrain)"


@needs_models
def test_no_novel_clip_trained_the_networks(models):
    pretraining = models.manifest["data"]["pretraining"]
    ids = pretraining["clip_ids"]
    assert len(ids) == pretraining["clips"] > 0
    assert not novel_clips(ids), novel_clips(ids)[:5]
    assert not set(pretraining["scenes"]) & set(load_scene_types()["novel"])
    assert models.manifest["data"].get("cnn") is None, "a separate CNN corpus would need the same check"


@needs_models
def test_no_novel_clip_is_in_the_vocabularies(models):
    expected = sorted(models.manifest["data"]["pretraining"]["clip_ids"])
    for vocabulary in (models.nouns, models.verbs):
        assert vocabulary.source_clips is not None, "%s vocabulary records no source clips" % vocabulary.kind
        assert sorted(vocabulary.source_clips) == expected
        assert not novel_clips(vocabulary.source_clips)


@needs_models
def test_no_novel_clip_is_in_the_knowledge_graph():
    path = os.path.join(MODELS, "knowledge.db")
    with sqlite3.connect("file:%s?mode=ro" % path, uri=True) as con:
        meta = dict(con.execute("SELECT key, value FROM meta"))
    ids = json.loads(meta["clip_ids"])
    assert len(ids) == int(meta["clips"]) > 0
    assert not novel_clips(ids), novel_clips(ids)[:5]


def test_the_check_would_catch_a_novel_clip():
    assert novel_clips(["open_door-12", "wipe_table-3"]) == ["open_door-12"]
    with pytest.raises(AssertionError):
        scene_of("a clip from elsewhere")
