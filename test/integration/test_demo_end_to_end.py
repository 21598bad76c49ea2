"""End to end on the stand-in with the shipped models (issues 6, 8 and 33).

A shortened story (demo.launch with a story file of test/integration/: the stand-in's person,
the whole pipeline from an empty memory, the simulated cooperator answering) is run once and
recorded with record.launch; the tests judge its summary, then replay the bag through
replay.launch into a fresh memory, answered by the recorded answers only. Each roslaunch gets
its own master on a free port. BALA_E2E_STORY picks the story: `paper` (demo_short.yaml, the
paper's Fig. 8 and 9: do_nothing + wipe_table, then open_door, then take_phone never taught) or
`novel` (story_novel.yaml: four other scenes, novel types of config/scene_types.yaml among
them, another stand-in seed), or a story file's path. Every story has the same shape: phase 1
teaches two scenes against each other, phase 2 a third, phase 3 meets a fourth (expect_novel).

Skipped, with the reason, while no model set has been shipped (make pretrain).

Run by `make e2e` (about 5 min; not part of make test, for its 15-minute budget). Two groups.
Every run: each phase reaches its goal within its time budget, the third scene is learned
without losing the first two, the fourth is asked about and learned, all four are in the
memory, and the replayed bag learns the same scenes. With BALA_E2E_STRICT=1 (make e2e) also the
paper's figures: <= 10 interactions for the first two, no question about them afterwards, the
fourth flagged as new. Those are borderline with the shipped perception and vary from run to run
(README, "Live end to end"), so a plain `pytest test/integration` leaves them out."""
import glob
import json
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time

import pytest
import yaml

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from private_master import free_port  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODELS = os.environ.get("BALA_MODEL_DIR", os.path.join(ROOT, "models"))
STORIES = {"paper": "demo_short.yaml", "novel": "story_novel.yaml"}
_story = os.environ.get("BALA_E2E_STORY", "paper")
STORY = os.path.join(ROOT, "test", "integration", STORIES[_story]) if _story in STORIES else os.path.abspath(_story)
with open(STORY) as _f:
    _story_spec = yaml.safe_load(_f)
_phases = _story_spec["phases"]
STORY_SEED = int(_story_spec.get("seed", 0))  # the stand-in's world seed (demo.launch seed)
FIRST_TWO = tuple(_phases[0]["learn"])    # taught against each other
THIRD = _phases[1]["learn"][0]            # taught next, without losing the first two
FOURTH = _phases[2]["expect_novel"]       # met later, never taught before: asked about, learned
ALL_FOUR = FIRST_TWO + (THIRD, FOURTH)

STRICT = os.environ.get("BALA_E2E_STRICT") == "1"
paper_figure = pytest.mark.skipif(not STRICT, reason="paper-figure threshold, borderline with the shipped perception: "
                                  "run by `make e2e` (BALA_E2E_STRICT=1)")

pytestmark = pytest.mark.skipif(not os.path.exists(os.path.join(MODELS, "manifest.json")),
                                reason="no shipped model set in models/ yet (make pretrain)")


