"""Model files: round trips, and a clear error naming the file for every way a file can be bad."""
import json
import os
import shutil

import pytest
import torch

from bala.perception import cnn as cnn_module
from bala.perception import lstm as lstm_module
from bala.perception import model_files
from bala.perception.model_files import ModelFileError, ModelSet
from bala.perception.synthetic import write_untrained_model_set


@pytest.fixture(scope="module")
def model_set(tmp_path_factory):
    folder = str(tmp_path_factory.mktemp("models"))
    write_untrained_model_set(folder, seed=1, window=6)
    return folder


def fresh_copy(model_set, tmp_path):
    target = str(tmp_path / "models")
    shutil.copytree(model_set, target)
    return target


def test_round_trip_all_parts(model_set):
    models = ModelSet(model_set)
    assert isinstance(models.cnn, cnn_module.NounCNN) and models.cnn.variant == "bala"
    assert isinstance(models.lstm, lstm_module.VerbLSTM) and models.window == 6
    assert models.nouns.words == ["ball", "box", "table"] and models.nouns.dim == 4096
    assert models.verbs.dim == 80 and len(models.verbs) == 4
    assert models.feature_sha == models.manifest["files"]["cnn"]["sha256"]
    assert models.id("cnn") == "untrained/cnn@" + models.manifest["files"]["cnn"]["sha256"][:12]
    # only the parts a node needs
    partial = ModelSet(model_set, ("lstm", "verbs"))
    assert partial.cnn is None and partial.nouns is None and partial.lstm is not None


def test_float16_storage_round_trip(tmp_path):
    torch.manual_seed(0)
    cnn = cnn_module.NounCNN().eval()
    entry = model_files.save_cnn(str(tmp_path / "cnn16.pt"), cnn, torch.float16)
    assert entry["bytes"] < 6e6  # half of the float32 file
    loaded = model_files.load_cnn_file(str(tmp_path / "cnn16.pt"))
    for name, tensor in cnn.state_dict().items():
        assert loaded.state_dict()[name].dtype == torch.float32
        assert torch.allclose(loaded.state_dict()[name], tensor, rtol=1e-3, atol=1e-4)


def test_missing_manifest_names_it(tmp_path):
    with pytest.raises(ModelFileError) as error:
        ModelSet(str(tmp_path))
    assert str(error.value).startswith(str(tmp_path / "manifest.json") + ": missing")


def test_missing_part(model_set, tmp_path):
    folder = fresh_copy(model_set, tmp_path)
    os.remove(os.path.join(folder, "lstm.pt"))
    with pytest.raises(ModelFileError, match=r"lstm\.pt: missing"):
        ModelSet(folder)
    ModelSet(folder, ("cnn", "nouns"))  # cnn_node does not need it


def test_corrupted_byte_fails_the_sha256(model_set, tmp_path):
    folder = fresh_copy(model_set, tmp_path)
    path = os.path.join(folder, "cnn.pt")
    with open(path, "r+b") as stream:
        stream.seek(5000)
        byte = stream.read(1)
        stream.seek(5000)
        stream.write(bytes([byte[0] ^ 0xFF]))
    with pytest.raises(ModelFileError) as error:
        ModelSet(folder, ("cnn",))
    assert error.value.path == path and "sha256" in error.value.problem


