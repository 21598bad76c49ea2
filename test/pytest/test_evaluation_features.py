"""The evaluation's feature cache is keyed on what made the features: two corpora with the same
clip ids, rendered under other variation ranges, never share cached features."""
import json
import os

import numpy as np
import pytest

from bala import corpus_export
from bala.evaluation.features import FeatureExtractor
from bala.perception.corpus import Corpus
from bala.perception.model_files import ModelSet

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODELS = os.environ.get("BALA_MODEL_DIR", os.path.join(ROOT, "models"))
needs_models = pytest.mark.skipif(not os.path.exists(os.path.join(MODELS, "manifest.json")),
                                  reason="no shipped model set in models/ yet (make pretrain)")


def dim_variations(tmp_path):
    """config/variations.yaml with the light far dimmer than its range."""
    with open(corpus_export.VARIATIONS_FILE) as f:
        text = f.read()
    assert "  intensity: [0.7, 1.15]" in text
    path = tmp_path / "dim.yaml"
    path.write_text(text.replace("  intensity: [0.7, 1.15]", "  intensity: [0.2, 0.2]")
                    .replace("  ambient: [0.25, 0.45]", "  ambient: [0.1, 0.1]"))
    return str(path)


@needs_models
def test_same_clip_ids_under_other_variations_do_not_share_features(tmp_path):
    folders = {"nominal": str(tmp_path / "nominal"), "dim": str(tmp_path / "dim")}
    variations = {"nominal": corpus_export.VARIATIONS_FILE, "dim": dim_variations(tmp_path)}
    for name, out in folders.items():
        corpus_export.export_corpus(out, ["wipe_table"], clips_per_scene=1, first_seed=250900, rate_hz=2.0,
                                    variations=variations[name], jobs=1, progress=False)
    corpora = {name: Corpus(out) for name, out in folders.items()}
    assert [c.id for c in corpora["nominal"].clips] == [c.id for c in corpora["dim"].clips]  # same clip ids
    indexes = {name: json.load(open(os.path.join(out, "index.json"))) for name, out in folders.items()}
    assert indexes["nominal"]["variations_sha256"] != indexes["dim"]["variations_sha256"]

    cache = str(tmp_path / "cache")
    extractor = FeatureExtractor(ModelSet(MODELS), cache_dir=cache)
    assert extractor.corpus_key(corpora["nominal"]) != extractor.corpus_key(corpora["dim"])
    first = {name: extractor.clip(corpus, corpus.clips[0]) for name, corpus in corpora.items()}
    assert not np.array_equal(first["nominal"]["cnn"], first["dim"]["cnn"])  # the dim corpus's own features
    assert len(os.listdir(cache)) == 2
    # a fresh extractor reads each corpus's features back from its own cache entry
    again = FeatureExtractor(ModelSet(MODELS), cache_dir=cache)
    for name, corpus in corpora.items():
        cached = again.clip(corpus, corpus.clips[0])
        assert np.array_equal(cached["cnn"], first[name]["cnn"]), name
