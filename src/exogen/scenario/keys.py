"""The scenario-key reference, docs/scenario-keys.md, written from exogen.scenario.schema.SCHEMA (docs/design.md section 7).

    python -m exogen.scenario.keys > docs/scenario-keys.md      # what `make docs` runs

Every row comes from the schema's Field (kind, range, meaning) and from the
loader itself: a key's default is the loader's (exogen.scenario), "models/NAME.toml"
where the model file supplies it, and "required" where the bundled `nominal`
scenario fails to load without it. tests/test_docs.py regenerates the file and
fails when it differs, so the reference cannot drift from the schema.
"""
import copy
import sys
import tomllib

from .. import models
from ..errors import ScenarioError
from .file import _defaults, from_document, scenario_dir
from .schema import DEFAULT_MODEL, Field, OPTIONAL_SECTIONS, SCHEMA

HEADER = """# Scenario keys

Generated from `src/exogen/scenario/schema.py` by `make docs` (`python -m exogen.scenario.keys`);
do not edit by hand: `tests/test_docs.py` fails when this file differs from the schema.

A scenario is a TOML file (`scenarios/*.toml`, or any path ending in `.toml`);
`--set SECTION.KEY=VALUE` (`python -m exogen.run`, `python -m exogen.sweep`'s
base) and `exogen.load_scenario(name, ["SECTION.KEY=VALUE"])` override one key.
"n" is the number of joints of the scenario's model file (2 for exo2, 3 for exo3).
"Default" is what the loader uses when the key is left out. "required" keys must be
given (every bundled scenario gives them). "optional" keys may be left out: the
[plant] keys then take the [parameters] values and no friction, [actuator] sets no
limit, [sensor] is an ideal encoder, no `controller.rate_hz` runs the continuous-time
controller, and no `initial.xhat` starts the HGO at zero. A bad value is a one-line
error naming the key and what is allowed.
"""


def _kind(f: Field) -> str:
    """What a value of this key looks like."""
    low = "" if f.low is None else f" {'>' if f.strict else '>='} {f.low:g}"
    low += "" if f.high is None else f", <= {f.high:g}"
    shapes = {"str": "string", "bool": "true or false", "number": f"number{low}",
              "choice": "one of " + ", ".join(f"`{c}`" for c in f.choices),
              "model": "a shipped model (" + ", ".join(f"`{c}`" for c in f.choices) + ") or a model file's path",
              "joints": f"n numbers{low}, or one for all joints",
              "vector": f"{f.size}n numbers{low}", "matrix": f"n rows of 2 numbers{low}",
              "gain": "n rows of 2n numbers",
              "harmonics": "n rows of K >= 1 numbers each", "names": "n strings, one per joint"}
    return shapes.get(f.kind, f.kind)


def _toml(value) -> str:
    return str(value).lower() if isinstance(value, bool) else repr(value).replace("'", '"')


def _required(section: str, key: str | None) -> bool:
    """Does the bundled nominal scenario fail to load, as 'missing', without this key?"""
    doc = tomllib.loads((scenario_dir() / "nominal.toml").read_text(encoding="utf-8"))
    doc = copy.deepcopy(doc)
    holder = doc if key is None else doc.get(section, {})
    name = section if key is None else key
    if name not in holder:
        return False
    del holder[name]
    try:
        from_document(doc, "nominal")
    except ScenarioError as e:
        return f"{section if key is None else section + '.' + key}: missing" in str(e)
    return False


def _default(section: str, key: str | None, f: Field) -> str:
    defaults = _defaults()
    holder = defaults if key is None else defaults.get(section, {})
    if (section if key is None else key) in holder:
        return f"`{_toml(holder[section if key is None else key])}`"
    if section not in OPTIONAL_SECTIONS and key in models.meta(DEFAULT_MODEL)["defaults"]:
        return "models/NAME.toml"
    if _required(section, key):
        return "required"
    return "optional"


def _row(name: str, f: Field, default: str) -> str:
    cells = (f"`{name}`", _kind(f), default, f.doc)
    return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"


def markdown() -> str:
    """The whole reference, one table for the top-level keys and one per section."""
    table = "| key | value | default | meaning |\n|---|---|---|---|"
    top = [_row(k, f, _default(k, None, f)) for k, f in SCHEMA.items() if not isinstance(f, dict)]
    out = [HEADER, "## Top-level keys\n", table, *top, ""]
    for section, fields in SCHEMA.items():
        if not isinstance(fields, dict):
            continue
        note = " (optional section)" if section in OPTIONAL_SECTIONS else ""
        out += [f"## [{section}]{note}\n", table]
        out += [_row(f"{section}.{k}", f, _default(section, k, f)) for k, f in fields.items()]
        out.append("")
    return "\n".join(out)


def main() -> int:
    sys.stdout.write(markdown())
    return 0


if __name__ == "__main__":
    sys.exit(main())
