"""Pretraining of the perception models on a clip corpus: deterministic, resumable, 2 cores.

Stages (each one's results go to the work folder; a rerun resumes after the last finished step):
  1. cnn       the CNN with BN and a temporary multi-label noun head on a pool of frames per clip
               (labels: per-frame `visible` nouns, bala.perception.labels); one checkpoint per
               epoch; BN folded and the head dropped at the end. Skipped with --cnn-weights FILE
               (an imported CNN, e.g. scripts/import_alexnet). --cnn-corpus DIR takes the
               frames from another corpus (e.g. many clips at 1 frame/s: more rooms and people for
               the same training time), so that the LSTM learns from noun vectors of clips the CNN
               never saw, as at run time. Not the default: at the same number of steps, a CNN
               trained on a larger corpus of its own gave the LSTM worse held-out verbs than the
               default recipe, while a linear probe of window features scored the two alike
               (doc/experiments.md, "Perception and pretraining").
  2. features  the 4096-d noun vector of every frame of every clip (pretraining and held-out),
               computed once with the inference encoder and cached (float16, one file per clip).
  3. lstm      the LSTM on windows of W cached noun vectors, predicting the clip's caption verbs
               through a temporary head; one checkpoint per epoch.
  4. vocab     noun and verb vocabularies: caption lemmas with prototypes and calibrations.
  5. eval      held-out metrics: noun top-1 per frame, verb top-1 per window (and baselines).
  6. write     weights, vocabularies and manifest.json into the output folder.

Every random choice comes from generators seeded by (seed, stage, epoch), so a run is
reproducible, and a resumed run equals an uninterrupted one.
"""
import argparse
import dataclasses
import json
import math
import os
import platform
import shlex
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from bala.perception import cnn as cnn_module
from bala.perception import labels as labels_module
from bala.perception import lstm as lstm_module
from bala.perception import model_files
from bala.perception.corpus import Corpus, CorpusError
from bala.perception.runtime import set_threads
from bala.perception.vocabulary import build_vocabulary
from bala.scenes import SCENE_TYPES_FILE, load_scene_types

try:
    from tqdm import tqdm
except ImportError:  # python3-tqdm is in the package list; keep working without bars
    def tqdm(iterable=None, **_):
        return iterable

# Documented seed ranges (doc/corpus_format.md); checked when a corpus states its range.
PRETRAIN_SEEDS = (0, 99999)
HELDOUT_SEEDS = (100000, 199999)


@dataclasses.dataclass
class PretrainConfig:
    corpus: str
    heldout: str
    out: str = "models"
    work: str = "data/pretrain_work"
    name: str = "bala-standin"
    seed: int = 0
    threads: int = 2
    # The LSTM step is many small operations after one matrix product: one thread runs it faster
    # than two, most of all on a machine shared with other jobs.
    lstm_threads: int = 1
    progress: bool = True
    variant: str = "bala"
    cnn_weights: str = ""  # an imported CNN file: skips stage 1
    cnn_corpus: str = ""  # a corpus for the CNN's frames (default: the pretraining corpus)
    cnn_epochs: int = 4
    cnn_pool_per_clip: int = 24  # frames per clip kept for CNN training (spread over the clip)
    # of those, frames per clip per epoch: 8 with the 660-clip corpus is 5280 frames (165 steps) an
    # epoch, which keeps the CNN stage within the 45-minute budget of `make pretrain`
    cnn_frames_per_clip: int = 8
    cnn_batch: int = 32
    cnn_lr: float = 1e-3
    # Colour augmentation of the CNN's training frames (cnn.colour_jitter_matrices), 0 = none.
    cnn_colour_jitter: float = 0.0
    min_visible: float = 0.002  # a noun counts as in view from this fraction of the image's pixels
    # The CNN's temporary head also predicts the clip's caption verbs per frame (labels.cnn_targets):
    # with objects in view alone, the head teaches the CNN nearly nothing that tells scenes apart
    # (without the verbs the learner's accuracy on the paper's four scenes is near chance).
    cnn_action_targets: bool = True
    # The CNN's temporary head also names each training frame's scene (softmax over the corpus'
    # scenes, this weight on its cross-entropy; 0 = off): the caption verbs overlap across scenes
    # (pick, take), and the scenes they confuse differ in a few pixels (cup, apple, book in hand).
    # A frame of a clip without a scene (an imported corpus) adds nothing. Dropped with the head.
    # On by default: it raises the held-out verb top-1 per window and the learner's accuracy
    # (doc/experiments.md, "Perception and pretraining"); the price is that perception is
    # pretrained on the target scenes themselves (pretraining seeds only).
    cnn_scene_weight: float = 1.0
    feature_batch: int = 16
    lstm_window: int = 40
    lstm_epochs: int = 24
    lstm_windows_per_clip: int = 8
    lstm_batch: int = 64
    lstm_lr: float = 2e-3
    lstm_input_dropout: float = 0.2
    # Each LSTM step also sees the noun vector's change since the previous frame (bala.perception.lstm).
    lstm_motion: bool = False
    # The LSTM sees each noun vector minus the running mean of its clip's (stream's) noun vectors,
    # with this time constant in frames; 0 = the vectors as they are (bala.perception.lstm).
    # Without it the LSTM learns the training rooms; with stream starts, 30 frames (3 s at 10 Hz)
    # gives better held-out verbs than 50 or 100 (doc/experiments.md).
    lstm_baseline_frames: int = 30
    # With a running baseline, each training clip also comes as a stream's clip: its baseline run
    # in over the end of another clip first, as in a live stream, where scenes follow each other:
    # an LSTM trained only on baselines from each clip's own start reads a clip that follows
    # another one far worse, and stream starts cost nothing on clips from their own start
    # (doc/experiments.md).
    lstm_stream_starts: bool = True
    # The LSTM's temporary heads also name the clip's scene (softmax over the corpus' scenes, this
    # weight on its cross-entropy; 0 = verbs only). Caption verbs overlap across scenes (pick, take:
    # five scenes each), so the verb loss alone barely pushes apart scenes that share them; a clip
    # without a scene (an imported corpus) adds nothing. The head is dropped like the verb head.
    # Off by default: on top of the CNN's scene head (cnn_scene_weight) it adds nothing
    # (doc/experiments.md).
    lstm_scene_weight: float = 0.0
    # Directions per word fitted to tell its samples from the others (bala.perception.vocabulary);
    # 0 = score by the word's mean prototype. Fitted directions tell verbs apart better than the
    # means; one, two or four are within one fit's noise of each other (doc/experiments.md). The
    # verbs' directions are stored beside the nearest-window vote below.
    verb_directions: int = 2
    noun_directions: int = 0
    # The verb vocabulary reads out by the vote of the k nearest pretraining windows (cosine; the
    # share whose clip's captions use the verb, bala.perception.vocabulary.NeighbourVote) among
    # every `verb_neighbour_stride`-th window; 0 = by the fitted directions. On clips the LSTM
    # never saw, the vote reads the verbs better than the directions; every 4th window at k = 100
    # does as well as every window at k = 400, at a quarter of the file (the stored windows,
    # 80-d in float16, count against the model set's 25 MB budget; doc/perception.md, "The model
    # set"; doc/experiments.md).
    verb_neighbours: int = 100
    verb_neighbour_stride: int = 4
    min_word_clips: int = 2  # a caption word needs this many clips to become a class / vocabulary word
    vocab_frame_stride: int = 2  # noun prototypes from every n-th frame
    store_dtype: str = "float32"
    # The split of the scene types (config/scene_types.yaml): no clip of a novel type may train
    # anything (the CNN, the LSTM, the vocabularies); held-out clips of every type are scored.
    scene_types: str = SCENE_TYPES_FILE
    commands: tuple = ()  # commands that produced the corpora (recorded in the manifest)

    def stage_key(self, stage):
        """The settings a stage's results depend on (a resumed stage must match them)."""
        common = ["seed", "threads", "min_visible", "min_word_clips"]  # float sums depend on the thread count
        fields = {"cnn": common + ["variant", "cnn_weights", "cnn_corpus", "cnn_epochs", "cnn_pool_per_clip",
                                   "cnn_frames_per_clip", "cnn_batch", "cnn_lr", "cnn_action_targets", "cnn_colour_jitter",
                                   "cnn_scene_weight"],
                  "lstm": common + ["variant", "cnn_weights", "cnn_corpus", "cnn_epochs", "cnn_pool_per_clip",
                                    "cnn_action_targets", "cnn_frames_per_clip", "cnn_batch", "cnn_lr", "cnn_colour_jitter",
                                    "cnn_scene_weight", "lstm_window",
                                    "lstm_epochs", "lstm_windows_per_clip", "lstm_batch", "lstm_lr",
                                    "lstm_input_dropout", "lstm_threads", "lstm_motion",
                                    "lstm_baseline_frames", "lstm_stream_starts", "lstm_scene_weight"]}[stage]
        # Options added later count only when set, so work folders written before them still resume.
        optional = {"cnn_corpus": "", "lstm_motion": False, "cnn_colour_jitter": 0.0, "lstm_baseline_frames": 0,
                    "lstm_stream_starts": False, "lstm_scene_weight": 0.0,
                    "cnn_scene_weight": 0.0}
        return {f: getattr(self, f) for f in fields if optional.get(f, None) != getattr(self, f)}


