"""Reader and writer of the on-disk clip corpus, format `bala-corpus/1` (doc/corpus_format.md).

    CORPUS/index.json                  the index: clips, captions, seed range, rate, size
    CORPUS/clips/<id>/frames.npz       key "frames": uint8 [T, H, W, 3] RGB
    CORPUS/clips/<id>/meta.json        captions, scene verbs/nouns, per-frame t/phase/visible

A malformed corpus raises CorpusError naming the file and what is wrong with it.
"""
import json
import os
from dataclasses import dataclass, field

import numpy as np

FORMAT = "bala-corpus/1"


class CorpusError(RuntimeError):
    """A corpus file is missing or malformed; the message names the file and the problem."""

    def __init__(self, path, problem):
        super().__init__("%s: %s" % (path, problem))
        self.path = path
        self.problem = problem


@dataclass
class Clip:
    id: str
    scene: str
    seed: object  # int for stand-in clips, None for imported ones
    path: str  # absolute folder of the clip
    frames: int
    captions: list = field(default_factory=list)


def _read_json(path):
    try:
        with open(path) as stream:
            return json.load(stream)
    except FileNotFoundError:
        raise CorpusError(path, "missing") from None
    except (OSError, ValueError) as error:
        raise CorpusError(path, "not readable JSON (%s)" % error) from None


class Corpus:
    """A corpus folder: its index, clip list, metadata and frames (read lazily, clip by clip)."""

    def __init__(self, root):
        self.root = os.path.abspath(root)
        self.index_path = os.path.join(self.root, "index.json")
        index = _read_json(self.index_path)
        if not isinstance(index, dict) or index.get("format") != FORMAT:
            raise CorpusError(self.index_path, "format is %r, expected %r" % (
                index.get("format") if isinstance(index, dict) else type(index).__name__, FORMAT))
        self.index = index
        self.source = index.get("source")
        self.rate_hz = float(index.get("rate_hz", 10.0))
        self.width = int(index.get("width", 227))
        self.height = int(index.get("height", 227))
        self.seed_range = index.get("seed_range")
        self.clips = []
        seen = set()
        for number, entry in enumerate(index.get("clips", [])):
            try:
                clip = Clip(id=str(entry["id"]), scene=str(entry.get("scene") or ""), seed=entry.get("seed"),
                            path=os.path.join(self.root, entry["path"]), frames=int(entry["frames"]),
                            captions=[str(c) for c in entry.get("captions", [])])
            except (KeyError, TypeError, ValueError) as error:
                raise CorpusError(self.index_path, "clip entry %d is malformed (%s)" % (number, error)) from None
            if clip.id in seen:
                raise CorpusError(self.index_path, "clip id %r appears twice" % clip.id)
            seen.add(clip.id)
            self.clips.append(clip)
        if not self.clips:
            raise CorpusError(self.index_path, "lists no clips")

    def sha256(self):
        """Digest of index.json: identifies the corpus in manifests."""
        from bala.perception.model_files import file_sha256
        return file_sha256(self.index_path)

    def meta(self, clip):
        path = os.path.join(clip.path, "meta.json")
        meta = _read_json(path)
        frames = meta.get("frames")
        if not isinstance(frames, list) or len(frames) != clip.frames:
            raise CorpusError(path, "lists %s frame entries, the index says %d" % (
                len(frames) if isinstance(frames, list) else "no", clip.frames))
        return meta

    def frames(self, clip):
        """uint8 [T, H, W, 3] RGB frames of a clip, checked against the index."""
        path = os.path.join(clip.path, "frames.npz")
        try:
            with np.load(path) as archive:
                frames = archive["frames"]
        except FileNotFoundError:
            raise CorpusError(path, "missing") from None
        except (OSError, ValueError, KeyError) as error:
            raise CorpusError(path, "not a readable npz with key 'frames' (%s)" % error) from None
        if frames.dtype != np.uint8 or frames.ndim != 4 or frames.shape[3] != 3:
            raise CorpusError(path, "frames are %s %s, expected uint8 [T, H, W, 3]" % (frames.dtype, frames.shape))
        if frames.shape[0] != clip.frames:
            raise CorpusError(path, "holds %d frames, the index says %d" % (frames.shape[0], clip.frames))
        return frames


class CorpusWriter:
    """Writes a corpus folder clip by clip; index.json is written by close() (atomically)."""

    def __init__(self, root, source, rate_hz=10.0, width=227, height=227, variations=None, seed_range=None):
        self.root = os.path.abspath(root)
        os.makedirs(os.path.join(self.root, "clips"), exist_ok=True)
        self.index = {"format": FORMAT, "source": source, "rate_hz": float(rate_hz), "width": int(width),
                      "height": int(height), "variations": variations, "seed_range": seed_range,
                      "scenes": [], "clips": []}

    def add_clip(self, clip_id, frames, captions, scene="", seed=None, verbs=(), nouns=(), frame_info=None):
        """frames: uint8 [T, H, W, 3] RGB. frame_info: per-frame dicts (t, phase, visible) or None."""
        frames = np.asarray(frames)
        if frames.dtype != np.uint8 or frames.ndim != 4 or frames.shape[1:] != (self.index["height"],
                                                                                self.index["width"], 3):
            raise ValueError("clip %s: frames %s %s, expected uint8 [T, %d, %d, 3]" % (
                clip_id, frames.dtype, frames.shape, self.index["height"], self.index["width"]))
        if frame_info is None:
            frame_info = [{"t": round(i / self.index["rate_hz"], 6), "phase": None, "visible": {}}
                          for i in range(len(frames))]
        if len(frame_info) != len(frames):
            raise ValueError("clip %s: %d frame entries for %d frames" % (clip_id, len(frame_info), len(frames)))
        relative = os.path.join("clips", clip_id)
        folder = os.path.join(self.root, relative)
        os.makedirs(folder, exist_ok=True)
        np.savez_compressed(os.path.join(folder, "frames.npz"), frames=frames)
        meta = {"id": clip_id, "scene": scene, "seed": seed, "rate_hz": self.index["rate_hz"],
                "captions": list(captions), "verbs": list(verbs), "nouns": list(nouns), "frames": frame_info}
        with open(os.path.join(folder, "meta.json"), "w") as stream:
            json.dump(meta, stream, indent=1)
        self.index["clips"].append({"id": clip_id, "scene": scene, "seed": seed, "path": relative,
                                    "frames": int(len(frames)), "captions": list(captions)})
        if scene and scene not in self.index["scenes"]:
            self.index["scenes"].append(scene)

    def close(self):
        path = os.path.join(self.root, "index.json")
        with open(path + ".tmp", "w") as stream:
            json.dump(self.index, stream, indent=1)
        os.replace(path + ".tmp", path)
        return path
