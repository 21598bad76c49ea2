"""The shipped model set (models/, written by `make pretrain`): loadable, within the size budget,
its recorded held-out metrics on the familiar scene types (the world it was pretrained on,
config/scene_types.yaml) stay above the floors, it still does on a small held-out set recomputed
here (one clip per familiar scene type rendered from the held-out seeds 100000-, the same set on
every machine; BALA_HELDOUT_CORPUS=DIR uses the first clip of each familiar type of a corpus
instead), and it reproduces its recorded metrics there.

The novel types' verbs are not in the vocabulary (their captions never reached pretraining), so
held-out verb metrics over every type measure the split, not the read-out; they are recorded in
the manifest (verb_top1, verb_top1_novel) and reported in doc/perception.md.

Skipped, with the reason, while no model set has been shipped yet."""
import os

import pytest
import torch

from bala.perception import cnn as cnn_module
from bala.perception import labels, lstm as lstm_module
from bala.perception.corpus import Corpus
from bala.perception.model_files import ModelSet
from bala.perception.pretrain import top1_metrics
from bala.scenes import load_scene_types

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODELS = os.environ.get("BALA_MODEL_DIR", os.path.join(ROOT, "models"))
HELDOUT = os.environ.get("BALA_HELDOUT_CORPUS", "")
# The perception targets (noun top-1 0.90, verb top-1 0.85 on held-out clips of the pretraining
# world) are reported in doc/perception.md, met or missed; the tests hold the floors under them.
FLOORS = {"noun_top1": 0.85, "verb_top1": 0.80}
REGRESSION_MARGIN = 0.08  # top-1 on a 22-clip set may fall this far below the recorded held-out value

needs_models = pytest.mark.skipif(not os.path.exists(os.path.join(MODELS, "manifest.json")),
                                  reason="no shipped model set in models/ yet (make pretrain)")


@pytest.fixture(scope="module")
def models():
    return ModelSet(MODELS)


@needs_models
def test_shipped_models_load_and_fit_the_budget(models):
    assert sum(f["bytes"] for f in models.manifest["files"].values()) <= 25e6
    assert models.manifest["data"]["pretraining"]["seed_range"] is not None
    assert models.manifest["commands"], "the manifest must say how the models were made"


@needs_models
def test_recorded_heldout_metrics_stay_above_the_floors_on_the_familiar_types(models):
    metrics = models.manifest["metrics"]
    assert metrics["noun_top1"] >= FLOORS["noun_top1"], metrics["noun_top1"]
    assert metrics["verb_top1_familiar"] >= FLOORS["verb_top1"], metrics["verb_top1_familiar"]


@pytest.fixture(scope="module")
def small_heldout(tmp_path_factory):
    """One clip per scene rendered now from the held-out seed range (100000-100021: never
    pretraining, interactive or test clips), or the corpus BALA_HELDOUT_CORPUS names. Always
    rendered by default, so that a checkout with make pretrain's held-out corpus (whose first clip
    per scene is another clip) and a clean clone judge the same 22 clips."""
    if HELDOUT:
        if not os.path.exists(os.path.join(HELDOUT, "index.json")):
            pytest.fail("BALA_HELDOUT_CORPUS=%s has no index.json" % HELDOUT)
        return Corpus(HELDOUT)
    try:
        from bala import corpus_export
    except ImportError as e:  # the C++ stand-in module is built by make build
        pytest.skip("cannot render a held-out set: %s" % e)
    out = str(tmp_path_factory.mktemp("heldout"))
    familiar = load_scene_types()["familiar"]
    corpus_export.export_corpus(out, familiar, clips_per_scene=1, first_seed=100000, jobs=2, progress=False)
    return Corpus(out)


@pytest.fixture(scope="module")
def small_heldout_metrics(models, small_heldout):
    """(noun metrics, verb metrics) of the shipped models on the small held-out set, recomputed
    here through the inference code the nodes use (encoder, recurrence, vocabularies)."""
    corpus = small_heldout
    chosen, seen = [], set()
    familiar = set(load_scene_types()["familiar"])
    for clip in corpus.clips:  # the first clip of each familiar scene type
        if clip.scene in familiar and clip.scene not in seen:
            seen.add(clip.scene)
            chosen.append(clip)
    encoder = cnn_module.NounEncoder(models.cnn)
    recurrence = lstm_module.VerbRecurrence(models.lstm)
    min_visible = models.manifest["config"]["min_visible"]
    noun_conf, noun_pos, verb_conf, verb_pos = [], [], [], []
    for clip in chosen:
        meta = corpus.meta(clip)
        words = labels.ClipWords(meta.get("captions") or clip.captions)
        visibility = labels.frame_visibility(meta)
        frames = corpus.frames(clip)
        vectors = torch.cat([encoder.encode(frames[i:i + 16]) for i in range(0, len(frames), 16)])
        noun_conf.append(models.nouns.confidences(vectors))
        noun_pos += [labels.noun_positives(models.nouns.words, v, words, min_visible) for v in visibility]
        verbs = recurrence.windows(vectors, models.window)
        verb_conf.append(models.verbs.confidences(verbs))
        verb_pos += [labels.verb_positives(models.verbs.words, words)] * len(verbs)
    nouns = top1_metrics("noun", torch.cat(noun_conf), torch.tensor(noun_pos), 0)
    verbs = top1_metrics("verb", torch.cat(verb_conf), torch.tensor(verb_pos), 0)
    print("small held-out set: %s %s" % (nouns, verbs))
    return nouns, verbs


@needs_models
def test_still_above_the_floor_on_a_small_heldout_set(small_heldout_metrics):
    """The floors on the 14 rendered clips of the familiar types (few clips: the floors sit under
    the 66-clip figures of the manifest)."""
    nouns, verbs = small_heldout_metrics
    assert nouns["noun_top1"] >= FLOORS["noun_top1"], nouns
    assert verbs["verb_top1"] >= FLOORS["verb_top1"], verbs


@needs_models
def test_small_heldout_set_reproduces_the_recorded_metrics(models, small_heldout_metrics):
    """A regression guard that can fail today: the shipped models, run through today's inference
    code on fresh held-out clips of the familiar types, stay within REGRESSION_MARGIN of the
    familiar-type metrics recorded when they were trained."""
    nouns, verbs = small_heldout_metrics
    recorded = models.manifest["metrics"]
    for key, measured, reference in (("noun_top1", nouns["noun_top1"], "noun_top1"),
                                     ("verb_top1", verbs["verb_top1"], "verb_top1_familiar")):
        assert measured >= recorded[reference] - REGRESSION_MARGIN, \
            "%s %.4f, recorded %.4f" % (key, measured, recorded[reference])
