"""The paper's interactive protocol, offline (documented once here; metrics.py defines the numbers).

Scenes are introduced one at a time, in a given order. Step k introduces scene s_k into a
continuous stream that alternates clips of s_k with clips of already-learned scenes (drawn
from their interactive clips, seeded). Frames are played at the corpus rate; on the
"continuous" stream (the default) they follow each other back to back, through one LSTM window
and running baseline, with nothing restarted or delayed at a clip boundary, as a camera streams
them; the "clips" stream (the true segmentation, an option) restarts the LSTM at each clip and
leaves ``gap_s`` between clips. The learner asks the simulated cooperator whenever its policy says
so. The answer arrives after ``answer_delay_s`` of stream time, about the frame the question named
(its stamp).

Cost is counted in human acts (``human_acts``): an answer to a question costs 1, a scene name
given with it 1 more, an offered demonstration 1 more; a question nobody answers costs nothing.

Step k ends when s_k is recognised stably: the last ``stable_clips`` clips of s_k were each
decided as s_k (metrics.clip_decision over the clip's frames after ``skip_s``) and no
question was asked during them; or when ``max_step_clips`` clips of s_k were shown (the step
is then recorded as not stable). The step's cost is every human act spent during it (answers
to its questions that arrive after the step's last frame included).

After each step, learning is frozen (questions are not answered) and every learned scene's
test clips are played: their clip decisions give row k of the accuracy matrix; the test
clips of the next, not yet learned scene give the positive frames of novelty detection, those
of learned scenes the negatives: the per-frame novelty scores of every frame after ``skip_s``
(the ``_all_frames`` lists, what the reported AUROC uses), and of the frames on which the learner
had evidence only (a window with activation), kept as a second measure.
"""
import random
from dataclasses import dataclass, field

import numpy as np

from bala.evaluation.metrics import clip_decision
from bala.teachers.answers import UNKNOWN, Question
from bala.teachers.simulated import SimulatedCooperator

WAITING_ANSWER = 1  # bala/SceneBelief WAITING_ANSWER: a question is outstanding


@dataclass
class ProtocolParams:
    rate_hz: float = 10.0
    gap_s: float = 1.0             # "clips" stream only: stream time without frames between two clips
    skip_s: float = 3.0            # frames of a clip before this are not used for its decision
    stable_clips: int = 2
    max_step_clips: int = 8        # clips of the new scene per step at most
    answer_delay_s: float = 0.5
    error_rate: float = 0.0        # cooperator's wrong answers
    seed: int = 0
    stream: str = "continuous"     # one LSTM stream over the clips as played (features.ContinuousVerbs); "clips": the true segmentation


@dataclass
class StepResult:
    scene: str
    interactions: int              # questions asked during the step
    stable: bool
    clips_shown: int
    questions: list = field(default_factory=list)
    acts: int = 0                  # human acts spent during the step (the cost)


@dataclass
class RunResult:
    order: list
    steps: list
    accuracy_rows: list            # after step k: {scene: accuracy on its test clips}
    novelty_positive: list
    novelty_negative: list
    confidence_trace: list         # (t, truth, {scene: confidence}, novelty, asked) for plots
    final_decisions: list          # (truth, decision) of the last test pass
    novelty_positive_all_frames: list = field(default_factory=list)  # with the frames without evidence
    novelty_negative_all_frames: list = field(default_factory=list)
    novelty_positive_by_scene: dict = field(default_factory=dict)  # {unseen scene: its test frames' novelty (all frames)}
    # Decisions made without asking (StreamPlayer.unasked): {"learning" | "test": [frames, wrong]}
    unasked: dict = field(default_factory=dict)


class NoveltyTrace(list):
    """A clip's novelty scores on frames with evidence; all_frames: of every frame after skip_s."""

    def __init__(self, with_evidence=(), all_frames=None):
        super().__init__(with_evidence)
        self.all_frames = list(with_evidence) if all_frames is None else list(all_frames)


def human_acts(reply):
    """The human acts an answer costs: 1 for answering, 1 more for a scene name, 1 more for a
    demonstration; 0 for no answer (UNKNOWN)."""
    if reply.answer == UNKNOWN:
        return 0
    return 1 + bool(reply.scene_name) + bool(reply.will_demonstrate)


