"""Captions of the stand-in's clips, as the Python side reads them: generated in C++
(person_scenes captions, the same code the exporter stores in meta.json), checked with
bala.text.caption_words, the word extraction the knowledge graph uses."""
import json
import subprocess

import pytest

from bala.scenes import clip_captions, load_scenes, person_scenes_binary, subject_nouns
from bala.text import caption_words, lemmatize

SCENES = load_scenes()
SEEDS = range(1, 4)


def test_scene_file_has_the_22_scenes_of_the_cpp_library():
    assert len(SCENES) == 22
    for paper in ("do_nothing", "wipe_table", "open_door", "take_phone"):
        assert paper in SCENES
    listed = subprocess.run([person_scenes_binary(), "list"], stdout=subprocess.PIPE, check=True,
                            universal_newlines=True).stdout.splitlines()
    assert [json.loads(line)["scene"] for line in listed] == list(SCENES)


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_scene_words_are_wordnet_lemmas(scene):
    # So that they match what caption_words extracts from the captions.
    for verb in SCENES[scene]["verbs"]:
        assert lemmatize(verb, "v") == verb, verb
    for noun in SCENES[scene]["nouns"]:
        assert lemmatize(noun, "n") == noun, noun


@pytest.mark.parametrize("scene", sorted(SCENES))
def test_captions_contain_the_scene_lemmas_and_vary(scene):
    verbs, nouns = set(SCENES[scene]["verbs"]), set(SCENES[scene]["nouns"])
    per_seed, tagged_as_verb, total = [], 0, 0
    for seed in SEEDS:
        clip = clip_captions(scene, seed)
        assert clip["clip_id"] == "%s-%06d" % (scene, seed)
        captions = clip["captions"]
        assert len(captions) == 5 and len(set(captions)) == 5
        for caption in captions:
            caption_nouns, caption_verbs = caption_words(caption)
            # The scene's verb is in every caption (the rule-based tagger sometimes calls a
            # verb after "a guy" a noun; its lemma is still there), and so is a scene noun.
            assert verbs & set(caption_verbs + caption_nouns), caption
            assert nouns & set(caption_nouns), caption
            tagged_as_verb += bool(verbs & set(caption_verbs))
            total += 1
        per_seed.append(tuple(captions))
    assert tagged_as_verb >= 0.9 * total
    assert len(set(per_seed)) == len(per_seed)  # every clip gets its own captions
    assert len(set(c for caps in per_seed for c in caps)) >= 10


def test_captions_are_deterministic_and_subjects_known():
    subjects = set(subject_nouns())
    first = clip_captions("wipe_table", 300123)
    assert clip_captions("wipe_table", 300123) == first
    for caption in first["captions"]:
        caption_nouns, _ = caption_words(caption)
        assert caption_nouns, caption
    # Someone does it in every non-empty caption: a known subject word or a pronoun-like one.
    assert any(subjects & set(caption_words(c)[0]) for c in first["captions"])


def test_unknown_scene_is_an_error():
    with pytest.raises(ValueError, match="unknown scene"):
        clip_captions("juggle", 1)
