"""The documentation stays true: the scenario-key reference is the schema's, the API examples run, every
relative link in README.md, CHANGELOG.md and docs/*.md resolves (to a file, and to a heading where it names one),
every repository path and `make` target README.md and docs/*.md cite exists, and docs/design.md's layout
names every top folder, package, module and Makefile target, and nothing that is gone."""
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


# --- the paths and make targets the docs cite, and design.md's layout (issue 31) ----------------------------

CITED = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
TOP = sorted({p.split("/")[0] for p in subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True,
                                                        check=True).stdout.split()} - {"LICENSE"})
CODE = re.compile(r"```.*?```|`[^`\n]+`", re.S)
PATH = re.compile(r"(?<![\w./~-])((?:" + "|".join(re.escape(t) for t in TOP if "." not in t[1:]) +
                  r")/[\w.{},*/-]*)")
SHORT = re.compile(r"(?<![\w./~-])((?:native|fmu|sweep)/[\w.{},*/-]*\w)")    # src/exogen's own folders
MAKE = re.compile(r"(?:^|`|\$ |&& )make ((?:[a-z][\w-]*[ \t]*)+)", re.M)


def expand(pattern):
    """Glob patterns of a cited path: NAME (a model's name) and * match anything, {a,b} is each of a, b."""
    m = re.search(r"\{([^{}]*)\}", pattern)
    if m:
        return [p for alt in m.group(1).split(",") for p in expand(pattern[:m.start()] + alt + pattern[m.end():])]
    return [re.sub(r"NAME|TARGET|MODE|VARIANT", "*", pattern)]


def cited_exists(path, root=ROOT):
    """Whether a cited repository path (a file, a folder with its trailing /, or a pattern) exists."""
    path = path.rstrip(".,:;)")
    return all(any(True for _ in root.glob(p.rstrip("/"))) for p in expand(path))


def make_targets():
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    return set(re.findall(r"^([a-z][\w-]*)\s*:(?!=)", text, re.M))


def dangling(docs, root=ROOT, targets=None):
    """Every repository path (a top folder's path, in the text or in code) and every `make TARGET` (in code) of
    docs that does not exist: ["doc: path"]."""
    targets = make_targets() if targets is None else targets
    bad = []
    for doc in docs:
        text = doc.read_text(encoding="utf-8")
        name = doc.relative_to(root)
        bad += [f"{name}: {p}" for p in sorted(set(PATH.findall(text))) if not cited_exists(p, root)]
        bad += [f"{name}: {p}" for p in sorted(set(SHORT.findall(text))) if not cited_exists("src/exogen/" + p, root)]
        for code in CODE.findall(text):
            for words in MAKE.findall(code.strip("`")):
                bad += [f"{name}: make {t}" for t in words.split() if t not in targets]
    return bad


def test_every_cited_path_and_make_target_exists():
    bad = dangling(CITED)
    assert not bad, "cited but missing:\n  " + "\n  ".join(bad)


def test_the_path_check_finds_a_dangling_path_and_target(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "src" / "exogen").mkdir(parents=True)
    (tmp_path / "src" / "exogen" / "a.py").write_text("")
    doc = tmp_path / "docs" / "x.md"
    doc.write_text("see src/exogen/a.py, `src/exogen/{a,b}.py`, src/exogen/NAME.py, native/gone.h and docs/\n"
                   "```\nmake test && make nowhere\n```\nwe make it so; `make test`\n", encoding="utf-8")
    assert dangling([doc], tmp_path, {"test"}) == ["docs/x.md: src/exogen/{a,b}.py", "docs/x.md: native/gone.h",
                                                   "docs/x.md: make nowhere"]


def layout():
    """docs/design.md section 9's layout: {entry (a folder with its /, or a file): its text}."""
    text = (ROOT / "docs" / "design.md").read_text(encoding="utf-8")
    block = re.search(r"^## 9\. Layout\n\n((?: {4}.*\n)+)", text, re.M).group(1)
    entries = {}
    for line in block.splitlines():
        m = re.match(r" {4}(\S+)\s+(.*)", line)
        if m and not line.startswith(" " * 5):
            key = m.group(1)
            entries[key] = m.group(2)
        else:
            entries[key] += " " + line.strip()
    return entries


