"""tools/bench.py: runs benchmark commands and merges their JSON results."""
import json
import os
import subprocess
import sys

BENCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "bench.py")


def run(*args):
    return subprocess.run([sys.executable, BENCH] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True)


def test_merges_results_and_keeps_other_keys(tmp_path):
    out = str(tmp_path / "results" / "bench.json")
    assert run("--out", out, "echo 'warming up'; echo '{\"a\": 1, \"b\": 2}'").returncode == 0
    assert run("--out", out, "echo '{\"b\": 3}'", "echo '{\"c\": 4.5}'").returncode == 0
    with open(out) as f:
        assert json.load(f) == {"a": 1, "b": 3, "c": 4.5}


def test_a_failing_command_is_reported_and_others_still_merge(tmp_path):
    out = str(tmp_path / "bench.json")
    result = run("--out", out, "exit 3", "echo 'no json here'", "echo '{\"ok\": true}'")
    assert result.returncode == 1
    assert result.stderr.count("FAILED") == 2
    with open(out) as f:
        assert json.load(f) == {"ok": True}
