"""The perception model set on disk: weights, vocabularies and a manifest that ties them together.

    MODEL_DIR/manifest.json   format bala-models/1: name, files (path, sha256, bytes), the CNN
                              variant and input normalisation, the LSTM window, data (corpora,
                              seed ranges), seed, commands, config, held-out metrics, timing
    MODEL_DIR/cnn.pt          {"format": "bala-cnn/1", variant, input_size, mean, std, state_dict}
    MODEL_DIR/lstm.pt         {"format": "bala-lstm/1", input_dim, hidden, motion, baseline_frames, window, feature_model, state_dict}
    MODEL_DIR/nouns.pt        {"format": "bala-vocabulary/1", kind "noun", words, prototypes, ...}
    MODEL_DIR/verbs.pt        the same for verbs

Every .pt file is written with torch.save and read with torch.load(..., weights_only=True): plain
tensors, lists, strings and numbers only, never pickled code. Loading checks the manifest's sha256,
the format, every tensor's name and shape against the architecture, and that the values are finite;
any problem raises ModelFileError naming the file and the problem.
"""
import hashlib
import json
import math
import os

import torch

from bala.perception import cnn as cnn_module
from bala.perception import lstm as lstm_module
from bala.perception.vocabulary import FORMAT as VOCABULARY_FORMAT
from bala.perception.vocabulary import NEIGHBOUR_KEYS, NeighbourVote, Vocabulary

MANIFEST = "manifest.json"
MANIFEST_FORMAT = "bala-models/1"
CNN_FORMAT = "bala-cnn/1"
LSTM_FORMAT = "bala-lstm/1"
PARTS = ("cnn", "lstm", "nouns", "verbs")


class ModelFileError(RuntimeError):
    """A model file is missing, corrupt or does not match; the message names the file and the problem."""

    def __init__(self, path, problem):
        super().__init__("%s: %s" % (path, problem))
        self.path = path
        self.problem = problem