class PretrainError(RuntimeError):
    pass


def _log(message):
    print("pretrain: %s" % message, file=sys.stderr, flush=True)


def _seed_ranges_overlap(a, b):
    """Two inclusive [first, last] seed ranges share a seed (a missing range shares none)."""
    return bool(a and b and not (a[1] < b[0] or b[1] < a[0]))


def _scene_targets(clips):
    """The clips' scene names (sorted) and each clip's index among them, for a temporary scene
    head; -100 (cross_entropy's ignore_index) for a clip without a scene (an imported corpus)."""
    names = sorted({c.scene for c in clips if c.scene})
    return names, [names.index(c.scene) if c.scene else -100 for c in clips]


def _rng(*key):
    return np.random.default_rng([int(k) for k in key])


def _torch_seed(*key):
    torch.manual_seed(int(_rng(*key).integers(0, 2 ** 62)))


def _atomic_save(data, path):
    torch.save(data, path + ".tmp")
    os.replace(path + ".tmp", path)


def _optimizer_tensors(optimizer):
    """The optimizer's per-parameter state only: its hyperparameters are floats, which torch 1.13's
    weights_only loader cannot read, and they come from the config anyway."""
    return optimizer.state_dict()["state"]


def _restore_optimizer(optimizer, state):
    full = optimizer.state_dict()
    full["state"] = state
    optimizer.load_state_dict(full)


def _another(rng, count, index):
    """A uniformly drawn index in range(count) other than `index` (count >= 2)."""
    other = int(rng.integers(count - 1))
    return other + (other >= index)


def _cosine_lr(base, step, total):
    return base * 0.5 * (1.0 + math.cos(math.pi * min(step, total) / max(total, 1)))


class CorpusLabels:
    """Caption words and visibility of every clip of a corpus."""

    def __init__(self, corpus, progress):
        self.corpus = corpus
        self.metas = []
        self.words = []
        self.visibility = []
        for clip in tqdm(corpus.clips, desc="labels %s" % os.path.basename(corpus.root), disable=not progress,
                         leave=False):
            meta = corpus.meta(clip)
            self.metas.append(meta)
            self.words.append(labels_module.ClipWords(meta.get("captions") or clip.captions))
            self.visibility.append(labels_module.frame_visibility(meta))


