"""The stand-in's scenes from Python: names, verb and noun lemmas, and clip captions.

Scenes live in config/scenes.yaml (format in doc/standin.md, "Scene file format").
Captions are generated in C++ (bala::person::CaptionGenerator), so the exporter, the node and
Python agree on them: the offline exporter stores them in each clip's meta.json, and
``clip_captions`` asks the ``person_scenes`` tool for the captions of any (scene, seed).
"""
import json
import os
import subprocess

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))


def _package_root():
    """The source tree (devel space) or, when installed, the package's share folder."""
    source = os.path.dirname(os.path.dirname(HERE))
    if os.path.isfile(os.path.join(source, "config", "scenes.yaml")):
        return source
    try:
        import rospkg
        return rospkg.RosPack().get_path("bala")
    except Exception:  # rospkg missing or package not on ROS_PACKAGE_PATH
        return source


PACKAGE_ROOT = _package_root()
SCENES_FILE = os.path.join(PACKAGE_ROOT, "config", "scenes.yaml")
VARIATIONS_FILE = os.path.join(PACKAGE_ROOT, "config", "variations.yaml")
SCENE_TYPES_FILE = os.path.join(PACKAGE_ROOT, "config", "scene_types.yaml")


class PersonScenesNotFound(RuntimeError):
    """Raised when the person_scenes executable has not been built (make build)."""


def load_scenes(path=SCENES_FILE):
    """{scene name: {"verbs": [...], "nouns": [...], "objects": [...], "description": str}}."""
    with open(path) as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or data.get("format") != "bala-scenes/1":
        raise ValueError("%s: not a bala-scenes/1 file" % path)
    scenes = {}
    for scene in data["scenes"]:
        scenes[scene["name"]] = {
            "verbs": list(scene["verbs"]), "nouns": list(scene["nouns"]),
            "objects": list(scene.get("objects", [])), "description": scene.get("description", "")}
    return scenes


def load_scene_types(path=SCENE_TYPES_FILE, scenes_file=SCENES_FILE):
    """The fixed split of the scene types (config/scene_types.yaml): {"familiar": [names],
    "novel": [names], "reasons": {novel name: why}}. Refuses a split that does not cover every
    scene of scenes_file exactly once."""
    with open(path) as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict) or data.get("format") != "bala-scene-types/1":
        raise ValueError("%s: not a bala-scene-types/1 file" % path)
    novel, familiar = data.get("novel") or {}, data.get("familiar") or []
    if not isinstance(novel, dict) or not isinstance(familiar, list):
        raise ValueError("%s: novel is a map of scene to reason, familiar a list of scenes" % path)
    known = set(load_scenes(scenes_file))
    both = set(novel) & set(familiar)
    unknown = (set(novel) | set(familiar)) - known
    missing = known - set(novel) - set(familiar)
    if both or unknown or missing or len(familiar) != len(set(familiar)):
        raise ValueError("%s: every scene of %s must be novel or familiar exactly once (in both: %s; unknown: %s; "
                         "in neither: %s)" % (path, scenes_file, sorted(both), sorted(unknown), sorted(missing)))
    return {"familiar": list(familiar), "novel": list(novel), "reasons": {k: str(v) for k, v in novel.items()}}


def subject_nouns(path=SCENES_FILE):
    """Lemmas of the words captions use for the person ("man", "woman", "shirt", ...)."""
    with open(path) as f:
        return list(yaml.safe_load(f)["subjects"]["nouns"])


def person_scenes_binary():
    """Path of the person_scenes executable: $BALA_PERSON_SCENES, else the catkin workspace's."""
    explicit = os.environ.get("BALA_PERSON_SCENES")
    if explicit:
        return explicit
    try:
        from catkin.find_in_workspaces import find_in_workspaces
        found = find_in_workspaces(["libexec"], project="bala", path="person_scenes", first_match_only=True)
    except ImportError:
        found = []
    if not found:
        candidate = os.path.join(PACKAGE_ROOT, ".ws", "devel", "lib", "bala", "person_scenes")
        found = [candidate] if os.access(candidate, os.X_OK) else []
    if not found:
        raise PersonScenesNotFound("person_scenes is not built: run `make build` (or set BALA_PERSON_SCENES)")
    return found[0]


def clip_captions(scene, seed, count=0, scenes_file=SCENES_FILE, variations_file=VARIATIONS_FILE):
    """The captions of clip (scene, seed) as the exporter stores them, with the scene's words.

    Returns {"scene", "seed", "clip_id", "variant", "verbs", "nouns", "subject_nouns", "captions"}."""
    command = [person_scenes_binary(), "--scenes", scenes_file, "--variations", variations_file,
               "captions", scene, str(int(seed))]
    if count:
        command.append(str(int(count)))
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if result.returncode != 0:
        raise ValueError("person_scenes captions %s %s failed: %s" % (scene, seed, result.stderr.strip()))
    return json.loads(result.stdout)
