"""tools/bench.py: merges the JSON objects that benchmark commands print; a failing command
or one without JSON leaves the output file as it was."""
import json
import os
import subprocess
import sys

import pytest

BENCH = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "bench.py")


def run(out, *commands):
    return subprocess.run([sys.executable, BENCH, "--out", str(out), *commands],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def test_merges_outputs_and_keeps_other_keys(tmp_path):
    out = tmp_path / "results" / "bench.json"
    proc = run(out, "echo '{\"a_ms\": 1.5}'", "echo noise; echo '{\"b_s\": 2, \"c\": 3}'")
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    assert (data["a_ms"], data["b_s"], data["c"]) == (1.5, 2, 3)
    assert data["bench_meta"]["b_s"]["command"].endswith("'{\"b_s\": 2, \"c\": 3}'")
    proc = run(out, "echo '{\"a_ms\": 9}'")  # rerun one benchmark: the others stay
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    assert (data["a_ms"], data["b_s"]) == (9, 2)


@pytest.mark.parametrize("command", ["false", "echo 'no json here'", "echo '[1, 2]'"])
def test_a_bad_command_changes_nothing(tmp_path, command):
    out = tmp_path / "bench.json"
    out.write_text('{"kept": 1}\n')
    proc = run(out, "echo '{\"new\": 2}'", command)
    assert proc.returncode != 0
    assert json.loads(out.read_text()) == {"kept": 1}
