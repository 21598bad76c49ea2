"""The README's results block is generated from results/: a figure there that the results files
do not hold fails this test (tools/readme_results.py)."""
import importlib.util
import json
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
spec = importlib.util.spec_from_file_location("readme_results", os.path.join(ROOT, "tools", "readme_results.py"))
readme_results = importlib.util.module_from_spec(spec)
spec.loader.exec_module(readme_results)


def test_the_readme_quotes_the_results_files():
    assert readme_results.main(["--check"]) == 0, "run make readme-results"


def test_a_stale_block_is_caught_and_rewritten(tmp_path):
    results = tmp_path / "results"
    results.mkdir()
    for name, _ in readme_results.RUNS:
        with open(os.path.join(ROOT, "results", name)) as f:
            data = json.load(f)
        data["methods"]["bala"]["acc%d" % len(data["scenes"])] = [0.123, 0.0]
        (results / name).write_text(json.dumps(data))
    readme = tmp_path / "README.md"
    readme.write_text(open(os.path.join(ROOT, "README.md")).read())
    args = ["--readme", str(readme), "--results", str(results)]
    assert readme_results.main(args + ["--check"]) == 1
    assert readme_results.main(args) == 0
    assert "| BALA | 0.12 ± 0.00 |" in readme.read_text()
    assert readme_results.main(args + ["--check"]) == 0
    readme.write_text("# no block\n")
    with pytest.raises(ValueError, match="no results block"):
        readme_results.main(args)
