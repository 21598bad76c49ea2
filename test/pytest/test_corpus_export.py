"""The offline exporter (bala.corpus_export, bala._standin): the corpus format of
doc/corpus_format.md, same seed -> same frames, and a non-empty folder is not overwritten."""
import json
import os

import numpy as np
import pytest

from bala import _standin, corpus_export


def test_exports_the_documented_corpus_format(tmp_path):
    out = str(tmp_path / "corpus")
    index = corpus_export.export_corpus(out, ["take_phone", "open_door"], clips_per_scene=1, first_seed=300500,
                                        rate_hz=4.0, size=48, jobs=1, progress=False)
    with open(os.path.join(out, "index.json")) as f:
        on_disk = json.load(f)
    assert on_disk["format"] == "bala-corpus/1" and on_disk["source"] == "standin"
    assert on_disk["width"] == on_disk["height"] == 48 and on_disk["rate_hz"] == 4.0
    assert on_disk["seed_range"] == [300500, 300501]
    assert on_disk["scenes"] == ["take_phone", "open_door"]
    assert on_disk["variations"] == "config/variations.yaml"
    assert [c["seed"] for c in on_disk["clips"]] == [300500, 300501]
    assert index["export"]["clips_with_script_errors"] == 0
    for clip in on_disk["clips"]:
        frames = np.load(os.path.join(out, clip["path"], "frames.npz"))["frames"]
        assert frames.dtype == np.uint8 and frames.shape[1:] == (48, 48, 3)
        assert frames.shape[0] == clip["frames"] > 20  # about 10 s at 4 Hz
        assert frames.std() > 5  # an image, not a blank
        with open(os.path.join(out, clip["path"], "meta.json")) as f:
            meta = json.load(f)
        assert meta["id"] == clip["id"] == "%s-%06d" % (clip["scene"], clip["seed"])
        assert len(meta["captions"]) >= 3 and meta["captions"] == clip["captions"]
        assert meta["verbs"] and meta["nouns"]
        assert len(meta["frames"]) == frames.shape[0]
        assert meta["frames"][1]["t"] == pytest.approx(0.25)
        assert any(f["visible"].get("person", 0) > 0.005 for f in meta["frames"])
        assert all(0 < sum(f["visible"].values()) <= 1.0 + 1e-6 for f in meta["frames"])


def test_same_seed_same_frames_and_refuses_a_non_empty_folder(tmp_path):
    source = _standin.ClipSource(corpus_export.WORLD_FILE, corpus_export.URDF_FILE, corpus_export.SCENES_FILE,
                                 corpus_export.VARIATIONS_FILE)
    a = source.render("wipe_table", 300777, 2.0, 40, 40)
    b = source.render("wipe_table", 300777, 2.0, 40, 40)
    c = source.render("wipe_table", 300778, 2.0, 40, 40)
    assert np.array_equal(a["frames"], b["frames"])
    assert not np.array_equal(a["frames"][:5], c["frames"][:5])
    with pytest.raises(ValueError, match="unknown scene"):
        source.render("juggle", 1, 2.0, 40, 40)
    # In another's look, start_from_seed moves the person to where the clip's own seed starts
    # them: the first frame changes with the start pose; with its own look it changes nothing.
    own = source.render("wipe_table", 300777, 2.0, 40, 40, 300778, False)
    moved = source.render("wipe_table", 300777, 2.0, 40, 40, 300778, True)
    assert own["meta"]["start_seed"] == 300778 and moved["meta"]["start_seed"] == 300777
    assert not np.array_equal(own["frames"][0], moved["frames"][0])
    assert np.array_equal(source.render("wipe_table", 300777, 2.0, 40, 40, -1, True)["frames"], a["frames"])
    (tmp_path / "keep.txt").write_text("x")
    with pytest.raises(corpus_export.ExportError, match="not empty"):
        corpus_export.export_corpus(str(tmp_path), ["wipe_table"], progress=False, jobs=1)
    assert os.listdir(str(tmp_path)) == ["keep.txt"]


def test_shared_appearance_gives_clip_k_of_every_scene_one_look(tmp_path):
    assert corpus_export.plan_clips(["a", "b"], 2, 10, shared_appearance=True) == [
        ("a", 10, 10), ("a", 11, 11), ("b", 12, 10), ("b", 13, 11)]
    assert corpus_export.plan_clips(["a", "b"], 2, 10) == [("a", 10, 10), ("a", 11, 11), ("b", 12, 12), ("b", 13, 13)]
    looks = {}
    for shared in (True, False):
        out = str(tmp_path / ("shared" if shared else "own"))
        index = corpus_export.export_corpus(out, ["take_phone", "open_door"], clips_per_scene=2, first_seed=300600,
                                            rate_hz=2.0, size=48, jobs=1, progress=False, shared_appearance=shared)
        assert index["appearance"] == ("shared" if shared else "per clip")
        clips = index["clips"]
        assert [c["seed"] for c in clips] == [300600, 300601, 300602, 300603]
        assert [c["appearance_seed"] for c in clips] == ([300600, 300601] * 2 if shared else [c["seed"] for c in clips])
        for clip in clips:
            with open(os.path.join(out, clip["path"], "meta.json")) as f:
                assert json.load(f)["appearance_seed"] == clip["appearance_seed"]
        # The top band of the first frame is wall and ceiling: the room, light, camera and sensor noise.
        looks[shared] = [np.load(os.path.join(out, c["path"], "frames.npz"))["frames"][0, :8] for c in clips]
    shared, own = looks[True], looks[False]
    assert np.array_equal(shared[0], shared[2]) and np.array_equal(shared[1], shared[3])  # clip k of both scenes
    assert not np.array_equal(shared[0], shared[1])  # two clips of one scene: two looks
    assert not np.array_equal(own[0], own[2])
    assert np.array_equal(own[0], shared[0])  # the first scene's clips are unchanged by the option


