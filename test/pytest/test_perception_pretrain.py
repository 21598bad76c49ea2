"""Pretraining end to end on a tiny synthetic corpus (coloured moving shapes written here):
it trains in seconds, computes held-out metrics, is deterministic under a seed, resumes exactly."""
import dataclasses
import json
import os
import shutil

import pytest

import torch

from bala.perception import lstm as lstm_module
from bala.perception import model_files, pretrain, synthetic
from bala.perception.corpus import Corpus


@pytest.fixture(scope="module")
def corpora(tmp_path_factory):
    root = tmp_path_factory.mktemp("corpus")
    synthetic.write_corpus(str(root / "train"), seeds=range(0, 3), frames=10)
    synthetic.write_corpus(str(root / "heldout"), seeds=range(100, 102), frames=10)
    return str(root / "train"), str(root / "heldout")


def tiny_config(corpora, folder, **changes):
    config = pretrain.PretrainConfig(
        corpus=corpora[0], heldout=corpora[1], out=os.path.join(folder, "models"), work=os.path.join(folder, "work"),
        name="tiny", seed=7, threads=2, progress=False, cnn_epochs=2, cnn_pool_per_clip=4, cnn_frames_per_clip=1,
        cnn_batch=6, lstm_window=4, lstm_epochs=20, lstm_windows_per_clip=4, lstm_batch=24, min_word_clips=1)
    return dataclasses.replace(config, **changes)


@pytest.fixture(scope="module")
def trained(corpora, tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("run1"))
    path, manifest = pretrain.run(tiny_config(corpora, folder))
    return folder, path, manifest


def test_corpus_format(corpora):
    corpus = Corpus(corpora[0])
    assert len(corpus.clips) == 12 and corpus.seed_range == [0, 2]
    clip = corpus.clips[0]
    assert corpus.frames(clip).shape == (10, 227, 227, 3)
    meta = corpus.meta(clip)
    assert set(meta["frames"][0]["visible"]) == {"box", "table"} or set(meta["frames"][0]["visible"]) == {"ball",
                                                                                                          "table"}


def test_end_to_end_trains_and_measures_heldout(trained):
    folder, path, manifest = trained
    metrics = manifest["metrics"]
    for key in ("noun_top1", "noun_map", "verb_top1", "verb_clip_end_top1"):
        assert 0.0 <= metrics[key] <= 1.0, key
    assert metrics["noun_samples"] == 8 * 10 and metrics["verb_samples"] == 8 * (10 - 4 + 1)
    # It learned something: well above always saying the most frequent word (4 verbs: chance 0.25).
    assert metrics["verb_top1"] >= metrics["verb_top1_majority_baseline"] + 0.25
    assert metrics["noun_top1"] >= metrics["noun_top1_majority_baseline"] + 0.2
    # The per-scene breakdown covers every held-out window once and agrees with the total.
    by_scene = metrics["verb_top1_by_scene"]
    assert sum(row["samples"] for row in by_scene.values()) == metrics["verb_samples"]
    weighted = sum(row["top1"] * row["samples"] for row in by_scene.values()) / metrics["verb_samples"]
    assert weighted == pytest.approx(metrics["verb_top1"], abs=1e-3)
    models = model_files.ModelSet(os.path.dirname(path))
    assert models.window == 4 and set(models.verbs.words) == {"bounce", "drop", "roll", "slide"}
    assert {"ball", "box", "table"} <= set(models.nouns.words)
    assert manifest["total_bytes"] <= 25e6
    assert manifest["data"]["pretraining"]["seed_range"] == [0, 2]
    assert manifest["data"]["heldout"]["seed_range"] == [100, 101]
    assert manifest["seed"] == 7 and manifest["cnn"]["training_classes"] == ["ball", "box", "table"]
    for part, entry in manifest["files"].items():
        assert model_files.file_sha256(os.path.join(folder, "models", entry["path"])) == entry["sha256"], part


