"""Model files (models/NAME.toml): a planar serial chain's links, joints and interaction point.

A model file is checked before anything is derived; a bad one raises
ModelFileError with one line naming the file, the link or joint, and the
field. The numbers in it are the defaults of the scenarios that name the
model; the derivation itself is symbolic in them.
"""
import math
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from .bounds import allowed, outside
from .model import EXO2, Chain

LINK_FIELDS = {"mass": "link mass [kg]", "length": "link length [m]",
               "com": "centre of mass [m]: along the link from its joint, or [along, across] (across positive on "
                      "the side the link turns to as its angle grows, docs/design.md section 1)",
               "inertia": "inertia about the centre of mass [kg m^2]"}
SIGNS = (1, -1)
POINTS = ("end", "com")
RESERVED = ("exo",)
#: a model's name: a lower-case C identifier without underscores (the kernels' prefix NAME_)
NAME_RE = re.compile(r"[a-z][a-z0-9]*")
TOP_KEYS = ("name", "description", "g", "variants", "links", "joints", "interaction")
#: model variants: the derived model, and eq. (2)-(3) as printed (the paper's chain only)
VARIANTS = ("lagrangian", "paper")


class ModelFileError(ValueError):
    """A model file that cannot be derived: one line naming the file, the item and the field."""


@dataclass(frozen=True)
class ModelSpec:
    """A validated model file: the chain to derive, and its numbers (the scenarios' defaults)."""

    name: str
    description: str
    chain: Chain
    link_names: tuple
    joint_names: tuple
    m: tuple
    l: tuple
    d: tuple
    d_perp: tuple       # centre of mass across the link (0 where com is one number)
    I: tuple
    g: float
    k: tuple            # k[i][j]: joint i's angle in force component j (x, y) [N/rad]
    variants: tuple = ("lagrangian",)

    @property
    def n(self):
        return self.chain.n

    @property
    def prefix(self):
        """C namespace of the model's kernels: NAME_."""
        return f"{self.name}_"


#: a link's or joint's name: what the C comments, the metadata and the outputs print
PART_NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_]{0,63}")
#: the largest model file read (exogen.models.cache.MAX_MODEL_BYTES is the same bound for files by path)
MAX_BYTES = 1 << 20


#: the model file's fields by the parameter record's names (exogen.derive.bounds)
BOUNDED = {"mass": "m", "length": "l", "com": "d", "com[0]": "d", "com[1]": "d_perp", "inertia": "I", "g": "g"}


def _number(fail, where, key, value, positive=True):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        fail(f"{where}: {key}: expected a number, got {str(value)[:40]!r}")
    if isinstance(value, int) and abs(value) > 2 ** 1023:
        fail(f"{where}: {key}: an integer too large for a float; allowed: finite numbers")
    if key in BOUNDED and math.isfinite(value) and (value > 0 or not positive) and outside(BOUNDED[key], value):
        fail(f"{where}: {key}: {value!r} is outside the physical bounds; allowed: {allowed(BOUNDED[key])}")
    if not math.isfinite(value) or (positive and value <= 0):
        fail(f"{where}: {key}: must be a finite number{' > 0' if positive else ''}, got {value!r}")
    return float(value)


def _table_list(fail, doc, key):
    items = doc.get(key)
    if items is None:
        fail(f"{key}: missing (one [[{key}]] table per link, from the hip down)")
    if not isinstance(items, list) or not all(isinstance(t, dict) for t in items):
        fail(f"{key}: expected [[{key}]] tables, got {items!r}")
    if not items:
        fail(f"{key}: zero {key}; a chain needs at least one")
    return items


def _unknown(fail, where, table, allowed):
    for key in table:
        if key not in allowed:
            fail(f"{where}: {key}: unknown field; allowed: {', '.join(allowed)}")


