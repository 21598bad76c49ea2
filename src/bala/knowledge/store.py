"""SQLite storage of the knowledge graph (WAL, one transaction per update).

Schema ``bala-knowledge/1``:

* ``node(id, kind, name, count)``: one row per noun, verb or learned scene. ``id`` is an
  AUTOINCREMENT integer, so SQLite never hands out an id twice, even after the node is
  deleted (a forgotten scene's id stays retired). It is the uint32 the q_learner uses as a
  Q-matrix row key. ``(kind, name)`` is unique; ``count`` is the word's corpus frequency
  (soft clip count, see build.py), 0 for scenes and for words added at run time.
* ``edge(a, b, relation, weight)``: undirected, stored once with ``a < b``, one row per
  relation (co-occurrence, a WordNet relation, scene membership), weight in (0, 1].
* ``meta(key, value)``: format, how the graph was built (corpus, parameters, time).

A file that SQLite cannot read, or that fails ``PRAGMA quick_check``, is corrupt. By default
(``on_corrupt="refuse"``) it is left untouched and opening fails with CorruptGraphError, so
that no learned scene is thrown away unasked; with ``on_corrupt="start_empty"`` it is renamed
``<name>.corrupt-YYYYmmdd-HHMMSS`` (with its -wal/-shm files), reported, and a fresh database
is created in its place. A readable SQLite file that is not a knowledge graph (another
program's database) is refused with an error and left untouched.
"""
import contextlib
import logging
import os
import sqlite3
import time

FORMAT = "bala-knowledge/1"

NOUN, VERB, SCENE = 0, 1, 2
KIND_NAMES = {NOUN: "noun", VERB: "verb", SCENE: "scene"}

# Edge relations. The weights of the WordNet relations are in build.py.
COOCCURRENCE = 0    # words that describe the same clips (normalised PMI)
SYNONYM = 1         # the two words share a WordNet synset
HYPERNYM = 2        # one word is a kind of the other (one or two levels)
DERIVATION = 3      # derivationally related forms (cleaning/n ~ clean/v)
SIBLING = 4         # co-hyponyms: both are kinds of the same thing (wipe ~ scrub: rub)
SHARED_HYPONYM = 5  # something is a kind of both (sweep is a way to wipe and to clean)
SCENE_WORD = 6      # a learned scene and one of its words
RELATION_NAMES = {COOCCURRENCE: "cooccurrence", SYNONYM: "synonym", HYPERNYM: "hypernym",
                  DERIVATION: "derivation", SIBLING: "sibling", SHARED_HYPONYM: "shared_hyponym",
                  SCENE_WORD: "scene_word"}
WORD_RELATIONS = (COOCCURRENCE, SYNONYM, HYPERNYM, DERIVATION, SIBLING, SHARED_HYPONYM)

MAX_ID = 2 ** 32 - 1  # ids travel as uint32

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS node(
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  kind INTEGER NOT NULL CHECK (kind IN (0, 1, 2)),
  name TEXT NOT NULL,
  count REAL NOT NULL DEFAULT 0,
  UNIQUE (kind, name));
CREATE TABLE IF NOT EXISTS edge(
  a INTEGER NOT NULL,
  b INTEGER NOT NULL,
  relation INTEGER NOT NULL,
  weight REAL NOT NULL CHECK (weight > 0 AND weight <= 1),
  PRIMARY KEY (a, b, relation),
  CHECK (a < b)) WITHOUT ROWID;
CREATE INDEX IF NOT EXISTS edge_b ON edge(b);
"""

log = logging.getLogger("bala.knowledge")


# What opening does with a corrupt file: leave it and fail, or move it aside and start empty.
ON_CORRUPT = ("refuse", "start_empty")


class StoreError(RuntimeError):
    """The database cannot be used (not a knowledge graph, newer format, unwritable)."""


class CorruptGraphError(StoreError):
    """The database is corrupt and was left untouched (on_corrupt="refuse"); path and reason say which and why."""

    def __init__(self, path, reason):
        super().__init__("knowledge graph database %s is corrupt (%s); it is left untouched" % (path, reason))
        self.path, self.reason = path, reason


def default_database_path():
    """$ROS_HOME/bala/knowledge.db, ROS_HOME defaulting to ~/.ros."""
    ros_home = os.environ.get("ROS_HOME") or os.path.join(os.path.expanduser("~"), ".ros")
    return os.path.join(ros_home, "bala", "knowledge.db")


def _is_corrupt(path):
    """None if path is a readable SQLite file, else the reason it is not."""
    try:
        con = sqlite3.connect(path, isolation_level=None)
        try:
            rows = con.execute("PRAGMA quick_check").fetchall()
            con.execute("SELECT count(*) FROM sqlite_master").fetchone()
        finally:
            con.close()
    except sqlite3.DatabaseError as e:
        return str(e)
    if rows != [("ok",)]:
        return "integrity check failed: " + "; ".join(r[0] for r in rows[:5])
    return None


def move_aside(path, reason):
    """Renames a corrupt database (and its -wal/-shm) with a timestamp; returns the new name."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    target = "%s.corrupt-%s" % (path, stamp)
    n = 1
    while os.path.exists(target):
        n += 1
        target = "%s.corrupt-%s-%d" % (path, stamp, n)
    os.rename(path, target)
    for suffix in ("-wal", "-shm"):
        if os.path.exists(path + suffix):
            os.rename(path + suffix, target + suffix)
    log.error("knowledge graph database %s is corrupt (%s); moved it aside to %s and started "
              "an empty one", path, reason, target)
    return target