def test_deterministic_and_resumable(corpora, trained, tmp_path, monkeypatch):
    """A second run from scratch with the same seed, killed right after the CNN's first epoch
    checkpoint and then resumed, gives bit-identical files: determinism and exact resume at once."""
    _, _, first = trained
    config = tiny_config(corpora, str(tmp_path))
    original = pretrain._atomic_save

    def save_then_die(data, path):
        original(data, path)
        if path.endswith(os.path.join("cnn", "epoch_001.pt")):
            raise KeyboardInterrupt("simulated kill")
    monkeypatch.setattr(pretrain, "_atomic_save", save_then_die)
    with pytest.raises(KeyboardInterrupt):
        pretrain.run(config)
    monkeypatch.setattr(pretrain, "_atomic_save", original)
    assert not os.path.exists(os.path.join(config.work, "cnn", "cnn.pt"))
    _, resumed = pretrain.run(config)
    for part in model_files.PARTS:
        assert first["files"][part]["sha256"] == resumed["files"][part]["sha256"], part
    assert first["metrics"] == resumed["metrics"]


def test_resume_refuses_other_settings(corpora, trained):
    folder, _, _ = trained
    with pytest.raises(pretrain.PretrainError, match=r"other settings \(cnn_lr\)"):
        pretrain.run(tiny_config(corpora, folder, cnn_lr=0.5))


def test_overlapping_corpora_are_refused(corpora, tmp_path):
    with pytest.raises(pretrain.PretrainError, match="shares 12 clip ids"):
        pretrain.Pretrainer(tiny_config((corpora[0], corpora[0]), str(tmp_path)))
    index_path = os.path.join(corpora[1], "index.json")
    other = str(tmp_path / "heldout")
    shutil.copytree(corpora[1], other)
    with open(index_path) as stream:
        index = json.load(stream)
    index["seed_range"] = [1, 50]
    with open(os.path.join(other, "index.json"), "w") as stream:
        json.dump(index, stream)
    with pytest.raises(pretrain.PretrainError, match="seed ranges overlap"):
        pretrain.Pretrainer(tiny_config((corpora[0], other), str(tmp_path)))


def test_window_longer_than_clips_is_refused(corpora, tmp_path):
    with pytest.raises(pretrain.PretrainError, match="fewer than the LSTM window 40"):
        pretrain.Pretrainer(tiny_config(corpora, str(tmp_path), lstm_window=40))


def test_command_line(corpora, trained, tmp_path, capsys):
    folder, _, first = trained
    out = str(tmp_path / "models")
    code = pretrain.main(["--corpus", corpora[0], "--heldout", corpora[1], "--out", out, "--work",
                          os.path.join(folder, "work"), "--name", "tiny", "--seed", "7", "--no-progress",
                          "--cnn-epochs", "2", "--cnn-pool-per-clip", "4", "--cnn-frames-per-clip", "1",
                          "--cnn-batch", "6", "--window", "4", "--lstm-epochs", "20", "--lstm-windows-per-clip", "4",
                          "--lstm-batch", "24", "--min-word-clips", "1", "--record-command", "export ..."])
    assert code == 0
    printed = capsys.readouterr().out
    assert "held-out: noun top-1" in printed and "verb top-1" in printed
    with open(os.path.join(out, "manifest.json")) as stream:
        manifest = json.load(stream)
    assert manifest["commands"][0] == "export ..."
    assert manifest["files"]["cnn"]["sha256"] == first["files"]["cnn"]["sha256"]  # reused the finished stages
    assert pretrain.main(["--corpus", str(tmp_path / "none"), "--heldout", corpora[1], "--no-progress"]) == 2


