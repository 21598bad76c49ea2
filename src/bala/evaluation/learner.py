"""BALA in-process: the very cores the nodes run, wired as the nodes wire them.

knowledge_node's SceneWordsCore (bag of words + graph associations) feeds q_learner's C++
core (bala._q_core); scene events go back to the graph (SceneWordsCore.apply_scene_event)
and a new scene's transfer priors come from the graph (SceneWordsCore.transfer_priors), as
through the ROS topics and services. Time is the frames' stamps (seconds)."""
import os
import shutil

from bala import _q_core
from bala.knowledge import KnowledgeGraph, build
from bala.knowledge.scene_words import NS, SceneWordsCore, SceneWordsParams
from bala.knowledge.store import NOUN, VERB

EVENT_CODES = {"learned": 0, "reinforced": 1, "forgotten": 2, "reset": 3}


class BalaLearner:
    name = "bala"

    def __init__(self, graph_db, workdir, q_settings=None, words_params=None):
        """graph_db: the pretrained knowledge graph (copied: learning changes the copy only)."""
        os.makedirs(workdir, exist_ok=True)
        path = os.path.join(workdir, "knowledge.db")
        for suffix in ("", "-wal", "-shm"):
            if os.path.exists(path + suffix):
                os.remove(path + suffix)
        if graph_db:
            shutil.copy(graph_db, path)
        self.graph = KnowledgeGraph.open(path)
        self.words = SceneWordsCore(self.graph, words_params or SceneWordsParams(),
                                    build.wordnet_links_for(build.BuildParams()))
        self.q = _q_core.QLearner(q_settings or {}, "")
        self.known_names = set()

    def close(self):
        self.graph.close()

    def frame(self, stamp, nouns, verbs, verb_vector=None):
        """One frame's candidates ((ids, words, confidences) per kind; verbs None before the
        LSTM window fills) and its verb vector (None before the window fills) -> the learner's
        belief dicts (usually one). The vector goes with the frame's words, as q_learner pairs
        /bala/verb_vector with /bala/words by stamp."""
        beliefs = []
        vector = [] if verb_vector is None else [float(v) for v in verb_vector]
        for out in self.scene_words(stamp, nouns, verbs):
            entries = out.entries
            belief = self.q.observe([e.id for e in entries], [e.kind for e in entries], [e.weight for e in entries],
                                    out.window_start / NS, out.window_end / NS, out.stamp / NS, vector)
            beliefs.append(belief)
        self._sync_events()
        return beliefs

    def scene_words(self, stamp, nouns, verbs):
        """One frame's candidates into knowledge_node's core -> its SceneWords outputs (usually one)."""
        stamp_ns = int(round(stamp * NS))
        outputs, _ = self.words.on_candidates(NOUN, stamp_ns, *nouns)
        if verbs is not None:
            more, _ = self.words.on_candidates(VERB, stamp_ns, *verbs)
            outputs += more
        return outputs

    def answer(self, question, reply, now):
        """Gives the teacher's Answer to a question dict; returns (ok, message)."""
        priors = []
        if reply.scene_name and not self.q.has_scene(reply.scene_name):
            priors = self.words.transfer_priors(reply.scene_name)
        result = self.q.answer(question["id"], reply.answer, reply.scene_name, reply.will_demonstrate, priors, now)
        self._sync_events()
        return result

    def abandon(self, question, now):
        return self.q.abandon(question["id"], now, "evaluation: learning frozen")

    def _sync_events(self):
        for event in self.q.take_events():
            ids = [i for i, _ in event["window"]]
            weights = [w for _, w in event["window"]]
            self.words.apply_scene_event(EVENT_CODES[event["kind"]], event["scene"], ids, weights)

    def scenes(self):
        return [s["name"] for s in self.q.scenes()]
