"""Builds the knowledge graph from captions: words, co-occurrence and WordNet relations.

Input: a bala clip corpus (doc/corpus_format.md: the captions in its index.json) or an
MSVD-style ``video_corpus.csv`` (VideoID, Start, End, Language, Description; one clip per
VideoID/Start/End). Each caption is split into noun and verb lemmas by
``bala.text.caption_words``.

Co-occurrence weighting (normalised PMI over clips)
---------------------------------------------------
All captions of a clip describe the same event, so the unit of co-occurrence is the clip,
not the sentence ("a man wipes the table" / "someone cleans a desk" link wipe, clean, table
and desk). A word's presence in clip k is the fraction of the clip's captions that contain
it, x_wk in (0, 1]; with one caption per clip this is the usual 0/1 count. With N clips:

    p(w)    = sum_k x_wk / N
    p(a, b) = sum_k x_ak * x_bk / N        (a and b in two captions drawn from one clip)
    npmi    = log(p(a, b) / (p(a) p(b))) / -log p(a, b)            in [-1, 1]

An edge is kept when npmi >= ``min_npmi`` and the two words share at least
``min_pair_clips`` clips; its weight is npmi. Each word then keeps its ``max_fanout``
strongest co-occurrence edges (an edge survives if either end keeps it), which bounds the
work of one association.

WordNet relations (between words of the graph)
----------------------------------------------
For a word, its senses are its first ``senses`` WordNet synsets (the most frequent ones).
Relations, with their weights (``WORDNET_WEIGHTS``):

* synonym (0.9): another lemma of one of its senses;
* hypernym (0.7 / 0.5): a lemma of a hypernym of a sense (one level) or of a hypernym's
  hypernym (two levels), or of a direct hyponym ("desk" is a kind of "table");
* derivation (0.8): a derivationally related form, across nouns and verbs (cleaning ~ clean);
* sibling (0.4): a co-hyponym, another kind of the same hypernym (wipe ~ scrub: both rub);
* shared hyponym (0.4): both are hypernyms of one word ("sweep" is a way to wipe and a way
  to clean, so wipe ~ clean).
Groups (siblings of one hypernym, hypernyms of one hyponym word) with more than
``max_group`` members in the graph are too general to mean anything and are skipped.
A relation found from either word's senses links the pair.

Rebuilding into an existing database keeps every known word's id (new words get new ids,
in sorted order), replaces the corpus and WordNet edges and keeps learned scenes and their
links; the whole rebuild is one transaction.
"""
import argparse
import collections
import csv
import functools
import json
import math
import os
import sys
import time

from .. import text
from . import store as st
from .store import COOCCURRENCE, DERIVATION, HYPERNYM, NOUN, SHARED_HYPONYM, SIBLING, SYNONYM, VERB

WORDNET_WEIGHTS = {SYNONYM: 0.9, DERIVATION: 0.8, HYPERNYM: 0.7, SIBLING: 0.4, SHARED_HYPONYM: 0.4}
HYPERNYM_TWO_LEVELS = 0.5
_POS = {NOUN: "n", VERB: "v"}
_KIND = {"n": NOUN, "v": VERB}


class CorpusError(ValueError):
    """The corpus file cannot be read as a bala corpus or an MSVD-style CSV."""


class BuildParams:
    def __init__(self, min_npmi=0.1, min_pair_clips=2, max_fanout=32, wordnet=True, senses=3,
                 max_group=40, language="English"):
        self.min_npmi, self.min_pair_clips, self.max_fanout = float(min_npmi), int(min_pair_clips), int(max_fanout)
        self.wordnet, self.senses, self.max_group = bool(wordnet), int(senses), int(max_group)
        self.language = language

    def as_dict(self):
        return dict(vars(self))


