"""Importers for real weights and real corpora, when a user has them.

import_alexnet: a torchvision AlexNet checkpoint (the state_dict of torchvision.models.alexnet,
  e.g. ImageNet weights downloaded elsewhere) -> a bala CNN file of variant "alexnet". Only the
  convolutional part (`features.*`) is kept; the fully connected classifier is dropped, as the
  paper drops its three FC layers. The result is used with `scripts/pretrain --cnn-weights FILE`
  (which trains the LSTM and vocabularies on its features) or any tool that loads a CNN file.

import_msvd: an MSVD-style corpus (video_corpus.csv with VideoID, Start, End, Language,
  Description, plus a folder of videos) -> the bala corpus format (doc/corpus_format.md).
  A row's video is `<VideoID>_<Start>_<End>.<ext>` (the YouTubeClips layout: already cut), or
  else `<VideoID>.<ext>`, read from Start to End seconds. Frames are sampled at rate_hz by
  their timestamps, centre-cropped to a square and resized to 227x227 (as frame_capture does),
  RGB. A clip's captions are its descriptions in the chosen language; its nouns and verbs are the
  caption lemmas (bala.text) found in at least two of its captions (or in its only caption).
  Videos are assigned to the held-out corpus by a hash of their clip id, so the split is stable.
"""
import collections
import csv
import glob
import hashlib
import os
import re
import sys

import numpy as np
import torch

from bala.perception import cnn as cnn_module
from bala.perception import model_files
from bala.perception.corpus import CorpusWriter

CONV_KEYS = ["features.%d.%s" % (i, p) for i in cnn_module.CONV_INDICES for p in ("weight", "bias")]
VIDEO_EXTENSIONS = (".avi", ".mp4", ".mkv", ".webm", ".mov", ".mpg", ".mpeg", ".flv", ".3gp")


class ImporterError(RuntimeError):
    """An input to an importer is unusable; the message names the file and the problem."""


def _log(message):
    print("import: %s" % message, file=sys.stderr, flush=True)


# ------------------------------------------------------------------ AlexNet

def alexnet_state(checkpoint_path):
    """The `features.*` tensors of a torchvision AlexNet checkpoint (plain, wrapped or DataParallel)."""
    data = model_files.load_torch(checkpoint_path)
    for wrapper in ("state_dict", "model", "model_state_dict"):
        if isinstance(data, dict) and isinstance(data.get(wrapper), dict):
            data = data[wrapper]
            break
    if not isinstance(data, dict):
        raise model_files.ModelFileError(checkpoint_path, "mismatched: not a state_dict (save one with "
                                                          "torch.save(model.state_dict(), path))")
    state = {}
    for key, tensor in data.items():
        key = key[len("module."):] if key.startswith("module.") else key
        state[key] = tensor
    missing = [k for k in CONV_KEYS if k not in state]
    if missing:
        raise model_files.ModelFileError(checkpoint_path, "mismatched: not a torchvision AlexNet state_dict "
                                                          "(missing %s)" % ", ".join(missing))
    return {k: state[k] for k in CONV_KEYS}


def import_alexnet(checkpoint_path, out_path, dtype=torch.float32):
    """Writes a bala CNN file (variant alexnet) from a torchvision AlexNet checkpoint; returns its entry."""
    cnn = cnn_module.NounCNN("alexnet")
    expected = cnn.expected_shapes()
    state = alexnet_state(checkpoint_path)
    for key, tensor in state.items():
        if tuple(tensor.shape) != expected[key]:
            raise model_files.ModelFileError(checkpoint_path, "mismatched: %s has shape %s, torchvision's AlexNet "
                                                              "has %s" % (key, tuple(tensor.shape), expected[key]))
    cnn.load_state_dict({k: v.float() for k, v in state.items()})
    entry = model_files.save_cnn(out_path, cnn.eval(), dtype)
    entry["source_sha256"] = model_files.file_sha256(checkpoint_path)
    return entry


# ------------------------------------------------------------------ MSVD

def fit_frame(frame_bgr, size=cnn_module.INPUT_SIZE):
    """Centre-crop to a square, resize to size x size (area filter), BGR -> RGB."""
    import cv2
    height, width = frame_bgr.shape[:2]
    side = min(height, width)
    top, left = (height - side) // 2, (width - side) // 2
    square = frame_bgr[top:top + side, left:left + side]
    interpolation = cv2.INTER_AREA if side > size else cv2.INTER_LINEAR
    return cv2.cvtColor(cv2.resize(square, (size, size), interpolation=interpolation), cv2.COLOR_BGR2RGB)


