"""The bench scripts' --docs (bench/peers section_file): a file without the script's section, or one that
cannot be read, is refused before the run, with one usage line and exit 2, and nothing is written. The
README's performance paragraph is the one bench/results.json gives."""
import json
import subprocess
import sys

import pytest

from conftest import ROOT

SCRIPTS = {"bench.py": "peers", "derive_scaling.py": "derive", "passive_pydy.py": "passive-pydy",
           "pinocchio_aba.py": "pinocchio", "build_cost.py": "build"}


@pytest.mark.parametrize("script", sorted(SCRIPTS))
def test_docs_without_the_section_is_refused_before_the_run(script, tmp_path):
    other = tmp_path / "other.md"
    other.write_text("# no sections here\n")
    for docs, says in ((tmp_path / "missing.md", "cannot read"), (other, f"<!-- {SCRIPTS[script]}:begin -->")):
        before = sorted(p.name for p in tmp_path.iterdir())
        done = subprocess.run([sys.executable, str(ROOT / "bench" / script), "--docs", str(docs),
                               "--out", str(tmp_path / "out.json")], capture_output=True, text=True, timeout=120)
        assert done.returncode == 2, done.stderr
        last = done.stderr.strip().splitlines()[-1]
        assert "--docs" in last and says in last, done.stderr
        assert sorted(p.name for p in tmp_path.iterdir()) == before
    assert other.read_text() == "# no sections here\n"


def test_the_readme_performance_paragraph_is_the_one_bench_results_give():
    """The README's numbers are bench/results.json's, as bench.py writes them (bench/readme.py), not typed;
    and the paragraph follows the results: a changed number changes it."""
    sys.path.insert(0, str(ROOT / "bench"))
    import readme
    from peers import markers
    results = json.loads((ROOT / "bench" / "results.json").read_text())
    begin, end = markers(readme.SECTION)
    written = (ROOT / "README.md").read_text().split(begin + "\n", 1)[1].split(end, 1)[0]
    assert written == readme.paragraph(results)
    batch = next(r for r in results["batch"]["1000"] if r["what"] == "simulate_batch N=1000 simd=True")
    assert f"{batch['steps_per_s'] / 1e6:.1f} M RK4 steps" in written.replace("\n", " ")
    batch["steps_per_s"] *= 2
    assert readme.paragraph(results) != written