# ---------------------------------------------------------------------- reading corpora
def read_clips(path, language="English"):
    """[(clip id, [captions])] from a bala corpus (folder or index.json) or an MSVD-style CSV."""
    if os.path.isdir(path):
        path = os.path.join(path, "index.json")
    if not os.path.isfile(path):
        raise CorpusError("no corpus at %s (expected a corpus folder, its index.json or a .csv)" % path)
    if path.endswith(".csv"):
        return _read_msvd_csv(path, language)
    try:
        with open(path) as f:
            index = json.load(f)
    except (OSError, ValueError) as e:
        raise CorpusError("cannot read corpus index %s: %s" % (path, e))
    if not isinstance(index, dict) or not str(index.get("format", "")).startswith("bala-corpus/"):
        raise CorpusError("%s is not a bala corpus index (format bala-corpus/1)" % path)
    clips = []
    for clip in index.get("clips", []):
        captions = [c for c in clip.get("captions", []) if isinstance(c, str) and c.strip()]
        if captions:
            clips.append((str(clip.get("id")), captions))
    return clips


def _read_msvd_csv(path, language):
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        needed = {"VideoID", "Start", "End", "Language", "Description"}
        missing = needed - set(reader.fieldnames or [])
        if missing:
            raise CorpusError("%s lacks the MSVD columns %s" % (path, ", ".join(sorted(missing))))
        clips = collections.OrderedDict()
        for row in reader:
            if language and row["Language"] != language:
                continue
            description = (row["Description"] or "").strip()
            if description:
                key = "%s_%s_%s" % (row["VideoID"], row["Start"], row["End"])
                clips.setdefault(key, []).append(description)
    return list(clips.items())


# ---------------------------------------------------------------------- co-occurrence
class Counts:
    """Soft clip counts of words and word pairs (module docstring)."""

    def __init__(self):
        self.clips = 0
        self.captions = 0
        self.word = collections.Counter()         # (kind, lemma) -> sum_k x_wk
        self.pair = collections.Counter()         # ((kind, lemma), (kind, lemma)) sorted -> sum_k x_a x_b
        self.pair_clips = collections.Counter()   # same keys -> clips with both
        self.clip_ids = []                        # the clips counted (provenance)


def count_clips(clips, caption_words=None):
    caption_words = caption_words or _cached_caption_words()
    counts = Counts()
    for clip_id, captions in clips:
        presence = collections.Counter()
        for caption in captions:
            nouns, verbs = caption_words(caption)
            presence.update({(NOUN, n) for n in nouns} | {(VERB, v) for v in verbs})
        if not presence:
            continue
        counts.clips += 1
        counts.clip_ids.append(str(clip_id))
        counts.captions += len(captions)
        x = {w: c / len(captions) for w, c in presence.items()}
        counts.word.update(x)
        words = sorted(x)
        for i, a in enumerate(words):
            xa = x[a]
            for b in words[i + 1:]:
                counts.pair[(a, b)] += xa * x[b]
                counts.pair_clips[(a, b)] += 1
    return counts


def _cached_caption_words():
    cache = {}

    def words(caption):
        if caption not in cache:
            cache[caption] = text.caption_words(caption)
        return cache[caption]
    return words


def npmi(p_ab, p_a, p_b):
    """Normalised pointwise mutual information in [-1, 1] (1 when p_ab = 1)."""
    if p_ab >= 1.0:
        return 1.0
    return math.log(p_ab / (p_a * p_b)) / -math.log(p_ab)


def cooccurrence_edges(counts, params):
    """{(word a, word b): npmi} after the thresholds and the fan-out bound."""
    n = float(counts.clips)
    scored = {}
    for pair, c_ab in counts.pair.items():
        if counts.pair_clips[pair] < params.min_pair_clips:
            continue
        a, b = pair
        w = npmi(c_ab / n, counts.word[a] / n, counts.word[b] / n)
        if w >= params.min_npmi:
            scored[pair] = min(w, 1.0)
    by_word = collections.defaultdict(list)
    for pair, w in scored.items():
        by_word[pair[0]].append((w, pair))
        by_word[pair[1]].append((w, pair))
    kept = set()
    for edges in by_word.values():
        edges.sort(key=lambda e: (-e[0], e[1]))
        kept.update(pair for _, pair in edges[:params.max_fanout])
    return {pair: scored[pair] for pair in kept}