def load_model(path, text=None):
    """Read and validate one model file into a ModelSpec (text: the file's contents, then path is not read)."""
    path = Path(path)

    def fail(message):
        raise ModelFileError(f"{path}: {message}")

    if text is None and path.exists() and not path.is_file():
        fail("not a regular file; a model file is a .toml file")
    if text is None and path.is_file() and path.stat().st_size > MAX_BYTES:
        fail(f"{path.stat().st_size} bytes; a model file has at most {MAX_BYTES}")
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8") if text is None else text)
    except OSError as e:
        fail(f"cannot read: {e.strerror}")
    except UnicodeDecodeError as e:
        fail(f"not UTF-8 text ({e.reason} at byte {e.start})")
    except tomllib.TOMLDecodeError as e:
        fail(f"not valid TOML: {e}")
    _unknown(fail, "(top level)", doc, TOP_KEYS)
    name = doc.get("name")
    if not isinstance(name, str) or not NAME_RE.fullmatch(name):
        fail(f"name: expected a lower-case C identifier without underscores (the kernels' prefix), got {name!r}")
    if name in RESERVED:
        fail(f"name: {name!r} is reserved (the runtime's own C prefix); choose another")
    if name != path.stem:
        fail(f"name: {name!r} differs from the file name {path.stem!r}")
    g = _number(fail, "(top level)", "g", doc.get("g", 9.81))
    links = _table_list(fail, doc, "links")
    joints = _table_list(fail, doc, "joints")
    values, link_names = _links(fail, links)
    if len(joints) != len(links):
        fail(f"joints: {len(joints)} joints for {len(links)} links; one joint per link")
    signs, rests, joint_names = [], [], []
    for i, joint in enumerate(joints):
        jname = _part_name(fail, f"joint {i + 1}", joint.get("name", f"{i + 1}"), joint_names)
        where = f"joint {i + 1} ({jname})"
        _unknown(fail, where, joint, ("name", "sign", "rest_deg"))
        if "sign" not in joint:
            fail(f"{where}: sign: missing (+1 or -1, docs/design.md section 9)")
        if joint["sign"] not in SIGNS or isinstance(joint["sign"], bool):
            fail(f"{where}: sign: {joint['sign']!r} is not a joint sign; allowed: 1, -1")
        signs.append(int(joint["sign"]))
        rest = _number(fail, where, "rest_deg", joint.get("rest_deg", 0), positive=False)
        rests.append(sp.Rational(str(rest)) * sp.pi / 180)
        joint_names.append(jname)
    ia = doc.get("interaction")
    if not isinstance(ia, dict):
        fail("interaction: missing ([interaction] with link, point and k)")
    _unknown(fail, "interaction", ia, ("link", "point", "k"))
    if ia.get("link") not in link_names:
        fail(f"interaction: link: {ia.get('link')!r} is not a link; allowed: {', '.join(map(repr, link_names))}")
    if ia.get("point") not in POINTS:
        fail(f"interaction: point: {ia.get('point')!r}; allowed: {', '.join(map(repr, POINTS))}")
    k = ia.get("k")
    n = len(links)
    if not (isinstance(k, list) and len(k) == n and all(isinstance(r, list) and len(r) == 2 for r in k)):
        fail(f"interaction: k: expected {n} rows of 2 numbers (joint i's angle in force x, y) [N/rad], got {k!r}")
    k = tuple(tuple(_number(fail, "interaction", f"k[{i}][{j}]", v, positive=False) for j, v in enumerate(r))
              for i, r in enumerate(k))
    chain = Chain(signs=tuple(signs), rest=tuple(rests), contact=(link_names.index(ia["link"]), ia["point"]))
    description = doc.get("description", "")
    if not isinstance(description, str):
        fail(f"description: expected a string, got {description!r}")
    return ModelSpec(name, description, chain, tuple(link_names), tuple(joint_names),
                     tuple(values["mass"]), tuple(values["length"]), tuple(values["com"]), tuple(values["across"]),
                     tuple(values["inertia"]), g, k, _variants(fail, doc, chain))


def _links(fail, links):
    """({field: [per link]}, with "across" beside "com"; [link names]) of the [[links]] tables, checked."""
    values = {f: [] for f in (*LINK_FIELDS, "across")}
    link_names = []
    for i, link in enumerate(links):
        lname = _part_name(fail, f"link {i + 1}", link.get("name", f"{i + 1}"), link_names)
        where = f"link {i + 1} ({lname})"
        _unknown(fail, where, link, ("name", *LINK_FIELDS))
        for f, doc_f in LINK_FIELDS.items():
            if f not in link:
                fail(f"{where}: {f}: missing ({doc_f})")
            if f == "com":
                along, across = _com(fail, where, link[f])
                values["com"].append(along)
                values["across"].append(across)
            else:
                values[f].append(_number(fail, where, f, link[f]))
        link_names.append(lname)
    return values, link_names


def _part_name(fail, where, name, taken):
    """A link's or joint's name: a string of PART_NAME_RE, not one of `taken` (the names before it)."""
    if not isinstance(name, str) or not PART_NAME_RE.fullmatch(name):
        fail(f"{where}: name: {str(name)[:40]!r}; allowed: a letter or digit, then letters, digits or _ "
             f"(at most 64)")
    if name in taken:
        fail(f"{where}: name: {name!r} is taken by an earlier one; names are unique")
    return name


def _com(fail, where, value):
    """(along, across) of a link's com: a number (along, across 0) or [along, across], finite, any sign."""
    if isinstance(value, list):
        if len(value) != 2:
            fail(f"{where}: com: expected a number or [along, across], got {len(value)} numbers")
        return tuple(_number(fail, where, f"com[{j}]", v, positive=False) for j, v in enumerate(value))
    return _number(fail, where, "com", value, positive=False), 0.0


def _variants(fail, doc, chain):
    """The model variants to derive: 'lagrangian' always, 'paper' for the paper's chain only."""
    variants = doc.get("variants", ["lagrangian"])
    if not isinstance(variants, list) or not variants or any(v not in VARIANTS for v in variants):
        fail(f"variants: expected a list from {', '.join(map(repr, VARIANTS))}, got {variants!r}")
    if "lagrangian" not in variants:
        fail("variants: 'lagrangian' (the derived model) is always derived; list it")
    if "paper" in variants and chain != EXO2:
        fail("variants: 'paper' is eq. (2)-(3) as printed, for the paper's chain only (two links, hip +1, "
             "knee -1, force at the shank's end)")
    return tuple(v for v in VARIANTS if v in variants)


def load_models(folder):
    """Every models/*.toml, sorted by name."""
    paths = sorted(Path(folder).glob("*.toml"))
    if not paths:
        raise ModelFileError(f"{folder}: no model files (*.toml)")
    return [load_model(p) for p in paths]
