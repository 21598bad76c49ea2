#!/usr/bin/python3
"""Benchmark of the knowledge graph at the paper's scale (not a test; run by `make bench`).

Writes a synthetic graph (7737 nouns, 3771 verbs, 63,873 edges) to a temporary SQLite file,
then measures
  kg_load_s:   opening it (integrity check included) and building the in-memory arrays,
               median of 5 loads, seconds;
  kg_assoc_ms: one two-hop association from a frame's bag of words (10 nouns + 10 verbs
               with random scores), median over 2000 queries, milliseconds;
and prints them as one JSON object (plus the 95th percentile and the graph's size)."""
import argparse
import json
import os
import statistics
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src"))

import numpy as np  # noqa: E402

from bala.knowledge import GraphStore, KnowledgeGraph  # noqa: E402
from bala.knowledge.synthetic import write_synthetic_graph  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--queries", type=int, default=2000)
    parser.add_argument("--loads", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bala-kg-bench-") as folder:
        path = os.path.join(folder, "knowledge.db")
        store = GraphStore(path)
        write_synthetic_graph(store)
        store.close()
        loads = []
        for _ in range(args.loads):
            started = time.perf_counter()
            graph = KnowledgeGraph.open(path)
            loads.append(time.perf_counter() - started)
            counts = graph.counts()
            graph.close()
        graph = KnowledgeGraph.open(path)
        rng = np.random.default_rng(1)
        ids = np.array(sorted(graph._index))
        nouns, verbs = ids[:counts["nouns"]], ids[counts["nouns"]:]
        times = []
        for _ in range(args.queries):
            seeds = {int(i): float(c) for i, c in zip(
                np.concatenate([rng.choice(nouns, 10, replace=False), rng.choice(verbs, 10, replace=False)]),
                rng.uniform(0.15, 1.0, 20))}
            started = time.perf_counter()
            graph.associate(seeds, explain=True)
            times.append((time.perf_counter() - started) * 1e3)
        graph.close()
    times.sort()
    print(json.dumps({"kg_load_s": round(statistics.median(loads), 4),
                      "kg_assoc_ms": round(statistics.median(times), 4),
                      "kg_assoc_p95_ms": round(times[int(0.95 * len(times))], 4),
                      "kg_nodes": counts["nouns"] + counts["verbs"], "kg_edges": counts["edges"]}))


if __name__ == "__main__":
    main()
