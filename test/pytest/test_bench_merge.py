"""tools/bench.py runs a list of benchmark commands and merges their JSON outputs."""
import json
import os
import subprocess
import sys

BENCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools", "bench.py")


def run(tmp_path, lines, *extra):
    listing = tmp_path / "benchmarks.txt"
    listing.write_text("\n".join(lines) + "\n")
    out = tmp_path / "bench.json"
    proc = subprocess.run([sys.executable, BENCH, "--list", str(listing), "--out", str(out)] + list(extra),
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    return proc, out


def test_merges_the_last_json_line_of_each_command_and_keeps_old_keys(tmp_path):
    (tmp_path / "bench.json").write_text(json.dumps({"old_key": 1, "a_ms": 99}))
    proc, out = run(tmp_path, ["# a comment", "echo warming up; echo '{\"a_ms\": 2.5}'", "echo '{\"b\": 3}'  # trailing"])
    assert proc.returncode == 0, proc.stderr
    assert json.loads(out.read_text()) == {"old_key": 1, "a_ms": 2.5, "b": 3}


def test_a_failing_benchmark_is_reported_and_the_others_still_merge(tmp_path):
    proc, out = run(tmp_path, ["echo '{\"a\": 1}'", "false", "echo no json here"])
    assert proc.returncode == 1
    assert "FAILED false" in proc.stderr and "no JSON object" in proc.stderr
    assert json.loads(out.read_text()) == {"a": 1}


def test_only_selects_commands(tmp_path):
    proc, out = run(tmp_path, ["echo '{\"a\": 1}'", "echo '{\"b\": 2}'"], "--only", "\"b\"")
    assert proc.returncode == 0, proc.stderr
    assert json.loads(out.read_text()) == {"b": 2}
