"""Words from captions: tokenising, WordNet lemmatising and noun/verb extraction.

WordNet comes from Debian's ``wordnet-base`` (/usr/share/wordnet). That package lacks the
``lexnames`` table which NLTK's reader opens, so this module assembles a reader folder of
links to Debian's files plus the table (below), once per process. Nothing is downloaded.

Captions are short descriptions of a clip ("a man is wiping the table"). ``caption_words``
splits one into noun lemmas and verb lemmas with a small rule-based tagger (no tagger model
is available offline): a word after an auxiliary or subject pronoun is a verb, a word after
a determiner is a noun, otherwise WordNet's sense frequencies decide.
"""
import atexit
import functools
import os
import re
import shutil
import tempfile
import warnings

WORDNET_DIR_DEFAULT = "/usr/share/wordnet"

# WordNet's lexicographer files (lexnames(5WN)): number, name, syntactic category
# (1 noun, 2 verb, 3 adjective, 4 adverb). Debian's wordnet-base does not ship this table.
_LEXNAMES = [
    "adj.all 3", "adj.pert 3", "adv.all 4", "noun.Tops 1", "noun.act 1", "noun.animal 1",
    "noun.artifact 1", "noun.attribute 1", "noun.body 1", "noun.cognition 1",
    "noun.communication 1", "noun.event 1", "noun.feeling 1", "noun.food 1", "noun.group 1",
    "noun.location 1", "noun.motive 1", "noun.object 1", "noun.person 1", "noun.phenomenon 1",
    "noun.plant 1", "noun.possession 1", "noun.process 1", "noun.quantity 1", "noun.relation 1",
    "noun.shape 1", "noun.state 1", "noun.substance 1", "noun.time 1", "verb.body 2",
    "verb.change 2", "verb.cognition 2", "verb.communication 2", "verb.competition 2",
    "verb.consumption 2", "verb.contact 2", "verb.creation 2", "verb.emotion 2", "verb.motion 2",
    "verb.perception 2", "verb.possession 2", "verb.social 2", "verb.stative 2", "verb.weather 2",
    "adj.ppl 3",
]

_REQUIRED_FILES = ["index.noun", "index.verb", "data.noun", "data.verb", "noun.exc", "verb.exc"]

# Words that carry no scene content. Auxiliaries and light verbs are dropped as verbs, but
# "nothing"/"nobody" are kept: they are the paper's do-nothing scene words (Eq. 2).
STOPWORDS = frozenset("""
a an the this that these those his her its their my your our some any another each every
is are was were be been being am 's do does did has have had having will would can could
may might shall should must to of in on at by for with from into onto over under up down
out off about after before while during through across along around near behind beside
between and or but so then than as it he she they we you i him them us me there here
who whom which what where when how very just also too not no yet still again
""".split())

_AUXILIARIES = frozenset("is are was were be been being am 's 're do does did will would can "
                         "could may might shall should must starts start begins begin keeps "
                         "keep".split())
_SUBJECTS = frozenset("he she they we you i someone somebody person man woman people guy lady boy girl "
                      "everyone nobody".split())
_DETERMINERS = frozenset("a an the this that these those his her its their my your our some "
                         "any another each every".split())

_TOKEN_RE = re.compile(r"[a-z]+(?:'[a-z]+)?")


class WordNetUnavailable(RuntimeError):
    """Raised when Debian's WordNet files are missing (package wordnet-base)."""


@functools.lru_cache(maxsize=None)
def wordnet(wordnet_dir=None):
    """The NLTK WordNet reader over Debian's wordnet-base (cached per folder).

    wordnet_dir defaults to $BALA_WORDNET_DIR or /usr/share/wordnet."""
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

    source = wordnet_dir or os.environ.get("BALA_WORDNET_DIR", WORDNET_DIR_DEFAULT)
    missing = [f for f in _REQUIRED_FILES if not os.path.isfile(os.path.join(source, f))]
    if missing:
        raise WordNetUnavailable(
            "WordNet files %s are missing in %s; install Debian's wordnet-base "
            "(bash tools/setup)" % (", ".join(missing), source))
    folder = tempfile.mkdtemp(prefix="bala-wordnet-")
    atexit.register(shutil.rmtree, folder, True)
    for name in os.listdir(source):
        os.symlink(os.path.join(source, name), os.path.join(folder, name))
    if not os.path.exists(os.path.join(folder, "lexnames")):
        with open(os.path.join(folder, "lexnames"), "w") as f:
            for number, row in enumerate(_LEXNAMES):
                name, category = row.split()
                f.write("%02d\t%s\t%s\n" % (number, name, category))
    with warnings.catch_warnings():
        # Debian's WordNet has no multilingual tables; bala uses English only.
        warnings.filterwarnings("ignore", message="The multilingual functions")
        return WordNetCorpusReader(folder, None)


