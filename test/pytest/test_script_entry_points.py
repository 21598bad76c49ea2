"""The entry points in scripts/ run as the README shows them (`rosrun bala import_alexnet ...`,
`<node type="cnn_node">`): each runs Debian's Python (where rospy and torch are, not the pyenv
python3 on PATH) and stays a thin wrapper over a module in src/bala/. None is executable in
the source tree: catkin_install_python puts an executable relay of each into devel/lib/bala,
and with the package at the workspace root rosrun does not see that the two are one program:
it lists both and waits for a choice on stdin (measured: `rosrun bala export_corpus` failed that
way, non-interactively, when scripts/ was executable)."""
import ast
import os
import re

import pytest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SCRIPTS = sorted(os.listdir(os.path.join(ROOT, "scripts")))


def test_there_are_entry_points():
    assert "cnn_node" in SCRIPTS and "evaluate" in SCRIPTS


@pytest.mark.parametrize("name", SCRIPTS)
def test_entry_point_is_a_thin_wrapper_that_rosrun_finds_once(name):
    path = os.path.join(ROOT, "scripts", name)
    assert not os.access(path, os.X_OK), "scripts/%s is executable: rosrun would find it twice" % name
    with open(path) as f:
        text = f.read()
    assert text.startswith("#!/usr/bin/python3\n"), "scripts/%s must start with #!/usr/bin/python3" % name
    assert re.search(r"^from bala[.\w]* import ", text, re.M), "scripts/%s imports nothing from bala" % name
    body = ast.parse(text).body
    docstring = body[0].end_lineno if body and isinstance(body[0], ast.Expr) else 0
    code = [line for line in text.splitlines()[docstring:] if line.strip() and not line.lstrip().startswith("#")]
    assert len(code) <= 12, "scripts/%s has %d lines of code: move the logic into src/bala/" % (name, len(code))
