"""The knowledge graph in memory: nodes with stable uint32 ids, weighted edges in CSR arrays,
spreading-activation association, and the run-time updates (learn / forget a scene).

Every update is written to the SQLite store in one transaction first and applied in memory
only after the commit, so memory never holds knowledge the disk does not.

Association (spreading activation, at most two hops)
----------------------------------------------------
Seeds are node ids with an activation a_s in [0, 1] (a word's bag-of-words score, or 1 for a
label's words). Where two words are linked by several relations (co-occurrence and WordNet,
say) the pair's weight is their noisy-OR, w = 1 - prod(1 - w_r), so every edge weight w_ij
is in (0, 1].

* hop 1: each of the ``fanout`` strongest neighbours j of a seed s receives the contribution
  a_s * w_sj * decay (the bound keeps hub words such as "man" from costing thousands of
  edges per frame; their strongest links are their most specific ones);
* hop 2: the ``hop2_sources`` most active hop-1 nodes (activation >= ``min_weight``) spread
  again the same way: neighbour k receives  act1_j * w_jk * decay;
* the contributions c reaching one node combine by noisy-OR:  act = 1 - prod(1 - c),
  so a node supported by several seeds is more active than one supported by one, and
  every activation stays in [0, 1] and below 1 - prod over its supporters of (1 - decay);
* seeds are left out of the result; nodes with act >= ``min_weight`` are returned, the
  ``max_results`` strongest first.
"""
import collections
import threading

import numpy as np

from . import store as st
from .store import NOUN, SCENE, SCENE_WORD, VERB

Association = collections.namedtuple("Association", "id kind name weight via")
Node = collections.namedtuple("Node", "id kind name")


class AssociationParams:
    """Spreading-activation parameters (see the module docstring)."""

    def __init__(self, hops=2, decay=0.8, fanout=32, hop2_sources=16, min_weight=0.05, max_results=20,
                 through_scenes=True):
        if hops not in (0, 1, 2):
            raise ValueError("hops must be 0, 1 or 2")
        if not 0.0 < decay <= 1.0:
            raise ValueError("decay must be in (0, 1]")
        if fanout < 1:
            raise ValueError("fanout must be >= 1")
        self.hops, self.decay, self.fanout, self.hop2_sources = hops, float(decay), int(fanout), int(hop2_sources)
        self.min_weight, self.max_results = float(min_weight), int(max_results)
        # False: activation neither reaches nor passes through learned-scene nodes (word-word
        # relations only), as for the words a camera window activates.
        self.through_scenes = bool(through_scenes)

    def words_only(self):
        """The same parameters, spreading over word-word relations only."""
        p = AssociationParams(self.hops, self.decay, self.fanout, self.hop2_sources, self.min_weight,
                              self.max_results, through_scenes=False)
        return p


def _noisy_or_by_key(keys, values):
    """Unique keys and 1 - prod(1 - v) of the values of each key."""
    unique, inverse = np.unique(keys, return_inverse=True)
    log_miss = np.bincount(inverse, weights=np.log1p(-np.minimum(values, 1.0 - 1e-12)),
                           minlength=len(unique))
    return unique, inverse, -np.expm1(log_miss)