def file_sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as stream:
        for block in iter(lambda: stream.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def save_torch(path, data):
    """Writes atomically; returns the manifest entry {path, sha256, bytes} (path relative to the folder)."""
    temporary = path + ".tmp"
    torch.save(data, temporary)
    os.replace(temporary, path)
    return {"path": os.path.basename(path), "sha256": file_sha256(path), "bytes": os.path.getsize(path)}


def load_torch(path):
    if not os.path.exists(path):
        raise ModelFileError(path, "missing")
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as error:  # torch raises many types for truncated or foreign files
        raise ModelFileError(path, "corrupt: torch.load(weights_only=True) failed (%s)" % (
            str(error).splitlines()[0] if str(error) else type(error).__name__)) from None


def _check_format(path, data, expected):
    if not isinstance(data, dict):
        raise ModelFileError(path, "mismatched: holds a %s, expected a dict of format %s" % (type(data).__name__,
                                                                                            expected))
    if data.get("format") != expected:
        raise ModelFileError(path, "mismatched: format %r, expected %r" % (data.get("format"), expected))


def _check_state(path, state, expected_shapes):
    if not isinstance(state, dict):
        raise ModelFileError(path, "mismatched: state_dict is not a dict")
    missing = sorted(set(expected_shapes) - set(state))
    unexpected = sorted(set(state) - set(expected_shapes))
    if missing or unexpected:
        raise ModelFileError(path, "mismatched: missing tensors %s, unexpected tensors %s" % (missing, unexpected))
    for name, shape in expected_shapes.items():
        tensor = state[name]
        if not isinstance(tensor, torch.Tensor) or not tensor.is_floating_point():
            raise ModelFileError(path, "mismatched: %s is not a floating-point tensor" % name)
        if tuple(tensor.shape) != shape:
            raise ModelFileError(path, "mismatched: %s has shape %s, expected %s" % (name, tuple(tensor.shape), shape))
        if not torch.isfinite(tensor).all():
            raise ModelFileError(path, "corrupt: %s holds NaN or infinite values" % name)
    return {name: tensor.float() for name, tensor in state.items()}


def _stored(state, dtype):
    return {name: tensor.detach().cpu().to(dtype) if tensor.is_floating_point() else tensor
            for name, tensor in state.items()}


# ------------------------------------------------------------------ CNN

def cnn_to_dict(cnn, dtype=torch.float32):
    return {"format": CNN_FORMAT, "variant": cnn.variant, "input_size": cnn_module.INPUT_SIZE,
            "output_dim": cnn_module.OUTPUT_DIM,
            # Tensors, not float lists: torch 1.13's weights_only unpickler reads no Python floats.
            "mean": torch.tensor(cnn_module.MEAN), "std": torch.tensor(cnn_module.STD),
            "state_dict": _stored(cnn.state_dict(), dtype)}


def cnn_from_dict(data, path):
    _check_format(path, data, CNN_FORMAT)
    variant = data.get("variant")
    if variant not in cnn_module.VARIANTS:
        raise ModelFileError(path, "mismatched: unknown CNN variant %r (known: %s)" % (
            variant, ", ".join(sorted(cnn_module.VARIANTS))))
    if data.get("input_size") != cnn_module.INPUT_SIZE or data.get("output_dim") != cnn_module.OUTPUT_DIM:
        raise ModelFileError(path, "mismatched: input %s / output %s, expected %d / %d" % (
            data.get("input_size"), data.get("output_dim"), cnn_module.INPUT_SIZE, cnn_module.OUTPUT_DIM))
    mean, std = data.get("mean"), data.get("std")
    if not (isinstance(mean, torch.Tensor) and isinstance(std, torch.Tensor)) or mean.shape != (3,) or \
            std.shape != (3,) or not torch.allclose(mean.double(), torch.tensor(cnn_module.MEAN, dtype=torch.float64)) \
            or not torch.allclose(std.double(), torch.tensor(cnn_module.STD, dtype=torch.float64)):
        raise ModelFileError(path, "mismatched: input normalisation %s / %s differs from bala's %s / %s" % (
            mean, std, cnn_module.MEAN, cnn_module.STD))
    model = cnn_module.NounCNN(variant)
    model.load_state_dict(_check_state(path, data.get("state_dict"), model.expected_shapes()))
    return model.eval()


def save_cnn(path, cnn, dtype=torch.float32):
    return save_torch(path, cnn_to_dict(cnn, dtype))


def load_cnn_file(path):
    return cnn_from_dict(load_torch(path), path)


# ------------------------------------------------------------------ LSTM

def save_lstm(path, model, window, feature_model, dtype=torch.float32):
    return save_torch(path, {"format": LSTM_FORMAT, "input_dim": model.input_dim, "hidden": model.hidden,
                             "motion": bool(model.motion), "baseline_frames": int(model.baseline_frames),
                             "window": int(window), "feature_model": feature_model,
                             "state_dict": _stored(model.state_dict(), dtype)})


def load_lstm_file(path):
    """Returns (VerbLSTM, window, feature_model sha256)."""
    data = load_torch(path)
    _check_format(path, data, LSTM_FORMAT)
    if data.get("input_dim") != lstm_module.INPUT_DIM or data.get("hidden") != lstm_module.HIDDEN:
        raise ModelFileError(path, "mismatched: LSTM %s -> %s, expected %d -> %d" % (
            data.get("input_dim"), data.get("hidden"), lstm_module.INPUT_DIM, lstm_module.HIDDEN))
    window = data.get("window")
    if not isinstance(window, int) or window < 1:
        raise ModelFileError(path, "mismatched: window %r is not a positive frame count" % (window,))
    motion = data.get("motion", False)  # files written before the motion input have no key
    if not isinstance(motion, bool):
        raise ModelFileError(path, "mismatched: motion %r is not true or false" % (motion,))
    baseline_frames = data.get("baseline_frames", 0)  # none before the running baseline
    # An int: torch 1.13's weights_only loader refuses Python floats.
    if isinstance(baseline_frames, bool) or not isinstance(baseline_frames, int) or baseline_frames < 0:
        raise ModelFileError(path, "mismatched: baseline_frames %r is not a frame count >= 0" % (baseline_frames,))
    model = lstm_module.VerbLSTM(motion=motion, baseline_frames=baseline_frames)
    model.load_state_dict(_check_state(path, data.get("state_dict"), model.expected_shapes()))
    return model.eval(), window, str(data.get("feature_model", ""))


# ------------------------------------------------------------------ vocabularies

def save_vocabulary(path, vocabulary, dtype=torch.float32):
    return save_torch(path, vocabulary.to_dict(dtype))


def load_vocabulary_file(path, kind, dim):
    data = load_torch(path)
    _check_format(path, data, VOCABULARY_FORMAT)
    if data.get("kind") != kind:
        raise ModelFileError(path, "mismatched: a %r vocabulary, expected %r" % (data.get("kind"), kind))
    words = data.get("words")
    if not isinstance(words, list) or not words or not all(isinstance(w, str) and w for w in words):
        raise ModelFileError(path, "mismatched: words must be a non-empty list of strings")
    if len(set(words)) != len(words):
        raise ModelFileError(path, "corrupt: a word appears twice")
    expected = {"prototypes": (len(words), dim), "center": (dim,), "calibration": (len(words), 2)}
    directions = data.get("directions")  # fitted directions (optional: files before them score by prototypes)
    if directions is not None:
        per_word = directions.shape[1] if isinstance(directions, torch.Tensor) and directions.ndim == 3 else 0
        if per_word < 1:
            raise ModelFileError(path, "mismatched: directions must be a [words, M, %d] tensor with M >= 1" % dim)
        expected["directions"] = (len(words), per_word, dim)
    tensors = _check_state(path, {k: data.get(k) for k in expected}, expected)
    vocabulary = Vocabulary(kind, words, tensors["prototypes"], tensors["center"], tensors["calibration"],
                            data.get("clip_counts"), tensors.get("directions"),
                            _neighbour_vote(path, data, len(words), dim))
    sources = data.get("source_clips")
    if sources is not None and not (isinstance(sources, list) and all(isinstance(c, str) for c in sources)):
        raise ModelFileError(path, "corrupt: source_clips must be a list of clip ids")
    vocabulary.source_clips = sources
    return vocabulary


def _neighbour_vote(path, data, words, dim):
    """The file's NeighbourVote, checked (None for a file without one: those read out by directions)."""
    present = [key for key in NEIGHBOUR_KEYS if key in data]
    if not present:
        return None
    if len(present) != len(NEIGHBOUR_KEYS):
        raise ModelFileError(path, "mismatched: a neighbour vote needs %s, the file has only %s"
                             % (", ".join(NEIGHBOUR_KEYS), ", ".join(present)))
    vectors, groups, group_words, k = (data[key] for key in NEIGHBOUR_KEYS)
    if not isinstance(vectors, torch.Tensor) or not vectors.is_floating_point() or vectors.ndim != 2 \
            or vectors.shape[1] != dim or vectors.shape[0] < 1:
        raise ModelFileError(path, "mismatched: neighbour_vectors must be a [samples, %d] floating-point tensor" % dim)
    if not torch.isfinite(vectors).all():
        raise ModelFileError(path, "corrupt: neighbour_vectors holds NaN or infinite values")
    if not isinstance(groups, torch.Tensor) or groups.is_floating_point() or groups.dtype == torch.bool \
            or tuple(groups.shape) != (vectors.shape[0],):
        raise ModelFileError(path, "mismatched: neighbour_groups must be %d integers" % vectors.shape[0])
    if not isinstance(group_words, torch.Tensor) or group_words.dtype != torch.bool or group_words.ndim != 2 \
            or group_words.shape[1] != words:
        raise ModelFileError(path, "mismatched: neighbour_group_words must be a [clips, %d] bool tensor" % words)
    if int(groups.min()) < 0 or int(groups.max()) >= group_words.shape[0]:
        raise ModelFileError(path, "corrupt: neighbour_groups index clips outside 0..%d" % (group_words.shape[0] - 1))
    if isinstance(k, bool) or not isinstance(k, int) or not 1 <= k <= vectors.shape[0]:
        raise ModelFileError(path, "mismatched: neighbour_k %r is not an integer in 1..%d" % (k, vectors.shape[0]))
    return NeighbourVote(vectors.float(), groups, group_words, k, normalised=True)


# ------------------------------------------------------------------ manifest

def write_manifest(model_dir, manifest):
    path = os.path.join(model_dir, MANIFEST)
    with open(path + ".tmp", "w") as stream:
        json.dump(manifest, stream, indent=2, sort_keys=True)
        stream.write("\n")
    os.replace(path + ".tmp", path)
    return path


def read_manifest(model_dir):
    path = os.path.join(model_dir, MANIFEST)
    if not os.path.exists(path):
        raise ModelFileError(path, "missing (no model set in %s; run `make pretrain` or import one)" % model_dir)
    try:
        with open(path) as stream:
            manifest = json.load(stream)
    except (OSError, ValueError) as error:
        raise ModelFileError(path, "corrupt: not readable JSON (%s)" % error) from None
    if not isinstance(manifest, dict) or manifest.get("format") != MANIFEST_FORMAT:
        raise ModelFileError(path, "mismatched: format %r, expected %r" % (
            manifest.get("format") if isinstance(manifest, dict) else None, MANIFEST_FORMAT))
    files = manifest.get("files")
    if not isinstance(files, dict):
        raise ModelFileError(path, "corrupt: no 'files' table")
    return manifest


def verified_path(model_dir, manifest, part):
    """The path of one part (cnn, lstm, nouns, verbs), after checking its sha256 against the manifest."""
    manifest_path = os.path.join(model_dir, MANIFEST)
    entry = manifest["files"].get(part)
    if not isinstance(entry, dict) or "path" not in entry or "sha256" not in entry:
        raise ModelFileError(manifest_path, "corrupt: no entry for %r in 'files'" % part)
    path = os.path.join(model_dir, entry["path"])
    if not os.path.exists(path):
        raise ModelFileError(path, "missing (listed in %s as the %s file)" % (manifest_path, part))
    digest = file_sha256(path)
    if digest != entry["sha256"]:
        raise ModelFileError(path, "corrupt or replaced: sha256 %s..., %s says %s..." % (
            digest[:12], MANIFEST, entry["sha256"][:12]))
    return path


def model_id(manifest, part):
    """The identifier published in FeatureVector.model: '<name>/<part>@<sha256 prefix>'."""
    return "%s/%s@%s" % (manifest.get("name", "bala"), part, manifest["files"][part]["sha256"][:12])


def sha_of_model_id(identifier):
    return identifier.rsplit("@", 1)[-1] if "@" in identifier else ""


class ModelSet:
    """The parts of one model set a consumer needs, loaded and cross-checked.

    ModelSet(dir, ("cnn", "nouns")) for cnn_node, ("lstm", "verbs") for lstm_node, all four for
    offline tools."""

    def __init__(self, model_dir, parts=PARTS):
        self.model_dir = os.path.abspath(model_dir)
        self.manifest = read_manifest(self.model_dir)
        self.cnn = self.lstm = self.nouns = self.verbs = None
        self.window = None
        self.feature_sha = None
        unknown = set(parts) - set(PARTS)
        if unknown:
            raise ValueError("unknown model parts %s" % sorted(unknown))
        if "cnn" in parts:
            self.cnn = load_cnn_file(verified_path(self.model_dir, self.manifest, "cnn"))
        if "nouns" in parts:
            self.nouns = load_vocabulary_file(verified_path(self.model_dir, self.manifest, "nouns"), "noun",
                                              cnn_module.OUTPUT_DIM)
        if "lstm" in parts:
            path = verified_path(self.model_dir, self.manifest, "lstm")
            self.lstm, self.window, self.feature_sha = load_lstm_file(path)
            cnn_sha = self.manifest["files"].get("cnn", {}).get("sha256")
            if cnn_sha and self.feature_sha and cnn_sha != self.feature_sha:
                raise ModelFileError(path, "mismatched: trained on features of CNN %s..., the manifest's CNN is %s..."
                                     % (self.feature_sha[:12], cnn_sha[:12]))
        if "verbs" in parts:
            self.verbs = load_vocabulary_file(verified_path(self.model_dir, self.manifest, "verbs"), "verb",
                                              lstm_module.HIDDEN)

    def id(self, part):
        return model_id(self.manifest, part)

    def metrics(self):
        metrics = self.manifest.get("metrics", {})
        return {k: v for k, v in metrics.items() if isinstance(v, (int, float)) and math.isfinite(v)}