def test_cnn_corpus_and_motion_lstm(corpora, tmp_path):
    """--cnn-corpus: the CNN learns from another corpus' frames (recorded in the manifest), the LSTM
    from the pretraining corpus; --lstm-motion writes an LSTM that the model set loads as one."""
    cnn_corpus = str(tmp_path / "cnn_corpus")
    synthetic.write_corpus(cnn_corpus, seeds=range(10, 14), frames=4)
    config = tiny_config(corpora, str(tmp_path), cnn_corpus=cnn_corpus, lstm_motion=True)
    path, manifest = pretrain.run(config)
    assert manifest["data"]["cnn"]["seed_range"] == [10, 13] and manifest["data"]["cnn"]["clips"] == 16
    assert manifest["data"]["pretraining"]["seed_range"] == [0, 2]
    assert manifest["lstm"]["motion"] is True and "change since the previous frame" in manifest["lstm"]["policy"]
    pool = os.path.join(config.work, "cnn", "pool.u8")
    assert os.path.getsize(pool) == 16 * 4 * 227 * 227 * 3  # every frame of the CNN corpus, none of the other
    models = model_files.ModelSet(os.path.dirname(path))
    assert models.lstm.motion and models.lstm.lstm.input_size == 2 * 4096
    assert manifest["metrics"]["verb_top1"] >= manifest["metrics"]["verb_top1_majority_baseline"] + 0.25
    with pytest.raises(pretrain.PretrainError, match="shares 8 clip ids with the CNN corpus"):
        pretrain.Pretrainer(tiny_config(corpora, str(tmp_path / "b"), cnn_corpus=corpora[1]))


def test_cnn_colour_jitter(corpora, trained, tmp_path):
    """--cnn-colour-jitter changes what the CNN learns (other weights than without), is recorded in
    the manifest's config and repeats bit for bit under the seed."""
    runs = []
    for name in ("a", "b"):
        path, manifest = pretrain.run(tiny_config(corpora, str(tmp_path / name), cnn_colour_jitter=0.5,
                                                  lstm_epochs=2))
        runs.append((path, manifest))
    assert runs[0][1]["config"]["cnn_colour_jitter"] == 0.5
    sha = {name: m["files"]["cnn"]["sha256"] for name, (_, m) in zip("ab", runs)}
    assert sha["a"] == sha["b"]
    assert sha["a"] != trained[2]["files"]["cnn"]["sha256"]
    assert trained[2]["config"]["cnn_colour_jitter"] == 0.0


def test_cnn_scene_head(corpora, trained, tmp_path):
    """cnn_scene_weight (default 1, --cnn-scene-weight): the CNN's temporary head also names each
    frame's scene (its epoch checkpoints hold the wider head; the shipped CNN has no head); another
    CNN than without, recorded in the config and in both stage keys only when set, bit for bit
    under the seed."""
    assert pretrain.PretrainConfig(corpus="a", heldout="b").cnn_scene_weight == 1.0
    on = tiny_config(corpora, str(tmp_path / "on"), lstm_epochs=2)
    off = tiny_config(corpora, str(tmp_path / "off"), cnn_scene_weight=0.0, lstm_epochs=2)
    for stage in ("cnn", "lstm"):
        assert "cnn_scene_weight" in on.stage_key(stage)
        assert "cnn_scene_weight" not in off.stage_key(stage)
    again = pretrain.run(on)[1]
    path, without_manifest = pretrain.run(off)
    assert trained[2]["config"]["cnn_scene_weight"] == 1.0 and without_manifest["config"]["cnn_scene_weight"] == 0.0
    assert again["files"]["cnn"]["sha256"] == trained[2]["files"]["cnn"]["sha256"]
    assert without_manifest["files"]["cnn"]["sha256"] != trained[2]["files"]["cnn"]["sha256"]
    scenes = sorted({c.scene for c in Corpus(corpora[0]).clips})
    checkpoint = torch.load(os.path.join(trained[0], "work", "cnn", "epoch_002.pt"), weights_only=True)
    without = torch.load(os.path.join(off.work, "cnn", "epoch_002.pt"), weights_only=True)
    assert (checkpoint["model"]["head.1.weight"].shape[0]
            == without["model"]["head.1.weight"].shape[0] + len(scenes))
    assert model_files.ModelSet(os.path.dirname(path)).cnn is not None
    assert pretrain.parse_args(["--corpus", "a", "--heldout", "b", "--cnn-scene-weight", "0.5"]).cnn_scene_weight == 0.5
    assert pretrain.parse_args(["--corpus", "a", "--heldout", "b"]).cnn_scene_weight == 1.0


