"""The documentation stays true: the scenario-key reference is the schema's, the API examples run, and every
relative link in README.md, CHANGELOG.md and docs/*.md resolves (to a file, and to a heading where it names one)."""
import re
import subprocess
import sys
from pathlib import Path

import pytest

from exogen.scenario import keys as scenario_keys
from exogen.scenario.schema import SCHEMA

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", ROOT / "CHANGELOG.md", *sorted((ROOT / "docs").glob("*.md"))]
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^```.*?^```", re.M | re.S)


def test_scenario_keys_md_is_generated_from_the_schema():
    """docs/scenario-keys.md is exactly what `make docs` writes now; a schema change without it fails here."""
    on_disk = (ROOT / "docs" / "scenario-keys.md").read_text(encoding="utf-8")
    assert on_disk == scenario_keys.markdown(), "docs/scenario-keys.md is stale: run `make docs` and commit it"


def test_scenario_keys_cli_prints_every_key():
    out = subprocess.run([sys.executable, "-m", "exogen.scenario.keys"], capture_output=True, text=True, check=True)
    assert out.stdout == scenario_keys.markdown()
    for key, spec in SCHEMA.items():
        for name in ([f"{key}.{s}" for s in spec] if isinstance(spec, dict) else [key]):
            assert f"| `{name}` |" in out.stdout, name


@pytest.mark.parametrize("key, words", [("reference.amp", "required"), ("simulation.h", "required"),
                                        ("mode", '`"nominal"`'), ("plant.friction_b", "optional"),
                                        ("interaction.k", "models/NAME.toml"), ("controller.Tp", "required")])
def test_scenario_keys_defaults(key, words):
    """The defaults the reference states, against the loader's own behaviour read here by hand."""
    (row,) = [r for r in scenario_keys.markdown().splitlines() if r.startswith(f"| `{key}` |")]
    assert row.split(" | ")[2] == words, row


def python_blocks(path):
    return re.findall(r"^```python\n(.*?)^```", path.read_text(encoding="utf-8"), re.M | re.S)


def test_api_examples_run():
    """docs/api.md's examples, in order, in one namespace: each asserts what the text says."""
    blocks = python_blocks(ROOT / "docs" / "api.md")
    assert len(blocks) >= 6
    namespace = {}
    for i, block in enumerate(blocks):
        exec(compile(block, f"docs/api.md (example {i + 1})", "exec"), namespace)


def slug(heading):
    """GitHub's anchor of a Markdown heading."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def anchors(path):
    text = FENCE.sub("", path.read_text(encoding="utf-8"))
    return {slug(h) for h in re.findall(r"^#+ (.*)$", text, re.M)}


def broken_links():
    bad = []
    for doc in DOCS:
        for target in LINK.findall(FENCE.sub("", doc.read_text(encoding="utf-8"))):
            if re.match(r"[a-z]+:", target):
                continue                                # https:, mailto: are not this repository's
            file, _, anchor = target.partition("#")
            dest = (doc.parent / file).resolve() if file else doc
            where = f"{doc.relative_to(ROOT)} -> {target}"
            if not dest.exists():
                bad.append(f"{where}: no such file")
            elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                bad.append(f"{where}: no heading #{anchor}")
    return bad


def test_every_relative_link_resolves():
    bad = broken_links()
    assert not bad, "broken links:\n  " + "\n  ".join(bad)


def test_the_link_check_finds_a_broken_link(tmp_path, monkeypatch):
    doc = tmp_path / "x.md"
    doc.write_text("# Top\n[a](missing.md) [b](#top) [c](#nowhere) [d](https://example.org)\n", encoding="utf-8")
    monkeypatch.setattr(sys.modules[__name__], "DOCS", [doc])
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    assert broken_links() == ["x.md -> missing.md: no such file", "x.md -> #nowhere: no heading #nowhere"]
