#!/usr/bin/python3
"""Runs benchmark commands and merges their JSON results into one file.

  tools/bench.py --out results/bench.json "CMD1" "CMD2" ...

Each command runs under bash; the last line of its standard output that is a JSON object
is its result. The results are merged key by key into --out (keys of earlier runs that no
command reports again are kept), which is written atomically. A failing command is
reported and the script exits 1 after running the others."""
import argparse
import json
import os
import subprocess
import sys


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


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True, help="JSON file to merge the results into")
    parser.add_argument("commands", nargs="+", help="benchmark commands (one shell command each)")
    args = parser.parse_args(argv)
    merged = {}
    if os.path.exists(args.out):
        with open(args.out) as f:
            merged = json.load(f)
    failures = 0
    for command in args.commands:
        print("bench: %s" % command, flush=True)
        run = subprocess.run(["bash", "-c", command], stdout=subprocess.PIPE, universal_newlines=True)
        result = last_json_object(run.stdout) if run.returncode == 0 else None
        if result is None:
            failures += 1
            print("bench: FAILED (exit %d, no JSON object on stdout): %s" % (run.returncode, command),
                  file=sys.stderr)
            continue
        print("bench: %s" % json.dumps(result, sort_keys=True), flush=True)
        merged.update(result)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(merged, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, args.out)
    print("bench: wrote %s (%d values)" % (args.out, len(merged)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