class Pretrainer:
    def __init__(self, config):
        self.config = config
        self.train = Corpus(config.corpus)
        self.heldout = Corpus(config.heldout)
        self.cnn_corpus = Corpus(config.cnn_corpus) if config.cnn_corpus and not config.cnn_weights else self.train
        self._check_corpora()
        os.makedirs(config.work, exist_ok=True)
        self.timing = {}
        self.train_labels = CorpusLabels(self.train, config.progress)
        self.heldout_labels = CorpusLabels(self.heldout, config.progress)
        self.cnn_labels = (CorpusLabels(self.cnn_corpus, config.progress) if self.separate_cnn_corpus
                           else self.train_labels)
        self.noun_classes, self.noun_class_source = labels_module.cnn_classes(
            self.cnn_labels.visibility, self.cnn_labels.words, config.min_word_clips)
        self.noun_words, self.noun_counts = labels_module.frequent_words(self.train_labels.words, "nouns",
                                                                         config.min_word_clips)
        self.verb_words, self.verb_counts = labels_module.frequent_words(self.train_labels.words, "verbs",
                                                                         config.min_word_clips)
        self.cnn_action_verbs = list(self.verb_words) if config.cnn_action_targets else []
        if not self.noun_classes or not self.verb_words:
            raise PretrainError("%s: the captions give %d noun classes and %d verbs (min_word_clips=%d); need both"
                                % (self.train.index_path, len(self.noun_classes), len(self.verb_words),
                                   config.min_word_clips))
        if config.verb_neighbours < 0 or config.verb_neighbour_stride < 1:
            raise PretrainError("--verb-neighbours must be >= 0 and --verb-neighbour-stride >= 1, got %d and %d"
                                % (config.verb_neighbours, config.verb_neighbour_stride))
        shortest = min(c.frames for c in self.train.clips + self.heldout.clips)
        if shortest < config.lstm_window:
            raise PretrainError("the shortest clip has %d frames, fewer than the LSTM window %d (--window)"
                                % (shortest, config.lstm_window))
        _log("%d pretraining clips, %d held-out clips; %d CNN noun classes (from %s), %d noun words, %d verbs"
             % (len(self.train.clips), len(self.heldout.clips), len(self.noun_classes), self.noun_class_source,
                len(self.noun_words), len(self.verb_words)))
        if self.separate_cnn_corpus:
            _log("CNN frames from %s (%d clips)" % (self.cnn_corpus.root, len(self.cnn_corpus.clips)))

    # ------------------------------------------------------------ checks and bookkeeping
    @property
    def separate_cnn_corpus(self):
        """The CNN learns from its own corpus (--cnn-corpus), not the pretraining one."""
        return self.cnn_corpus is not self.train

    def _check_corpora(self):
        trained = [("pretraining", self.train, PRETRAIN_SEEDS)]
        if self.separate_cnn_corpus:
            trained.append(("CNN", self.cnn_corpus, PRETRAIN_SEEDS))
        try:
            self.scene_types = load_scene_types(self.config.scene_types)
        except (OSError, ValueError) as e:
            raise PretrainError("scene types: %s" % e)
        for name, corpus, _ in trained:
            novel = [c.id for c in corpus.clips if c.scene in self.scene_types["novel"]]
            if novel:
                raise PretrainError("the %s corpus %s holds %d clips of novel scene types (e.g. %s; %s): pretraining "
                                    "sees the familiar world only (export it with --scenes familiar)"
                                    % (name, corpus.root, len(novel), novel[0], self.config.scene_types))
            if _seed_ranges_overlap(self.train.seed_range, self.cnn_corpus.seed_range):
                _log("warning: the CNN corpus' seeds %s overlap the pretraining corpus' %s (the LSTM then learns "
                     "from rooms the CNN has seen)" % (self.cnn_corpus.seed_range, self.train.seed_range))
        for name, corpus, _ in trained:
            overlap = {c.id for c in corpus.clips} & {c.id for c in self.heldout.clips}
            if overlap:
                raise PretrainError("held-out corpus %s shares %d clip ids with the %s corpus (e.g. %s)"
                                    % (self.heldout.root, len(overlap), name, sorted(overlap)[0]))
            if _seed_ranges_overlap(corpus.seed_range, self.heldout.seed_range):
                raise PretrainError("seed ranges overlap: %s %s, held-out %s"
                                    % (name, corpus.seed_range, self.heldout.seed_range))
        for name, corpus, documented in trained + [("held-out", self.heldout, HELDOUT_SEEDS)]:
            r = corpus.seed_range
            if r and corpus.source == "standin" and not (documented[0] <= r[0] and r[1] <= documented[1]):
                _log("warning: %s seeds %s are outside the documented range %s" % (name, r, documented))
            if (corpus.width, corpus.height) != (cnn_module.INPUT_SIZE, cnn_module.INPUT_SIZE):
                raise PretrainError("%s: frames are %dx%d, the CNN takes %dx%d (re-export or re-import at 227)"
                                    % (corpus.index_path, corpus.width, corpus.height, cnn_module.INPUT_SIZE,
                                       cnn_module.INPUT_SIZE))

    def _stage_dir(self, stage):
        path = os.path.join(self.config.work, stage)
        os.makedirs(path, exist_ok=True)
        key = {"settings": self.config.stage_key(stage), "corpus": self.train.sha256()}
        if self.separate_cnn_corpus:
            key["cnn_corpus"] = self.cnn_corpus.sha256()
        key_path = os.path.join(path, "settings.json")
        if os.path.exists(key_path):
            with open(key_path) as stream:
                previous = json.load(stream)
            if previous != key:
                differ = sorted(k for k in set(previous["settings"]) | set(key["settings"])
                                if previous["settings"].get(k) != key["settings"].get(k))
                if previous["corpus"] != key["corpus"]:
                    differ.append("corpus")
                raise PretrainError("%s holds a %s stage made with other settings (%s); remove it or choose "
                                    "another --work folder" % (path, stage, ", ".join(differ)))
        else:
            with open(key_path, "w") as stream:
                json.dump(key, stream, indent=1, sort_keys=True)
        return path

    @staticmethod
    def _latest_epoch(folder, epochs):
        for epoch in range(epochs, 0, -1):
            if os.path.exists(os.path.join(folder, "epoch_%03d.pt" % epoch)):
                return epoch
        return 0

    # ------------------------------------------------------------ stage 1: CNN
    def _frame_pool(self, folder):
        """A fixed pool of frames per clip (uint8 memmap) with the CNN's targets and masks."""
        cfg = self.config
        pool_path = os.path.join(folder, "pool.u8")
        labels_path = os.path.join(folder, "pool_labels.pt")
        size = cnn_module.INPUT_SIZE
        entries = []
        for number, clip in enumerate(self.cnn_corpus.clips):
            count = min(cfg.cnn_pool_per_clip, clip.frames)
            rng = _rng(cfg.seed, 1, number)
            edges = np.linspace(0, clip.frames, count + 1)
            picks = [int(rng.integers(int(edges[i]), max(int(edges[i]) + 1, int(edges[i + 1]))))
                     for i in range(count)]
            entries += [(number, p) for p in picks]
        if os.path.exists(labels_path):
            data = torch.load(labels_path, weights_only=True)
            pool = np.memmap(pool_path, np.uint8, "r", shape=(len(entries), size, size, 3))
            return pool, data["targets"], data["masks"]
        pool = np.memmap(pool_path, np.uint8, "w+", shape=(len(entries), size, size, 3))
        targets, masks = [], []
        row = 0
        by_clip = {}
        for number, frame in entries:
            by_clip.setdefault(number, []).append(frame)
        for number in tqdm(sorted(by_clip), desc="cnn frame pool", disable=not cfg.progress):
            clip = self.cnn_corpus.clips[number]
            frames = self.cnn_corpus.frames(clip)
            for frame in by_clip[number]:
                pool[row] = frames[frame]
                target, mask = labels_module.cnn_targets(self.noun_classes, self.cnn_labels.visibility[number][frame],
                                                         self.cnn_labels.words[number], cfg.min_visible,
                                                         self.cnn_action_verbs)
                targets.append(target)
                masks.append(mask)
                row += 1
        pool.flush()
        targets = torch.tensor(targets)
        masks = torch.tensor(masks)
        _atomic_save({"targets": targets, "masks": masks}, labels_path)
        return pool, targets, masks

    def train_cnn(self):
        """Returns the path of the trained (or imported) CNN file."""
        cfg = self.config
        if cfg.cnn_weights:
            model_files.load_cnn_file(cfg.cnn_weights)  # fail early if it is not a usable CNN file
            return cfg.cnn_weights
        folder = self._stage_dir("cnn")
        final = os.path.join(folder, "cnn.pt")
        if os.path.exists(final):
            _log("cnn: done before (%s)" % final)
            return final
        started = time.time()
        pool, targets, masks = self._frame_pool(folder)
        _torch_seed(cfg.seed, 10)
        word_classes = len(self.noun_classes) + len(self.cnn_action_verbs)
        rows_of_clip = self._pool_rows()
        scene_names, scene_of_clip = _scene_targets(self.cnn_corpus.clips) if cfg.cnn_scene_weight else ([], [])
        scene_of_row = torch.tensor([scene for scene, rows in zip(scene_of_clip, rows_of_clip)
                                     for _ in rows]) if scene_names else None  # the pool rows' scenes
        model = cnn_module.NounCNNTrainer(word_classes + len(scene_names), cfg.variant)  # seeded initialisation
        model = model.to(memory_format=torch.channels_last)
        optimizer = torch.optim.AdamW(model.parameters(), lr=cfg.cnn_lr, weight_decay=1e-4)
        steps_per_epoch = math.ceil(sum(min(cfg.cnn_frames_per_clip, len(r)) for r in rows_of_clip) / cfg.cnn_batch)
        total_steps = steps_per_epoch * cfg.cnn_epochs
        start_epoch = self._latest_epoch(folder, cfg.cnn_epochs)
        if start_epoch:
            state = torch.load(os.path.join(folder, "epoch_%03d.pt" % start_epoch), weights_only=True)
            model.load_state_dict(state["model"])
            _restore_optimizer(optimizer, state["optimizer"])
            _log("cnn: resuming after epoch %d of %d" % (start_epoch, cfg.cnn_epochs))
        for epoch in range(start_epoch + 1, cfg.cnn_epochs + 1):
            rng = _rng(cfg.seed, 11, epoch)
            _torch_seed(cfg.seed, 12, epoch)
            chosen = []
            for rows in rows_of_clip:
                chosen += list(rng.choice(rows, size=min(cfg.cnn_frames_per_clip, len(rows)), replace=False))
            chosen = np.array(chosen)[rng.permutation(len(chosen))]
            flips = rng.random(len(chosen)) < 0.5
            model.train()
            bar = tqdm(range(steps_per_epoch), desc="cnn epoch %d/%d" % (epoch, cfg.cnn_epochs),
                       disable=not cfg.progress)
            running = None
            for step in bar:
                rows = chosen[step * cfg.cnn_batch:(step + 1) * cfg.cnn_batch]
                batch = np.stack([pool[r][:, ::-1] if f else pool[r] for r, f in
                                  zip(rows, flips[step * cfg.cnn_batch:(step + 1) * cfg.cnn_batch])])
                if cfg.cnn_colour_jitter > 0:
                    x = cnn_module.normalise_jittered(batch, cnn_module.colour_jitter_matrices(
                        rng, len(batch), cfg.cnn_colour_jitter))
                else:
                    x = cnn_module.normalise(batch)
                x = x.contiguous(memory_format=torch.channels_last)
                y, m = targets[rows], masks[rows]
                global_step = (epoch - 1) * steps_per_epoch + step
                for group in optimizer.param_groups:
                    group["lr"] = _cosine_lr(cfg.cnn_lr, global_step, total_steps)
                logits = model(x)
                loss = (F.binary_cross_entropy_with_logits(logits[:, :word_classes], y, reduction="none")
                        * m).sum() / m.sum().clamp(min=1)
                if scene_of_row is not None:
                    scenes = scene_of_row[rows]
                    if (scenes >= 0).any():  # a batch of scene-less frames only would give NaN
                        loss = loss + cfg.cnn_scene_weight * F.cross_entropy(logits[:, word_classes:], scenes)
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                optimizer.step()
                running = loss.item() if running is None else 0.9 * running + 0.1 * loss.item()
                if hasattr(bar, "set_postfix"):
                    bar.set_postfix(loss="%.4f" % running)
            _atomic_save({"model": model.state_dict(), "optimizer": _optimizer_tensors(optimizer), "epoch": epoch},
                         os.path.join(folder, "epoch_%03d.pt" % epoch))
            _log("cnn: epoch %d/%d, training loss %.4f" % (epoch, cfg.cnn_epochs, running))
        model.eval()
        folded = cnn_module.fold_batch_norm(model.to(memory_format=torch.contiguous_format))
        model_files.save_cnn(final, folded)
        self.timing["cnn_s"] = round(time.time() - started, 1)
        return final

    def _pool_rows(self):
        rows, start = [], 0
        for clip in self.cnn_corpus.clips:
            count = min(self.config.cnn_pool_per_clip, clip.frames)
            rows.append(list(range(start, start + count)))
            start += count
        return rows

    # ------------------------------------------------------------ stage 2: features
    def extract_features(self, cnn_path):
        """Noun vectors of every frame: {split: [float16 tensor [T, 4096] per clip]}."""
        cfg = self.config
        cnn_sha = model_files.file_sha256(cnn_path)
        folder = os.path.join(cfg.work, "features", cnn_sha[:16])
        encoder = None
        started = time.time()
        result = {}
        for split, corpus in (("train", self.train), ("heldout", self.heldout)):
            os.makedirs(os.path.join(folder, split), exist_ok=True)
            vectors = []
            for clip in tqdm(corpus.clips, desc="features %s" % split, disable=not cfg.progress):
                path = os.path.join(folder, split, clip.id + ".pt")
                if os.path.exists(path):
                    vectors.append(torch.load(path, weights_only=True))
                    continue
                if encoder is None:
                    encoder = cnn_module.NounEncoder(model_files.load_cnn_file(cnn_path))
                frames = corpus.frames(clip)
                parts = [encoder.encode(frames[i:i + cfg.feature_batch])
                         for i in range(0, len(frames), cfg.feature_batch)]
                clip_vectors = torch.cat(parts).half()
                _atomic_save(clip_vectors, path)
                vectors.append(clip_vectors)
            result[split] = vectors
        if encoder is not None:
            self.timing["features_s"] = round(time.time() - started, 1)
        return result, cnn_sha

    # ------------------------------------------------------------ stage 3: LSTM
    def train_lstm(self, features, cnn_sha):
        cfg = self.config
        folder = self._stage_dir("lstm")
        folder = os.path.join(folder, cnn_sha[:16])
        os.makedirs(folder, exist_ok=True)
        final = os.path.join(folder, "lstm_final.pt")
        window = cfg.lstm_window
        targets = torch.tensor([labels_module.verb_positives(self.verb_words, w) for w in self.train_labels.words],
                               dtype=torch.float32)
        _torch_seed(cfg.seed, 20)
        model = lstm_module.VerbLSTM(input_dropout=cfg.lstm_input_dropout, motion=cfg.lstm_motion,
                                     baseline_frames=cfg.lstm_baseline_frames)
        head = nn.Linear(model.hidden, len(self.verb_words))
        scene_names, scene_of_clip = _scene_targets(self.train.clips)
        scene_head = None
        if cfg.lstm_scene_weight and scene_names:
            scene_head = nn.Linear(model.hidden, len(scene_names))
            scene_targets = torch.tensor(scene_of_clip)
        # Each clip's running baseline from its first frame, before the windows are cut from it,
        # and (lstm_stream_starts) once more after the last baseline_frames frames of another clip.
        train, clip_of = self._baselined_sequences(features["train"], cfg.lstm_baseline_frames,
                                                   cfg.lstm_baseline_frames and cfg.lstm_stream_starts, 23)
        total = sum(v.shape[0] for v in train)
        mean = sum(v.double().sum(0) for v in train) / total
        var = sum(((v.double() - mean) ** 2).sum(0) for v in train) / total
        model.set_standardisation(mean.float(), var.sqrt().float())
        # Standardised once here instead of in every batch; float16 like the cache unless a value
        # would not fit (a near-constant dimension with an outlier).
        standardised = []
        for vectors in train:
            vectors = model.scale(vectors.float())  # the baseline is subtracted above already
            standardised.append(vectors.half() if vectors.abs().max() < 6e4 else vectors)
        train = standardised
        if os.path.exists(final):
            model.load_state_dict(torch.load(final, weights_only=True))
            _log("lstm: done before (%s)" % final)
            return model.eval()
        started = time.time()
        _log("lstm: " + set_threads(cfg.lstm_threads))
        parameters = list(model.parameters()) + list(head.parameters())
        if scene_head is not None:
            parameters += list(scene_head.parameters())
        optimizer = torch.optim.AdamW(parameters, lr=cfg.lstm_lr, weight_decay=1e-4)
        per_epoch = len(features["train"]) * cfg.lstm_windows_per_clip
        steps_per_epoch = math.ceil(per_epoch / cfg.lstm_batch)
        total_steps = steps_per_epoch * cfg.lstm_epochs
        start_epoch = self._latest_epoch(folder, cfg.lstm_epochs)
        if start_epoch:
            state = torch.load(os.path.join(folder, "epoch_%03d.pt" % start_epoch), weights_only=True)
            model.load_state_dict(state["model"])
            head.load_state_dict(state["head"])
            if scene_head is not None:
                scene_head.load_state_dict(state["scene_head"])
            _restore_optimizer(optimizer, state["optimizer"])
            _log("lstm: resuming after epoch %d of %d" % (start_epoch, cfg.lstm_epochs))
        versions = len(train) // len(features["train"])  # sequences per clip (1, or 2 with stream starts)
        bar = tqdm(range(start_epoch + 1, cfg.lstm_epochs + 1), desc="lstm epochs", disable=not cfg.progress)
        for epoch in bar:
            rng = _rng(cfg.seed, 21, epoch)
            _torch_seed(cfg.seed, 22, epoch)
            samples = []
            for c in range(len(features["train"])):
                for _ in range(cfg.lstm_windows_per_clip):
                    # no draw with one version per clip: the same windows as before stream starts
                    v = c * versions + (int(rng.integers(versions)) if versions > 1 else 0)
                    samples.append((v, int(rng.integers(0, train[v].shape[0] - window + 1))))
            order = rng.permutation(len(samples))
            model.train()
            losses = []
            for step in range(steps_per_epoch):
                chosen = [samples[i] for i in order[step * cfg.lstm_batch:(step + 1) * cfg.lstm_batch]]
                x = torch.stack([train[c][s:s + window].float() for c, s in chosen])
                y = targets[[clip_of[v] for v, _ in chosen]]
                global_step = (epoch - 1) * steps_per_epoch + step
                for group in optimizer.param_groups:
                    group["lr"] = _cosine_lr(cfg.lstm_lr, global_step, total_steps)
                verb_vectors = model.verb_vectors(x, standardised=True)
                loss = F.binary_cross_entropy_with_logits(head(verb_vectors), y)
                if scene_head is not None:
                    scenes = scene_targets[[clip_of[v] for v, _ in chosen]]
                    if (scenes >= 0).any():  # a batch of scene-less clips only would give NaN
                        loss = loss + cfg.lstm_scene_weight * F.cross_entropy(scene_head(verb_vectors), scenes)
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                nn.utils.clip_grad_norm_(parameters, 1.0)
                optimizer.step()
                losses.append(loss.item())
            if hasattr(bar, "set_postfix"):
                bar.set_postfix(loss="%.4f" % np.mean(losses))
            state = {"model": model.state_dict(), "head": head.state_dict(),
                     "optimizer": _optimizer_tensors(optimizer), "epoch": epoch}
            if scene_head is not None:
                state["scene_head"] = scene_head.state_dict()
            _atomic_save(state,
                         os.path.join(folder, "epoch_%03d.pt" % epoch))
            if epoch == cfg.lstm_epochs:
                _log("lstm: epoch %d/%d, training loss %.4f" % (epoch, cfg.lstm_epochs, float(np.mean(losses))))
        _atomic_save(model.state_dict(), final)
        set_threads(cfg.threads)
        self.timing["lstm_s"] = round(time.time() - started, 1)
        return model.eval()

    # ------------------------------------------------------------ stage 4: vocabularies
    def _baselined_sequences(self, clips, frames, stream_starts, stage):
        """Each clip's noun vectors minus their running baseline (from its own first frame), and
        with stream_starts a second copy whose baseline ran first over the last `frames` frames
        of another clip (seeded choice). Returns (sequences, clip index of each), clip by clip."""
        if not frames:
            return list(clips), list(range(len(clips)))
        rng = _rng(self.config.seed, stage)
        sequences, clip_of = [], []
        for c, vectors in enumerate(clips):
            sequences.append(lstm_module.subtract_running_baseline(vectors, frames))
            clip_of.append(c)
            if stream_starts and len(clips) > 1:
                before = clips[_another(rng, len(clips), c)][-frames:]
                sequences.append(lstm_module.subtract_running_baseline(vectors, frames, run_in=before))
                clip_of.append(c)
        return sequences, clip_of

    def _noun_samples(self, labels, vectors, stride):
        rows, positives = [], []
        for number, clip_vectors in enumerate(vectors):
            for frame in range(0, clip_vectors.shape[0], stride):
                rows.append(clip_vectors[frame])
                positives.append(labels_module.noun_positives(self.noun_words, labels.visibility[number][frame],
                                                              labels.words[number], self.config.min_visible))
        return torch.stack(rows).float(), torch.tensor(positives, dtype=torch.bool)

    def _verb_samples(self, labels, vectors, recurrence, last_only=False, after_other=None):
        """Verb vectors of every window (last_only: of each clip's last) with their positives.
        after_other (a seed stage): each clip's running baseline first runs over the end of
        another clip of the same set, as in a stream (no effect on a model without a baseline)."""
        rows, positives, clip_of = [], [], []
        rng = _rng(self.config.seed, after_other) if after_other is not None else None
        for number, clip_vectors in enumerate(vectors):
            run_in = None
            if rng is not None and recurrence.baseline_frames and len(vectors) > 1:
                run_in = vectors[_another(rng, len(vectors), number)][-recurrence.baseline_frames:].float()
            verbs = recurrence.windows(clip_vectors.float(), self.config.lstm_window, run_in)
            if last_only:
                verbs = verbs[-1:]
            rows.append(verbs)
            positives += [labels_module.verb_positives(self.verb_words, labels.words[number])] * verbs.shape[0]
            clip_of += [number] * verbs.shape[0]
        return torch.cat(rows), torch.tensor(positives, dtype=torch.bool), clip_of

    def vocabulary_verb_samples(self, features, recurrence):
        """The pretraining windows the verb vocabulary is built from, as (vectors, positives, clip of
        each): every clip from its own start and, with a running baseline and stream starts, once
        more after the end of another clip (prototypes of both starts, as in training)."""
        vectors, positives, clip_of = self._verb_samples(self.train_labels, features["train"], recurrence)
        if recurrence.baseline_frames and self.config.lstm_stream_starts:
            more = self._verb_samples(self.train_labels, features["train"], recurrence, after_other=25)
            vectors, positives = torch.cat([vectors, more[0]]), torch.cat([positives, more[1]])
            clip_of = clip_of + more[2]
        return vectors, positives, clip_of

    def build_vocabularies(self, features, lstm):
        cfg = self.config
        started = time.time()
        vectors, positives = self._noun_samples(self.train_labels, features["train"], cfg.vocab_frame_stride)
        nouns = build_vocabulary("noun", self.noun_words, vectors, positives, self.noun_counts, seed=cfg.seed,
                                 directions_per_word=cfg.noun_directions)
        verb_vectors, verb_positive, verb_clips = self.vocabulary_verb_samples(features,
                                                                               lstm_module.VerbRecurrence(lstm))
        verbs = build_vocabulary("verb", self.verb_words, verb_vectors, verb_positive, self.verb_counts, seed=cfg.seed,
                                 directions_per_word=cfg.verb_directions, neighbour_k=cfg.verb_neighbours,
                                 neighbour_stride=cfg.verb_neighbour_stride, groups=verb_clips)
        nouns.source_clips = verbs.source_clips = [c.id for c in self.train.clips]  # provenance in the files
        majority = {"noun": nouns.words[int(torch.argmax(positives[:, [self.noun_words.index(w) for w in nouns.words]]
                                                         .sum(0)))],
                    "verb": verbs.words[int(torch.argmax(verb_positive[:, [self.verb_words.index(w) for w in verbs.words]]
                                                         .sum(0)))]}
        self.timing["vocab_s"] = round(time.time() - started, 1)
        return nouns, verbs, majority

    # ------------------------------------------------------------ stage 5: held-out evaluation
    def evaluate(self, features, lstm, nouns, verbs, majority):
        cfg = self.config
        started = time.time()
        metrics = {}
        vectors, positives = self._noun_samples(self.heldout_labels, features["heldout"], 1)
        positives = positives[:, [self.noun_words.index(w) for w in nouns.words]]
        confidences = nouns.confidences(vectors)
        metrics.update(top1_metrics("noun", confidences, positives, nouns.words.index(majority["noun"])))
        # Chance level of the mAP: a score that knows nothing ranks a word's frames at its prevalence.
        present = positives.any(0)
        metrics["noun_map_prevalence_baseline"] = round(float(positives.float().mean(0)[present].mean()), 4)
        frame_scenes = [self.heldout.clips[c].scene for c, clip_vectors in enumerate(features["heldout"])
                        for _ in range(clip_vectors.shape[0])]
        metrics.update(object_noun_metrics(confidences, positives, nouns.words, frame_scenes))
        recurrence = lstm_module.VerbRecurrence(lstm)
        variants = [("", False, None), ("_clip_end", True, None)]
        if recurrence.baseline_frames:  # each held-out clip after another one, as in a live stream
            variants.append(("_stream", False, 24))
        for suffix, last_only, after_other in variants:
            verb_vectors, verb_positive, clip_of = self._verb_samples(self.heldout_labels, features["heldout"],
                                                                      recurrence, last_only, after_other)
            verb_positive = verb_positive[:, [self.verb_words.index(w) for w in verbs.words]]
            confidences = verbs.confidences(verb_vectors)
            result = top1_metrics("verb", confidences, verb_positive, verbs.words.index(majority["verb"]))
            if not suffix:
                metrics["verb_top1_by_scene"] = top1_by_scene(
                    confidences, verb_positive, [self.heldout.clips[c].scene for c in clip_of], verbs.words)
                if verbs.readout == "neighbours":  # what the fitted directions alone would score
                    metrics["verb_top1_directions"] = top1_metrics(
                        "verb", verbs.direction_confidences(verb_vectors), verb_positive,
                        verbs.words.index(majority["verb"]))["verb_top1"]
            metrics.update({k.replace("verb_", "verb%s_" % suffix, 1) if suffix else k: v for k, v in result.items()})
        for group in ("familiar", "novel"):  # held-out verbs of each scene-type group (window-weighted)
            rows = [r for scene, r in metrics.get("verb_top1_by_scene", {}).items()
                    if scene in self.scene_types[group]]
            samples = sum(r["samples"] for r in rows)
            if samples:
                metrics["verb_top1_%s" % group] = round(sum(r["top1"] * r["samples"] for r in rows) / samples, 4)
        metrics["noun_majority_word"] = majority["noun"]
        metrics["verb_majority_word"] = majority["verb"]
        metrics["heldout_clips"] = len(self.heldout.clips)
        self.timing["eval_s"] = round(time.time() - started, 1)
        return metrics

    # ------------------------------------------------------------ stage 6: output
    def write(self, cnn_path, cnn_sha, lstm, nouns, verbs, metrics, started):
        cfg = self.config
        dtype = {"float32": torch.float32, "float16": torch.float16}[cfg.store_dtype]
        os.makedirs(cfg.out, exist_ok=True)
        cnn = model_files.load_cnn_file(cnn_path)
        files = {"cnn": model_files.save_cnn(os.path.join(cfg.out, "cnn.pt"), cnn, dtype)}
        # The LSTM names the CNN it was trained on (the file as written, so the node can check).
        files["lstm"] = model_files.save_lstm(os.path.join(cfg.out, "lstm.pt"), lstm, cfg.lstm_window,
                                              files["cnn"]["sha256"], dtype)
        files["nouns"] = model_files.save_vocabulary(os.path.join(cfg.out, "nouns.pt"), nouns, dtype)
        files["verbs"] = model_files.save_vocabulary(os.path.join(cfg.out, "verbs.pt"), verbs, dtype)
        self.timing["total_s"] = round(time.time() - started, 1)
        manifest = {
            "format": model_files.MANIFEST_FORMAT,
            "name": cfg.name,
            "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "files": files,
            "total_bytes": sum(f["bytes"] for f in files.values()),
            "cnn": {"variant": cnn.variant, "input_size": cnn_module.INPUT_SIZE, "output_dim": cnn_module.OUTPUT_DIM,
                    "normalisation": {"mean": list(cnn_module.MEAN), "std": list(cnn_module.STD),
                                      "formula": "(rgb / 255 - mean) / std per channel; RGB; NCHW; 227x227"},
                    "source": ("imported: %s (sha256 %s)" % (cfg.cnn_weights, cnn_sha)) if cfg.cnn_weights
                    else "trained by bala.perception.pretrain (BN folded, noun head dropped)",
                    "training_classes": self.noun_classes, "training_labels": self.noun_class_source},
            "lstm": {"input_dim": lstm_module.INPUT_DIM, "hidden": lstm_module.HIDDEN, "window": cfg.lstm_window,
                     "motion": cfg.lstm_motion, "baseline_frames": cfg.lstm_baseline_frames,
                     "policy": "sliding window of the last `window` frames, from a zero state each frame"
                               + ((", each noun vector minus its running mean over the stream (time constant "
                                   "%d frames)" % cfg.lstm_baseline_frames) if cfg.lstm_baseline_frames else "")
                               + (" (each step: the noun vector and its change since the previous frame)"
                                  if cfg.lstm_motion else ""),
                     "training_classes": self.verb_words},
            "vocabularies": {"nouns": len(nouns), "verbs": len(verbs), "noun_readout": nouns.readout,
                             "verb_readout": verbs.readout + (" (k = %d of %d pretraining windows)" % (
                                 verbs.neighbours.k, verbs.neighbours.vectors.shape[0]) if verbs.neighbours else "")},
            "scene_types": {"file": os.path.relpath(cfg.scene_types), "sha256": model_files.file_sha256(cfg.scene_types),
                            "familiar": list(self.scene_types["familiar"]), "novel": list(self.scene_types["novel"])},
            "data": {"pretraining": dict(_corpus_record(self.train), clip_ids=[c.id for c in self.train.clips]),
                     "heldout": _corpus_record(self.heldout),
                     "cnn": _corpus_record(self.cnn_corpus) if self.separate_cnn_corpus else None,
                     "seed_ranges": {"pretraining": list(PRETRAIN_SEEDS), "heldout": list(HELDOUT_SEEDS)}},
            "seed": cfg.seed,
            "config": {k: v for k, v in dataclasses.asdict(self.config).items() if k not in ("commands", "progress")},
            "commands": list(cfg.commands) + [_this_command()],
            "metrics": metrics,
            "timing": self.timing,
            "software": {"torch": torch.__version__, "numpy": np.__version__, "python": platform.python_version(),
                         "threads": cfg.threads},
        }
        path = model_files.write_manifest(cfg.out, manifest)
        return path, manifest

    def run(self):
        started = time.time()
        cnn_path = self.train_cnn()
        features, cnn_sha = self.extract_features(cnn_path)
        lstm = self.train_lstm(features, cnn_sha)
        nouns, verbs, majority = self.build_vocabularies(features, lstm)
        metrics = self.evaluate(features, lstm, nouns, verbs, majority)
        path, manifest = self.write(cnn_path, cnn_sha, lstm, nouns, verbs, metrics, started)
        return path, manifest


