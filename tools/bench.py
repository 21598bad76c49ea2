#!/usr/bin/python3
"""Runs benchmark commands and merges their JSON outputs into one file.

Usage: tools/bench.py --out results/bench.json CMD [CMD ...]

Each CMD is a shell command line that prints a JSON object on stdout (the last line that
parses as a JSON object is taken). Keys from all commands are merged into the existing
--out file (keys of benchmarks not rerun are kept), with "bench_meta" recording when and
with what each key was last measured. A command that fails or prints no JSON object fails
the whole run, and the file is left as it was.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import time


def last_json_object(text):
    for line in reversed(text.strip().splitlines()):
        line = line.strip()
        if line.startswith("{"):
            try:
                value = json.loads(line)
            except json.JSONDecodeError:
                continue
            if isinstance(value, dict):
                return value
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True, help="JSON file to merge the results into")
    parser.add_argument("commands", nargs="+", help="benchmark command lines")
    args = parser.parse_args(argv)

    merged = {}
    if os.path.exists(args.out):
        with open(args.out) as f:
            try:
                merged = json.load(f)
            except json.JSONDecodeError as e:
                sys.exit("bench: %s is not JSON (%s); move it aside first" % (args.out, e))
    meta = merged.get("bench_meta", {})
    for command in args.commands:
        print("bench: %s" % command, flush=True)
        start = time.monotonic()
        proc = subprocess.run(command, shell=True, stdout=subprocess.PIPE, text=True)
        if proc.returncode != 0:
            sys.exit("bench: '%s' failed with exit code %d" % (command, proc.returncode))
        result = last_json_object(proc.stdout)
        if result is None:
            sys.exit("bench: '%s' printed no JSON object" % command)
        print("bench:   %s (%.1f s)" % (json.dumps(result), time.monotonic() - start), flush=True)
        stamp = time.strftime("%Y-%m-%dT%H:%M:%S")
        for key, value in result.items():
            merged[key] = value
            meta[key] = {"command": command, "measured": stamp, "host": platform.node()}
    merged["bench_meta"] = meta
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(merged, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, args.out)
    print("bench: wrote %s" % args.out)


if __name__ == "__main__":
    main()
