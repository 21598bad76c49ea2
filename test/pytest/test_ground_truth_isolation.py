"""The stand-in's ground truth (/standin/scene, bala/StandinScene) reaches only the simulated
cooperator and the evaluation: no learner node's code, launch file or configuration names it,
nor the services that steer the person (the learner sees only frames and the human's answers)."""
import os

import pytest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")

# Everything the learner runs: frame_capture, cnn_node, lstm_node, knowledge_node, q_learner.
LEARNER = [
    "src/frame_capture", "include/bala/frame_capture", "include/bala/ros/frame_capture_nodelet.h",
    "src/bala/perception", "scripts/cnn_node", "scripts/lstm_node",
    "src/bala/knowledge", "src/bala/knowledge_node.py", "scripts/knowledge_node",
    "src/q_learner", "include/bala/q_learner", "include/bala/ros/q_learner_node.h",
    "launch_xml/frame_capture.launch", "launch_xml/perception.launch", "launch_xml/knowledge_node.launch",
    "launch_xml/q_learner.launch",
    "config/frame_capture.yaml", "config/cnn_node.yaml", "config/lstm_node.yaml", "config/knowledge_node.yaml",
    "config/q_learner.yaml",
]
FORBIDDEN = ["standin/scene", "StandinScene", "standin/set_scene", "standin/demonstrate"]


def learner_files():
    for entry in LEARNER:
        path = os.path.join(ROOT, entry)
        assert os.path.exists(path), "learner path %s is gone: update this test" % entry
        if os.path.isfile(path):
            yield entry, path
            continue
        for folder, _, names in os.walk(path):
            for name in sorted(names):
                if name.endswith((".py", ".cpp", ".h", ".launch", ".yaml", ".xml")) or "." not in name:
                    full = os.path.join(folder, name)
                    yield os.path.relpath(full, ROOT), full


@pytest.mark.parametrize("word", FORBIDDEN)
def test_no_learner_file_names_the_ground_truth(word):
    offenders = []
    for rel, path in learner_files():
        with open(path, encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                if word in line:
                    offenders.append("%s:%d: %s" % (rel, number, line.strip()))
    assert not offenders, "the learner must not read the stand-in's ground truth:\n" + "\n".join(offenders)


def test_the_learner_files_are_found():
    files = [rel for rel, _ in learner_files()]
    assert len(files) > 20
    assert any(rel.endswith("cnn_node.py") for rel in files)
    assert any(rel.endswith("q_learner_node.cpp") for rel in files)
