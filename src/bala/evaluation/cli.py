"""scripts/evaluate: the paper's Table 1 on the stand-in's clips (doc/evaluation.md).

    evaluate --models models --interactive data/corpus/eval-interactive --test data/corpus/eval-test \\
             --scenes paper4 --orders 5 --out results
"""
import argparse
import json
import math
import os
import shutil
import sys
import tempfile
import time

from bala.evaluation.runner import METHODS, evaluate, write_outputs
from bala.evaluation.protocol import ProtocolParams
from bala.scenes import SCENE_TYPES_FILE

PAPER_SCENES = ["do_nothing", "wipe_table", "open_door", "take_phone"]
# Seed ranges of the stand-in's clips, one per use, disjoint (doc/evaluation.md, "Splits").
# 300,000-399,999 held the test clips while the learner's rules were chosen with them in view:
# retired, no role accepts them.
SEED_RANGES = {"pretraining": (0, 99999), "heldout": (100000, 199999),
               "tuning_interactive": (200000, 249999), "tuning_test": (250000, 299999),
               "interactive": (400000, 449999), "test": (450000, 499999)}
RETIRED_SEEDS = (300000, 399999)
# What a test run may not set: the shipped settings make the test figures.
TUNING_ONLY = ("q_setting", "words_setting", "settle_still", "budget_steps", "budget_sweep")
DEFAULT_TOP_K = 5


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--models", default="models", help="model set (manifest.json, cnn.pt, ...)")
    p.add_argument("--graph", default="", help="pretrained knowledge graph (default <models>/knowledge.db)")
    p.add_argument("--interactive", required=True,
                   help="corpus of interactive-learning clips (seeds 400000-449999; with --tuning 200000-249999); "
                        "comma-separated: one per world (order i in world i mod W)")
    p.add_argument("--test", required=True, help="corpus of test clips (seeds 450000-499999; with --tuning 250000-299999); "
                                                 "comma-separated: one per world, paired with --interactive")
    p.add_argument("--scenes", default="paper4", help="paper4 (the paper's four), all, familiar or novel (a group of config/scene_types.yaml), "
                        "or a comma-separated list")
    p.add_argument("--orders", type=int, default=5, help="cross-validation scene orders (default 5)")
    p.add_argument("--methods", default=",".join(METHODS), help="comma-separated subset of %s" % ", ".join(METHODS))
    p.add_argument("--noise", default="0.05,0.10", help="wrong-answer rates for the robustness runs")
    p.add_argument("--interactive-clips", type=int, default=0, help="clips per scene to use (0 = all)")
    p.add_argument("--test-clips", type=int, default=0, help="test clips per scene (0 = all)")
    p.add_argument("--variations", default="", help="variations file of the corpora (default: the one their index names)")
    p.add_argument("--cache", default="build/eval_cache", help="cache of per-clip perception outputs")
    p.add_argument("--out", default="results", help="folder for the results file, its table and the plots")
    p.add_argument("--suffix", default=None,
                   help="output names eval<SUFFIX>.json, table<SUFFIX>.md, *<SUFFIX>.png (default: '' for paper4, "
                        "'_full' for all, '_<N>' for N other scenes)")
    p.add_argument("--shift-interactive", default="",
                   help="BALA also runs on these corpora (one per world, comma-separated), rendered under wider "
                        "variation ranges than training; its figures go to methods.bala.shift.<variations file>")
    p.add_argument("--shift-test", default="", help="the test corpora paired with --shift-interactive")
    p.add_argument("--tuning", action="store_true",
                   help="a tuning run: both corpora from the tuning seed ranges (interactive 200000-249999, test "
                        "250000-299999); only a tuning run may change settings")
    p.add_argument("--stream", choices=("continuous", "clips"), default="continuous",
                   help="continuous (default): one LSTM stream over the clips as played, nothing restarted at a clip "
                        "boundary, as lstm_node sees a camera; clips: the LSTM restarts at every true clip start "
                        "(the true segmentation, labelled so in the outputs)")
    p.add_argument("--names", choices=("opaque", "words"), default="opaque",
                   help="opaque (default): the cooperator names scenes by ids without words (scene_07), so no prior "
                        "comes from a name's words; words: by their names (wipe_table)")
    p.add_argument("--q-setting", action="append", default=[], metavar="NAME=VALUE",
                   help="tuning only: a q_learner setting for BALA (config/q_learner.yaml; true/false for on/off), "
                        "repeatable")
    p.add_argument("--top-k", type=int, default=DEFAULT_TOP_K,
                   help="noun and verb candidates per frame, as cnn_node's and lstm_node's ~top_k (default 5; "
                        "another value in tuning runs only)")
    p.add_argument("--words-setting", action="append", default=[], metavar="NAME=VALUE",
                   help="tuning only: a knowledge_node bag-of-words setting for BALA (config/knowledge_node.yaml: "
                        "window, min_confidence, min_score, max_nouns, max_verbs, max_associated), repeatable")
    p.add_argument("--settle-still", type=float, default=None,
                   help="tuning only, continuous stream: lstm_node's settle_still (the running baseline starts "
                        "again when the view settles after motion; 0: never); default: lstm_node's default")
    p.add_argument("--budget-steps", type=int, default=None,
                   help="tuning only: the supervised baselines' training steps (default baselines.TRAINING_BUDGET)")
    p.add_argument("--budget-sweep", default="",
                   help="tuning only: comma-separated step counts at which the supervised baselines are also "
                        "tested (writes budget_sweep<SUFFIX>.json; trains for the largest)")
    p.add_argument("--threads", type=int, default=2, help="torch threads of the perception and the baselines")
    p.add_argument("--jobs", type=int, default=2, help="processes for the protocol runs of BALA and the DQN (default 2, the cores)")
    p.add_argument("--seed", type=int, default=0)
    return p.parse_args(argv)


