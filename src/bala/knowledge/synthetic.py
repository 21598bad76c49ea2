"""A random knowledge graph at the paper's scale, for the benchmark (not for learning).

The paper's graph has 7737 nouns, 3771 verbs and (BALA's Fig. 3 data) 63,873 edges. Edge
ends are drawn with Zipf-like popularity (a few hub words such as "man" or "table", many
rare ones), as in caption co-occurrence; weights are uniform in [0.05, 1]."""
import numpy as np

from .store import COOCCURRENCE, NOUN, VERB

PAPER_NOUNS, PAPER_VERBS, PAPER_EDGES = 7737, 3771, 63873


def write_synthetic_graph(graph_store, nouns=PAPER_NOUNS, verbs=PAPER_VERBS, edges=PAPER_EDGES, seed=0):
    """Fills an empty GraphStore; returns the node ids in insertion order."""
    rng = np.random.default_rng(seed)
    n = nouns + verbs
    with graph_store.transaction() as con:
        con.executemany("INSERT INTO node(kind, name, count) VALUES (?, ?, ?)",
                        [(NOUN, "noun%05d" % i, 1.0) for i in range(nouns)]
                        + [(VERB, "verb%05d" % i, 1.0) for i in range(verbs)])
        ids = [r[0] for r in con.execute("SELECT id FROM node ORDER BY id")]
        popularity = 1.0 / np.arange(1, n + 1) ** 0.8
        popularity /= popularity.sum()
        order = rng.permutation(n)  # hubs spread over nouns and verbs
        pairs = set()
        while len(pairs) < edges:
            a = order[rng.choice(n, size=edges, p=popularity)]
            b = order[rng.choice(n, size=edges, p=popularity)]
            for x, y in zip(a.tolist(), b.tolist()):
                if x != y:
                    pairs.add((min(x, y), max(x, y)))
                    if len(pairs) == edges:
                        break
        weights = rng.uniform(0.05, 1.0, size=edges)
        graph_store.insert_edges(con, ((ids[a], ids[b], COOCCURRENCE, float(w))
                                       for (a, b), w in zip(sorted(pairs), weights)))
    return ids
