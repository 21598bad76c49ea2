"""What made an evaluation's figures: the code's commit, the corpora, the files it read.

Every results file records these (doc/evaluation.md, "Provenance"), so a figure can be tied
to the code, models, settings and data that produced it."""
import hashlib
import json
import os
import subprocess

from bala.perception.model_files import file_sha256 as model_file_sha256
from bala.scenes import PACKAGE_ROOT

# Paths whose changes do not make the code dirty: the evaluation writes its results there.
OUTPUT_PATHS = ("results/",)


def file_sha256(path):
    """The sha256 of a file's bytes, or None when it cannot be read."""
    try:
        return model_file_sha256(path)
    except OSError:
        return None


def git_state(root=PACKAGE_ROOT):
    """{"commit": sha or None, "dirty": bool or None}: the checkout the code runs from. Dirty means a
    tracked file differs from the commit (results/ excepted); None when root is not a git checkout."""
    def git(*args):
        return subprocess.run(("git", "-C", root) + args, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              universal_newlines=True, check=True).stdout
    try:
        commit = git("rev-parse", "HEAD").strip()
        changed = [line[3:] for line in git("status", "--porcelain", "--untracked-files=no").splitlines()]
    except (OSError, subprocess.CalledProcessError):
        return {"commit": None, "dirty": None}
    return {"commit": commit, "dirty": any(not path.startswith(OUTPUT_PATHS) for path in changed)}


def corpus_identity(corpus):
    """A corpus as the results name it: its folder, the sha256 of its index.json (which lists every
    clip with its seed and the variations file with its hash), the clip count and seed range."""
    seeds = [c.seed for c in corpus.clips if c.seed is not None]
    return {"root": corpus.root, "index_sha256": corpus.sha256(), "clips": len(corpus.clips),
            "seeds": [min(seeds), max(seeds)] if seeds else None,
            "appearance": corpus.index.get("appearance", "per clip"),
            "variations": corpus.index.get("variations"),
            "variations_sha256": corpus.index.get("variations_sha256")}


def variations_identity(path):
    """{"file": path, "sha256": ...} of a variations file (relative paths are read from the package)."""
    if not path:
        return None
    full = path if os.path.isabs(path) else os.path.join(PACKAGE_ROOT, path)
    return {"file": path, "sha256": file_sha256(full)}


def stable_hash(value):
    """A short hash of a JSON-able value (sorted keys)."""
    return hashlib.sha256(json.dumps(value, sort_keys=True, default=str).encode()).hexdigest()[:16]
