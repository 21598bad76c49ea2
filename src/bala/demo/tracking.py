"""ROS-free bookkeeping of a live run: per-clip decisions from beliefs, interactions per
scene. Used by the demo director and the online evaluation (ground truth is allowed here:
this is the evaluation side, never the learner)."""
from dataclasses import dataclass, field

import numpy as np

from bala.evaluation.metrics import clip_decision
from bala.teachers.simulated import performed_scene


@dataclass
class ClipRecord:
    clip_id: str
    scene: str
    start: float
    end: float = None
    beliefs: list = field(default_factory=list)   # (stamp, {scene: confidence}, novelty, decision)
    decision: str = None
    learned_at_start: tuple = ()

    def decide(self, skip_s=3.0):
        """The clip's decision: highest mean confidence over its frames after skip_s
        seconds (the learner's window filling), as in bala.evaluation.metrics."""
        frames = [b for b in self.beliefs if b[0] >= self.start + skip_s] or self.beliefs
        scenes = sorted({s for b in frames for s in b[1]})
        if not scenes:
            self.decision = None
            return None
        matrix = np.array([[b[1].get(s, np.nan) for s in scenes] for b in frames], dtype=float)
        self.decision = clip_decision(scenes, matrix)
        return self.decision

    def max_novelty(self):
        return max((b[2] for b in self.beliefs), default=0.0)


class RunTracker:
    """Follows ground truth and beliefs; closes a clip when the ground-truth clip id changes."""

    def __init__(self, skip_s=3.0):
        self.skip_s = skip_s
        self.current = None
        self.clips = []          # closed ClipRecords
        self.interactions = []   # (question_stamp, truth scene or None, Interaction-like dict)
        self.learned = []        # scene names in order of learning
        self.learned_stamp = {}  # scene -> stamp of the first belief that knew it
        self.stable = {}         # scene -> the learner's stopping rule holds (latest belief)
        self._truth = []         # (stamp, scene, clip_id, phase) for attribution

    def on_truth(self, stamp, scene, clip_id, phase):
        self._truth.append((stamp, scene, clip_id, phase))
        if len(self._truth) > 20000:
            del self._truth[:10000]
        if performed_scene(scene, phase) is None:
            return None
        if self.current is None or clip_id != self.current.clip_id:
            closed = self._close(stamp)
            self.current = ClipRecord(clip_id, scene, stamp, learned_at_start=tuple(self.learned))
            return closed
        return None

    def _close(self, stamp):
        if self.current is None:
            return None
        self.current.end = stamp
        self.current.decide(self.skip_s)
        self.clips.append(self.current)
        closed, self.current = self.current, None
        return closed

    def finish(self, stamp):
        return self._close(stamp)

    def on_belief(self, stamp, scenes, confidences, novelty, decision, stable=()):
        """stable: per scene of `scenes`, whether the learner has stopped confirming it (empty when
        the belief does not say)."""
        if stable:
            self.stable = dict(zip(scenes, stable))
        for scene in scenes:
            if scene not in self.learned:
                self.learned.append(scene)
                self.learned_stamp[scene] = stamp
        if self.current is not None and stamp >= self.current.start:
            self.current.beliefs.append((stamp, dict(zip(scenes, confidences)), novelty, decision))

    def settled(self, scenes):
        """Whether the learner's stopping rule holds for every one of `scenes` (the latest belief's
        SceneBelief.stable): learned, and no more questions to confirm them."""
        return all(self.stable.get(scene, False) for scene in scenes)

    def truth_at(self, stamp):
        best = None
        for entry in reversed(self._truth):
            if entry[0] <= stamp:
                best = entry
                break
        return best

    def scene_at(self, stamp):
        """The scene performed at stamp (performed_scene of the latest truth not after it), or None."""
        truth = self.truth_at(stamp)
        return performed_scene(truth[1], truth[3]) if truth else None

    def learned_before(self, scene, stamp):
        """Whether a belief up to `stamp` already knew `scene`. A question's answer can teach its
        scene before the Interaction message arrives, so "was it new when asked?" is decided by
        stamps, not by what is known on arrival."""
        return scene in self.learned_stamp and self.learned_stamp[scene] <= stamp

    def on_interaction(self, question_stamp, record):
        """Counts a question for the scene performed at its frame; one asked while the person
        walks between two scenes (phase "transition", which the simulated cooperator cannot
        answer either) is about no scene (None)."""
        self.interactions.append((question_stamp, self.scene_at(question_stamp), record))

    def interactions_per_scene(self):
        counts = {}
        for _, scene, _ in self.interactions:
            counts[scene] = counts.get(scene, 0) + 1
        return counts

    @staticmethod
    def accuracy(clips):
        """Fraction of clips decided as their true scene (NaN for no clips)."""
        clips = list(clips)
        if not clips:
            return float("nan")
        return sum(1 for c in clips if c.decision == c.scene) / float(len(clips))

    def known_clips(self):
        """Closed clips whose scene was already learned when they started (running accuracy)."""
        return [c for c in self.clips if c.scene in c.learned_at_start]


class NewSceneFlags:
    """Which scenes were flagged as new before they were learned (the demo's summary and the e2e
    test's check; the paper's Fig. 9): a belief with novelty >= threshold while the true scene was
    not yet known, or a "what is it?" question (no proposed scene) about a scene not yet learned
    at the question's stamp. Callers pass performed_scene (None during a walk between scenes, which
    performs none). flagged: {scene: how}, the first way each scene was flagged."""

    def __init__(self, threshold=0.5):
        self.threshold = threshold
        self.flagged = {}

    def on_belief(self, truth_scene, known_before, novelty):
        if truth_scene and truth_scene not in known_before and novelty >= self.threshold:
            self.flagged.setdefault(truth_scene, "novelty %.2f" % novelty)

    def on_question(self, truth_scene, proposed_scene, learned_before):
        if truth_scene and not proposed_scene and not learned_before:
            self.flagged.setdefault(truth_scene, "asked 'what is it?'")