def check_tuning_only(args):
    """A test run takes the shipped settings: refuse what only a tuning run may set."""
    if args.tuning:
        return
    given = [name for name in TUNING_ONLY if getattr(args, name) not in (None, [], "")]
    if args.top_k != DEFAULT_TOP_K:
        given.append("top_k")
    if given:
        raise SystemExit("evaluate: %s change the learner or the baselines, which only a tuning run may do "
                         "(--tuning, on the tuning corpora); the test figures come from the shipped settings"
                         % ", ".join("--" + name.replace("_", "-") for name in given))


def check_seeds(name, corpus):
    lo, hi = SEED_RANGES[name]
    seeds = [c.seed for c in corpus.clips if c.seed is not None]
    bad = [s for s in seeds if not lo <= s <= hi]
    if bad:
        retired = RETIRED_SEEDS[0] <= bad[0] <= RETIRED_SEEDS[1]
        raise SystemExit("evaluate: the %s corpus %s has seeds outside %d-%d (e.g. %d%s): seed ranges must be "
                         "disjoint from pretraining and from each other" % (
                             name.replace("_", " "), corpus.root, lo, hi, bad[0],
                             ", in the retired range %d-%d" % RETIRED_SEEDS if retired else ""))
    return [min(seeds), max(seeds)] if seeds else None


def role_of(name, tuning):
    """A corpus's role in SEED_RANGES: "interactive" / "test", or "tuning_..." in a tuning run."""
    return "tuning_" + name if tuning else name


