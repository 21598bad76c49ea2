"""Offline exporter of the stand-in's clip corpus (format ``bala-corpus/1``, doc/corpus_format.md).

Each clip is rendered in-process by the C++ clip renderer (module ``bala._standin``: the
person performing the scene in its own Bullet world, filmed by the robot's head camera), in
``jobs`` worker processes (one world per process and clip), and written as
``clips/<id>/frames.npz`` (np.savez, key "frames", uint8 [T, H, W, 3] RGB) and
``clips/<id>/meta.json``; ``index.json`` lists every clip with the seed range and the
variations file. No ROS master is needed.
"""
import argparse
import hashlib
import json
import multiprocessing
import os
import sys
import time

import numpy as np

from bala.scenes import PACKAGE_ROOT, SCENE_TYPES_FILE, SCENES_FILE, VARIATIONS_FILE, load_scene_types

WORLD_FILE = os.path.join(PACKAGE_ROOT, "config", "standin_world.yaml")
URDF_FILE = os.path.join(PACKAGE_ROOT, "urdf", "baxter_standin.urdf")
FORMAT = "bala-corpus/1"


class ExportError(RuntimeError):
    """Bad arguments or an output folder that must not be overwritten."""


def plan_clips(scenes, clips_per_scene, first_seed, shared_appearance=False, world_seed=None):
    """[(scene, seed, appearance seed)]: clip k of scene i gets seed first_seed + i * clips_per_scene + k,
    so that every clip of the corpus has its own seed in [first_seed, first_seed + N - 1].

    Its appearance (person, lighting, camera, object colours and placement, image noise) comes from its
    own seed, or with shared_appearance from first_seed + k: clip k of every scene is the same
    person in the same room, as in an action dataset where each subject performs every action.
    Why: with a look of its own per clip, a look names its scene in the training clips, and a
    network trained on them can learn who and where instead of what is done.

    world_seed: every clip gets the look of that seed: one person in one room filmed by one
    camera, as a robot's own stream is. Played back to back, such clips have no jump in the
    picture where one ends and the next begins (a cue a real camera does not give). The person
    still starts each clip where its own seed puts them (export_corpus: start_from_seed), as in
    every performance of the live stream."""
    if shared_appearance and world_seed is not None:
        raise ExportError("shared appearance and one world exclude each other")
    plan = []
    for i, scene in enumerate(scenes):
        for k in range(clips_per_scene):
            seed = first_seed + i * clips_per_scene + k
            look = world_seed if world_seed is not None else first_seed + k if shared_appearance else seed
            plan.append((scene, seed, look))
    return plan


def appearance_mode(shared_appearance=False, world_seed=None):
    """The index's "appearance": "per clip", "shared" or "one world"."""
    return "one world" if world_seed is not None else "shared" if shared_appearance else "per clip"


_source = None
_settings = None


def _init_worker(settings):
    global _source, _settings
    from bala import _standin  # built C++ module (make build)
    _settings = settings
    _source = _standin.ClipSource(settings["world"], settings["urdf"], settings["scenes_file"],
                                  settings["variations"])


def _render_one(job):
    scene, seed, appearance_seed = job
    s = _settings
    result = _source.render(scene, seed, s["rate_hz"], s["width"], s["height"], appearance_seed,
                            s["start_from_seed"])
    meta = result["meta"]
    clip_dir = os.path.join(s["out"], "clips", meta["id"])
    os.makedirs(clip_dir, exist_ok=True)
    frames = result["frames"]
    # Stored, not deflated: the frames carry sensor noise, so deflate saves only about a fifth of
    # the size and packs many times slower, which would halve the exporter's speed.
    np.savez(os.path.join(clip_dir, "frames.npz"), frames=frames)
    meta["script_errors"] = list(result["errors"])
    with open(os.path.join(clip_dir, "meta.json"), "w") as f:
        json.dump(meta, f)
    return {"id": meta["id"], "scene": scene, "seed": seed, "appearance_seed": appearance_seed,
            "path": "clips/" + meta["id"],
            "frames": int(frames.shape[0]), "captions": meta["captions"],
            "errors": len(result["errors"])}