def read_video(path, start_s=None, end_s=None, rate_hz=10.0, max_frames=0, size=cnn_module.INPUT_SIZE):
    """Frames of a video (uint8 [T, size, size, 3] RGB) sampled at rate_hz between start_s and end_s."""
    import cv2
    capture = cv2.VideoCapture(path)
    if not capture.isOpened():
        raise ImporterError("%s: OpenCV cannot open this video" % path)
    fps = capture.get(cv2.CAP_PROP_FPS) or 25.0
    frames = []
    next_t = start_s or 0.0
    index = 0
    try:
        while True:
            ok, frame = capture.read()
            if not ok:
                break
            t = index / fps
            index += 1
            if end_s is not None and t > end_s + 1e-6:
                break
            if t + 1e-6 < next_t:
                continue
            frames.append(fit_frame(frame, size))
            next_t += 1.0 / rate_hz
            if max_frames and len(frames) >= max_frames:
                break
    finally:
        capture.release()
    if not frames:
        raise ImporterError("%s: no frame between %s s and %s s" % (path, start_s, end_s))
    return np.stack(frames)


def _find_video(folder, video_id, start, end):
    for stem, cut in (("%s_%s_%s" % (video_id, start, end), True), (video_id, False)):
        for extension in VIDEO_EXTENSIONS:
            path = os.path.join(folder, stem + extension)
            if os.path.exists(path):
                return path, cut
        matches = [p for p in glob.glob(os.path.join(glob.escape(folder), glob.escape(stem) + ".*"))
                   if p.lower().endswith(VIDEO_EXTENSIONS)]
        if matches:
            return sorted(matches)[0], cut
    return None, False


def read_msvd_csv(csv_path, language="English"):
    """{(VideoID, Start, End): [descriptions]} in file order, for one language ('' = all)."""
    required = ("VideoID", "Start", "End", "Language", "Description")
    clips = collections.OrderedDict()
    try:
        with open(csv_path, newline="", encoding="utf-8") as stream:
            reader = csv.DictReader(stream)
            missing = [c for c in required if c not in (reader.fieldnames or [])]
            if missing:
                raise ImporterError("%s: columns %s are missing (has %s)" % (csv_path, ", ".join(missing),
                                                                            reader.fieldnames))
            for row in reader:
                description = (row.get("Description") or "").strip()
                if not description or (language and row.get("Language") != language):
                    continue
                key = (row["VideoID"].strip(), row["Start"].strip(), row["End"].strip())
                clips.setdefault(key, []).append(description)
    except FileNotFoundError:
        raise ImporterError("%s: missing" % csv_path) from None
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise ImporterError("%s: not a readable CSV (%s)" % (csv_path, error)) from None
    return clips


def _clip_words(captions):
    from bala import text
    noun_counts, verb_counts = collections.Counter(), collections.Counter()
    for caption in captions:
        nouns, verbs = text.caption_words(caption)
        noun_counts.update(set(nouns))
        verb_counts.update(set(verbs))
    need = 2 if len(captions) > 1 else 1
    return (sorted(w for w, c in noun_counts.items() if c >= need),
            sorted(w for w, c in verb_counts.items() if c >= need))


def heldout_share(clip_id):
    """A stable number in [0, 1) from the clip id (the held-out split)."""
    return int(hashlib.sha256(clip_id.encode()).hexdigest()[:8], 16) / 2.0 ** 32


