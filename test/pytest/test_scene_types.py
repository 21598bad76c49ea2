"""The fixed split of the scene types (config/scene_types.yaml): eight novel types with a reason
each, the paper's open_door and take_phone among them, every scene exactly once."""
import pytest

from bala import scenes


def test_the_split_holds_eight_novel_types_with_the_paper_s_two():
    split = scenes.load_scene_types()
    assert len(split["novel"]) == 8
    assert {"open_door", "take_phone"} <= set(split["novel"])
    assert {"do_nothing", "wipe_table"} <= set(split["familiar"])  # the paper's four: two familiar, two novel
    assert all(len(reason) > 20 for reason in split["reasons"].values())
    assert sorted(split["novel"] + split["familiar"]) == sorted(scenes.load_scenes())


def test_a_split_that_misses_or_repeats_a_scene_is_refused(tmp_path):
    text = open(scenes.SCENE_TYPES_FILE).read()
    for broken in (text.replace("  - turn_on_lamp\n", ""), text + "  - open_door\n",
                   text.replace("  - stand_up\n", "  - stand_up\n  - juggle\n")):
        path = tmp_path / "types.yaml"
        path.write_text(broken)
        with pytest.raises(ValueError, match="exactly once"):
            scenes.load_scene_types(str(path))
