#!/usr/bin/python3
"""Runs the project's benchmarks and merges their results into one JSON file.

Each benchmark is a shell command (one per line of the list file, '#' starts a comment)
that prints a JSON object as the last non-empty line of its stdout. The keys of every
object are merged into --out, keeping keys that other benchmarks wrote before, so that
benchmarks can be run one at a time (--only SUBSTRING) without losing the others.

    tools/bench.py --list tools/benchmarks.txt --out results/bench.json [--only bench_standin]
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import time


def read_commands(path):
    commands = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                commands.append(line)
    return commands


def last_json_object(text):
    for line in reversed(text.strip().splitlines()):
        line = line.strip()
        if line.startswith("{"):
            return json.loads(line)
    raise ValueError("no JSON object in its output")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--list", required=True, help="file with one benchmark command per line")
    parser.add_argument("--out", required=True, help="JSON file to merge the results into")
    parser.add_argument("--only", default="", help="run only the commands containing this text")
    parser.add_argument("--timeout", type=float, default=600.0, help="seconds per benchmark (default 600)")
    args = parser.parse_args(argv)

    commands = [c for c in read_commands(args.list) if args.only in c]
    if not commands:
        print("bench: no benchmark commands selected from %s" % args.list, file=sys.stderr)
        return 2
    results = {}
    if os.path.exists(args.out):
        try:
            with open(args.out) as f:
                results = json.load(f)
        except ValueError:
            print("bench: %s is not valid JSON; starting afresh" % args.out, file=sys.stderr)
    failures = 0
    for command in commands:
        start = time.monotonic()
        try:
            proc = subprocess.run(command, shell=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  universal_newlines=True, timeout=args.timeout)
            if proc.returncode != 0:
                raise RuntimeError("exit %d: %s" % (proc.returncode, proc.stderr.strip()[-500:]))
            values = last_json_object(proc.stdout)
            if not isinstance(values, dict):
                raise ValueError("its last JSON line is not an object")
        except (subprocess.TimeoutExpired, RuntimeError, ValueError) as e:
            failures += 1
            print("bench: FAILED %s: %s" % (command, e), file=sys.stderr)
            continue
        results.update(values)
        print("bench: %s (%.1f s): %s" % (shlex.split(command)[0:3], time.monotonic() - start, json.dumps(values)))
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(results, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, args.out)
    print("bench: %d keys in %s%s" % (len(results), args.out, ", %d benchmarks failed" % failures if failures else ""))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