def export_corpus(out, scenes=None, clips_per_scene=1, first_seed=0, rate_hz=10.0, size=227,
                  variations=VARIATIONS_FILE, jobs=2, overwrite=False, progress=True,
                  world=WORLD_FILE, urdf=URDF_FILE, scenes_file=SCENES_FILE, shared_appearance=False, append=False,
                  scene_group=None, world_seed=None):
    """Renders the corpus into `out`; returns the index (also written to out/index.json).

    append: add the clips to the stand-in corpus already in `out` (same frame size, rate,
    variations file and appearance mode; seeds that no clip there has). Its index then lists
    both, with the hull of both seed ranges (what the disjointness checks compare: never less).
    scene_group: the scene-type group the scenes are (scene_selection), recorded as "scene_types"."""
    if clips_per_scene < 1 or size < 16 or not rate_hz > 0 or jobs < 1:
        raise ExportError("clips-per-scene >= 1, size >= 16, rate > 0 and jobs >= 1 are required")
    if world_seed is not None and not 0 <= world_seed < 2 ** 32:
        raise ExportError("--world-seed must be in 0..2^32-1, got %d" % world_seed)
    if append and world_seed is not None:
        raise ExportError("--append and --world-seed exclude each other")
    earlier = _corpus_to_extend(out, rate_hz, size, variations, shared_appearance) if append else None
    if not append and os.path.isdir(out) and os.listdir(out) and not overwrite:
        raise ExportError("%s is not empty; choose an empty folder or pass --overwrite (or --append)" % out)
    for path in (world, urdf, scenes_file, variations):
        if not os.path.isfile(path):
            raise ExportError("no such file: %s" % path)
    from bala import _standin
    known = _standin.ClipSource(world, urdf, scenes_file, variations).scenes()
    scenes = list(known) if not scenes else list(scenes)
    unknown = [s for s in scenes if s not in known]
    if unknown:
        raise ExportError("unknown scene(s) %s; known: %s" % (", ".join(unknown), ", ".join(known)))
    os.makedirs(out, exist_ok=True)
    settings = {"world": os.path.abspath(world), "urdf": os.path.abspath(urdf),
                "scenes_file": os.path.abspath(scenes_file), "variations": os.path.abspath(variations),
                "rate_hz": float(rate_hz), "width": int(size), "height": int(size), "out": os.path.abspath(out),
                # One world: the look is the world's, the start pose the clip's own (as live).
                "start_from_seed": world_seed is not None}
    plan = plan_clips(scenes, clips_per_scene, first_seed, shared_appearance, world_seed)
    last_seed = first_seed + len(plan) - 1
    if earlier is not None:
        low, high = earlier["seed_range"]
        if first_seed <= high and last_seed >= low:
            raise ExportError("%s holds seeds %d-%d; the new clips' %d-%d overlap them (choose another --first-seed)"
                              % (out, low, high, first_seed, last_seed))
    start = time.time()
    clips = []
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(plan), unit="clip", desc="export")
    if jobs == 1:
        _init_worker(settings)
        results = map(_render_one, plan)
        pool = None
    else:
        # One World per process and clip. "fork": the workers see the very `bala` package
        # (and its compiled modules) the parent imported from the devel space.
        pool = multiprocessing.get_context("fork").Pool(jobs, _init_worker, (settings,))
        results = pool.imap(_render_one, plan)
    try:
        for entry in results:
            clips.append(entry)
            if bar:
                bar.update(1)
    finally:
        if pool:
            pool.close()
            pool.join()
        if bar:
            bar.close()
    elapsed = time.time() - start
    frames = sum(c["frames"] for c in clips)
    index = {
        "format": FORMAT, "source": "standin", "rate_hz": float(rate_hz), "width": int(size),
        "height": int(size), "variations": _package_relative(variations),
        "variations_sha256": _file_sha256(variations),  # the ranges' content: a file name alone can be edited
        "seed_range": [first_seed, last_seed], "scenes": scenes,
        "appearance": appearance_mode(shared_appearance, world_seed),
        "clips": [{k: c[k] for k in ("id", "scene", "seed", "appearance_seed", "path", "frames", "captions")}
                  for c in clips],
        "export": {"seconds": round(elapsed, 2), "frames": frames, "jobs": jobs,
                   "frames_per_second": round(frames / elapsed, 1) if elapsed > 0 else None,
                   "clips_with_script_errors": sum(1 for c in clips if c["errors"])},
    }
    if scene_group is not None:
        index["scene_types"] = dict(scene_group)
    if world_seed is not None:
        index["world_seed"] = int(world_seed)
        index["start_pose"] = "clip seed"
    if earlier is not None:
        if earlier.get("scene_types") != index.get("scene_types"):
            index.pop("scene_types", None)  # a mixed corpus is no single group
        index["clips"] = earlier["clips"] + index["clips"]
        index["scenes"] = list(earlier["scenes"]) + [s for s in scenes if s not in earlier["scenes"]]
        index["seed_range"] = [min(earlier["seed_range"][0], first_seed), max(earlier["seed_range"][1], last_seed)]
        index["earlier_exports"] = earlier.get("earlier_exports", []) + [
            dict(earlier.get("export", {}), seed_range=earlier["seed_range"])]
    # Written whole, then renamed: an interrupted export never leaves half an index behind.
    path = os.path.join(out, "index.json")
    with open(path + ".tmp", "w") as f:
        json.dump(index, f, indent=1)
    os.replace(path + ".tmp", path)
    return index


