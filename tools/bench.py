"""Runs bala's benchmarks and merges their JSON outputs into one file.

Each benchmark is a command that prints one JSON object (its last line that parses as a
JSON object is used). Results are merged into --out (default results/bench.json): keys a
run produces replace the old ones, other keys are kept, so benchmarks can be run alone
(`--only NAME`). A table of the numbers is printed at the end.

Usage: /usr/bin/python3 tools/bench.py [--out results/bench.json] [--only NAME ...]
"""
import argparse
import json
import os
import platform
import shlex
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

# name -> command (run in the repository root, in the sourced workspace environment).
# Keep each benchmark short (under a minute or two) on the 2-core reference machine.
BENCHMARKS = {
    "export_fps": "/usr/bin/python3 test/bench/bench_export.py 2",
    "frame_capture": "rosrun bala bench_frame_capture 500",
    "knowledge_graph": "/usr/bin/python3 test/bench/bench_knowledge_graph.py",
    "q_learner": "rosrun bala bench_q_learner 200 build/ros_home",
    "standin": "rosrun bala bench_standin",
    "perception": "rosrun bala bench_perception --threads 2",
}


def last_json_object(text):
    for line in reversed(text.strip().splitlines()):
        line = line.strip()
        if line.startswith("{"):
            try:
                value = json.loads(line)
            except ValueError:
                continue
            if isinstance(value, dict):
                return value
    return None


def run(name, command):
    start = time.time()
    proc = subprocess.run(command, shell=True, cwd=ROOT, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)
    values = last_json_object(proc.stdout)
    if proc.returncode != 0 or values is None:
        sys.stdout.write(proc.stdout[-3000:])
        raise SystemExit("bench: %s failed (exit %d, %s)" % (
            name, proc.returncode, "no JSON output" if values is None else "see output above"))
    print("bench: %-16s %5.1f s" % (name, time.time() - start))
    return values


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=os.path.join(ROOT, "results", "bench.json"))
    parser.add_argument("--only", nargs="*", default=None, help="benchmark names (default: all)")
    parser.add_argument("commands", nargs="*",
                        help="ad-hoc benchmark commands to run instead of the registered ones")
    args = parser.parse_args(argv)
    if args.commands:
        benchmarks = {"command%d" % i: c for i, c in enumerate(args.commands)}
    else:
        benchmarks = BENCHMARKS
    names = args.only or list(benchmarks)
    unknown = [n for n in names if n not in benchmarks]
    if unknown:
        parser.error("unknown benchmark(s) %s; known: %s" % (", ".join(unknown), ", ".join(benchmarks)))

    results = {}
    if os.path.exists(args.out):
        with open(args.out) as f:
            results = json.load(f)
    # Every benchmark must succeed before anything is written: a failure changes nothing.
    meta = results.setdefault("bench_meta", {})
    for name in names:
        values = run(name, benchmarks[name])
        results.update(values)
        for key in values:
            meta[key] = {"benchmark": name, "command": benchmarks[name], "date": time.strftime("%Y-%m-%d")}
    results["machine"] = {"cpu": _cpu_model(), "cores": os.cpu_count(), "python": platform.python_version(),
                          "date": time.strftime("%Y-%m-%d")}
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(results, f, indent=2, sort_keys=True)
        f.write("\n")
    width = max(len(k) for k in results)
    for key in sorted(results):
        if key not in ("machine", "bench_meta"):
            print("%-*s  %s" % (width, key, results[key]))
    print("bench: wrote %s" % os.path.relpath(args.out, os.getcwd()))


def _cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


if __name__ == "__main__":
    main()