class GraphStore:
    """The knowledge graph's SQLite database. Not thread-safe: one owner, one thread at a time.

    ``on_corrupt``: "refuse" (raise CorruptGraphError, the file untouched) or "start_empty"
    (move it aside, start an empty database). ``recovered_from`` is the moved-aside file when
    the database was found corrupt, else None.
    """

    def __init__(self, path=None, on_corrupt="refuse"):
        if on_corrupt not in ON_CORRUPT:
            raise ValueError("on_corrupt must be one of %s, not %r" % (", ".join(ON_CORRUPT), on_corrupt))
        self.path = path or default_database_path()
        self.recovered_from = None
        if self.path != ":memory:":
            os.makedirs(os.path.dirname(os.path.abspath(self.path)), exist_ok=True)
            if os.path.exists(self.path) and os.path.getsize(self.path) > 0:
                reason = _is_corrupt(self.path)
                if reason and on_corrupt == "refuse":
                    raise CorruptGraphError(self.path, reason)
                if reason:
                    self.recovered_from = move_aside(self.path, reason)
        try:
            self.con = sqlite3.connect(self.path, isolation_level=None, check_same_thread=False)
        except sqlite3.DatabaseError as e:
            raise StoreError("cannot open knowledge graph database %s: %s" % (self.path, e))
        try:
            exists = self._check_schema()  # before any write: a foreign file stays as it was
            self.con.execute("PRAGMA journal_mode=WAL")
            self.con.execute("PRAGMA synchronous=FULL")
            if not exists:
                self._create_schema()
        except (sqlite3.DatabaseError, StoreError) as e:
            self.con.close()
            if isinstance(e, StoreError):
                raise
            raise StoreError("cannot open knowledge graph database %s: %s" % (self.path, e))

    def _check_schema(self):
        """True for a bala knowledge graph, False for an empty database; raises otherwise."""
        tables = {r[0] for r in self.con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        if tables and "meta" not in tables:
            raise StoreError("%s is an SQLite database but not a bala knowledge graph (tables: %s); "
                             "refusing to touch it" % (self.path, ", ".join(sorted(tables))))
        if "meta" in tables:
            row = self.con.execute("SELECT value FROM meta WHERE key='format'").fetchone()
            if row is None or row[0] != FORMAT:
                raise StoreError("%s has format %r, this program reads %r"
                                 % (self.path, row[0] if row else None, FORMAT))
            return True
        return False

    def _create_schema(self):
        with self.transaction():
            for statement in _SCHEMA.strip().split(";"):
                if statement.strip():
                    self.con.execute(statement)
            self.con.execute("INSERT INTO meta VALUES ('format', ?)", (FORMAT,))

    @contextlib.contextmanager
    def transaction(self):
        """BEGIN IMMEDIATE ... COMMIT, or ROLLBACK if the block raises."""
        self.con.execute("BEGIN IMMEDIATE")
        try:
            yield self.con
        except BaseException:
            self.con.execute("ROLLBACK")
            raise
        self.con.execute("COMMIT")

    def close(self):
        self.con.close()

    # ------------------------------------------------------------------ reads
    def meta(self):
        return dict(self.con.execute("SELECT key, value FROM meta"))

    def nodes(self):
        """All nodes as a list of (id, kind, name, count), by id."""
        return self.con.execute("SELECT id, kind, name, count FROM node ORDER BY id").fetchall()

    def edges(self):
        """All edges as a list of (a, b, relation, weight)."""
        return self.con.execute("SELECT a, b, relation, weight FROM edge").fetchall()

    # ------------------------------------------------------------------ writes (inside transaction())
    def insert_node(self, con, kind, name, count=0.0):
        cur = con.execute("INSERT INTO node(kind, name, count) VALUES (?, ?, ?)", (kind, name, count))
        if cur.lastrowid > MAX_ID:
            raise StoreError("node id %d does not fit in uint32" % cur.lastrowid)
        return cur.lastrowid

    @staticmethod
    def insert_edges(con, rows):
        """rows: (a, b, relation, weight) with a != b; stored with a < b."""
        con.executemany("INSERT OR REPLACE INTO edge VALUES (?, ?, ?, ?)",
                        ((min(a, b), max(a, b), r, w) for a, b, r, w in rows))

    @staticmethod
    def set_meta(con, items):
        con.executemany("INSERT OR REPLACE INTO meta VALUES (?, ?)", items.items())