# ---------------------------------------------------------------------- WordNet
def _names(synset):
    return {l.name().lower() for l in synset.lemmas() if "_" not in l.name() and "-" not in l.name()}


@functools.lru_cache(maxsize=200000)
def _senses(lemma, pos, senses):
    """The word's first `senses` synsets (WordNet orders them by frequency)."""
    return tuple(text.wordnet().synsets(lemma, pos)[:senses])


def wordnet_neighbours(kind, lemma, senses=3, max_group=40, known=None):
    """{(kind, lemma): {relation: weight}} WordNet relates to the word (module docstring).

    A relation found through a synset T of the other word counts only if T is one of that
    word's first `senses` senses too, so rare meanings ("pick" as in "clean a chicken") do
    not link common words. known: optional predicate (kind, lemma) -> bool; only known words
    are returned and counted in the max_group limit."""
    wn = text.wordnet()
    pos = _POS[kind]
    known = known or (lambda k, w: True)
    out = collections.defaultdict(dict)

    def frequent(k, name, synset):
        return known(k, name) and synset in _senses(name, _POS[k], senses)

    def add(k, name, synset, relation, weight):
        if (k, name) != (kind, lemma) and frequent(k, name, synset):
            out[(k, name)][relation] = max(out[(k, name)].get(relation, 0.0), weight)

    def add_group(members, relation):
        """members: {(name, synset)}; skipped when too many words share the link."""
        members = {(n, s) for n, s in members if n != lemma and frequent(kind, n, s)}
        if len({n for n, _ in members}) <= max_group:
            for name, synset in members:
                add(kind, name, synset, relation, WORDNET_WEIGHTS[relation])

    for synset in _senses(lemma, pos, senses):
        for name in _names(synset):
            add(kind, name, synset, SYNONYM, WORDNET_WEIGHTS[SYNONYM])
        for l in synset.lemmas():
            if l.name().lower() == lemma:
                for form in l.derivationally_related_forms():
                    form_kind = _KIND.get(form.synset().pos())
                    if form_kind is not None and "_" not in form.name():
                        add(form_kind, form.name().lower(), form.synset(), DERIVATION,
                            WORDNET_WEIGHTS[DERIVATION])
        for hyper in synset.hypernyms() + synset.instance_hypernyms():
            for name in _names(hyper):
                add(kind, name, hyper, HYPERNYM, WORDNET_WEIGHTS[HYPERNYM])
            for hyper2 in hyper.hypernyms():
                for name in _names(hyper2):
                    add(kind, name, hyper2, HYPERNYM, HYPERNYM_TWO_LEVELS)
            add_group({(n, h) for h in hyper.hyponyms() if h != synset for n in _names(h)}, SIBLING)
        for hypo in synset.hyponyms():
            for name in _names(hypo):
                add(kind, name, hypo, HYPERNYM, WORDNET_WEIGHTS[HYPERNYM])
                # what else is the hyponym word a kind of, in the same lexicographer file
                # (sweep: a way to wipe and a way to clean, both verb.contact)?
                add_group({(n, h) for s in wn.synsets(name, pos) for h in s.hypernyms()
                           if h != synset and h.lexname() == synset.lexname() for n in _names(h)},
                          SHARED_HYPONYM)
    return out


def wordnet_edges(words, params):
    """{(word a, word b) sorted: {relation: weight}} among the given (kind, lemma) words."""
    vocabulary = set(words)
    def known(k, w):
        return (k, w) in vocabulary
    edges = collections.defaultdict(dict)
    for word in sorted(vocabulary):
        for other, relations in wordnet_neighbours(word[0], word[1], params.senses, params.max_group,
                                                   known).items():
            pair = (word, other) if word < other else (other, word)
            for relation, weight in relations.items():
                edges[pair][relation] = max(edges[pair].get(relation, 0.0), weight)
    return edges