def tokenize(text):
    """Lowercase word tokens of a text ("A man's wiping" -> ["a", "man", "'s", "wiping"])."""
    tokens = []
    for token in _TOKEN_RE.findall(text.lower()):
        if token.endswith("'s") and len(token) > 2:
            tokens += [token[:-2], "'s"]
        else:
            tokens.append(token)
    return tokens


@functools.lru_cache(maxsize=65536)
def lemmatize(word, pos):
    """The WordNet base form of word as pos ('n' or 'v'); the word itself if WordNet has none.

    "wiping" -> "wipe", "tables" -> "table", "took" -> "take"."""
    if pos not in ("n", "v"):
        raise ValueError("pos must be 'n' or 'v', not %r" % (pos,))
    word = word.lower()
    lemma = wordnet().morphy(word, pos)
    return lemma if lemma else word


@functools.lru_cache(maxsize=65536)
def _sense_count(lemma, pos):
    """How often WordNet's tagged corpus used lemma in this part of speech (+1 per sense)."""
    total = 0
    for synset in wordnet().synsets(lemma, pos):
        for synset_lemma in synset.lemmas():
            if synset_lemma.name().lower() == lemma:
                total += synset_lemma.count() + 1
    return total


def _is_word(word, pos):
    return bool(wordnet().synsets(word, pos))


def tag(tokens):
    """Tags each token as 'n', 'v' or None (dropped) by the rules in the module docstring."""
    tags = []
    for i, token in enumerate(tokens):
        if token in STOPWORDS and token not in ("nothing", "nobody"):
            tags.append(None)
            continue
        previous = tokens[i - 1] if i > 0 else ""
        noun_ok = _is_word(token, "n")
        verb_ok = _is_word(token, "v")
        if not (noun_ok or verb_ok):
            tags.append(None)
            continue
        if previous in _AUXILIARIES and not token.endswith(("ing", "ed")) and _is_word(token, "a") \
                and not (token.endswith("s") and verb_ok):
            tags.append(None)  # a predicate adjective: "the room is empty", "the door is open"
        elif verb_ok and not noun_ok:
            tags.append("v")
        elif noun_ok and not verb_ok:
            tags.append("n")
        elif previous in _DETERMINERS or (i > 0 and tags[-1] is None and previous not in _AUXILIARIES
                                          and previous not in _SUBJECTS and previous in STOPWORDS
                                          and previous not in ("to",)):
            # after a determiner or a preposition: a noun ("the table", "with a cloth", "on table")
            tags.append("n")
        elif previous in _AUXILIARIES or previous in _SUBJECTS or previous == "to" or \
                (token.endswith("ing") and _is_word(lemmatize(token, "v"), "v")):
            tags.append("v")
        else:
            noun_count = _sense_count(lemmatize(token, "n"), "n")
            verb_count = _sense_count(lemmatize(token, "v"), "v")
            tags.append("v" if verb_count > noun_count else "n")
    return tags


def caption_words(caption):
    """(noun lemmas, verb lemmas) of a caption, in order of appearance, stopwords dropped.

    "a man is wiping the table" -> (["man", "table"], ["wipe"])."""
    tokens = tokenize(caption)
    nouns, verbs = [], []
    for token, pos in zip(tokens, tag(tokens)):
        if pos == "n":
            nouns.append(lemmatize(token, "n"))
        elif pos == "v":
            verbs.append(lemmatize(token, "v"))
    return nouns, verbs
