"""Learner states from the 80-d verb vector itself, next to the bag of words: a probe.

    /usr/bin/python3 tools/verb_code_probe.py --codes K --top N [--factor F] [--models models]
        [--features data/pretrain_work/features] -- SCRIPTS_EVALUATE_ARGS...

Run in a sourced devel space. The learner's states are the words of the CNN's and the LSTM's
candidates (the paper's bag of words); the RNN baseline, a classifier on the 80-d verb vectors,
is more accurate on 22 scenes (README "Evaluation"). This probe asks whether the learner gains
from states that come from the verb vector directly, without changing the nodes:
  1. a codebook of K directions: spherical k-means (30 rounds, seed 0) of the centred, unit-length
     verb vectors of every LSTM window of the pretraining clips (their cached noun vectors under
     --features, through the shipped LSTM): pretraining seeds only, never the clips it is scored on;
  2. the offline evaluation (`scripts/evaluate` with the arguments after `--`), where each frame's
     SceneWords states get N more: the codewords nearest the frame's verb vector (cosine), each
     a verb-kind state with weight F x max(0, cosine), ids from 50,000,000 up (no word has
     such an id; they never reach the knowledge graph).
The evaluation's own clip stream ("clips") gives each frame's verb vector. Use the tuning corpus
(`--test data/corpus/tuning --tuning`), never the test clips, when the answer chooses settings."""
import argparse
import sys

from bala.evaluation.verb_codes import build_codebook, install


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    split = argv.index("--") if "--" in argv else len(argv)
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--codes", type=int, required=True, help="codewords in the codebook (K)")
    p.add_argument("--top", type=int, required=True, help="codewords per frame (N)")
    p.add_argument("--factor", type=float, default=1.0, help="weight of a codeword state at cosine 1 (F)")
    p.add_argument("--models", default="models")
    p.add_argument("--features", default="data/pretrain_work/features")
    args = p.parse_args(argv[:split])
    if not 0.0 < args.factor <= 1.0:
        p.error("--factor must be in (0, 1]: a state's weight is at most 1")
    if args.codes < 1 or not 1 <= args.top <= args.codes:
        p.error("need --codes >= 1 and 1 <= --top <= --codes")
    from bala.evaluation import cli
    from bala.perception.model_files import ModelSet
    try:
        mean, centres = build_codebook(ModelSet(args.models), args.features, args.codes)
    except FileNotFoundError as e:
        sys.exit("verb_code_probe: %s" % e)
    install(mean, centres, args.top, args.factor)
    evaluate_args = argv[split + 1:]
    if "--models" not in evaluate_args:
        evaluate_args = ["--models", args.models] + evaluate_args
    cli.main(evaluate_args)


if __name__ == "__main__":
    main()
