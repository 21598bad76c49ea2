"""`make ablation`: the learner's rules, one removed at a time, on the tuning stream.

    ablate --models models --interactive T-w0,... --test U-w0,... --scenes paper4 \\
           --ablations config/ablations.yaml --out results/tuning

Each row is one run of the tuning protocol (scripts/evaluate --tuning, BALA only, no noise runs)
with the shipped settings except the `remove` settings of one rule of config/ablations.yaml; the
first row is the shipped learner itself. Writes ablation<suffix>.json (every row's figures and
its run's protocol record: commit, models, settings, corpora) and ablation<suffix>.md (the table,
each figure beside its change from the shipped row)."""
import argparse
import json
import os
import shutil
import sys
import tempfile

import yaml

from bala.evaluation import cli
from bala.scenes import PACKAGE_ROOT

SHIPPED = "shipped"
# (key in a results file, column title, digits); N is the number of scenes of the run.
FIGURES = (("accN", "accuracy", 2), ("costN", "human acts / scene", 2), ("questionsN", "questions / scene", 2),
           ("forgetting", "forgetting", 2), ("novelty_auroc", "novelty AUROC", 2),
           ("stable_fraction", "steps stable", 2), ("unasked_error", "unasked error", 3),
           ("unasked_error_test", "unasked error (test)", 3))


class AblationError(ValueError):
    """A malformed ablations file."""


def load_ablations(path):
    """[{"name", "rule", "remove": {setting: value}}] from the YAML list; checks names and keys."""
    try:
        with open(path) as f:
            entries = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise AblationError("%s: %s" % (path, e))
    if not isinstance(entries, list) or not entries:
        raise AblationError("%s: expected a list of ablations" % path)
    seen = set()
    for i, entry in enumerate(entries):
        if not isinstance(entry, dict) or set(entry) != {"name", "rule", "remove"}:
            raise AblationError("%s: entry %d needs exactly name, rule and remove" % (path, i + 1))
        name = entry["name"]
        if not isinstance(name, str) or not name or name == SHIPPED or name in seen:
            raise AblationError("%s: entry %d: name %r is empty, reserved or repeated" % (path, i + 1, name))
        seen.add(name)
        if not isinstance(entry["remove"], dict) or not entry["remove"]:
            raise AblationError("%s: %s: remove must map settings to values" % (path, name))
        for key, value in entry["remove"].items():
            if not isinstance(value, (bool, int, float)):
                raise AblationError("%s: %s: %s = %r is not a number or a boolean" % (path, name, key, value))
    return entries


def q_setting_args(remove):
    """{setting: value} -> ["--q-setting", "NAME=VALUE", ...] (booleans as true/false)."""
    args = []
    for key, value in sorted(remove.items()):
        text = ("true" if value else "false") if isinstance(value, bool) else repr(value)
        args += ["--q-setting", "%s=%s" % (key, text)]
    return args


def figures(results):
    """The row's figures from one BALA results file."""
    n = len(results["scenes"])
    bala = results["methods"]["bala"]
    def value(key):  # a (mean, std) pair's mean; pooled figures are plain numbers
        found = bala.get(key[:-1] + str(n) if key.endswith("N") else key)
        return found[0] if isinstance(found, (list, tuple)) else found
    return {key: value(key) for key, _, _ in FIGURES}


def markdown(rows, scenes):
    """The table: one row per run, each figure with its change from the shipped row."""
    shipped = rows[0]["figures"]
    lines = ["Learner ablations on the tuning stream (%d scenes: %s); each row removes one rule, "
             "every other setting shipped. In brackets: the change from the shipped learner." % (
                 len(scenes), ", ".join(scenes)), "",
             "| removed | rule | " + " | ".join(title for _, title, _ in FIGURES) + " |",
             "|---|---|" + "---|" * len(FIGURES)]
    for row in rows:
        cells = []
        for key, _, digits in FIGURES:
            value = row["figures"].get(key)
            if value is None:
                cells.append("–")
                continue
            text = "%.*f" % (digits, value)
            if row["name"] != SHIPPED and shipped.get(key) is not None:
                text += " (%+.*f)" % (digits, value - shipped[key])
            cells.append(text)
        lines.append("| %s | %s | %s |" % (row["name"], row["rule"], " | ".join(cells)))
    return "\n".join(lines) + "\n"


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--models", default="models")
    p.add_argument("--interactive", required=True, help="tuning interactive corpora, one per world, comma-separated")
    p.add_argument("--test", required=True, help="tuning test corpora, paired with --interactive")
    p.add_argument("--scenes", default="paper4", help="as scripts/evaluate --scenes")
    p.add_argument("--orders", type=int, default=5)
    p.add_argument("--ablations", default=os.path.join(PACKAGE_ROOT, "config", "ablations.yaml"))
    p.add_argument("--only", default="", help="comma-separated ablation names to run (default: all)")
    p.add_argument("--cache", default="build/eval_cache")
    p.add_argument("--out", default="results/tuning")
    p.add_argument("--suffix", default=None, help="file suffix (default: as scripts/evaluate names the scenes)")
    p.add_argument("--jobs", type=int, default=2)
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    entries = load_ablations(args.ablations)
    if args.only:
        wanted = [n for n in args.only.split(",") if n]
        unknown = sorted(set(wanted) - {e["name"] for e in entries})
        if unknown:
            raise SystemExit("ablate: no ablation named %s in %s" % (", ".join(unknown), args.ablations))
        entries = [e for e in entries if e["name"] in wanted]
    for entry in entries:  # every setting is checked before the first run starts
        cli.parse_q_settings(q_setting_args(entry["remove"])[1::2])
    base = ["--tuning", "--models", args.models, "--interactive", args.interactive, "--test", args.test,
            "--scenes", args.scenes, "--orders", str(args.orders), "--methods", "bala", "--noise", "",
            "--cache", args.cache, "--jobs", str(args.jobs)]
    work = tempfile.mkdtemp(prefix="ablation-", dir=args.cache if os.path.isdir(args.cache) else None)
    rows = []
    try:
        for entry in [{"name": SHIPPED, "rule": "(the shipped learner)", "remove": {}}] + entries:
            out = os.path.join(work, entry["name"])
            cli.main(base + q_setting_args(entry["remove"]) + ["--out", out, "--suffix", ""])
            with open(os.path.join(out, "eval.json")) as f:
                results = json.load(f)
            rows.append({"name": entry["name"], "rule": entry["rule"], "remove": entry["remove"],
                         "figures": figures(results), "protocol": results["protocol"]})
    finally:
        shutil.rmtree(work, ignore_errors=True)
    scenes = results["scenes"]
    suffix = args.suffix if args.suffix is not None else cli.results_suffix(args.scenes, len(scenes))
    os.makedirs(args.out, exist_ok=True)
    record = {"ablations_file": os.path.relpath(os.path.abspath(args.ablations), PACKAGE_ROOT),
              "scenes": scenes, "command": "ablate " + " ".join(sys.argv[1:] if argv is None else argv),
              "rows": rows}
    with open(os.path.join(args.out, "ablation%s.json" % suffix), "w") as f:
        json.dump(record, f, indent=2, default=float)
        f.write("\n")
    table = markdown(rows, scenes)
    with open(os.path.join(args.out, "ablation%s.md" % suffix), "w") as f:
        f.write(table)
    print(table)


if __name__ == "__main__":
    main()
