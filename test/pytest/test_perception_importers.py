"""Importers on fixtures made here: a torchvision AlexNet checkpoint and a small MSVD-style corpus."""
import csv
import os

import cv2
import numpy as np
import pytest
import torch
import torchvision

from bala.perception import cnn as cnn_module
from bala.perception import importers, model_files
from bala.perception.corpus import Corpus


@pytest.fixture(scope="module")
def alexnet_checkpoint(tmp_path_factory):
    torch.manual_seed(0)
    model = torchvision.models.alexnet(weights=None).eval()
    path = str(tmp_path_factory.mktemp("alexnet") / "alexnet.pth")
    torch.save(model.state_dict(), path)
    return model, path


def test_alexnet_round_trip(alexnet_checkpoint, tmp_path):
    reference, path = alexnet_checkpoint
    out = str(tmp_path / "cnn_alexnet.pt")
    entry = importers.import_alexnet(path, out)
    assert entry["sha256"] == model_files.file_sha256(out)
    cnn = model_files.load_cnn_file(out)
    assert cnn.variant == "alexnet"
    x = cnn_module.normalise(np.random.default_rng(0).integers(0, 256, (2, 227, 227, 3), dtype=np.uint8)).contiguous()
    with torch.no_grad():
        assert torch.allclose(cnn.features(x), reference.features(x), atol=1e-5)  # the same convolutions
        assert cnn(x).shape == (2, 4096)
    for name, tensor in reference.features.state_dict().items():
        assert torch.equal(cnn.features.state_dict()[name], tensor)
    vectors = cnn_module.NounEncoder(cnn).encode(np.zeros((1, 227, 227, 3), np.uint8))
    assert vectors.shape == (1, 4096)


def test_alexnet_wrapped_and_dataparallel_checkpoints(alexnet_checkpoint, tmp_path):
    reference, _ = alexnet_checkpoint
    path = str(tmp_path / "wrapped.pth")
    torch.save({"state_dict": {"module." + k: v for k, v in reference.state_dict().items()}}, path)
    importers.import_alexnet(path, str(tmp_path / "cnn.pt"))
    assert torch.equal(model_files.load_cnn_file(str(tmp_path / "cnn.pt")).features[0].weight,
                       reference.features[0].weight)


def test_not_an_alexnet_checkpoint(tmp_path):
    path = str(tmp_path / "resnet.pth")
    torch.save(torchvision.models.resnet18(weights=None).state_dict(), path)
    with pytest.raises(model_files.ModelFileError, match=r"resnet\.pth: mismatched: not a torchvision AlexNet"):
        importers.import_alexnet(path, str(tmp_path / "cnn.pt"))
    state = torchvision.models.alexnet(weights=None).state_dict()
    state["features.3.weight"] = torch.zeros(192, 64, 3, 3)
    torch.save(state, path)
    with pytest.raises(model_files.ModelFileError, match=r"features.3.weight has shape \(192, 64, 3, 3\)"):
        importers.import_alexnet(path, str(tmp_path / "cnn.pt"))


def write_video(path, seconds, fps=25, size=(160, 120), colour=(0, 0, 255)):
    writer = cv2.VideoWriter(path, cv2.VideoWriter_fourcc(*"MJPG"), fps, size)
    assert writer.isOpened()
    for i in range(int(seconds * fps)):
        frame = np.zeros((size[1], size[0], 3), np.uint8)
        frame[:] = colour  # BGR
        cv2.circle(frame, (10 + 4 * i, size[1] // 2), 12, (255, 255, 255), -1)
        writer.write(frame)
    writer.release()


@pytest.fixture(scope="module")
def msvd(tmp_path_factory):
    root = tmp_path_factory.mktemp("msvd")
    videos = root / "YouTubeClips"
    videos.mkdir()
    write_video(str(videos / "abc-123_4_6.avi"), 2.0, colour=(0, 0, 255))  # cut clip, red in BGR
    write_video(str(videos / "longvid.avi"), 3.0, colour=(255, 0, 0))  # whole video, read 1 s .. 2 s
    rows = [("abc-123", 4, 6, "English", "a man is slicing a tomato"),
            ("abc-123", 4, 6, "English", "someone slices tomatoes"),
            ("abc-123", 4, 6, "German", "ein Mann schneidet eine Tomate"),
            ("longvid", 1, 2, "English", "a ball is rolling"),
            ("nowhere", 0, 5, "English", "a video that is not in the folder")]
    with open(root / "video_corpus.csv", "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(["VideoID", "Start", "End", "WorkerID", "Source", "AnnotationTime", "Language", "Description"])
        for video_id, start, end, language, text in rows:
            writer.writerow([video_id, start, end, 1, "clean", 10, language, text])
    return root


def test_msvd_import(msvd, tmp_path):
    summary = importers.import_msvd(str(msvd / "video_corpus.csv"), str(msvd / "YouTubeClips"), str(tmp_path / "c"),
                                    progress=False)
    assert summary["clips"] == 2 and summary["missing_video"] == 1 and summary["rows"] == 4
    corpus = Corpus(str(tmp_path / "c"))
    assert corpus.source == "msvd" and corpus.rate_hz == 10.0 and corpus.seed_range is None
    clips = {c.id: c for c in corpus.clips}
    cut = clips["abc-123_4_6"]
    assert cut.captions == ["a man is slicing a tomato", "someone slices tomatoes"]  # English only
    frames = corpus.frames(cut)
    assert frames.dtype == np.uint8 and frames.shape == (20, 227, 227, 3)  # 2 s at 10 Hz
    assert frames[0, 5, 5, 0] > 200 and frames[0, 5, 5, 2] < 60  # red background, now RGB
    meta = corpus.meta(cut)
    assert meta["verbs"] == ["slice"] and "tomato" in meta["nouns"]  # lemmas in both captions
    assert meta["frames"][1]["t"] == 0.1 and meta["frames"][0]["visible"] == {}
    whole = corpus.frames(clips["longvid_1_2"])
    assert 10 <= whole.shape[0] <= 11  # 1 s .. 2 s of a 3 s video at 10 Hz
    assert whole[0, 5, 5, 2] > 200  # blue background


def test_msvd_heldout_split_is_stable(msvd, tmp_path):
    summary = importers.import_msvd(str(msvd / "video_corpus.csv"), str(msvd / "YouTubeClips"), str(tmp_path / "a"),
                                    heldout_out=str(tmp_path / "h"), heldout_fraction=0.5, progress=False)
    assert summary["clips"] + summary["heldout_clips"] == 2
    for clip_id in ("abc-123_4_6", "longvid_1_2"):
        expected = "h" if importers.heldout_share(clip_id) < 0.5 else "a"
        assert os.path.isdir(tmp_path / expected / "clips" / clip_id)


def test_msvd_bad_inputs(msvd, tmp_path):
    bad_csv = tmp_path / "bad.csv"
    bad_csv.write_text("VideoID,Description\nx,y\n")
    with pytest.raises(importers.ImporterError, match="columns Start, End, Language are missing"):
        importers.import_msvd(str(bad_csv), str(msvd / "YouTubeClips"), str(tmp_path / "c"), progress=False)
    with pytest.raises(importers.ImporterError, match="no description in language 'French'"):
        importers.import_msvd(str(msvd / "video_corpus.csv"), str(msvd / "YouTubeClips"), str(tmp_path / "c"),
                              language="French", progress=False)
