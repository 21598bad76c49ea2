"""The knowledge_node's logic without ROS: word candidates in, scene words out.

Candidates arrive per frame and kind (nouns from the CNN, verbs from the LSTM), stamped with
the camera frame's stamp. Words are identified by their lemma and kind; the ids the scene
words carry are the knowledge graph's node ids (the q_learner's Q-row keys), not the
perception vocabularies' ids.

One SceneWords output per frame: a frame is published when its nouns and (unless
``require_verbs`` is off) its verbs have both arrived, or as soon as a newer frame arrives
(so a missing or late LSTM delays the output by one frame, never stops it). The output is
the two bags of words over the window ending at that frame (bow.py) plus the graph's
associations of those words (graph.py), ASSOCIATED, the ``max_associated`` strongest.
"""
import collections
import math
import re
import threading

from .. import text
from .bow import SlidingBagOfWords
from .graph import AssociationParams
from .store import NOUN, SCENE, VERB

ASSOCIATED = 2  # SceneWords.ASSOCIATED
NS = 1000000000

_WORD_RE = re.compile(r"^[a-z0-9][a-z0-9 _'\-]{0,63}$")
SCENE_NAME_RE = re.compile(r"^[a-z0-9_ ]{1,64}$")

Entry = collections.namedtuple("Entry", "id word kind weight via")  # via: strongest source (ASSOCIATED)
Output = collections.namedtuple("Output", "stamp window_start window_end entries")  # stamps in ns


class BadInput(ValueError):
    """A message or request that is refused; nothing changed."""


class SceneWordsParams:
    def __init__(self, window=0.1, min_confidence=0.1, min_score=0.15, max_nouns=10, max_verbs=10,
                 max_associated=10, require_verbs=True, add_unknown_words=True,
                 label_word_weight=1.0, relearn_rate=0.5, association=None):
        self.window = float(window)
        self.min_confidence, self.min_score = float(min_confidence), float(min_score)
        self.max_nouns, self.max_verbs, self.max_associated = int(max_nouns), int(max_verbs), int(max_associated)
        self.require_verbs, self.add_unknown_words = bool(require_verbs), bool(add_unknown_words)
        self.label_word_weight, self.relearn_rate = float(label_word_weight), float(relearn_rate)
        self.association = association or AssociationParams()
        if not 0.0 < self.label_word_weight <= 1.0:
            raise ValueError("label_word_weight must be in (0, 1]")