def _this_command():
    """This process's command line, without the --record-command options (they are listed apart)."""
    if os.path.basename(sys.argv[0]) != "pretrain":
        return "bala.perception.pretrain.run(PretrainConfig(...))"
    args, skip = [], False
    for arg in sys.argv[1:]:
        if skip:
            skip = False
        elif arg == "--record-command":
            skip = True
        elif not arg.startswith("--record-command="):
            args.append(arg)
    return shlex.join(["scripts/pretrain"] + args)


def _corpus_record(corpus):
    return {"path": os.path.relpath(corpus.root), "index_sha256": corpus.sha256(), "source": corpus.source,
            "seed_range": corpus.seed_range, "clips": len(corpus.clips), "frames": sum(c.frames for c in corpus.clips),
            "scenes": sorted({c.scene for c in corpus.clips if c.scene}),
            "variations": corpus.index.get("variations"), "appearance": corpus.index.get("appearance")}


def average_precision(scores, positives):
    """Mean over columns with a positive of the average precision of ranking rows by score."""
    values = []
    for column in range(scores.shape[1]):
        truth = positives[:, column]
        if not truth.any():
            continue
        order = torch.argsort(scores[:, column], descending=True)
        hits = truth[order].float()
        precision = torch.cumsum(hits, 0) / torch.arange(1, len(hits) + 1)
        values.append(float((precision * hits).sum() / hits.sum()))
    return float(np.mean(values)) if values else float("nan")


