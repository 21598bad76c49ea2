"""A small corpus of coloured moving shapes in the bala corpus format, for tests and benchmarks.

Four scenes; two nouns (a red box, a blue ball), in half of the clips over a brown table, two
motions each, so that the noun is visible in every single frame but the verb only in the motion
(box: slide vs drop; ball: roll vs bounce). Sizes, colours, speeds, positions, background and noise vary with the seed;
per-frame `visible` fractions are computed from the drawn masks, as the stand-in's exporter does.
Nothing here is used by the interactive learner; it only exercises pretraining code quickly.
"""
import numpy as np

from bala.perception.corpus import CorpusWriter

SCENES = {
    # captions: without a table, with a table
    "slide_box": {"noun": "box", "verb": "slide", "captions": (["a red box slides to the right"],
                                                               ["the box is sliding across the table"])},
    "drop_box": {"noun": "box", "verb": "drop", "captions": (["a box drops down"], ["the red box is dropping"
                                                                                   " onto a table"])},
    "roll_ball": {"noun": "ball", "verb": "roll", "captions": (["the ball is rolling"],
                                                               ["a blue ball rolls across the table"])},
    "bounce_ball": {"noun": "ball", "verb": "bounce", "captions": (["the blue ball is bouncing"],
                                                                   ["a ball bounces on the table"])},
}
SIZE = 227


def render_clip(scene, seed, frames=20, size=SIZE, rate_hz=10.0):
    """Returns (frames uint8 [T, size, size, 3], per-frame info list, captions) of one clip."""
    spec = SCENES[scene]
    rng = np.random.default_rng([seed, sorted(SCENES).index(scene)])
    yy, xx = np.mgrid[0:size, 0:size]
    background = rng.uniform(60, 140, 3)
    has_table = bool(rng.random() < 0.5)
    table_top = int(size * rng.uniform(0.72, 0.8)) if has_table else size
    table_colour = np.array([120, 80, 40]) + rng.uniform(-20, 20, 3)
    colour = (np.array([210, 40, 40]) if spec["noun"] == "box" else np.array([40, 60, 210])) + rng.uniform(-25, 25, 3)
    radius = rng.uniform(14, 24)
    speed = rng.uniform(0.7, 1.3)
    x0 = rng.uniform(0.1, 0.3) * size
    y_rest = table_top - radius
    phase0 = rng.uniform(0, 0.5)
    video = np.empty((frames, size, size, 3), np.uint8)
    info = []
    for t in range(frames):
        s = speed * t / max(frames - 1, 1)  # progress 0 .. ~1
        if spec["verb"] in ("slide", "roll"):
            cx, cy = x0 + s * 0.6 * size, y_rest
        elif spec["verb"] == "drop":
            cx, cy = x0 + 0.3 * size, radius + min(s, 1.0) * (y_rest - radius)
        else:  # bounce
            cx, cy = x0 + 0.3 * size, y_rest - abs(np.sin(np.pi * (2.5 * s + phase0))) * 0.45 * size
        image = np.empty((size, size, 3), np.float32)
        image[:] = background
        table = yy >= table_top
        image[table] = table_colour
        if spec["noun"] == "box":
            mask = (np.abs(xx - cx) <= radius) & (np.abs(yy - cy) <= radius)
        else:
            mask = (xx - cx) ** 2 + (yy - cy) ** 2 <= radius ** 2
        image[mask] = colour
        image += rng.standard_normal(image.shape, dtype=np.float32) * 6
        video[t] = np.clip(image, 0, 255).astype(np.uint8)
        total = float(size * size)
        info.append({"t": round(t / rate_hz, 6), "phase": "move",
                     "visible": {spec["noun"]: round(mask.sum() / total, 6),
                                 "table": round((table & ~mask).sum() / total, 6)}})
    return video, info, list(spec["captions"][int(has_table)])


def write_corpus(root, seeds, frames=20, scenes=None, size=SIZE, rate_hz=10.0):
    """Writes one clip per (scene, seed) into a corpus folder; returns the index path."""
    scenes = list(scenes or SCENES)
    writer = CorpusWriter(root, source="synthetic", rate_hz=rate_hz, width=size, height=size,
                          seed_range=[min(seeds), max(seeds)])
    for scene in scenes:
        for seed in seeds:
            video, info, captions = render_clip(scene, seed, frames, size, rate_hz)
            spec = SCENES[scene]
            writer.add_clip("%s-%06d" % (scene, seed), video, captions, scene=scene, seed=seed,
                            verbs=[spec["verb"]], nouns=[spec["noun"], "table"], frame_info=info)
    return writer.close()


def write_untrained_model_set(model_dir, seed=0, window=5, variant="bala",
                              nouns=("ball", "box", "table"), verbs=("bounce", "drop", "roll", "slide")):
    """A complete model set with randomly initialised weights and random prototypes, named
    'untrained': it exercises loading, the nodes and the benchmarks where no trained set exists.
    Its candidates mean nothing. Returns the manifest path."""
    import os

    import torch

    from bala.perception import model_files
    from bala.perception.cnn import NounCNN, OUTPUT_DIM
    from bala.perception.lstm import HIDDEN, VerbLSTM
    from bala.perception.vocabulary import Vocabulary

    os.makedirs(model_dir, exist_ok=True)
    torch.manual_seed(seed)
    cnn = NounCNN(variant).eval()
    lstm = VerbLSTM().eval()
    files = {"cnn": model_files.save_cnn(os.path.join(model_dir, "cnn.pt"), cnn)}
    files["lstm"] = model_files.save_lstm(os.path.join(model_dir, "lstm.pt"), lstm, window, files["cnn"]["sha256"])
    for part, kind, words, dim in (("nouns", "noun", nouns, OUTPUT_DIM), ("verbs", "verb", verbs, HIDDEN)):
        vocabulary = Vocabulary(kind, list(words), torch.rand(len(words), dim), torch.rand(dim) * 0.5,
                                torch.tensor([[4.0, 0.0]] * len(words)))
        files[part] = model_files.save_vocabulary(os.path.join(model_dir, part + ".pt"), vocabulary)
    manifest = {"format": model_files.MANIFEST_FORMAT, "name": "untrained", "files": files,
                "total_bytes": sum(f["bytes"] for f in files.values()),
                "cnn": {"variant": variant}, "lstm": {"window": window}, "metrics": {},
                "note": "random weights for tests and benchmarks; not a trained model"}
    return model_files.write_manifest(model_dir, manifest)