def import_msvd(csv_path, video_dir, out, heldout_out=None, heldout_fraction=0.1, language="English",
                rate_hz=10.0, max_frames=0, limit=0, progress=True):
    """Writes the corpus (and the held-out corpus if heldout_out); returns a summary dict."""
    try:
        from tqdm import tqdm
    except ImportError:
        def tqdm(iterable, **_):
            return iterable
    clips = read_msvd_csv(csv_path, language)
    if not clips:
        raise ImporterError("%s: no description in language %r" % (csv_path, language))
    if not os.path.isdir(video_dir):
        raise ImporterError("%s: not a folder of videos" % video_dir)
    size = cnn_module.INPUT_SIZE
    writers = {"train": CorpusWriter(out, "msvd", rate_hz, size, size)}
    if heldout_out:
        writers["heldout"] = CorpusWriter(heldout_out, "msvd", rate_hz, size, size)
    summary = {"rows": sum(len(v) for v in clips.values()), "clips": 0, "heldout_clips": 0, "missing_video": 0,
               "unreadable": 0}
    items = list(clips.items())[:limit] if limit else list(clips.items())
    for (video_id, start, end), captions in tqdm(items, desc="msvd", disable=not progress):
        clip_id = re.sub(r"[^A-Za-z0-9_-]", "_", "%s_%s_%s" % (video_id, start, end))
        path, cut = _find_video(video_dir, video_id, start, end)
        if path is None:
            summary["missing_video"] += 1
            continue
        try:
            frames = read_video(path, None if cut else float(start), None if cut else float(end), rate_hz,
                                max_frames, size)
        except (ImporterError, ValueError) as error:
            _log("skipping %s: %s" % (clip_id, error))
            summary["unreadable"] += 1
            continue
        nouns, verbs = _clip_words(captions)
        split = "heldout" if heldout_out and heldout_share(clip_id) < heldout_fraction else "train"
        writers[split].add_clip(clip_id, frames, captions, scene="", seed=None, verbs=verbs, nouns=nouns)
        summary["heldout_clips" if split == "heldout" else "clips"] += 1
    if not summary["clips"]:
        raise ImporterError("%s: no clip could be imported (%d videos missing, %d unreadable)" % (
            csv_path, summary["missing_video"], summary["unreadable"]))
    if heldout_out and not summary["heldout_clips"]:
        _log("warning: no clip fell into the held-out share %.2f; %s lists no clips" % (heldout_fraction,
                                                                                       heldout_out))
    for writer in writers.values():
        writer.close()
    return summary


# ------------------------------------------------------------------ command lines

def main_alexnet(argv=None):
    import argparse
    parser = argparse.ArgumentParser(prog="import_alexnet", description="Converts a torchvision AlexNet checkpoint "
                                     "(state_dict) into a bala CNN file of variant 'alexnet' (4096-d noun vectors); "
                                     "train the LSTM and vocabularies on it with scripts/pretrain --cnn-weights OUT.")
    parser.add_argument("checkpoint", help="torchvision AlexNet state_dict (.pth)")
    parser.add_argument("--out", required=True, help="bala CNN file to write (e.g. models/alexnet/cnn_import.pt)")
    parser.add_argument("--store-dtype", default="float32", choices=["float32", "float16"])
    args = parser.parse_args(argv)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    try:
        entry = import_alexnet(args.checkpoint, args.out, getattr(torch, args.store_dtype))
    except model_files.ModelFileError as error:
        _log("error: %s" % error)
        return 2
    print("wrote %s (AlexNet features, sha256 %s, %.1f MB) from %s (sha256 %s)" % (
        args.out, entry["sha256"], entry["bytes"] / 1e6, args.checkpoint, entry["source_sha256"]))
    return 0


def main_msvd(argv=None):
    import argparse
    parser = argparse.ArgumentParser(prog="import_msvd", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--csv", required=True, help="video_corpus.csv (VideoID, Start, End, Language, Description)")
    parser.add_argument("--videos", required=True, help="folder of the videos")
    parser.add_argument("--out", required=True, help="corpus folder to write")
    parser.add_argument("--heldout-out", default="", help="also write a held-out corpus here")
    parser.add_argument("--heldout-fraction", type=float, default=0.1)
    parser.add_argument("--language", default="English", help="descriptions in this language ('' = all)")
    parser.add_argument("--rate", type=float, default=10.0, help="frames per second to keep (default 10)")
    parser.add_argument("--max-frames", type=int, default=0, help="at most this many frames per clip (0 = all)")
    parser.add_argument("--limit", type=int, default=0, help="import only the first N clips (0 = all)")
    parser.add_argument("--no-progress", action="store_true")
    args = parser.parse_args(argv)
    try:
        summary = import_msvd(args.csv, args.videos, args.out, args.heldout_out or None, args.heldout_fraction,
                              args.language, args.rate, args.max_frames, args.limit, not args.no_progress)
    except ImporterError as error:
        _log("error: %s" % error)
        return 2
    print("imported %(clips)d clips (+%(heldout_clips)d held out) from %(rows)d descriptions; "
          "%(missing_video)d videos missing, %(unreadable)d unreadable" % summary)
    return 0