def wordnet_links_for(params):
    """A KnowledgeGraph.add_word ``relations`` callable giving a new word's WordNet links."""
    def links(kind, name, graph):
        found = wordnet_neighbours(kind, name, params.senses, params.max_group,
                                   lambda k, w: graph.lookup(k, w) is not None)
        return [(graph.lookup(*other), relation, weight)
                for other, relations in sorted(found.items()) for relation, weight in relations.items()]
    return links


# ---------------------------------------------------------------------- writing
def build_graph(graph_store, clips, params=None, source="", caption_words=None, log=print):
    """Counts, weights and writes the graph into graph_store (one transaction).

    Returns a summary dict (words, edges by relation, seconds)."""
    params = params or BuildParams()
    started = time.time()
    counts = count_clips(clips, caption_words)
    if counts.clips == 0:
        raise CorpusError("the corpus has no captions with nouns or verbs")
    log("knowledge graph: %d clips, %d captions, %d words" % (counts.clips, counts.captions, len(counts.word)))
    cooc = cooccurrence_edges(counts, params)
    relations = wordnet_edges(counts.word, params) if params.wordnet else {}
    summary = collections.Counter()
    with graph_store.transaction() as con:
        ids = {(k, n): i for i, k, n, _ in graph_store.nodes()}
        con.execute("UPDATE node SET count = 0 WHERE kind IN (?, ?)", (NOUN, VERB))
        for word in sorted(counts.word):
            if word not in ids:
                ids[word] = graph_store.insert_node(con, word[0], word[1], counts.word[word])
        con.executemany("UPDATE node SET count = ? WHERE id = ?",
                        ((counts.word[w], ids[w]) for w in counts.word))
        con.execute("DELETE FROM edge WHERE relation IN (%s)" % ",".join("?" * len(st.WORD_RELATIONS)),
                    st.WORD_RELATIONS)
        rows = [(ids[a], ids[b], COOCCURRENCE, w) for (a, b), w in cooc.items()]
        summary[st.RELATION_NAMES[COOCCURRENCE]] = len(rows)
        for (a, b), rels in relations.items():
            for relation, weight in rels.items():
                rows.append((ids[a], ids[b], relation, weight))
                summary[st.RELATION_NAMES[relation]] += 1
        graph_store.insert_edges(con, rows)
        graph_store.set_meta(con, {
            "built_from": source, "built_at": time.strftime("%Y-%m-%dT%H:%M:%S"),
            "clips": str(counts.clips), "captions": str(counts.captions),
            "clip_ids": json.dumps(sorted(counts.clip_ids)),  # which clips' captions made the co-occurrences
            "build_params": json.dumps(params.as_dict(), sort_keys=True)})
    kinds = collections.Counter(k for k, _ in counts.word)
    return {"clips": counts.clips, "captions": counts.captions, "nouns": kinds[NOUN], "verbs": kinds[VERB],
            "edges": dict(summary), "seconds": round(time.time() - started, 2)}


def seed_database(path, initial_graph, params=None, log=print):
    """Fills the empty database at `path` from initial_graph: a knowledge-graph database
    (copied with SQLite's backup API, read-only on the source) or a corpus (built).

    Returns a one-line description of what was done."""
    if initial_graph.endswith(".db"):
        if not os.path.isfile(initial_graph):
            raise st.StoreError("initial graph %s does not exist" % initial_graph)
        import sqlite3
        source = sqlite3.connect("file:%s?mode=ro" % initial_graph, uri=True)
        target = sqlite3.connect(path)
        try:
            source.backup(target)
        finally:
            source.close()
            target.close()
        graph_store = st.GraphStore(path)  # checks the copy's format
        graph_store.close()
        return "copied the initial graph %s" % initial_graph
    graph_store = st.GraphStore(path)
    try:
        summary = build_graph(graph_store, read_clips(initial_graph, (params or BuildParams()).language),
                              params, source=initial_graph, log=log)
    finally:
        graph_store.close()
    return "built the graph from %s: %d nouns, %d verbs" % (initial_graph, summary["nouns"], summary["verbs"])