def scene_selection(text, scene_types_file=SCENE_TYPES_FILE):
    """--scenes -> (scene names or None for all, the scene-type group's record or None).
    "familiar" / "novel" name a group of the scene-type split; the record names the split file
    and its sha256, so a corpus says which world it was drawn from."""
    if text in ("familiar", "novel"):
        try:
            split = load_scene_types(scene_types_file)
        except (OSError, ValueError) as e:
            raise ExportError("--scenes %s: %s" % (text, e))
        return list(split[text]), {"group": text, "file": _package_relative(scene_types_file),
                                   "sha256": _file_sha256(scene_types_file)}
    if text == "all":
        return None, None
    return [s for s in text.split(",") if s], None


def _corpus_to_extend(out, rate_hz, size, variations, shared_appearance):
    """The index of the stand-in corpus in `out` that an --append export may extend, or ExportError."""
    path = os.path.join(out, "index.json")
    try:
        with open(path) as f:
            index = json.load(f)
    except (OSError, ValueError) as error:
        raise ExportError("--append: no readable corpus index at %s (%s)" % (path, error)) from None
    expected = {"format": FORMAT, "source": "standin", "rate_hz": float(rate_hz), "width": int(size),
                "height": int(size), "appearance": "shared" if shared_appearance else "per clip"}
    for key, value in expected.items():
        if index.get(key, "per clip" if key == "appearance" else None) != value:
            raise ExportError("--append: %s has %s %r, this export %r" % (path, key, index.get(key), value))
    if index.get("variations") != _package_relative(variations) or \
            index.get("variations_sha256", _file_sha256(variations)) != _file_sha256(variations):
        raise ExportError("--append: %s was rendered with variations %s, this export with %s"
                          % (path, index.get("variations"), _package_relative(variations)))
    return index


def _file_sha256(path):
    """A file's content hash (the variations file's: the feature cache and the results tell corpora
    apart by it; the scene-type split's)."""
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def _package_relative(path):
    """A config file as an index names it: relative to the package when inside it, else absolute."""
    path = os.path.abspath(path)
    return os.path.relpath(path, PACKAGE_ROOT) if path.startswith(PACKAGE_ROOT + os.sep) else path


def main(argv=None):
    """Renders the stand-in's captioned clip corpus (scripts/export_corpus)."""
    parser = argparse.ArgumentParser(prog="export_corpus", description=main.__doc__.split("\n")[0])
    parser.add_argument("--scenes", default="all",
                        help="comma-separated scene names, all (default), or familiar / novel: a group of the "
                             "scene-type split (config/scene_types.yaml)")
    parser.add_argument("--clips-per-scene", type=int, default=1)
    parser.add_argument("--first-seed", type=int, default=0,
                        help="seed of the first clip; clips get consecutive seeds (seed ranges: doc/evaluation.md, Splits)")
    parser.add_argument("--rate", type=float, default=10.0, help="stored frames per second (default 10)")
    parser.add_argument("--size", type=int, default=227, help="frame width and height in pixels (default 227)")
    parser.add_argument("--variations", default=VARIATIONS_FILE, help="variations file")
    parser.add_argument("--world", default=WORLD_FILE, help="stand-in world file")
    parser.add_argument("--out", required=True, help="output folder (must be empty unless --overwrite)")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--overwrite", action="store_true", help="write into a non-empty folder")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--append", action="store_true",
                        help="add these clips to the corpus in --out (same size, rate, variations, appearance; new seeds)")
    parser.add_argument("--world-seed", type=int, default=None,
                        help="every clip the look of this seed: one person, room and camera (a robot's own stream)")
    parser.add_argument("--shared-appearance", action="store_true",
                        help="clip k of every scene gets the look (person, objects, lighting, camera) of seed first-seed + k")
    args = parser.parse_args(argv)
    try:
        scenes, group = scene_selection(args.scenes)
        index = export_corpus(
            args.out, scenes, args.clips_per_scene, args.first_seed, args.rate, args.size, args.variations,
            args.jobs, args.overwrite, not args.no_progress, world=args.world,
            shared_appearance=args.shared_appearance, append=args.append, scene_group=group,
            world_seed=args.world_seed)
    except ExportError as e:
        print("export_corpus: %s" % e, file=sys.stderr)
        return 2
    print(json.dumps(dict(index["export"], clips=len(index["clips"]), out=args.out), sort_keys=True))
    return 0