def open_worlds(interactive, test, tuning):
    """Comma-separated corpus folders, paired in order, one pair per world -> ([{"interactive":
    Corpus, "test": Corpus}], {role: [lowest, highest seed]}); checks every corpus's seed range
    for its role and that no two corpora share a clip id."""
    from bala.perception.corpus import Corpus
    folders = {"interactive": [f for f in interactive.split(",") if f], "test": [f for f in test.split(",") if f]}
    if len(folders["interactive"]) != len(folders["test"]) or not folders["test"]:
        raise SystemExit("evaluate: the interactive and test corpora need one folder per world each "
                         "(comma-separated), got %d and %d" % (len(folders["interactive"]), len(folders["test"])))
    worlds = [{"interactive": Corpus(i), "test": Corpus(t)} for i, t in zip(folders["interactive"], folders["test"])]
    seed_ranges = {}
    for pair in worlds:
        for name, corpus in pair.items():
            role = role_of(name, tuning)
            low_high = check_seeds(role, corpus)
            known = seed_ranges.get(role)
            seed_ranges[role] = low_high if known is None else [min(known[0], low_high[0]), max(known[1], low_high[1])]
    clips = [c for pair in worlds for corpus in pair.values() for c in corpus.clips]
    if len({c.id for c in clips}) != len(clips):
        raise SystemExit("evaluate: the worlds' corpora share clip ids; each world needs seeds of its own")
    return worlds, seed_ranges


def world_features(worlds, scenes, names, extractor, args, tqdm):
    """{"interactive": [world's {name: [clip features]}], "test": [...]}: the perception outputs
    of each world's clips of `scenes` (seed order; --interactive-clips / --test-clips per scene)."""
    clips = {"interactive": [], "test": []}
    for w, pair in enumerate(worlds):
        for name, corpus in pair.items():
            limit = args.interactive_clips if name == "interactive" else args.test_clips
            chosen = []
            for scene in scenes:
                of_scene = sorted((c for c in corpus.clips if c.scene == scene), key=lambda c: c.seed)
                chosen += of_scene[:limit] if limit else of_scene
            label = "perception (%s clips%s)" % (name, ", world %d/%d" % (w + 1, len(worlds)) if len(worlds) > 1 else "")
            features = [extractor.clip(corpus, c) for c in tqdm(chosen, desc=label)]
            clips[name].append(renamed({s: [f for f in features if f["scene"] == s] for s in scenes}, names))
    return clips


def results_suffix(scenes_arg, count):
    """The results files' suffix for --scenes: "" (paper4), "_full" (all), "_familiar" /
    "_novel", or "_<count>" for a list of scenes."""
    if scenes_arg == "paper4":
        return ""
    if scenes_arg == "all":
        return "_full"
    return "_" + scenes_arg if scenes_arg in ("familiar", "novel") else "_%d" % count


def opaque_names(scenes):
    """{scene: id without words}: scene_01, scene_02, ... in the scenes' sorted order."""
    return {scene: "scene_%02d" % (i + 1) for i, scene in enumerate(sorted(scenes))}


def renamed(clips_by_scene, names):
    """The clips with their scenes renamed (what the cooperator says and the accuracy compares)."""
    return {names[scene]: [dict(c, scene=names[scene]) for c in clips] for scene, clips in clips_by_scene.items()}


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