def teacher_question(q):
    """A learner's question (the dict bala._q_core returns) as the teachers' Question."""
    return Question(q["id"], q["stamp"], q["text"], q["proposed_scene"], tuple(q["candidates"]))


def clip_verb_vectors(clip):
    """A clip's cached per-frame verb vectors (features.FeatureExtractor: NaN rows before the
    window fills) -> a list with None for those frames."""
    rows = clip.get("lstm")
    if rows is None:
        return [None] * clip["frames"]
    return [None if np.isnan(row).any() else row for row in np.asarray(rows, np.float32)]


class StreamPlayer:
    """Plays clips into a learner and answers its questions with a cooperator."""

    def __init__(self, learner, cooperator, params, trace=None, verbs=None):
        """verbs: features.ContinuousVerbs for the "continuous" stream; None plays each clip's own verbs."""
        self.learner = learner
        self.verbs = verbs
        self.cooperator = cooperator
        self.params = params
        self.t = 1000.0
        self.pending = []      # (due time, question, truth)
        self.trace = trace
        self.acts = 0          # human acts spent on answers so far
        # Frames on which the learner decided a scene without asking (no question on the frame,
        # none awaiting an answer), and how many of those decisions were wrong (not the clip's
        # scene: a known scene decided on a new scene's frame is wrong too); learning: while the
        # human answers, test: the frozen test passes.
        self.unasked = {"learning": [0, 0], "test": [0, 0]}

    def play(self, clip, learning=True):
        """Plays one clip; returns (decision, asked questions, per-frame novelty after skip)."""
        dt = 1.0 / self.params.rate_hz
        start = self.t
        scenes_rows, novelty, all_novelty, asked = [], [], [], []
        if self.verbs is not None:
            verbs, vectors = self.verbs.clip_with_vectors(clip)
        else:
            verbs, vectors = clip["verbs"], clip_verb_vectors(clip)
        for i in range(clip["frames"]):
            self.t = start + i * dt
            self._deliver(learning)
            for belief in self.learner.frame(self.t, clip["nouns"][i], verbs[i], vectors[i]):
                q = belief["question"]
                if belief["decision"] and q is None and belief.get("waiting") != WAITING_ANSWER:
                    counts = self.unasked["learning" if learning else "test"]
                    counts[0] += 1
                    counts[1] += belief["decision"] != clip["scene"]
                if q is not None:
                    asked.append(q)
                    if learning:
                        self.pending.append((self.t + self.params.answer_delay_s, q, clip["scene"]))
                    else:
                        self.learner.abandon(q, self.t)
                if self.trace is not None:
                    self.trace.append((self.t, clip["scene"], dict(zip(belief["scenes"], belief["confidences"])),
                                       belief["novelty"], q is not None))
                if self.t - start >= self.params.skip_s:
                    scenes_rows.append(dict(zip(belief["scenes"], belief["confidences"])))
                    all_novelty.append(belief["novelty"])
                    if belief.get("evidence", True):
                        novelty.append(belief["novelty"])
        if self.verbs is None:  # the true segmentation: a pause, and every answer in before the next clip
            self.t = start + clip["frames"] * dt + self.params.gap_s
            self._deliver(learning, flush=True)
        else:  # the camera streams on: the next clip's first frame is the next frame
            self.t = start + clip["frames"] * dt
        names = sorted({s for row in scenes_rows for s in row})
        matrix = np.array([[row.get(s, np.nan) for s in names] for row in scenes_rows], float) \
            if names else np.zeros((0, 0))
        return clip_decision(names, matrix) if names else None, asked, NoveltyTrace(novelty, all_novelty)

    def finish_learning(self):
        """Before learning is frozen: the answers still on their way arrive (time moves to the last one)."""
        if self.pending:
            self.t = max(self.t, max(due for due, _, _ in self.pending))
            self._deliver(True, flush=True)

    def _deliver(self, learning, flush=False):
        keep = []
        for due, q, truth in self.pending:
            if flush or due <= self.t:
                reply = self.cooperator.answer(teacher_question(q), (truth, "", "act"))
                if learning:
                    self.acts += human_acts(reply)
                    self.learner.answer(q, reply, max(self.t, due))
            else:
                keep.append((due, q, truth))
        self.pending = keep


