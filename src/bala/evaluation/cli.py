"""scripts/evaluate: the paper's Table 1 on the stand-in's clips (README, "Evaluation").

    evaluate --models models --graph models/knowledge.db --interactive data/corpus/interactive \\
             --test data/corpus/test --scenes paper4 --orders 5 --out results
"""
import argparse
import math
import os
import shutil
import sys
import tempfile
import time

from bala.evaluation.runner import METHODS, evaluate, write_outputs
from bala.evaluation.protocol import ProtocolParams

PAPER_SCENES = ["do_nothing", "wipe_table", "open_door", "take_phone"]
SEED_RANGES = {"pretraining": (0, 99999), "heldout": (100000, 199999), "interactive": (200000, 299999),
               "test": (300000, 399999)}


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--models", default="models", help="model set (manifest.json, cnn.pt, ...)")
    p.add_argument("--graph", default="", help="pretrained knowledge graph (default <models>/knowledge.db)")
    p.add_argument("--interactive", required=True, help="corpus of interactive-learning clips (seeds 200000-299999)")
    p.add_argument("--test", required=True, help="corpus of test clips (seeds 300000-399999)")
    p.add_argument("--scenes", default="paper4", help="paper4 (the paper's four), all, or a comma-separated list")
    p.add_argument("--orders", type=int, default=5, help="cross-validation scene orders (default 5)")
    p.add_argument("--methods", default=",".join(METHODS), help="comma-separated subset of %s" % ", ".join(METHODS))
    p.add_argument("--noise", default="0.05,0.10", help="wrong-answer rates for the robustness runs")
    p.add_argument("--interactive-clips", type=int, default=0, help="clips per scene to use (0 = all)")
    p.add_argument("--test-clips", type=int, default=0, help="test clips per scene (0 = all)")
    p.add_argument("--variations", default="", help="variations file of the corpora (recorded in eval.json)")
    p.add_argument("--cache", default="build/eval_cache", help="cache of per-clip perception outputs")
    p.add_argument("--out", default="results", help="folder for eval.json, table.md and the plots")
    p.add_argument("--tuning", action="store_true",
                   help="--test is a tuning corpus (seeds in the interactive range, none shared with --interactive): "
                        "for choosing parameters without the test clips")
    p.add_argument("--q-setting", action="append", default=[], metavar="NAME=VALUE",
                   help="a q_learner setting for BALA (config/q_learner.yaml; true/false for on/off), repeatable")
    p.add_argument("--top-k", type=int, default=5,
                   help="noun and verb candidates per frame, as cnn_node's and lstm_node's ~top_k (default 5)")
    p.add_argument("--words-setting", action="append", default=[], metavar="NAME=VALUE",
                   help="a knowledge_node bag-of-words setting for BALA (config/knowledge_node.yaml: window, "
                        "min_confidence, min_score, max_nouns, max_verbs, max_associated), repeatable")
    p.add_argument("--settle-still", type=float, default=None,
                   help="with --stream continuous: lstm_node's settle_still (the running baseline starts again "
                        "when the view settles after motion; 0: never); default: lstm_node's default")
    p.add_argument("--stream", choices=("clips", "continuous"), default="clips",
                   help="BALA's LSTM stream: restarted at each clip, or one stream over the clips as played, as "
                        "lstm_node sees the live stand-in (default clips)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    return p.parse_args(argv)


def check_seeds(name, corpus):
    lo, hi = SEED_RANGES[name]
    seeds = [c.seed for c in corpus.clips if c.seed is not None]
    bad = [s for s in seeds if not lo <= s <= hi]
    if bad:
        raise SystemExit("evaluate: the %s corpus %s has seeds outside %d-%d (e.g. %d): seed ranges must be "
                         "disjoint from pretraining and from each other" % (name, corpus.root, lo, hi, bad[0]))
    return [min(seeds), max(seeds)] if seeds else None


def parse_q_settings(items):
    """["name=value", ...] -> {name: float}; true/false -> 1/0. Unknown names are refused by the core."""
    settings = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise SystemExit("evaluate: --q-setting wants NAME=VALUE, got %r" % item)
        word = value.strip().lower()
        try:
            settings[name.strip()] = 1.0 if word == "true" else 0.0 if word == "false" else float(word)
        except ValueError:
            raise SystemExit("evaluate: --q-setting %s: %r is not a number or true/false" % (name, value))
    if settings:
        from bala import _q_core
        try:
            _q_core.QLearner(settings)
        except ValueError as e:
            raise SystemExit("evaluate: --q-setting: %s" % e)
    return settings


WORDS_SETTINGS = ("window", "min_confidence", "min_score", "max_nouns", "max_verbs", "max_associated")


def parse_words_settings(items):
    """["name=value", ...] -> SceneWordsParams keyword arguments; unknown names and bad values refused."""
    settings = {}
    for item in items:
        name, sep, value = (part.strip() for part in item.partition("="))
        if not sep or name not in WORDS_SETTINGS:
            raise SystemExit("evaluate: --words-setting wants NAME=VALUE with NAME one of %s, got %r"
                             % (", ".join(WORDS_SETTINGS), item))
        try:
            number = float(value)
        except ValueError:
            raise SystemExit("evaluate: --words-setting %s: %r is not a number" % (name, value))
        fraction = name.startswith("min_")
        if not (0.0 <= number <= 1.0 if fraction else 0.0 < number < math.inf):
            raise SystemExit("evaluate: --words-setting %s: %r must be %s"
                             % (name, value, "in [0, 1]" if fraction else "positive"))
        settings[name] = int(number) if name.startswith("max_") else number
    return settings


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    from tqdm import tqdm

    from bala.evaluation.features import ContinuousVerbs, FeatureExtractor
    from bala.perception.lstm import SettleRestart
    from bala.evaluation.learner import BalaLearner
    from bala.knowledge.scene_words import SceneWordsParams
    from bala.perception.corpus import Corpus
    from bala.perception.model_files import ModelSet
    from bala.perception.runtime import set_threads

    set_threads(args.threads)
    models = ModelSet(args.models)
    graph = args.graph or os.path.join(args.models, "knowledge.db")
    if not os.path.exists(graph):
        raise SystemExit("evaluate: no knowledge graph %s (make pretrain builds models/knowledge.db)" % graph)
    q_settings = parse_q_settings(args.q_setting)
    words_settings = parse_words_settings(args.words_setting)
    if args.top_k < 1:
        raise SystemExit("evaluate: --top-k must be at least 1, got %d" % args.top_k)
    corpora = {"interactive": Corpus(args.interactive), "test": Corpus(args.test)}
    seed_ranges = {name: check_seeds("interactive" if name == "test" and args.tuning else name, corpus)
                   for name, corpus in corpora.items()}
    if args.tuning:
        shared = {c.seed for c in corpora["test"].clips} & {c.seed for c in corpora["interactive"].clips}
        if shared:
            raise SystemExit("evaluate: the tuning corpus shares seeds with the interactive corpus (e.g. %d)" % min(shared))
    seed_ranges["pretraining"] = models.manifest.get("data", {}).get("seed_ranges", {}).get("pretraining")
    available = sorted(set(c.scene for c in corpora["test"].clips) & set(c.scene for c in corpora["interactive"].clips))
    if args.scenes == "paper4":
        scenes = PAPER_SCENES
    elif args.scenes == "all":
        scenes = available
    else:
        scenes = [s.strip() for s in args.scenes.split(",") if s.strip()]
    missing = [s for s in scenes if s not in available]
    if missing:
        raise SystemExit("evaluate: scenes %s have no clips in both corpora" % ", ".join(missing))

    extractor = FeatureExtractor(models, top_k=args.top_k, cache_dir=args.cache)
    clips = {}
    for name, corpus in corpora.items():
        limit = args.interactive_clips if name == "interactive" else args.test_clips
        chosen = []
        for scene in scenes:
            of_scene = sorted((c for c in corpus.clips if c.scene == scene), key=lambda c: c.seed)
            chosen += of_scene[:limit] if limit else of_scene
        features = [extractor.clip(corpus, c) for c in tqdm(chosen, desc="perception (%s clips)" % name)]
        clips[name] = {s: [f for f in features if f["scene"] == s] for s in scenes}

    # A folder of this run's own: the learner's copy of the knowledge graph changes as it learns, and
    # two evaluations sharing one copy (run side by side on one cache) would learn into each other's.
    os.makedirs(args.cache, exist_ok=True)
    workdir = tempfile.mkdtemp(prefix="learner-", dir=args.cache)
    params = ProtocolParams(rate_hz=corpora["test"].rate_hz, seed=args.seed, stream=args.stream)
    noise = tuple(float(v) for v in args.noise.split(",") if v.strip())
    bar = tqdm(desc="evaluation", bar_format="{desc}: {elapsed}")
    started = time.time()

    def settle():
        return SettleRestart() if args.settle_still is None else SettleRestart(still=args.settle_still)

    def make_learner():
        return BalaLearner(graph, workdir, q_settings, SceneWordsParams(**words_settings))

    results = evaluate(clips["interactive"], clips["test"], make_learner, scenes,
                       orders=args.orders, methods=[m for m in args.methods.split(",") if m], noise=noise,
                       params=params, seed=args.seed, progress=lambda m: bar.set_description_str(m),
                       make_verbs=lambda: ContinuousVerbs(models, extractor.top_k, extractor.ranking,
                                                          settle()))
    bar.close()
    shutil.rmtree(workdir, ignore_errors=True)
    extra = {"seed_ranges": seed_ranges, "variations": args.variations or corpora["test"].index.get("variations"),
             "models": {part: models.id(part) for part in ("cnn", "lstm", "nouns", "verbs")},
             "corpora": {name: c.root for name, c in corpora.items()},
             "command": "evaluate " + " ".join(sys.argv[1:] if argv is None else argv),
             "test_role": "tuning" if args.tuning else "test", "q_settings": q_settings,
             "words_settings": words_settings, "top_k": args.top_k,
             "wall_seconds_total": time.time() - started}
    write_outputs(results, args.out, extra)
    with open(os.path.join(args.out, "table.md")) as f:
        print(f.read())
    print("evaluate: wrote %s/eval.json, table.md and plots" % args.out)


if __name__ == "__main__":
    main()