def r_precision(confidences, positives):
    """Mean over samples of the fraction of positives among the sample's top-|positives| words."""
    counts = positives.sum(1)
    order = torch.argsort(confidences, 1, descending=True)
    ranked = torch.gather(positives, 1, order).float()
    within = torch.arange(positives.shape[1])[None, :] < counts[:, None]
    return float(((ranked * within).sum(1) / counts.clamp(min=1)).mean())


def top1_by_scene(confidences, positives, scenes, words):
    """Per scene of the samples: top-1 (as in top1_metrics, unlabelled samples left out) and the word
    named most often, {scene: {"top1": float, "samples": int, "most_named": word}}, scenes sorted.
    Where a scene's verbs fail, and which word takes over (a diagnostic; not a target)."""
    top = torch.argmax(confidences, 1)
    labelled = positives.any(1)
    result = {}
    for scene in sorted(set(scenes)):
        rows = torch.tensor([s == scene for s in scenes]) & labelled
        if not rows.any():
            continue
        named = top[rows]
        hits = positives[rows][torch.arange(len(named)), named].float().mean().item()
        most = int(torch.bincount(named, minlength=len(words)).argmax())  # ties: the lower index
        result[scene] = {"top1": round(hits, 4), "samples": int(rows.sum()), "most_named": words[most]}
    return result