TOKEN = re.compile(r"(?:[\w.*/-]|\{[^{}\s]*\})+")
EXTENSIONS = r"py|pyx|pxi|h|c|cc|toml|md|json|csv|sh|ld|urdf|txt"


def listed_names(text):
    """The files, patterns and folders an entry names: words with a file's extension, or ending in /."""
    words = [w.rstrip(".") for w in TOKEN.findall(text)]
    return {w for w in words if w.endswith("/") and len(w) > 1
            or re.search(rf"\.(?:{EXTENSIONS}|\{{[\w,]*\}})$", w) and not w.startswith("exogen.")}


def matched(rel, names, folders=False):
    """Whether a file's path rel (under its entry's folder) is one of names (patterns; a bare name matches the
    file's own name); with folders, a name ending in / matches every file under that folder."""
    parts = rel.split("/")
    for name in names:
        for pattern in expand(name):
            if pattern.endswith("/"):
                if folders and any(Path("/".join(parts[k:-1])).match(pattern[:-1]) for k in range(len(parts) - 1)):
                    return True
            elif Path(rel).match(pattern) or Path(parts[-1]).match(pattern):
                return True
    return False


def exists_under(key, name, files):
    """Whether a name listed under entry `key` exists: a repository path (it names a top folder) from the
    root, anything else somewhere under the entry's folder (a module of a subpackage too) or a file it
    writes elsewhere (derive/'s generated files)."""
    if name.split("/")[0] in TOP:
        return cited_exists(name)
    return all(any(matched(f[len(key):], {p}, folders=True) for f in files if f.startswith(key))
               or any(matched(f, {p}) for f in files) for p in expand(name))     # or what the entry writes


def repository_files():
    return subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                          capture_output=True, text=True, check=True).stdout.split()


def layout_problems(entries, files):
    """(missing, gone): what the layout entries do not name (top folders, modules and compiled sources of
    src/exogen and derive/ and their subpackages, generated files, Makefile targets) and what they name
    that does not exist."""
    folders = sorted({f.split("/")[0] for f in files if "/" in f})
    missing = [t + "/" for t in folders if not any(k.split("/")[0] == t for k in entries)]
    for folder, kinds in (("src/exogen/", (".py", ".pyx", ".pxi", ".h", ".c")), ("derive/", (".py", ".c")),
                          ("generated/", (".py", ".c", ".h"))):
        names = listed_names(entries[folder])
        missing += [f for f in files if f.startswith(folder) and f.endswith(kinds)
                    and Path(f).name not in ("__init__.py", "__main__.py") and not matched(f[len(folder):], names)]
        subs = {f[len(folder):].split("/")[0] + "/" for f in files if f.startswith(folder) and "/" in f[len(folder):]}
        missing += [folder + sub for sub in sorted(subs) if not any(n.startswith(sub) for n in names)]
    listed = set(entries["Makefile"].replace(",", " ").split())
    missing += [f"make {t}" for t in sorted(make_targets() - {"all"} - listed)]
    gone = [f"{key} {n}" for key, text in entries.items() if key.endswith("/")
            for n in sorted(listed_names(text)) if not exists_under(key, n, files)]
    gone += [f"make {t}" for t in sorted(listed - make_targets())]
    return missing, gone


def test_design_layout_lists_every_top_folder_and_package_and_module():
    """Every top folder of the repository has an entry (with the Makefile); every module and compiled source
    of src/exogen and derive/ (and each subpackage), every generated file and every Makefile target is named;
    and every name the layout lists exists under its entry."""
    missing, gone = layout_problems(layout(), repository_files())
    assert not missing and not gone, f"not in docs/design.md's layout: {missing}; listed but gone: {gone}"


def test_the_layout_check_finds_a_missing_and_a_gone_module():
    entries = layout()
    entries["src/exogen/"] = entries["src/exogen/"].replace("errors.py,", "gone.py,").replace("fmu/", "fmx/")
    entries["Makefile"] = entries["Makefile"].replace("fuzz,", "")
    del entries["bench/"]
    missing, gone = layout_problems(entries, repository_files())
    assert missing == ["bench/", "src/exogen/errors.py", "src/exogen/fmu/", "make fuzz"], missing
    assert gone == ["src/exogen/ fmx/", "src/exogen/ gone.py"], gone