def run_order(make_learner, order, interactive, test, params, make_verbs=None):
    """One cross-validation run of the protocol, offline.

    make_learner(): a fresh learner; order: scene names in order of introduction;
    interactive / test: {scene: [clip features]}; make_verbs(): a fresh features.ContinuousVerbs
    (required for params.stream "continuous"). Returns a RunResult."""
    if params.stream not in ("clips", "continuous"):
        raise ValueError("stream must be 'clips' or 'continuous', not %r" % params.stream)
    if params.stream == "continuous" and make_verbs is None:
        raise ValueError("the continuous stream needs make_verbs (the LSTM that runs over it)")
    learner = make_learner()
    cooperator = SimulatedCooperator(error_rate=params.error_rate, seed=params.seed)
    trace = []
    verbs = make_verbs() if params.stream == "continuous" else None
    try:
        return run_protocol(StreamPlayer(learner, cooperator, params, trace, verbs), order, interactive, test, params,
                            trace)
    finally:
        close = getattr(learner, "close", None)
        if close:
            close()


def run_protocol(player, order, interactive, test, params, trace=None, test_every_step=True):
    """The protocol's steps over any player: player.play(clip, learning) -> (decision, questions
    asked, per-frame novelty after skip_s). The offline StreamPlayer plays clip features into
    an in-process learner; bala.evaluation.online plays the same clips (scene, seed) through
    the stand-in and the ROS nodes. test_every_step=False tests only after the last step
    (the accuracy matrix then has that row only; novelty positives are not measured)."""
    rng = random.Random(params.seed)
    steps, rows, positives, negatives, positives_all, negatives_all = [], [], [], [], [], []
    positives_by_scene = {}
    cursor = {s: 0 for s in order}
    final = []

    def next_clip(scene):
        clips = interactive[scene]
        clip = clips[cursor[scene] % len(clips)]
        cursor[scene] += 1
        return clip

    def acts_so_far():
        return getattr(player, "acts", None)

    for k, scene in enumerate(order):
        known = order[:k]
        questions, recent, shown = [], [], 0
        stable = False
        acts_before = acts_so_far()
        while shown < params.max_step_clips:
            decision, asked, _ = player.play(next_clip(scene))
            shown += 1
            questions += asked
            recent.append(decision == scene and not asked)
            if len(recent) >= params.stable_clips and all(recent[-params.stable_clips:]):
                stable = True
                break
            if known:
                _, asked_old, _ = player.play(next_clip(rng.choice(known)))
                questions += asked_old
                if asked_old:
                    recent.append(False)
        finish = getattr(player, "finish_learning", None)
        if finish:
            finish()
        # A player that cannot see the answers (the live one) counts a human act per question.
        acts = len(questions) if acts_before is None else acts_so_far() - acts_before
        steps.append(StepResult(scene, len(questions), stable, shown,
                                [q["proposed_scene"] or "?" for q in questions], acts))
        if not test_every_step and k + 1 < len(order):
            continue
        row = {}
        final = []
        for learned in order[:k + 1]:
            correct = 0
            for clip in test[learned]:
                decision, _, novelty = player.play(clip, learning=False)
                correct += decision == learned
                negatives.extend(novelty)
                negatives_all.extend(getattr(novelty, "all_frames", novelty))
                final.append((learned, decision))
            row[learned] = correct / float(len(test[learned]))
        rows.append(row)
        if test_every_step and k + 1 < len(order):
            for clip in test[order[k + 1]]:
                _, _, novelty = player.play(clip, learning=False)
                positives.extend(novelty)
                positives_all.extend(getattr(novelty, "all_frames", novelty))
                positives_by_scene.setdefault(order[k + 1], []).extend(getattr(novelty, "all_frames", novelty))
    return RunResult(list(order), steps, rows, positives, negatives, trace if trace is not None else [], final,
                     positives_all, negatives_all, positives_by_scene,
                     {k: list(v) for k, v in getattr(player, "unasked", {}).items()})