def object_noun_metrics(confidences, positives, words, frame_scenes, scenes_file=None):
    """What the person handles: on the frames of clips whose scene uses an object
    (config/scenes.yaml `objects`: phone, cup, cloth, broom, ...) that is a vocabulary noun,
    top-1 among the object nouns alone (a hit: the scene's own object, in view in the frame),
    against always naming the most frequent one, with mAP and R-precision over the object nouns.
    The plain noun top-1 is met by any noun that is always in view (the room's furniture); this
    one is not. frame_scenes: each row's scene."""
    from bala.scenes import SCENES_FILE, load_scenes
    scene_objects = {name: set(s.get("objects") or ()) for name, s in load_scenes(scenes_file or SCENES_FILE).items()}
    objects = sorted(set().union(*scene_objects.values()) & set(words))
    rows = [i for i, scene in enumerate(frame_scenes) if scene_objects.get(scene, set()) & set(objects)]
    if not objects or not rows:
        return {}
    columns = [words.index(w) for w in objects]
    handled = torch.tensor([[w in scene_objects[frame_scenes[i]] for w in objects] for i in rows])
    truth = positives[rows][:, columns] & handled
    result = top1_metrics("noun_object", confidences[rows][:, columns], truth, int(torch.argmax(truth.sum(0))))
    result["noun_object_words"] = objects
    return result


