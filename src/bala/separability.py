"""Are the stand-in's scenes trivially separable? A 1-nearest-neighbour classifier on raw,
downscaled pixels of single frames, trained on clips of some seeds and tested on clips of
disjoint seeds, over all scenes (issue 4). Also draws a contact sheet: frames of every scene.

A high accuracy would mean a scene is told by its look alone (where the person stands, what
is on the table), so learning curves built on the stand-in would mean little.
"""
import argparse
import json
import sys

import numpy as np

from bala import corpus_export


def _source(variations):
    from bala import _standin
    return _standin.ClipSource(corpus_export.WORLD_FILE, corpus_export.URDF_FILE, corpus_export.SCENES_FILE,
                               variations)


def downscale(frames, side):
    """[T, H, W, 3] uint8 -> [T, side*side*3] float32 (area average)."""
    import cv2
    return np.stack([cv2.resize(f, (side, side), interpolation=cv2.INTER_AREA).reshape(-1)
                     for f in frames]).astype(np.float32)


def clip_features(source, scene, seed, rate_hz, size, side):
    result = source.render(scene, seed, rate_hz, size, size)
    frames = result["frames"]
    return downscale(frames, side), frames


def nearest_neighbour_accuracy(train_x, train_y, test_x, test_y):
    """Fraction of test rows whose nearest training row (Euclidean) has the same label."""
    train_sq = (train_x ** 2).sum(1)
    correct = 0
    for start in range(0, len(test_x), 256):
        block = test_x[start:start + 256]
        d = train_sq[None, :] - 2.0 * block @ train_x.T
        nearest = d.argmin(1)
        correct += int((train_y[nearest] == test_y[start:start + 256]).sum())
    return correct / float(len(test_x))


def run(train_seeds, test_seeds, rate_hz=2.0, size=64, side=16, variations=corpus_export.VARIATIONS_FILE,
        scenes=None, sheet=None, sheet_frames=5, progress=True):
    """Returns {"accuracy", "chance", "train_frames", "test_frames", "per_scene": {scene: acc}}."""
    if set(train_seeds) & set(test_seeds):
        raise ValueError("train and test seeds must be disjoint")
    source = _source(variations)
    scenes = scenes or source.scenes()
    xs, ys, txs, tys = [], [], [], []
    sheet_rows = []
    jobs = [(i, s, seed, True) for i, s in enumerate(scenes) for seed in train_seeds]
    jobs += [(i, s, seed, False) for i, s in enumerate(scenes) for seed in test_seeds]
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(jobs), unit="clip", desc="separability")
    for label, scene, seed, train in jobs:
        feats, frames = clip_features(source, scene, seed, rate_hz, size, side)
        (xs if train else txs).append(feats)
        (ys if train else tys).append(np.full(len(feats), label))
        if sheet and not train and seed == test_seeds[0]:
            picks = np.linspace(0, len(frames) - 1, sheet_frames).round().astype(int)
            sheet_rows.append((scene, frames[picks]))
        if bar:
            bar.update(1)
    if bar:
        bar.close()
    train_x, train_y = np.concatenate(xs), np.concatenate(ys)
    test_x, test_y = np.concatenate(txs), np.concatenate(tys)
    accuracy = nearest_neighbour_accuracy(train_x, train_y, test_x, test_y)
    per_scene = {}
    for label, scene in enumerate(scenes):
        mask = test_y == label
        per_scene[scene] = round(nearest_neighbour_accuracy(train_x, train_y, test_x[mask], test_y[mask]), 3)
    if sheet:
        write_contact_sheet(sheet, sheet_rows)
    return {"accuracy": round(accuracy, 4), "chance": round(1.0 / len(scenes), 4), "scenes": len(scenes),
            "train_frames": int(len(train_x)), "test_frames": int(len(test_x)), "train_seeds": list(train_seeds),
            "test_seeds": list(test_seeds), "pixels": "%dx%dx3" % (side, side), "rate_hz": rate_hz,
            "per_scene": per_scene}


def write_contact_sheet(path, rows):
    """rows: [(scene, frames [K, H, W, 3])] -> one PNG, a row per scene with its name."""
    import cv2
    label_w = 150
    tiles = []
    for scene, frames in rows:
        strip = np.concatenate(list(frames), axis=1)
        label = np.full((strip.shape[0], label_w, 3), 255, np.uint8)
        cv2.putText(label, scene, (4, strip.shape[0] // 2 + 5), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1,
                    cv2.LINE_AA)
        tiles.append(np.concatenate([label, strip], axis=1))
    sheet = np.concatenate(tiles, axis=0)
    cv2.imwrite(path, cv2.cvtColor(sheet, cv2.COLOR_RGB2BGR))


def seed_range(text):
    first, last = text.split(":")
    return list(range(int(first), int(last)))


def main(argv=None):
    """Nearest-neighbour baseline on raw downscaled pixels of single stand-in frames (scripts/check_separability)."""
    parser = argparse.ArgumentParser(prog="check_separability", description=main.__doc__.split("\n")[0])
    parser.add_argument("--train-seeds", type=seed_range, default=seed_range("300000:300003"),
                        help="FIRST:END (end excluded) seeds of the training clips, per scene")
    parser.add_argument("--test-seeds", type=seed_range, default=seed_range("300100:300102"),
                        help="FIRST:END seeds of the test clips, per scene (disjoint from training)")
    parser.add_argument("--rate", type=float, default=2.0, help="frames per second sampled from each clip")
    parser.add_argument("--size", type=int, default=64, help="rendered frame size (pixels)")
    parser.add_argument("--side", type=int, default=16, help="downscaled side the classifier sees (pixels)")
    parser.add_argument("--variations", default=corpus_export.VARIATIONS_FILE)
    parser.add_argument("--sheet", help="write a contact sheet PNG (frames of every scene, first test seed)")
    args = parser.parse_args(argv)
    try:
        result = run(args.train_seeds, args.test_seeds, args.rate, args.size, args.side,
                     args.variations, sheet=args.sheet)
    except ValueError as e:
        print("check_separability: %s" % e, file=sys.stderr)
        return 2
    print(json.dumps(result, sort_keys=True))
    return 0