def effective_settings(q_settings, words_settings, args, params, budget):
    """Every setting that made the figures, defaults included."""
    from bala import _q_core
    from bala.evaluation.baselines import TRAINING_BUDGET
    from bala.knowledge.scene_words import SceneWordsParams
    from bala.perception.lstm import SETTLE_DEFAULTS

    words = vars(SceneWordsParams(**words_settings)).copy()
    words["association"] = vars(words["association"]).copy()
    settle = dict(SETTLE_DEFAULTS)
    if args.settle_still is not None:
        settle["still"] = args.settle_still
    return {"q_learner": dict(_q_core.default_settings(), **q_settings), "q_learner_overrides": q_settings,
            "words": words, "words_overrides": words_settings, "top_k": args.top_k,
            "settle": settle if args.stream == "continuous" else None,
            "protocol": vars(params).copy(), "baselines": dict(TRAINING_BUDGET, **budget)}  # steps: by kind, or one for all


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    check_tuning_only(args)
    from tqdm import tqdm

    from bala.evaluation import provenance
    from bala.evaluation.features import ContinuousVerbs, FeatureExtractor
    from bala.perception.lstm import SettleRestart
    from bala.evaluation.learner import BalaLearner
    from bala.knowledge.scene_words import SceneWordsParams
    from bala.perception.model_files import ModelSet
    from bala.perception.runtime import set_threads

    code = provenance.git_state()  # the code as the run starts
    set_threads(args.threads)
    models = ModelSet(args.models)
    graph = args.graph or os.path.join(args.models, "knowledge.db")
    if not os.path.exists(graph):
        raise SystemExit("evaluate: no knowledge graph %s (make pretrain builds models/knowledge.db)" % graph)
    q_settings = parse_q_settings(args.q_setting)
    words_settings = parse_words_settings(args.words_setting)
    if args.top_k < 1:
        raise SystemExit("evaluate: --top-k must be at least 1, got %d" % args.top_k)
    sweep = sorted({int(v) for v in args.budget_sweep.split(",") if v.strip()})
    budget = {"steps": max(sweep)} if sweep else {}  # a sweep trains every kind for its largest count
    if args.budget_steps is not None:
        if args.budget_steps < 1:
            raise SystemExit("evaluate: --budget-steps must be at least 1")
        budget["steps"] = max(args.budget_steps, budget.get("steps", 0))
    worlds, seed_ranges = open_worlds(args.interactive, args.test, args.tuning)
    corpora = worlds[0]
    roles = {name: role_of(name, args.tuning) for name in corpora}
    seed_ranges["pretraining"] = models.manifest.get("data", {}).get("seed_ranges", {}).get("pretraining")
    available = sorted(set.intersection(*[set(c.scene for c in corpus.clips) for pair in worlds
                                          for corpus in pair.values()]))
    from bala.scenes import load_scene_types
    scene_types = load_scene_types()
    if args.scenes == "paper4":
        scenes = PAPER_SCENES
    elif args.scenes == "all":
        scenes = available
    elif args.scenes in ("familiar", "novel"):
        scenes = list(scene_types[args.scenes])
    else:
        scenes = [s.strip() for s in args.scenes.split(",") if s.strip()]
    missing = [s for s in scenes if s not in available]
    if missing:
        raise SystemExit("evaluate: scenes %s have no clips in both corpora" % ", ".join(missing))
    suffix = args.suffix if args.suffix is not None else results_suffix(args.scenes, len(scenes))

    extractor = FeatureExtractor(models, top_k=args.top_k, cache_dir=args.cache)
    names = opaque_names(scenes) if args.names == "opaque" else {s: s for s in scenes}
    clips = world_features(worlds, scenes, names, extractor, args, tqdm)
    shift = None
    if args.shift_interactive or args.shift_test:
        shift_worlds, _ = open_worlds(args.shift_interactive, args.shift_test, args.tuning)
        shift = {"worlds": shift_worlds, "clips": world_features(shift_worlds, scenes, names, extractor, args, tqdm)}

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

    def make_learner():  # a folder per process: parallel runs never share the graph's copy
        return BalaLearner(graph, os.path.join(workdir, str(os.getpid())), q_settings, SceneWordsParams(**words_settings))

    def make_verbs():
        return ContinuousVerbs(models, extractor.top_k, extractor.ranking, settle())

    one = len(worlds) == 1
    groups = {names[s]: ("novel" if s in scene_types["novel"] else "familiar") for s in scenes}
    results = evaluate(clips["interactive"], clips["test"], make_learner, [names[s] for s in scenes],
                       orders=args.orders, methods=[m for m in args.methods.split(",") if m], noise=noise,
                       params=params, seed=args.seed, progress=lambda m: bar.set_description_str(m),
                       make_verbs=make_verbs, budget=budget, budget_checkpoints=sweep, workers=max(1, args.jobs),
                       groups=groups)
    if shift is not None:  # BALA again, the same settings, on corpora rendered under other variation ranges
        shifted = evaluate(shift["clips"]["interactive"], shift["clips"]["test"], make_learner, [names[s] for s in scenes],
                           orders=args.orders, methods=["bala"], noise=(), params=params, seed=args.seed,
                           progress=lambda m: bar.set_description_str("shifted " + m),
                           make_verbs=make_verbs, workers=max(1, args.jobs), groups=groups)
        shifted.pop("_bala_runs", None)
        entry = shifted["methods"]["bala"]
        n = len(scenes)
        test_corpus = shift["worlds"][0]["test"]
        name = os.path.splitext(os.path.basename(test_corpus.index.get("variations") or "unknown"))[0]
        results["methods"]["bala"]["shift"] = {name: dict(
            {key: entry[key] for key in ("acc%d" % n, "cost%d" % n, "questions%d" % n, "forgetting", "novelty_auroc",
                                         "acc_novel", "cost_novel", "acc_familiar", "cost_familiar",
                                         "novelty_auroc_novel") if key in entry},
            variations=provenance.variations_identity(test_corpus.index.get("variations")),
            corpora={role: [provenance.corpus_identity(pair[role]) for pair in shift["worlds"]]
                     for role in ("interactive", "test")})}
    bar.close()
    shutil.rmtree(workdir, ignore_errors=True)
    truth_of = {opaque: scene for scene, opaque in names.items()}
    results["scenes"] = scenes
    results["scene_orders"] = [[truth_of[s] for s in order] for order in results["scene_orders"]]
    matrix = results["methods"].get("bala", {}).get("accuracy_matrix")
    if matrix:
        matrix["scenes"] = [truth_of[s] for s in matrix["scenes"]]
    variations = args.variations or corpora["test"].index.get("variations")
    protocol = dict(code, stream=args.stream, names=args.names,
                    segmentation="true clip boundaries (LSTM restarted at each clip)" if args.stream == "clips"
                    else "none: one stream, nothing restarted at a clip boundary",
                    role="tuning" if args.tuning else "test",
                    models={part: models.id(part) for part in ("cnn", "lstm", "nouns", "verbs")},
                    graph={"file": graph, "sha256": provenance.file_sha256(graph)},
                    settings=effective_settings(q_settings, words_settings, args, params, budget),
                    corpora={name: dict(provenance.corpus_identity(c), role=roles[name]) for name, c in corpora.items()}
                    if one else {name: [dict(provenance.corpus_identity(pair[name]), role=roles[name], world=w)
                                        for w, pair in enumerate(worlds)] for name in corpora},
                    worlds=len(worlds), appearance=sorted({c.index.get("appearance", "per clip")
                                                           for pair in worlds for c in pair.values()}),
                    variations=provenance.variations_identity(variations), seed_ranges=seed_ranges,
                    names_map=names,
                    scene_types={"familiar": [s for s in scenes if s in scene_types["familiar"]],
                                 "novel": [s for s in scenes if s in scene_types["novel"]],
                                 "file": "config/scene_types.yaml",
                                 "sha256": provenance.file_sha256(SCENE_TYPES_FILE),
                                 "models_pretrained_on": models.manifest.get("scene_types", {}).get("familiar")},
                    command="evaluate " + " ".join(argv))
    results["protocol"] = protocol
    results["wall_seconds_total"] = time.time() - started
    sweeps = {m: e.pop("budget_sweep") for m, e in results["methods"].items() if "budget_sweep" in e}
    write_outputs(results, args.out, suffix=suffix)
    if sweeps:
        with open(os.path.join(args.out, "budget_sweep%s.json" % suffix), "w") as f:
            json.dump({"protocol": protocol, "steps": sweep, "methods": sweeps}, f, indent=2, default=float)
            f.write("\n")
    with open(os.path.join(args.out, "table%s.md" % suffix)) as f:
        print(f.read())
    print("evaluate: wrote %s/eval%s.json, table%s.md and plots" % (args.out, suffix, suffix))


if __name__ == "__main__":
    main()