def top1_metrics(kind, confidences, positives, majority_index):
    """Top-1 accuracy (the most confident word describes the sample) with the constant-word baseline
    (always the word with the most pretraining samples), and two ranking metrics a constant word
    cannot game: mean average precision per word, and R-precision per sample."""
    has_label = positives.any(1)
    confidences, positives = confidences[has_label], positives[has_label]
    top = torch.argmax(confidences, 1)
    empty = not len(top)
    top1 = float("nan") if empty else positives[torch.arange(len(top)), top].float().mean().item()
    majority = float("nan") if empty else positives[:, majority_index].float().mean().item()
    return {"%s_top1" % kind: round(top1, 4), "%s_top1_majority_baseline" % kind: round(majority, 4),
            "%s_map" % kind: round(average_precision(confidences, positives), 4),
            "%s_rprecision" % kind: round(float("nan") if empty else r_precision(confidences, positives), 4),
            "%s_samples" % kind: int(len(top)), "%s_unlabelled_samples" % kind: int((~has_label).sum())}


def parse_args(argv=None):
    defaults = PretrainConfig(corpus="", heldout="")
    parser = argparse.ArgumentParser(prog="pretrain", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--corpus", required=True, help="pretraining corpus folder (bala-corpus/1)")
    parser.add_argument("--heldout", required=True, help="held-out corpus folder (disjoint seeds)")
    parser.add_argument("--out", default=defaults.out, help="output model folder (default %(default)s)")
    parser.add_argument("--work", default=defaults.work, help="checkpoints and caches (default %(default)s)")
    parser.add_argument("--name", default=defaults.name, help="model set name in the manifest")
    parser.add_argument("--seed", type=int, default=defaults.seed)
    parser.add_argument("--threads", type=int, default=defaults.threads, help="CPU threads (default %(default)s)")
    parser.add_argument("--lstm-threads", type=int, default=defaults.lstm_threads,
                        help="CPU threads while training the LSTM (default %(default)s)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bars")
    parser.add_argument("--variant", default=defaults.variant, choices=sorted(cnn_module.VARIANTS))
    parser.add_argument("--cnn-weights", default="", help="use this CNN file (e.g. from import_alexnet) instead of training")
    parser.add_argument("--cnn-corpus", default="",
                        help="train the CNN on this corpus' frames (default: the pretraining corpus)")
    parser.add_argument("--cnn-epochs", type=int, default=defaults.cnn_epochs)
    parser.add_argument("--cnn-pool-per-clip", type=int, default=defaults.cnn_pool_per_clip)
    parser.add_argument("--cnn-frames-per-clip", type=int, default=defaults.cnn_frames_per_clip)
    parser.add_argument("--cnn-batch", type=int, default=defaults.cnn_batch)
    parser.add_argument("--cnn-lr", type=float, default=defaults.cnn_lr)
    parser.add_argument("--cnn-colour-jitter", type=float, default=defaults.cnn_colour_jitter,
                        help="colour augmentation of the CNN's training frames, 0-1 (default %(default)s: none)")
    parser.add_argument("--min-visible", type=float, default=defaults.min_visible)
    parser.add_argument("--no-cnn-action-targets", action="store_true",
                        help="train the CNN's temporary head on nouns in view only (no caption verbs)")
    parser.add_argument("--cnn-scene-weight", type=float, default=defaults.cnn_scene_weight,
                        help="weight of a temporary scene head's loss in CNN training (0: nouns and verbs only; "
                             "default %(default)s)")
    parser.add_argument("--window", type=int, default=defaults.lstm_window, help="LSTM window, frames")
    parser.add_argument("--lstm-epochs", type=int, default=defaults.lstm_epochs)
    parser.add_argument("--lstm-windows-per-clip", type=int, default=defaults.lstm_windows_per_clip)
    parser.add_argument("--lstm-batch", type=int, default=defaults.lstm_batch)
    parser.add_argument("--lstm-lr", type=float, default=defaults.lstm_lr)
    parser.add_argument("--lstm-input-dropout", type=float, default=defaults.lstm_input_dropout,
                        help="fraction of noun-vector dimensions dropped per training window (default %(default)s)")
    parser.add_argument("--lstm-motion", action="store_true",
                        help="each LSTM step also sees the noun vector's change since the previous frame")
    parser.add_argument("--lstm-baseline-frames", type=int, default=defaults.lstm_baseline_frames,
                        help="the LSTM sees noun vectors minus their running mean over about this many frames "
                             "(default %(default)s; 0: none)")
    parser.add_argument("--no-lstm-stream-starts", action="store_true",
                        help="train the LSTM on running baselines from each clip's own first frame only "
                             "(default: also after the end of another clip, as in a stream)")
    parser.add_argument("--lstm-scene-weight", type=float, default=defaults.lstm_scene_weight,
                        help="weight of a temporary scene head's loss in LSTM training (0: verbs only; "
                             "default %(default)s)")
    parser.add_argument("--verb-directions", type=int, default=defaults.verb_directions,
                        help="directions per verb fitted to tell its windows from the others (0: the mean "
                             "prototype; default %(default)s)")
    parser.add_argument("--noun-directions", type=int, default=defaults.noun_directions,
                        help="the same for nouns (default %(default)s)")
    parser.add_argument("--verb-neighbours", type=int, default=defaults.verb_neighbours,
                        help="read verbs out by the vote of this many nearest pretraining windows (0: by the "
                             "fitted directions; default %(default)s)")
    parser.add_argument("--verb-neighbour-stride", type=int, default=defaults.verb_neighbour_stride,
                        help="every n-th pretraining window votes (default %(default)s)")
    parser.add_argument("--min-word-clips", type=int, default=defaults.min_word_clips)
    parser.add_argument("--store-dtype", default=defaults.store_dtype, choices=["float32", "float16"])
    parser.add_argument("--scene-types", default=defaults.scene_types,
                        help="the scene-type split; the pretraining corpus may hold familiar types only "
                             "(default %(default)s)")
    parser.add_argument("--record-command", action="append", default=[],
                        help="a command that made the corpora, recorded in the manifest (repeatable)")
    args = parser.parse_args(argv)
    return PretrainConfig(corpus=args.corpus, heldout=args.heldout, out=args.out, work=args.work, name=args.name,
                          seed=args.seed, threads=args.threads, lstm_threads=args.lstm_threads,
                          progress=not args.no_progress, variant=args.variant,
                          cnn_weights=args.cnn_weights, cnn_corpus=args.cnn_corpus, cnn_epochs=args.cnn_epochs,
                          cnn_pool_per_clip=args.cnn_pool_per_clip, cnn_frames_per_clip=args.cnn_frames_per_clip,
                          cnn_batch=args.cnn_batch, cnn_lr=args.cnn_lr,
                          cnn_colour_jitter=args.cnn_colour_jitter, min_visible=args.min_visible,
                          cnn_action_targets=not args.no_cnn_action_targets,
                          cnn_scene_weight=args.cnn_scene_weight,
                          lstm_window=args.window, lstm_epochs=args.lstm_epochs,
                          lstm_windows_per_clip=args.lstm_windows_per_clip, lstm_batch=args.lstm_batch,
                          lstm_lr=args.lstm_lr, lstm_motion=args.lstm_motion,
                          lstm_baseline_frames=args.lstm_baseline_frames,
                          lstm_stream_starts=not args.no_lstm_stream_starts,
                          lstm_scene_weight=args.lstm_scene_weight,
                          verb_directions=args.verb_directions, noun_directions=args.noun_directions,
                          verb_neighbours=args.verb_neighbours, verb_neighbour_stride=args.verb_neighbour_stride,
                          lstm_input_dropout=args.lstm_input_dropout, min_word_clips=args.min_word_clips,
                          store_dtype=args.store_dtype, scene_types=args.scene_types,
                          commands=tuple(args.record_command))


def run(config):
    _log(set_threads(config.threads))
    path, manifest = Pretrainer(config).run()
    return path, manifest


def main(argv=None):
    config = parse_args(argv)
    try:
        path, manifest = run(config)
    except (PretrainError, CorpusError, model_files.ModelFileError) as error:
        _log("error: %s" % error)
        return 2
    metrics = manifest["metrics"]
    print("held-out: noun top-1 %.4f (constant-word baseline %.4f, mAP %.4f, %d frames); "
          "verb top-1 %.4f per window (baseline %.4f), %.4f at clip end (%d windows)" % (
              metrics["noun_top1"], metrics["noun_top1_majority_baseline"], metrics["noun_map"],
              metrics["noun_samples"], metrics["verb_top1"], metrics["verb_top1_majority_baseline"],
              metrics["verb_clip_end_top1"], metrics["verb_samples"]))
    for scene, row in metrics.get("verb_top1_by_scene", {}).items():
        print("  %-16s verb top-1 %.3f over %4d windows, most named: %s" % (scene, row["top1"], row["samples"],
                                                                          row["most_named"]))
    print("wrote %s (%d files, %.1f MB) in %.0f s" % (path, len(manifest["files"]), manifest["total_bytes"] / 1e6,
                                                     manifest["timing"]["total_s"]))
    return 0