def roslaunch(workdir, name, args, timeout_s):
    """Runs `roslaunch bala ARGS` on a master of its own until it ends by itself (its required
    node finished); returns its exit code. Stops it and fails after timeout_s."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, ROS_HOME=os.path.join(workdir, "ros_home"),
               ROS_LOG_DIR=os.path.join(workdir, "log"), PYTHONUNBUFFERED="1")
    with open(os.path.join(workdir, name + ".log"), "w") as log:
        proc = subprocess.Popen(["roslaunch", "-p", str(port), "bala"] + args, env=env, stdout=log,
                                stderr=subprocess.STDOUT, cwd=workdir, start_new_session=True)
        try:
            return proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
            pytest.fail("%s did not finish within %d s (log: %s)" % (name, timeout_s, log.name))


def log_tail(workdir, name, lines=60):
    with open(os.path.join(workdir, name + ".log"), errors="replace") as f:
        return "".join(f.readlines()[-lines:])


def learned_scenes(memory_dir):
    with sqlite3.connect("file:%s?mode=ro" % os.path.join(memory_dir, "q_matrix.sqlite"), uri=True) as db:
        return sorted(row[0] for row in db.execute("SELECT name FROM scenes"))


@pytest.fixture(scope="module")
def run():
    workdir = tempfile.mkdtemp(prefix="bala_e2e_")
    summary_file = os.path.join(workdir, "summary.json")
    rc = roslaunch(workdir, "demo", ["demo.launch", "story:=" + STORY, "seed:=%d" % STORY_SEED,
                                     "memory_dir:=" + os.path.join(workdir, "memory"),
                                     "summary_file:=" + summary_file, "model_dir:=" + MODELS, "viz:=false",
                                     "record:=" + os.path.join(workdir, "demo")], timeout_s=400)
    assert os.path.exists(summary_file), "the demo wrote no summary (exit %s):\n%s" % (rc, log_tail(workdir, "demo"))
    with open(summary_file) as f:
        summary = json.load(f)
    summary["workdir"] = workdir
    return summary


def test_learns_the_first_two_against_each_other(run):
    first = run["phases"][0]
    assert first["complete"], "phase 1 incomplete: %s" % json.dumps(run, indent=1)
    clips = [c for c in run["clips"] if c["scene"] in FIRST_TWO and c["known"]]
    assert clips and clips[-1]["decision"] == clips[-1]["scene"], clips


@paper_figure
def test_learns_the_first_two_within_ten_interactions(run):
    first = run["phases"][0]
    assert first["complete"], "phase 1 incomplete: %s" % json.dumps(run, indent=1)
    assert sum(first["interactions"].values()) <= 10, first["interactions"]


@paper_figure
def test_then_recognises_both_without_asking(run):
    later = run["phases"][1:]
    asked = {s: sum(p["interactions"].get(s, 0) for p in later) for s in FIRST_TWO}
    assert asked == {s: 0 for s in FIRST_TWO}, "asked again about learned scenes: %s" % asked
    clips = [c for c in run["clips"] if c["scene"] in FIRST_TWO and c["known"]]
    wrong = [c for c in clips if c["decision"] != c["scene"]]
    assert len(clips) >= 3 and not wrong, "clips after learning: %s" % clips


def test_learns_the_third_without_losing_the_first_two(run):
    assert run["phases"][1]["complete"], run["phases"][1]
    after = [c for c in run["clips"][-6:] if c["known"] and c["scene"] in FIRST_TWO + (THIRD,)]
    assert after and all(c["decision"] == c["scene"] for c in after), after


def test_asks_about_the_fourth_and_learns_it(run):
    assert run["phases"][2]["complete"], run["phases"][2]
    assert run["phases"][2]["interactions"].get(FOURTH, 0) >= 1, run["phases"][2]


@paper_figure
def test_flags_the_fourth_as_new(run):
    assert FOURTH in run["flagged_new"], run["flagged_new"]


def test_all_four_scenes_are_learned(run):
    assert sorted(run["learned"]) == sorted(ALL_FOUR)
    assert learned_scenes(os.path.join(run["workdir"], "memory")) == sorted(ALL_FOUR)


def test_replayed_bag_learns_the_same_scenes_with_the_recorded_answers(run):
    workdir = run["workdir"]
    bags = glob.glob(os.path.join(workdir, "demo_*.bag"))
    assert len(bags) == 1, "expected one recorded bag, found %s" % os.listdir(workdir)
    replay_memory = os.path.join(workdir, "replay_memory")
    roslaunch(workdir, "replay", ["replay.launch", "bag:=" + bags[0], "memory_dir:=" + replay_memory,
                                  "model_dir:=" + MODELS], timeout_s=400)
    assert learned_scenes(replay_memory) == sorted(run["learned"]), log_tail(workdir, "replay")