def test_truncated_file_is_corrupt(model_set, tmp_path):
    path = str(tmp_path / "cnn.pt")
    with open(os.path.join(model_set, "cnn.pt"), "rb") as stream:
        data = stream.read()
    with open(path, "wb") as stream:
        stream.write(data[:len(data) // 2])
    with pytest.raises(ModelFileError, match=r"cnn\.pt: corrupt: torch.load\(weights_only=True\) failed"):
        model_files.load_cnn_file(path)


def test_pickled_code_is_refused(tmp_path):
    path = str(tmp_path / "evil.pt")
    torch.save({"format": model_files.CNN_FORMAT, "payload": shutil.rmtree}, path)  # a global, not data
    with pytest.raises(ModelFileError, match="corrupt"):
        model_files.load_cnn_file(path)


def test_mismatched_shapes_and_format(tmp_path):
    path = str(tmp_path / "cnn.pt")
    data = model_files.cnn_to_dict(cnn_module.NounCNN("alexnet"))
    data["variant"] = "bala"  # AlexNet channels claimed to be the paper's layout
    torch.save(data, path)
    with pytest.raises(ModelFileError, match=r"mismatched: features.0.weight has shape \(64, 3, 11, 11\), "
                                             r"expected \(128, 3, 11, 11\)"):
        model_files.load_cnn_file(path)
    torch.save({"format": "something-else"}, path)
    with pytest.raises(ModelFileError, match="mismatched: format 'something-else'"):
        model_files.load_cnn_file(path)
    data = model_files.cnn_to_dict(cnn_module.NounCNN())
    del data["state_dict"]["features.3.bias"]
    torch.save(data, path)
    with pytest.raises(ModelFileError, match=r"missing tensors \['features.3.bias'\]"):
        model_files.load_cnn_file(path)


@pytest.mark.parametrize("motion,baseline", [(False, 0), (True, 0), (False, 100)])
def test_lstm_file_round_trip(tmp_path, motion, baseline):
    path = str(tmp_path / "lstm.pt")
    model = lstm_module.VerbLSTM(motion=motion, baseline_frames=baseline)
    model.set_standardisation(torch.rand(4096), torch.rand(4096) + 0.5)
    model_files.save_lstm(path, model, 12, "0" * 64)
    loaded, window, feature_model = model_files.load_lstm_file(path)
    assert loaded.motion == motion and window == 12 and feature_model == "0" * 64
    assert loaded.baseline_frames == baseline
    assert all(torch.equal(a, b) for a, b in zip(model.state_dict().values(), loaded.state_dict().values()))
    data = torch.load(path, weights_only=True)
    data["motion"] = not motion  # the flag and the weights disagree: refused, naming the tensor
    torch.save(data, path)
    with pytest.raises(ModelFileError, match=r"mismatched: lstm.weight_ih_l0 has shape"):
        model_files.load_lstm_file(path)
    data["motion"] = "yes"
    torch.save(data, path)
    with pytest.raises(ModelFileError, match="mismatched: motion 'yes' is not true or false"):
        model_files.load_lstm_file(path)
    data["motion"] = motion
    for bad in (-3, "100", True):
        data["baseline_frames"] = bad
        torch.save(data, path)
        with pytest.raises(ModelFileError, match="mismatched: baseline_frames .* is not a frame count >= 0"):
            model_files.load_lstm_file(path)
    del data["baseline_frames"]  # a file from before the option: no baseline
    torch.save(data, path)
    assert model_files.load_lstm_file(path)[0].baseline_frames == 0


def test_nan_weights_are_corrupt(tmp_path):
    path = str(tmp_path / "lstm.pt")
    model = lstm_module.VerbLSTM()
    with torch.no_grad():
        model.lstm.weight_hh_l0[0, 0] = float("nan")
    model_files.save_lstm(path, model, 10, "0" * 64)
    with pytest.raises(ModelFileError, match="corrupt: lstm.weight_hh_l0 holds NaN"):
        model_files.load_lstm_file(path)


def test_lstm_trained_on_another_cnn_is_mismatched(model_set, tmp_path):
    folder = fresh_copy(model_set, tmp_path)
    lstm, window, _ = model_files.load_lstm_file(os.path.join(folder, "lstm.pt"))
    entry = model_files.save_lstm(os.path.join(folder, "lstm.pt"), lstm, window, "f" * 64)
    with open(os.path.join(folder, "manifest.json")) as stream:
        manifest = json.load(stream)
    manifest["files"]["lstm"] = entry
    model_files.write_manifest(folder, manifest)
    with pytest.raises(ModelFileError, match=r"lstm\.pt: mismatched: trained on features of CNN ffffffffffff"):
        ModelSet(folder)


def test_vocabulary_of_the_wrong_kind_or_dim(model_set):
    with pytest.raises(ModelFileError, match="mismatched: a 'verb' vocabulary, expected 'noun'"):
        model_files.load_vocabulary_file(os.path.join(model_set, "verbs.pt"), "noun", 4096)
    with pytest.raises(ModelFileError, match=r"prototypes has shape \(3, 4096\), expected \(3, 80\)"):
        model_files.load_vocabulary_file(os.path.join(model_set, "nouns.pt"), "noun", 80)


def test_corrupt_manifest(model_set, tmp_path):
    folder = fresh_copy(model_set, tmp_path)
    with open(os.path.join(folder, "manifest.json"), "w") as stream:
        stream.write("{not json")
    with pytest.raises(ModelFileError, match=r"manifest\.json: corrupt: not readable JSON"):
        ModelSet(folder)


def test_vocabulary_with_fitted_directions(model_set, tmp_path):
    """A vocabulary file with fitted directions round-trips; directions of the wrong shape are
    refused with the file named (a file without them scores by its prototypes, as before)."""
    from bala.perception.vocabulary import Vocabulary
    plain = model_files.load_vocabulary_file(os.path.join(model_set, "verbs.pt"), "verb", 80)
    directions = torch.nn.functional.normalize(torch.randn(len(plain.words), 2, 80,
                                                           generator=torch.Generator().manual_seed(0)), dim=-1)
    fitted = Vocabulary("verb", plain.words, plain.prototypes, plain.center, plain.calibration,
                        plain.clip_counts, directions)
    path = str(tmp_path / "verbs.pt")
    model_files.save_vocabulary(path, fitted)
    loaded = model_files.load_vocabulary_file(path, "verb", 80)
    probe = torch.randn(5, 80, generator=torch.Generator().manual_seed(1))
    assert loaded.directions_per_word == 2 and torch.allclose(loaded.confidences(probe), fitted.confidences(probe))
    data = fitted.to_dict()
    data["directions"] = directions[:, :, :40]
    torch.save(data, path)
    with pytest.raises(ModelFileError, match=r"verbs\.pt: mismatched: directions has shape \(4, 2, 40\), expected \(4, 2, 80\)"):
        model_files.load_vocabulary_file(path, "verb", 80)
    data["directions"] = directions.clone()
    data["directions"][0, 0, 0] = float("nan")
    torch.save(data, path)
    with pytest.raises(ModelFileError, match="corrupt: directions holds NaN"):
        model_files.load_vocabulary_file(path, "verb", 80)


def test_vocabulary_with_a_neighbour_vote(model_set, tmp_path):
    """A verb vocabulary that reads out by its nearest pretraining windows round-trips bit for bit
    (its vectors are kept in float16 as stored); an incomplete or inconsistent vote is refused
    with the file named."""
    from bala.perception.vocabulary import NeighbourVote, Vocabulary
    plain = model_files.load_vocabulary_file(os.path.join(model_set, "verbs.pt"), "verb", 80)
    generator = torch.Generator().manual_seed(2)
    groups = torch.arange(30) % 6
    group_words = torch.rand(6, len(plain.words), generator=generator) > 0.5
    vote = NeighbourVote(torch.randn(30, 80, generator=generator), groups, group_words, 5)
    voted = Vocabulary("verb", plain.words, plain.prototypes, plain.center, plain.calibration, plain.clip_counts,
                       neighbours=vote)
    path = str(tmp_path / "verbs.pt")
    model_files.save_vocabulary(path, voted)
    loaded = model_files.load_vocabulary_file(path, "verb", 80)
    probe = torch.randn(7, 80, generator=generator)
    assert loaded.readout == "neighbours" and plain.readout == "directions"
    assert torch.equal(loaded.confidences(probe), voted.confidences(probe))
    assert torch.equal(loaded.evidence(probe), voted.evidence(probe))
    good = voted.to_dict()

    def refused(change, message):
        data = dict(good)
        change(data)
        torch.save(data, path)
        with pytest.raises(ModelFileError, match=r"verbs\.pt: " + message):
            model_files.load_vocabulary_file(path, "verb", 80)

    refused(lambda d: d.pop("neighbour_k"), "mismatched: a neighbour vote needs")
    refused(lambda d: d.update(neighbour_vectors=torch.full((30, 80), float("nan"))),
            "corrupt: neighbour_vectors holds NaN")
    refused(lambda d: d.update(neighbour_vectors=torch.zeros(30, 40)), r"mismatched: neighbour_vectors must be a \[samples, 80\]")
    refused(lambda d: d.update(neighbour_groups=torch.full((30,), 6, dtype=torch.int32)),
            r"corrupt: neighbour_groups index clips outside 0\.\.5")
    refused(lambda d: d.update(neighbour_groups=groups.float()), "mismatched: neighbour_groups must be 30 integers")
    refused(lambda d: d.update(neighbour_group_words=group_words[:, :2]),
            r"mismatched: neighbour_group_words must be a \[clips, 4\] bool tensor")
    refused(lambda d: d.update(neighbour_k=31), "mismatched: neighbour_k 31 is not an integer in 1..30")