def test_stream_starts(corpora, trained, tmp_path):
    """With a running baseline, each training clip also comes after the end of another clip; the
    held-out metrics then include the stream case (each clip after another held-out clip), and
    without stream starts the LSTM differs."""
    assert trained[2]["config"]["lstm_stream_starts"] and trained[2]["lstm"]["baseline_frames"] == 30
    assert "verb_stream_top1" in trained[2]["metrics"]
    config = tiny_config(corpora, str(tmp_path), lstm_stream_starts=False, lstm_epochs=2)
    trainer = pretrain.Pretrainer(config)
    clips = [torch.rand(6, 3), torch.rand(7, 3)]
    sequences, clip_of = trainer._baselined_sequences(clips, 4, True, 23)
    assert clip_of == [0, 0, 1, 1] and [len(x) for x in sequences] == [6, 6, 7, 7]
    assert torch.allclose(sequences[0], lstm_module.subtract_running_baseline(clips[0], 4))
    ran_in = lstm_module.subtract_running_baseline(torch.cat([clips[1][-4:], clips[0]]), 4)[4:]
    assert torch.allclose(sequences[1], ran_in)  # the only other clip ran in first
    assert trainer._baselined_sequences(clips, 0, True, 23) == (clips, [0, 1])
    without = pretrain.run(config)[1]
    with_starts = pretrain.run(dataclasses.replace(config, work=str(tmp_path / "work2"), out=str(tmp_path / "m2"),
                                                   lstm_stream_starts=True))[1]
    assert without["files"]["cnn"]["sha256"] == with_starts["files"]["cnn"]["sha256"]
    assert without["files"]["lstm"]["sha256"] != with_starts["files"]["lstm"]["sha256"]


def test_lstm_scene_head(corpora, trained, tmp_path):
    """--lstm-scene-weight: the LSTM's training also names each clip's scene through a temporary
    head (kept in the epoch checkpoints for resuming, not in the shipped files); another LSTM than
    the verbs-only one, the same CNN, recorded in the config; off, it leaves the stage key as before."""
    config = tiny_config(corpora, str(tmp_path), lstm_scene_weight=1.0, lstm_epochs=2)
    assert "lstm_scene_weight" in config.stage_key("lstm")
    assert "lstm_scene_weight" not in dataclasses.replace(config, lstm_scene_weight=0.0).stage_key("lstm")
    path, manifest = pretrain.run(config)
    assert manifest["config"]["lstm_scene_weight"] == 1.0 and trained[2]["config"]["lstm_scene_weight"] == 0.0
    assert manifest["files"]["cnn"]["sha256"] == trained[2]["files"]["cnn"]["sha256"]
    verbs_only = pretrain.run(dataclasses.replace(config, lstm_scene_weight=0.0, work=str(tmp_path / "work2"),
                                                  out=str(tmp_path / "m2")))[1]
    assert manifest["files"]["lstm"]["sha256"] != verbs_only["files"]["lstm"]["sha256"]
    folder = os.path.join(config.work, "lstm", manifest["files"]["cnn"]["sha256"][:16])
    checkpoint = torch.load(os.path.join(folder, "epoch_002.pt"), weights_only=True)
    scenes = sorted({c.scene for c in Corpus(corpora[0]).clips})
    assert checkpoint["scene_head"]["weight"].shape == (len(scenes), 80)
    assert model_files.ModelSet(os.path.dirname(path)).lstm.hidden == 80  # the node loads it as any LSTM
    assert pretrain.parse_args(["--corpus", "a", "--heldout", "b", "--lstm-scene-weight", "0.5"]).lstm_scene_weight == 0.5


