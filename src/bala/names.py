"""Scene names: the one rule for what a user or a teacher may call a scene."""
import re

MAX_SCENE_NAME = 64
_SCENE_NAME_RE = re.compile(r"^[a-z0-9_ ]+$")


def scene_name_problem(name):
    """Why name is not a valid scene name, or None if it is.

    Valid names have 1 to 64 characters from [a-z0-9_ ] and are not only spaces."""
    if not isinstance(name, str):
        return "scene name must be a string"
    if not name.strip():
        return "scene name is empty"
    if len(name) > MAX_SCENE_NAME:
        return "scene name has %d characters, at most %d are allowed" % (len(name), MAX_SCENE_NAME)
    if not _SCENE_NAME_RE.match(name):
        bad = sorted(set(c for c in name if not re.match(r"[a-z0-9_ ]", c)))
        return "scene name %r has characters outside [a-z0-9_ ]: %s" % (name, " ".join(repr(c) for c in bad))
    return None


def normalize_scene_name(text):
    """A person's words to a scene name: lowercase, trimmed, inner spaces to underscores
    ("Wipe the Table " -> "wipe_the_table"). The result still needs scene_name_problem()."""
    return "_".join(text.strip().lower().split())