class SceneWordsCore:
    """Thread-safe: candidate callbacks and service calls may come from different threads."""

    def __init__(self, graph, params=None, word_links=None):
        """word_links: the relations callable for words added at run time (build.wordnet_links_for)."""
        self.graph = graph
        self.params = p = params or SceneWordsParams()
        self.word_links = word_links
        window_ns = int(round(p.window * NS))
        self._bags = {NOUN: SlidingBagOfWords(window_ns, p.min_confidence, p.min_score, p.max_nouns),
                      VERB: SlidingBagOfWords(window_ns, p.min_confidence, p.min_score, p.max_verbs)}
        self._pending = None  # (stamp, set of kinds arrived) of the frame not yet published
        self._published = None  # stamp of the newest published frame
        self.last_output = None
        self._lock = threading.RLock()
        # A window's associations spread over word-word relations only: through learned scenes,
        # one scene's window would activate the words of every scene sharing a word with it, and
        # the learner's rewards would then move those words between scenes (found by the
        # offline evaluation). Transfer priors for a new scene's name still use scene links.
        self._window_association = p.association.words_only()

    # ------------------------------------------------------------------ candidates
    def _validate(self, kind, stamp, ids, words, confidences):
        if kind not in (NOUN, VERB):
            raise BadInput("kind %r is neither NOUN (0) nor VERB (1)" % (kind,))
        if stamp <= 0:
            raise BadInput("the header stamp is zero")
        if not len(ids) == len(words) == len(confidences):
            raise BadInput("ids, words and confidences have different lengths (%d, %d, %d)"
                           % (len(ids), len(words), len(confidences)))
        for word, confidence in zip(words, confidences):
            if not (isinstance(confidence, (int, float)) and math.isfinite(confidence) and 0.0 <= confidence <= 1.0):
                raise BadInput("confidence %r of %r is not in [0, 1]" % (confidence, word))
            if not _WORD_RE.match(word):
                raise BadInput("%r is not a lemma (lowercase letters, digits, ' _-, 1 to 64)" % (word,))

    def _resolve(self, kind, words):
        """Graph ids of (kind, word); adds or refuses unknown words (before anything changes)."""
        unknown = [w for w in words if self.graph.lookup(kind, w) is None]
        if unknown and not self.params.add_unknown_words:
            raise BadInput("words not in the knowledge graph: %s" % ", ".join(sorted(set(unknown))))
        for word in unknown:
            self.graph.add_word(kind, word, self.word_links)
        return [self.graph.lookup(kind, w) for w in words]

    def on_candidates(self, kind, stamp, ids, words, confidences):
        """One WordCandidates message (stamp in ns). Returns the outputs now due (0, 1 or 2).

        Raises BadInput, changing nothing, for a bad message."""
        with self._lock:
            self._validate(kind, stamp, ids, words, confidences)
            graph_ids = self._resolve(kind, words)
            reset = False
            newest = max((b.newest for b in self._bags.values() if b.newest is not None), default=None)
            if newest is not None and stamp <= newest - self._bags[kind].window:
                reset = True  # the clock went back (simulation restart, bag loop): start afresh
                for bag in self._bags.values():
                    bag.clear()
                self._pending = self._published = None
            outputs = []
            if self._pending is not None and stamp > self._pending[0]:
                outputs.append(self._output(self._pending[0]))  # superseded: publish what it has
                self._pending = None
            confidences_by_id = {}
            for graph_id, confidence in zip(graph_ids, confidences):
                confidences_by_id[graph_id] = max(confidence, confidences_by_id.get(graph_id, 0.0))
            self._bags[kind].add(stamp, confidences_by_id)
            if self._published is None or stamp > self._published:
                if self._pending is None:
                    self._pending = (stamp, set())
                if stamp == self._pending[0]:
                    self._pending[1].add(kind)
                    needed = {NOUN, VERB} if self.params.require_verbs else {NOUN}
                    if needed <= self._pending[1]:
                        outputs.append(self._output(stamp))
                        self._pending = None
            return outputs, reset

    def _output(self, end):
        frames = self._bags[NOUN].frames_until(end) + self._bags[VERB].frames_until(end)
        start = min(f.stamp for f in frames) if frames else end
        entries = []
        seeds = {}
        for kind in (NOUN, VERB):
            for word_id, score in self._bags[kind].words(end):
                entries.append(Entry(word_id, self.graph.node(word_id).name, kind, score, None))
                seeds[word_id] = score
        if seeds and self.params.max_associated > 0:
            for a in self.graph.associate(seeds, self._window_association, explain=True)[:self.params.max_associated]:
                entries.append(Entry(a.id, a.name, ASSOCIATED, a.weight, a.via))
        self._published = end
        self.last_output = Output(end, start, end, entries)
        return self.last_output

    # ------------------------------------------------------------------ text and scenes
    def resolve_text(self, phrase, add_missing=False):
        """Graph ids of a phrase's words ("wipe_table", "cleaning the floor"), and the words
        that are not in the graph. Each token is taken as the part of speech bala.text tags
        it with, else as the other one if the graph only knows that; with add_missing, a
        WordNet word the graph lacks is added (with its WordNet links)."""
        tokens = text.tokenize(phrase.replace("_", " "))
        tags = text.tag(tokens)
        ids, missing = [], []
        for token, pos in zip(tokens, tags):
            if token in text.STOPWORDS and token not in ("nothing", "nobody"):
                continue
            order = [pos, "n" if pos == "v" else "v"] if pos else ["v", "n"]
            found = None
            for p in order:
                found = self.graph.lookup(NOUN if p == "n" else VERB, text.lemmatize(token, p))
                if found is not None:
                    break
            if found is None and add_missing and pos is not None:
                found = self.graph.add_word(NOUN if pos == "n" else VERB, text.lemmatize(token, pos),
                                            self.word_links)
            if found is None:
                missing.append(token)
            elif found not in ids:
                ids.append(found)
        return ids, missing

    @staticmethod
    def _check_scene_name(name):
        if not SCENE_NAME_RE.match(name) or not name.strip():
            raise BadInput("scene name %r must be 1 to 64 characters of [a-z0-9_ ]" % (name,))

    def _check_seeds(self, ids, weights, what):
        if weights and len(weights) != len(ids):
            raise BadInput("%s: ids and weights have different lengths (%d, %d)" % (what, len(ids), len(weights)))
        for i, node_id in enumerate(ids):
            if not self.graph.has(node_id):
                raise BadInput("%s: unknown id %d" % (what, node_id))
            if weights and not (math.isfinite(weights[i]) and 0.0 <= weights[i] <= 1.0):
                raise BadInput("%s: weight %r of id %d is not in [0, 1]" % (what, weights[i], node_id))

    def learn_scene(self, name, word_ids=(), weights=()):
        """Links scene `name` to its words (one transaction). Returns (scene id, {word id: weight}, note).

        The words are word_ids with weights, or, when word_ids is empty, the nouns and verbs of
        the current window with their scores; the words of the name itself are added with
        ``label_word_weight``."""
        with self._lock:
            self._check_scene_name(name)
            word_ids, weights = list(word_ids), list(weights)
            self._check_seeds(word_ids, weights, "learn_scene")
            if len(weights) != len(word_ids):
                raise BadInput("learn_scene: weights must be given for every word id")
            for node_id, weight in zip(word_ids, weights):
                if self.graph.node(node_id).kind == SCENE:
                    raise BadInput("learn_scene: id %d is a scene, not a word" % node_id)
                if weight <= 0.0:
                    raise BadInput("learn_scene: weight of id %d must be > 0" % node_id)
            links = dict(zip(word_ids, weights))
            source = "the given words"
            if not word_ids:
                source = "the current window"
                if self.last_output is not None:
                    links = {e.id: e.weight for e in self.last_output.entries if e.kind in (NOUN, VERB)}
            label_ids, missing = self.resolve_text(name, add_missing=True)
            for node_id in label_ids:
                links[node_id] = max(links.get(node_id, 0.0), self.params.label_word_weight)
            if not links:
                raise BadInput("learn_scene: no words to link to %r (empty window, name words unknown)" % name)
            scene_id, result = self.graph.learn_scene(name, links, self.params.relearn_rate)
            note = "linked %r to %d words from %s and its name" % (name, len(result), source)
            if missing:
                note += "; name words not in WordNet or the graph: %s" % ", ".join(missing)
            return scene_id, result, note

    # The learner's scene changes (q_learner's scene_events), applied to the graph: the one
    # place this glue lives, for knowledge_node and the offline evaluation alike.
    LEARNED, REINFORCED, FORGOTTEN, RESET = 0, 1, 2, 3  # SceneEvent constants

    def apply_scene_event(self, event, name, ids=(), weights=(), learner_scenes=None):
        """Keeps the graph's scene nodes in step with the Q matrix's columns. Returns a note,
        or None when nothing changed. LEARNED / REINFORCED link the scene to the rewarded
        window's word nodes (scene nodes and non-positive weights are skipped), FORGOTTEN
        removes it, RESET removes every scene. Raises BadInput for a refused change.

        learner_scenes: the scenes the learner holds now (its list_scenes), to check the
        destructive events against: FORGOTTEN is refused for a scene the learner still holds,
        and RESET removes only the scenes it no longer holds. So a stale or forged event on
        the topic (anyone may publish one) takes nothing the learner still knows."""
        with self._lock:
            if event in (self.LEARNED, self.REINFORCED):
                links = [(i, w) for i, w in zip(ids, weights)
                         if w > 0.0 and self.graph.has(i) and self.graph.node(i).kind != SCENE]
                _, _, note = self.learn_scene(name, [i for i, _ in links], [min(1.0, float(w)) for _, w in links])
                return note
            held = set(learner_scenes) if learner_scenes is not None else set()
            if event == self.FORGOTTEN:
                if name in held:
                    raise BadInput("the learner still holds scene %r: a stale or forged event; nothing forgotten"
                                   % name)
                self.forget_scene(name)
                return "forgot scene %r with the learner" % name
            if event == self.RESET:
                gone = [scene for scene in self.graph.scenes() if scene not in held]
                for scene in gone:
                    self.forget_scene(scene)
                kept = len(self.graph.scenes())
                if kept:
                    return "the learner was reset: forgot %d scenes, kept the %d it still holds" % (len(gone), kept)
                return "the learner was reset: forgot every scene"
            raise BadInput("unknown scene event %r" % (event,))

    def transfer_priors(self, name):
        """[(id, weight)] for a new scene called `name`: its words (weight 1) and what the graph
        associates with them, as the q_learner asks knowledge_node's associate service."""
        try:
            seeds, associations, _ = self.associate(name.replace("_", " "))
        except BadInput:
            return []
        return [(int(i), float(w)) for i, w in seeds] + [(int(a.id), float(a.weight)) for a in associations]

    def forget_scene(self, name):
        with self._lock:
            self._check_scene_name(name)
            scene_id = self.graph.forget_scene(name)
            if scene_id is None:
                raise BadInput("no learned scene %r" % name)
            return scene_id

    def associate(self, phrase, ids=(), weights=()):
        """(seeds [(id, weight)], [Association], missing words) for a phrase and/or ids."""
        with self._lock:
            ids, weights = list(ids), list(weights)
            self._check_seeds(ids, weights, "associate")
            text_ids, missing = self.resolve_text(phrase) if phrase.strip() else ([], [])
            seeds = collections.OrderedDict((i, 1.0) for i in text_ids)
            for i, node_id in enumerate(ids):
                seeds[node_id] = max(seeds.get(node_id, 0.0), weights[i] if weights else 1.0)
            return list(seeds.items()), self.graph.associate(dict(seeds), explain=True), missing


# ---------------------------------------------------------------------- marker layout
_GOLDEN_ANGLE = math.pi * (3.0 - math.sqrt(5.0))
KIND_HEIGHT = {NOUN: 0.0, VERB: 0.4, SCENE: 0.8}


def node_position(node_id, kind, radius=1.0):
    """A fixed place for a node in the rviz view (x, y, z in metres, relative to the marker
    origin): a sunflower spiral by id, one layer per kind, so a node never moves."""
    r = radius * math.sqrt(((node_id * 0.6180339887) % 1.0) * 0.85 + 0.15)
    angle = node_id * _GOLDEN_ANGLE
    return (r * math.cos(angle), r * math.sin(angle), KIND_HEIGHT.get(kind, 0.0))