def test_top1_by_scene_counts_each_scene_and_its_most_named_word():
    words = ["cut", "pour", "wipe"]
    confidences = torch.tensor([[0.9, 0.1, 0.0], [0.8, 0.2, 0.0], [0.1, 0.9, 0.0],  # scene a: cut, cut, pour
                                [0.0, 0.1, 0.9], [0.0, 0.2, 0.8],                    # scene b: wipe, wipe
                                [0.5, 0.4, 0.1]])                                    # scene c: no label
    positives = torch.tensor([[1, 0, 0], [1, 0, 0], [1, 0, 0], [0, 1, 0], [0, 1, 0], [0, 0, 0]], dtype=torch.bool)
    result = pretrain.top1_by_scene(confidences, positives, ["a", "a", "a", "b", "b", "c"], words)
    assert result == {"a": {"top1": pytest.approx(2 / 3, abs=1e-4), "samples": 3, "most_named": "cut"},
                      "b": {"top1": 0.0, "samples": 2, "most_named": "wipe"}}


def test_a_novel_scene_type_in_the_pretraining_corpus_is_refused(corpora, tmp_path):
    """Pretraining sees the familiar world only: a corpus with a clip of a novel type of the
    scene-type split is refused, naming the clip."""
    other = str(tmp_path / "train")
    shutil.copytree(corpora[0], other)
    with open(os.path.join(other, "index.json")) as stream:
        index = json.load(stream)
    index["clips"][0]["scene"] = "open_door"  # a novel type of config/scene_types.yaml
    with open(os.path.join(other, "index.json"), "w") as stream:
        json.dump(index, stream)
    with pytest.raises(pretrain.PretrainError, match="1 clips of novel scene types .e.g. %s" % index["clips"][0]["id"]):
        pretrain.Pretrainer(tiny_config((other, corpora[1]), str(tmp_path)))


def test_the_manifest_and_vocabularies_record_the_split_and_the_clips(trained):
    _, _, manifest = trained
    assert manifest["scene_types"]["novel"] and manifest["scene_types"]["familiar"]
    ids = manifest["data"]["pretraining"]["clip_ids"]
    assert len(ids) == manifest["data"]["pretraining"]["clips"]
    models = model_files.ModelSet(os.path.dirname(trained[1]))
    assert sorted(models.verbs.source_clips) == sorted(ids) == sorted(models.nouns.source_clips)


def test_object_noun_metrics_score_the_handled_object_against_the_most_frequent_one():
    words = ["door", "cup", "phone", "table"]
    # four frames: two of drink_from_cup (cup in view), two of take_phone (phone in view); the door always in view
    positives = torch.tensor([[1, 1, 0, 1], [1, 1, 0, 1], [1, 0, 1, 1], [1, 0, 1, 1]], dtype=torch.bool)
    scenes = ["drink_from_cup", "drink_from_cup", "take_phone", "take_phone"]
    right = torch.tensor([[9, 2, 1, 0], [9, 2, 1, 0], [9, 1, 2, 0], [9, 1, 2, 0]], dtype=torch.float)
    result = pretrain.object_noun_metrics(right, positives, words, scenes)
    assert result["noun_object_words"] == ["cup", "phone"]
    assert result["noun_object_top1"] == 1.0 and result["noun_object_top1_majority_baseline"] == 0.5
    wrong = torch.tensor([[9, 1, 2, 0]] * 4, dtype=torch.float)  # always "phone"
    assert pretrain.object_noun_metrics(wrong, positives, words, scenes)["noun_object_top1"] == 0.5
    assert pretrain.object_noun_metrics(right, positives, words, ["walk_across"] * 4) == {}
