"""The episodic memory's cost per frame: q_learner's core (bala._q_core) with 100 scenes of 100
remembered verb vectors each (10,000, filled by labels on random 80-d vectors), timed on one
frame of words with and without a verb vector (median of 300 frames).

    /usr/bin/python3 tools/bench_episodic_memory.py     (in a sourced devel space)"""
import time

import numpy as np

from bala import _q_core


def main():
    rng = np.random.default_rng(0)
    learner = _q_core.QLearner({"ask_after_frames": 100000})
    t = 0.0
    for scene in range(100):
        ids = list(range(scene * 5, scene * 5 + 5))
        for _ in range(20):  # 20 labels of 5 frames each: 100 vectors a scene
            for _ in range(5):
                t += 0.1
                learner.observe(ids, [1] * 5, [1.0] * 5, t - 0.1, t, t, rng.standard_normal(80).tolist())
            learner.label("scene %d" % scene, now=t)
    print("remembered vectors: %d over %d scenes" % (sum(learner.exemplars()), len(learner.exemplars())))
    for with_vector in (False, True):
        times = []
        for _ in range(300):
            t += 0.1
            vector = rng.standard_normal(80).tolist() if with_vector else []
            start = time.perf_counter()
            learner.observe([0, 1, 2, 3, 4], [1] * 5, [1.0] * 5, t - 0.1, t, t, vector)
            times.append(time.perf_counter() - start)
        print("one frame %s a verb vector: median %.3f ms" % ("with" if with_vector else "without",
                                                          1000 * float(np.median(times))))


if __name__ == "__main__":
    main()