class KnowledgeGraph:
    """Nodes (nouns, verbs, learned scenes) and weighted undirected edges, backed by a GraphStore.

    Reads (associate, lookup) and updates may come from different threads (rospy callbacks
    and services); a lock serialises them.
    """

    def __init__(self, store, params=None):
        self.store = store
        self.params = params or AssociationParams()
        self._lock = threading.RLock()
        self._load()

    @classmethod
    def open(cls, path=None, params=None, on_corrupt="refuse"):
        """The graph of the database at path; on_corrupt as GraphStore's."""
        return cls(st.GraphStore(path, on_corrupt), params)

    def close(self):
        self.store.close()

    # ------------------------------------------------------------------ loading
    def _load(self):
        nodes = self.store.nodes()
        self._ids = np.array([n[0] for n in nodes], dtype=np.int64)
        self._kinds = np.array([n[1] for n in nodes], dtype=np.uint8)
        self._names = [n[2] for n in nodes]
        self._index = {int(i): k for k, i in enumerate(self._ids)}
        self._by_name = {(n[1], n[2]): n[0] for n in nodes}
        edges = self.store.edges()
        if edges:
            e = np.array(edges, dtype=np.float64)
            # ids are loaded sorted, so an id's index is its rank
            self._ea = np.searchsorted(self._ids, e[:, 0].astype(np.int64))
            self._eb = np.searchsorted(self._ids, e[:, 1].astype(np.int64))
            if not (np.array_equal(self._ids[self._ea], e[:, 0]) and np.array_equal(self._ids[self._eb], e[:, 1])):
                raise st.StoreError("%s: an edge refers to a node that does not exist" % self.store.path)
            self._erel = e[:, 2].astype(np.uint8)
            self._ew = e[:, 3]
        else:
            self._ea = self._eb = np.zeros(0, np.int64)
            self._erel = np.zeros(0, np.uint8)
            self._ew = np.zeros(0, np.float64)
        self._build_csr()

    def _build_csr(self):
        """CSR adjacency (both directions) with the relations of one pair merged by noisy-OR."""
        n = len(self._ids)
        if len(self._ea):
            pair = self._ea * n + self._eb
            unique, _, weight = _noisy_or_by_key(pair, self._ew)
            a, b = unique // n, unique % n
            src = np.concatenate([a, b])
            dst = np.concatenate([b, a])
            w = np.concatenate([weight, weight])
            order = np.lexsort((-w, src))  # rows by source, each row strongest first
            self._nbr, self._w = dst[order], w[order]
            self._indptr = np.concatenate([[0], np.cumsum(np.bincount(src, minlength=n))])
        else:
            self._nbr, self._w = np.zeros(0, np.int64), np.zeros(0)
            self._indptr = np.zeros(n + 1, np.int64)

    # ------------------------------------------------------------------ reads
    def __len__(self):
        return len(self._ids)

    @property
    def edge_count(self):
        """Distinct linked pairs (relations of one pair counted once)."""
        return len(self._nbr) // 2

    def counts(self):
        """{"nouns": n, "verbs": n, "scenes": n, "edges": n}."""
        kinds = np.bincount(self._kinds, minlength=3)
        return {"nouns": int(kinds[NOUN]), "verbs": int(kinds[VERB]), "scenes": int(kinds[SCENE]),
                "edges": self.edge_count}

    def lookup(self, kind, name):
        """The id of the node (kind, name), or None."""
        with self._lock:
            return self._by_name.get((kind, name))

    def node(self, node_id):
        """Node(id, kind, name); KeyError for an unknown id."""
        with self._lock:
            k = self._index[int(node_id)]
            return Node(int(self._ids[k]), int(self._kinds[k]), self._names[k])

    def has(self, node_id):
        with self._lock:
            return int(node_id) in self._index

    def scenes(self):
        """{scene name: id}."""
        return {self._names[k]: int(self._ids[k]) for k in np.flatnonzero(self._kinds == SCENE)}

    def neighbours(self, node_id):
        """[(id, weight)] of a node, strongest first."""
        k = self._index[int(node_id)]
        lo, hi = self._indptr[k], self._indptr[k + 1]
        order = np.argsort(-self._w[lo:hi], kind="stable")
        return [(int(self._ids[self._nbr[lo + j]]), float(self._w[lo + j])) for j in order]

    def relations(self, a, b):
        """{relation: weight} stored between the nodes a and b."""
        ka, kb = self._index[int(a)], self._index[int(b)]
        lo, hi = min(ka, kb), max(ka, kb)
        mask = (self._ea == lo) & (self._eb == hi) | (self._ea == hi) & (self._eb == lo)
        return {int(r): float(w) for r, w in zip(self._erel[mask], self._ew[mask])}

    def scene_words(self, scene_id):
        """{word id: weight} of a learned scene."""
        k = self._index[int(scene_id)]
        mask = (self._erel == SCENE_WORD) & ((self._ea == k) | (self._eb == k))
        other = np.where(self._ea[mask] == k, self._eb[mask], self._ea[mask])
        return {int(self._ids[o]): float(w) for o, w in zip(other, self._ew[mask])}

    # ------------------------------------------------------------------ association
    def _spread(self, sources, activation, decay, fanout, through_scenes=True):
        """(neighbour index, contribution, source index) of the `fanout` strongest edges
        leaving each source (without scene neighbours unless through_scenes)."""
        starts = self._indptr[sources]
        lengths = np.minimum(self._indptr[sources + 1] - starts, fanout)
        total = int(lengths.sum())
        if total == 0:
            empty = np.zeros(0, np.int64)
            return empty, np.zeros(0), empty
        first = np.cumsum(lengths) - lengths
        positions = np.repeat(starts - first, lengths) + np.arange(total)
        contribution = self._w[positions] * np.repeat(activation * decay, lengths)
        neighbours, origins = self._nbr[positions], np.repeat(sources, lengths)
        if not through_scenes:
            keep = self._kinds[neighbours] != SCENE
            return neighbours[keep], contribution[keep], origins[keep]
        return neighbours, contribution, origins

    def associate(self, seeds, params=None, explain=False):
        """Spreading activation from seeds {id: activation in [0, 1]} (module docstring).

        Returns [Association(id, kind, name, weight, via)], strongest first, seeds excluded;
        ``via`` is the id of the node that contributed most (only with explain=True, else None).
        Raises ValueError for an unknown id or an activation that is NaN or outside [0, 1]."""
        p = params or self.params
        with self._lock:
            if not seeds or p.hops == 0:
                return []
            try:
                src = np.fromiter((self._index[int(i)] for i in seeds), np.int64, len(seeds))
            except KeyError as e:
                raise ValueError("unknown node id %s" % e.args[0])
            act = np.fromiter((float(seeds[i]) for i in seeds), np.float64, len(seeds))
            if not np.all((act >= 0.0) & (act <= 1.0)):  # also false for NaN
                raise ValueError("seed activations must be in [0, 1], got %s" % act.tolist())
            nbr, contribution, origin = self._spread(src, act, p.decay, p.fanout, p.through_scenes)
            if p.hops == 2 and len(nbr):
                unique, _, act1 = _noisy_or_by_key(nbr, contribution)
                keep = ~np.isin(unique, src) & (act1 >= p.min_weight)
                unique, act1 = unique[keep], act1[keep]
                if len(unique) > p.hop2_sources:
                    top = np.argpartition(-act1, p.hop2_sources - 1)[:p.hop2_sources]
                    unique, act1 = unique[top], act1[top]
                nbr2, contribution2, origin2 = self._spread(unique, act1, p.decay, p.fanout, p.through_scenes)
                nbr = np.concatenate([nbr, nbr2])
                contribution = np.concatenate([contribution, contribution2])
                origin = np.concatenate([origin, origin2])
            if not len(nbr):
                return []
            unique, inverse, weight = _noisy_or_by_key(nbr, contribution)
            keep = ~np.isin(unique, src) & (weight >= p.min_weight)
            candidates = np.flatnonzero(keep)
            if len(candidates) > p.max_results:
                candidates = candidates[np.argpartition(-weight[candidates], p.max_results - 1)[:p.max_results]]
            candidates = candidates[np.argsort(-weight[candidates], kind="stable")]
            via = {}
            if explain:
                # the strongest contribution to each node: sort by (node, -contribution)
                order = np.lexsort((-contribution, inverse))
                first = order[np.concatenate([[True], np.diff(inverse[order]) != 0])]
                via = dict(zip(inverse[first].tolist(), self._ids[origin[first]].tolist()))
            return [Association(int(self._ids[unique[c]]), int(self._kinds[unique[c]]),
                                self._names[unique[c]], float(weight[c]), via.get(int(c)))
                    for c in candidates]

    # ------------------------------------------------------------------ updates
    def _apply_new_node(self, node_id, kind, name):
        self._index[node_id] = len(self._ids)
        self._ids = np.append(self._ids, node_id)
        self._kinds = np.append(self._kinds, np.uint8(kind))
        self._names.append(name)
        self._by_name[(kind, name)] = node_id
        self._indptr = np.append(self._indptr, self._indptr[-1])

    def _apply_edges(self, remove_mask, rows):
        """Drops the edges in remove_mask and appends rows (a id, b id, relation, weight)."""
        keep = ~remove_mask
        self._ea, self._eb = self._ea[keep], self._eb[keep]
        self._erel, self._ew = self._erel[keep], self._ew[keep]
        if rows:
            idx = self._index
            self._ea = np.append(self._ea, [idx[a] for a, _, _, _ in rows]).astype(np.int64)
            self._eb = np.append(self._eb, [idx[b] for _, b, _, _ in rows]).astype(np.int64)
            self._erel = np.append(self._erel, [r for _, _, r, _ in rows]).astype(np.uint8)
            self._ew = np.append(self._ew, [w for _, _, _, w in rows]).astype(np.float64)
        self._build_csr()

    def add_word(self, kind, name, relations=None):
        """Adds a noun or verb seen at run time (one transaction); returns its id.

        relations: optional callable (kind, name, graph) -> [(other id, relation, weight)]
        giving its links to existing words (build.wordnet_links_for). An existing word's id
        is returned unchanged."""
        if kind not in (NOUN, VERB):
            raise ValueError("add_word: kind must be NOUN or VERB")
        with self._lock:
            existing = self.lookup(kind, name)
            if existing is not None:
                return existing
            links = relations(kind, name, self) if relations else []
            with self.store.transaction() as con:
                node_id = self.store.insert_node(con, kind, name)
                rows = [(node_id, other, rel, w) for other, rel, w in links if other != node_id]
                self.store.insert_edges(con, rows)
            self._apply_new_node(node_id, kind, name)
            self._apply_edges(np.zeros(len(self._ea), bool), rows)
            return node_id

    def learn_scene(self, name, word_weights, relearn_rate=0.5, min_link=0.05):
        """Links scene `name` to its words {word id: weight in (0, 1]} (one transaction).

        A new scene gets a new node and the given links. A scene learned before keeps its id;
        each link moves toward the new weight, w <- (1 - rate) * w_old + rate * w_new (a word
        absent now has w_new = 0), and links below min_link are dropped.
        Returns (scene id, {word id: weight})."""
        if not 0.0 < relearn_rate <= 1.0:
            raise ValueError("relearn_rate must be in (0, 1]")
        with self._lock:
            for word_id, weight in word_weights.items():
                if not self.has(word_id):
                    raise ValueError("unknown word id %d" % word_id)
                if self.node(word_id).kind == SCENE:
                    raise ValueError("id %d is a scene, not a word" % word_id)
                if not 0.0 < weight <= 1.0:  # also false for NaN
                    raise ValueError("link weight %r of word %d is not in (0, 1]" % (weight, word_id))
            scene_id = self.lookup(SCENE, name)
            if scene_id is None:
                links = dict(word_weights)
            else:
                old = self.scene_words(scene_id)
                links = {}
                for word_id in set(old) | set(word_weights):
                    w = (1 - relearn_rate) * old.get(word_id, 0.0) + relearn_rate * word_weights.get(word_id, 0.0)
                    if w >= min_link:
                        links[word_id] = min(w, 1.0)
            with self.store.transaction() as con:
                new_scene = scene_id is None
                if new_scene:
                    scene_id = self.store.insert_node(con, SCENE, name)
                else:
                    con.execute("DELETE FROM edge WHERE relation = ? AND (a = ? OR b = ?)",
                                (SCENE_WORD, scene_id, scene_id))
                rows = [(scene_id, w, SCENE_WORD, weight) for w, weight in links.items()]
                self.store.insert_edges(con, rows)
            if new_scene:
                self._apply_new_node(scene_id, SCENE, name)
            k = self._index[scene_id]
            remove = (self._erel == SCENE_WORD) & ((self._ea == k) | (self._eb == k))
            self._apply_edges(remove, rows)
            return scene_id, links

    def forget_scene(self, name):
        """Removes a learned scene and its links (one transaction). Its id is never reused.

        Returns the scene's former id, or None when no such scene is known."""
        with self._lock:
            scene_id = self.lookup(SCENE, name)
            if scene_id is None:
                return None
            with self.store.transaction() as con:
                con.execute("DELETE FROM edge WHERE a = ? OR b = ?", (scene_id, scene_id))
                con.execute("DELETE FROM node WHERE id = ?", (scene_id,))
            # Rebuild the in-memory arrays without the node (rare: a forget is a user action).
            k = self._index[scene_id]
            remove = (self._ea == k) | (self._eb == k)
            keep_nodes = np.ones(len(self._ids), bool)
            keep_nodes[k] = False
            remap = np.cumsum(keep_nodes) - 1
            ea, eb = remap[self._ea[~remove]], remap[self._eb[~remove]]
            self._erel, self._ew = self._erel[~remove], self._ew[~remove]
            self._ea, self._eb = ea, eb
            self._ids, self._kinds = self._ids[keep_nodes], self._kinds[keep_nodes]
            del self._names[k]
            del self._by_name[(SCENE, name)]
            self._index = {int(i): j for j, i in enumerate(self._ids)}
            self._build_csr()
            return scene_id