def test_append_adds_clips_with_new_seeds_and_refuses_a_mismatch(tmp_path):
    out = str(tmp_path / "corpus")
    first = corpus_export.export_corpus(out, ["take_phone", "open_door"], clips_per_scene=1, first_seed=300700,
                                        rate_hz=2.0, size=40, jobs=1, progress=False)
    both = corpus_export.export_corpus(out, ["take_phone", "wave_hand"], clips_per_scene=1, first_seed=300702,
                                       rate_hz=2.0, size=40, jobs=1, progress=False, append=True)
    with open(os.path.join(out, "index.json")) as f:
        on_disk = json.load(f)
    assert on_disk == both
    assert [c["seed"] for c in on_disk["clips"]] == [300700, 300701, 300702, 300703]
    assert on_disk["seed_range"] == [300700, 300703]
    assert on_disk["scenes"] == ["take_phone", "open_door", "wave_hand"]
    assert on_disk["earlier_exports"][0]["seed_range"] == first["seed_range"]
    for clip in on_disk["clips"]:
        assert os.path.exists(os.path.join(out, clip["path"], "frames.npz"))
    refusals = [(dict(first_seed=300701), "overlap"), (dict(first_seed=300710, size=48), "width"),
                (dict(first_seed=300710, shared_appearance=True), "appearance"),
                (dict(first_seed=300710, rate_hz=4.0), "rate_hz")]
    for changes, reason in refusals:
        args = dict(clips_per_scene=1, first_seed=300710, rate_hz=2.0, size=40, jobs=1, progress=False, append=True)
        args.update(changes)
        with pytest.raises(corpus_export.ExportError, match=reason):
            corpus_export.export_corpus(out, ["wave_hand"], **args)
        with open(os.path.join(out, "index.json")) as f:
            assert json.load(f) == both  # nothing changed
    with pytest.raises(corpus_export.ExportError, match="no readable corpus index"):
        corpus_export.export_corpus(str(tmp_path / "empty"), ["wave_hand"], progress=False, jobs=1, append=True)


def test_scene_groups_select_the_split_s_types_and_are_recorded(tmp_path):
    from bala.scenes import load_scene_types
    split = load_scene_types()
    for group in ("familiar", "novel"):
        scenes, record = corpus_export.scene_selection(group)
        assert scenes == split[group]
        assert record["group"] == group and record["file"] == "config/scene_types.yaml" and len(record["sha256"]) == 64
    assert corpus_export.scene_selection("all") == (None, None)
    assert corpus_export.scene_selection("wipe_table,open_door") == (["wipe_table", "open_door"], None)
    scenes, record = corpus_export.scene_selection("novel")
    out = str(tmp_path / "novel")
    index = corpus_export.export_corpus(out, scenes[:1], clips_per_scene=1, first_seed=300700, rate_hz=2.0, size=32,
                                        jobs=1, progress=False, scene_group=record)
    assert index["scene_types"] == record
    assert corpus_export.main(["--scenes", "novel", "--clips-per-scene", "1", "--first-seed", "300800", "--rate", "1",
                               "--size", "24", "--jobs", "1", "--no-progress", "--out", str(tmp_path / "cli")]) == 0
    with open(str(tmp_path / "cli" / "index.json")) as f:
        on_disk = json.load(f)
    assert on_disk["scenes"] == split["novel"] and on_disk["scene_types"]["group"] == "novel"


def test_one_world_gives_every_clip_the_look_of_the_world_seed(tmp_path):
    out = str(tmp_path / "world")
    index = corpus_export.export_corpus(out, ["take_phone", "wipe_table"], clips_per_scene=2, first_seed=300900,
                                        rate_hz=2.0, size=32, jobs=1, progress=False, world_seed=300950)
    assert index["appearance"] == "one world" and index["world_seed"] == 300950
    assert [c["seed"] for c in index["clips"]] == [300900, 300901, 300902, 300903]
    assert {c["appearance_seed"] for c in index["clips"]} == {300950}
    # The look is the world's, the start pose each clip's own (as every live performance's).
    assert index["start_pose"] == "clip seed"
    for clip in index["clips"]:
        with open(os.path.join(out, clip["path"], "meta.json")) as f:
            meta = json.load(f)
        assert meta["appearance_seed"] == 300950 and meta["start_seed"] == clip["seed"]
    with pytest.raises(corpus_export.ExportError, match="exclude"):
        corpus_export.export_corpus(str(tmp_path / "both"), ["take_phone"], first_seed=300960, jobs=1, progress=False,
                                    shared_appearance=True, world_seed=300960)