def open_graph(path, initial_graph="", params=None, association=None, log=print, on_corrupt="refuse"):
    """Opens the graph database at path; a new or empty one (also one that replaced a corrupt
    file, moved aside with on_corrupt="start_empty") is first filled from initial_graph when that
    is set. A corrupt file raises store.CorruptGraphError, untouched, with on_corrupt="refuse".

    Returns (KnowledgeGraph, [(level, note)]) with level "error", "warn" or "info"."""
    from .graph import KnowledgeGraph
    notes = []
    graph_store = st.GraphStore(path, on_corrupt)
    if graph_store.recovered_from:
        notes.append(("error", "knowledge graph database %s was corrupt: moved it aside to %s"
                      % (path, graph_store.recovered_from)))
    empty = not graph_store.nodes()
    graph_store.close()
    if empty and initial_graph:
        for suffix in ("", "-wal", "-shm"):
            if os.path.exists(path + suffix):
                os.remove(path + suffix)  # an empty schema only: nothing learned is lost
        notes.append(("info", seed_database(path, initial_graph, params, log)))
    graph = KnowledgeGraph.open(path, association)
    if not len(graph):
        notes.append(("warn", "the knowledge graph %s is empty: no associations until it is built "
                      "(rosrun bala build_knowledge_graph CORPUS) or ~initial_graph is set" % path))
    return graph, notes


def main(argv=None):
    """Builds (or rebuilds in place) bala's knowledge graph from a caption corpus (scripts/build_knowledge_graph)."""
    parser = argparse.ArgumentParser(prog="build_knowledge_graph", description=main.__doc__.split("\n")[0])
    parser.add_argument("corpus", help="corpus folder, index.json or video_corpus.csv")
    parser.add_argument("--database", default=st.default_database_path(),
                        help="SQLite file to write (default: $ROS_HOME/bala/knowledge.db)")
    defaults = BuildParams()
    parser.add_argument("--min-npmi", type=float, default=defaults.min_npmi,
                        help="smallest normalised PMI of a co-occurrence edge (default %(default)s)")
    parser.add_argument("--min-pair-clips", type=int, default=defaults.min_pair_clips,
                        help="clips two words must share to be linked (default %(default)s)")
    parser.add_argument("--max-fanout", type=int, default=defaults.max_fanout,
                        help="co-occurrence edges each word keeps, strongest first (default %(default)s)")
    parser.add_argument("--no-wordnet", action="store_true", help="skip the WordNet relations")
    parser.add_argument("--senses", type=int, default=defaults.senses,
                        help="WordNet senses per word considered (default %(default)s)")
    parser.add_argument("--max-group", type=int, default=defaults.max_group,
                        help="largest sibling / shared-hyponym group linked (default %(default)s)")
    parser.add_argument("--language", default=defaults.language,
                        help="MSVD Language column to keep, '' for all (default %(default)s)")
    args = parser.parse_args(argv)
    params = BuildParams(args.min_npmi, args.min_pair_clips, args.max_fanout, not args.no_wordnet,
                         args.senses, args.max_group, args.language)
    try:
        clips = read_clips(args.corpus, args.language)
        graph_store = st.GraphStore(args.database, on_corrupt="start_empty")  # a rebuild asked for
        if graph_store.recovered_from:
            print("build_knowledge_graph: %s was corrupt; moved aside to %s"
                  % (args.database, graph_store.recovered_from), file=sys.stderr)
        summary = build_graph(graph_store, clips, params, source=args.corpus,
                              log=lambda m: print(m, file=sys.stderr))
        graph_store.close()
    except (CorpusError, st.StoreError) as e:
        print("build_knowledge_graph: %s" % e, file=sys.stderr)
        return 2
    summary["database"] = args.database
    print(json.dumps(summary, sort_keys=True))
    return 0
