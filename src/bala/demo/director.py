"""demo_director: plays the demo's story on the stand-in and narrates it in the terminal.

It reads what a spectator would (ground truth, the learner's beliefs, the questions and
answers) and switches the stand-in's scenes; it never talks to the learner itself."""
import json
import os
import signal
import sys
import time

import rospy
import yaml

from bala.demo.stage import LiveStage
from bala.demo.tracking import NewSceneFlags
from bala.teachers.simulated import performed_scene

ANSWER = {0: "no answer", 1: "YES", 2: "NO"}


def end_launch():
    """Ends the roslaunch that started this node the way Ctrl-C does: every node shuts down cleanly
    (roslaunch reports a required node that exits as "died", whatever its exit code). Does
    nothing, and returns False, when the parent process is not roslaunch (rosrun, rostest)."""
    parent = os.getppid()
    try:
        with open("/proc/%d/cmdline" % parent, "rb") as f:
            arguments = f.read().split(b"\0")
    except OSError:
        return False
    if not any(os.path.basename(a) == b"roslaunch" for a in arguments[:2]):
        return False
    os.kill(parent, signal.SIGINT)
    return True


def say(text):
    sys.stdout.write(text + "\n")
    sys.stdout.flush()


class DemoDirector:
    def __init__(self):
        story_file = rospy.get_param("~story", "")
        with open(story_file) as f:
            self.story = yaml.safe_load(f)
        self.summary_file = rospy.get_param("~summary_file", "")
        self.memory_dir = rospy.get_param("~memory_dir", "")
        self.flags = NewSceneFlags(self.story.get("novelty_threshold", 0.5))
        self.start_wall = time.monotonic()
        self.stage = LiveStage(self.story.get("skip_seconds", 3.0), on_clip=self.report_clip,
                               on_belief=self.on_belief, on_interaction=self.on_interaction)
        self.tracker = self.stage.tracker
        self.lock = self.stage.lock

    # ------------------------------------------------------------------ narration (stage hooks)
    def on_belief(self, msg, known_before):
        for scene in self.tracker.learned[len(known_before):]:
            say("  >> learned a new scene: %s (%d scenes known, %d interactions so far)"
                % (scene, len(self.tracker.learned), msg.interactions))
        truth = self.stage.last_truth
        if truth is not None:
            self.flags.on_belief(performed_scene(truth.scene, truth.phase), known_before, msg.novelty)

    def on_interaction(self, msg):
        stamp = msg.question_stamp.to_sec()
        scene = self.tracker.scene_at(stamp)
        if scene is not None:
            self.flags.on_question(scene, msg.proposed_scene, self.tracker.learned_before(scene, stamp))
        answer = ANSWER.get(msg.answer, "?")
        if msg.scene_name:
            answer += ", it is %s" % msg.scene_name
        say("  [t=%5.1fs] robot asks: %-40s human: %s" % (self.elapsed(), msg.text, answer))

    def report_clip(self, clip):
        known = clip.scene in clip.learned_at_start
        running = self.tracker.accuracy(self.tracker.known_clips())
        say("  clip %-22s -> decided %-14s %s  running accuracy %s"
            % (clip.scene, clip.decision or "(none)", ("ok" if clip.decision == clip.scene else "WRONG") if known
               else "(not yet learned)", "%.2f" % running if running == running else "-"))

    # ------------------------------------------------------------------ story
    def elapsed(self):
        return time.monotonic() - self.start_wall

    def phase_done(self, phase):
        learned = set(self.tracker.learned)
        if not set(phase.get("learn", [])) <= learned:
            return False
        need = phase.get("stable_clips", 1)
        for scene in set(phase.get("learn", [])) | set(phase.get("rotate", [])):
            recent = [c for c in self.tracker.clips if c.scene == scene and scene in c.learned_at_start][-need:]
            if len(recent) < need or any(c.decision != scene for c in recent):
                return False
        return True

    def phase_settled(self, phase):
        """The learner no longer asks to confirm any scene the phase teaches."""
        return self.tracker.settled(phase.get("learn", []))

    def run(self):
        self.stage.wait_ready()
        say("bala demo: the robot watches the stand-in's person and learns scenes by asking a human.")
        final_clips = []
        outcome = {"phases": []}
        for phase in self.story["phases"]:
            say("\n== %s" % phase["title"])
            phase_start = self.elapsed()
            with self.lock:
                first_interaction = len(self.tracker.interactions)
            if phase.get("sequence"):
                for scene in phase["sequence"]:
                    clip = self.stage.show(scene)
                    if clip is not None:
                        final_clips.append(clip)
                outcome["phases"].append({"title": phase["title"], "seconds": self.elapsed() - phase_start,
                                          "interactions": self.interactions_since(first_interaction)})
                continue
            i = 0
            while not rospy.is_shutdown() and self.elapsed() - phase_start < phase["max_seconds"]:
                self.stage.show(phase["rotate"][i % len(phase["rotate"])])
                i += 1
                with self.lock:
                    if self.phase_done(phase) and (not phase.get("settle") or self.phase_settled(phase)):
                        break
            with self.lock:
                done = self.phase_done(phase)
                settled = self.phase_settled(phase)
            settling = ""
            if phase.get("settle"):
                settling = (", the learner stopped asking about %s" % ", ".join(phase["learn"]) if settled
                            else ", the learner still confirms some of its scenes")
            say("   phase %s after %.0f s%s" % ("complete" if done else "INCOMPLETE (time budget spent)",
                                                self.elapsed() - phase_start, settling))
            outcome["phases"].append({"title": phase["title"], "complete": done, "settled": settled,
                                      "seconds": self.elapsed() - phase_start,
                                      "interactions": self.interactions_since(first_interaction)})
        return self.summarize(final_clips, outcome)

    def interactions_since(self, first):
        """Questions asked since the first-th, counted by the scene being performed when asked
        ("(between scenes)" when none was)."""
        with self.lock:
            counts = {}
            for _, scene, _ in self.tracker.interactions[first:]:
                key = scene if scene is not None else "(between scenes)"
                counts[key] = counts.get(key, 0) + 1
            return counts

    def summarize(self, final_clips, outcome):
        with self.lock:
            per_scene = self.tracker.interactions_per_scene()
            learned = list(self.tracker.learned)
            accuracy = self.tracker.accuracy(final_clips)
            flagged = dict(self.flags.flagged)
        say("\n== Summary")
        say("  scenes learned:        %s" % ", ".join(learned))
        for scene in learned:
            say("  interactions %-14s %d" % (scene + ":", per_scene.get(scene, 0)))
        if per_scene.get(None):
            say("  interactions (between scenes): %d" % per_scene[None])
        say("  total interactions:    %d" % sum(per_scene.values()))
        for scene, how in flagged.items():
            say("  flagged as new:        %s (%s)" % (scene, how))
        say("  final pass accuracy:   %.2f (%d of %d clips)" % (accuracy, sum(c.decision == c.scene for c in final_clips),
                                                                 len(final_clips)))
        say("  wall time:             %.0f s" % self.elapsed())
        if self.memory_dir:
            say("  learned memory is in:  %s" % self.memory_dir)
        outcome.update({"learned": learned, "interactions": {str(k): v for k, v in per_scene.items()},
                        "flagged_new": flagged, "final_accuracy": accuracy,
                        "final_clips": [{"scene": c.scene, "decision": c.decision} for c in final_clips],
                        "clips": [{"scene": c.scene, "decision": c.decision, "known": c.scene in c.learned_at_start,
                                   "max_novelty": c.max_novelty()} for c in self.tracker.clips],
                        "wall_seconds": self.elapsed(), "memory_dir": self.memory_dir})
        if self.summary_file:
            os.makedirs(os.path.dirname(os.path.abspath(self.summary_file)), exist_ok=True)
            with open(self.summary_file, "w") as f:
                json.dump(outcome, f, indent=2)
        return outcome
