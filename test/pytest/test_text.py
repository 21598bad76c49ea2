"""bala.text: WordNet from Debian's wordnet-base, lemmatising, caption words."""
import pytest

from bala import text


def test_wordnet_loads_from_debian_files():
    wn = text.wordnet()
    assert wn.synsets("table", "n")
    assert wn.synset("dog.n.01").lexname() == "noun.animal"  # needs the lexnames table


def test_lemmatize_nouns_and_verbs():
    assert text.lemmatize("wiping", "v") == "wipe"
    assert text.lemmatize("tables", "n") == "table"
    assert text.lemmatize("took", "v") == "take"
    assert text.lemmatize("knives", "n") == "knife"
    assert text.lemmatize("zzqx", "n") == "zzqx"  # unknown words pass through
    with pytest.raises(ValueError):
        text.lemmatize("table", "x")


def test_tokenize_splits_possessives_and_drops_punctuation():
    assert text.tokenize("A man's wiping, the TABLE!") == ["a", "man", "'s", "wiping", "the", "table"]


@pytest.mark.parametrize("caption,nouns,verbs", [
    ("a man is wiping the table", ["man", "table"], ["wipe"]),
    ("someone cleans a desk with a cloth", ["someone", "desk", "cloth"], ["clean"]),
    ("the person takes the phone from the table", ["person", "phone", "table"], ["take"]),
    ("a woman waters the plant", ["woman", "plant"], ["water"]),
    ("a girl pours water into a cup", ["girl", "water", "cup"], ["pour"]),
    ("a man is cutting bread with a knife", ["man", "bread", "knife"], ["cut"]),
    ("she closes the door", ["door"], ["close"]),
    ("the room is empty", ["room"], []),
    ("nothing happens", ["nothing"], ["happen"]),
])
def test_caption_words(caption, nouns, verbs):
    assert text.caption_words(caption) == (nouns, verbs)


def test_missing_wordnet_gives_clear_error(tmp_path):
    with pytest.raises(text.WordNetUnavailable, match="wordnet-base"):
        text.wordnet(str(tmp_path))
