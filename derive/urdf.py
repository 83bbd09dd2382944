"""`python -m derive.urdf ROBOT.urdf --chain ROOT:TIP --name NAME`: a URDF chain as a model file (docs/urdf.md).

The chain from link ROOT (fixed) down to link TIP must be planar: revolute
(or continuous) joints with parallel axes, fixed joints merged into the link
they hang from. Each moving link becomes one [[links]] entry of
models/NAME.toml (docs/design.md sections 1 and 9) such that the model's
joint angles q_i are the URDF's joint positions: the plane's normal is the
first joint's axis, the model's "down" is the gravity direction given in
ROOT's frame (default -z), sign_i is +1 or -1 as joint i's axis is parallel
or antiparallel to the first, and rest_deg is the link's angle at q = 0.
Hostile or unsupported input is one line naming the link or joint, exit 2,
nothing written.
"""
import argparse
import json
import math
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .model_file import NAME_RE, RESERVED, ModelFileError, ModelSpec, load_model

#: largest URDF read [bytes]; real robots' files are well under 1 MB
MAX_BYTES = 16 * 2 ** 20
#: geometric tolerance: unit vectors (parallel axes, gravity in the plane) and metres (offsets)
TOL = 1e-9
MOVING = ("revolute", "continuous")
JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")


class URDFError(ValueError):
    """A URDF that cannot be imported: one line naming the link or joint, and what is allowed."""


@dataclass
class Joint:
    name: str
    kind: str
    parent: str
    child: str
    xyz: np.ndarray
    R: np.ndarray          # joint frame in the parent link's frame
    axis: np.ndarray       # unit, in the joint (child link) frame


@dataclass
class Inertial:
    mass: float
    xyz: np.ndarray        # centre of mass in the link's frame
    I: np.ndarray          # inertia about the centre of mass, in the link's frame


# ---------------------------------------------------------------------------- reading

def read_xml(path: Path) -> ET.Element:
    """The <robot> element of a URDF: UTF-8, at most MAX_BYTES, no DTD or entities (rejected, not expanded)."""
    try:
        with open(path, "rb") as f:
            data = f.read(MAX_BYTES + 1)
    except OSError as e:
        raise URDFError(f"{path}: cannot read it ({e.strerror or e})") from None
    if len(data) > MAX_BYTES:
        raise URDFError(f"{path}: larger than {MAX_BYTES // 2 ** 20} MB; allowed: a URDF up to that size")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise URDFError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start})") from None
    if re.search(r"<!\s*(DOCTYPE|ENTITY)", text, re.IGNORECASE):
        raise URDFError(f"{path}: has a DTD or entity declaration (<!DOCTYPE or <!ENTITY); allowed: plain URDF "
                        f"XML without them (xacro output is plain)")
    try:
        root = ET.fromstring(text.encode("utf-8"))
    except ET.ParseError as e:
        raise URDFError(f"{path}: not valid XML ({e})") from None
    if root.tag != "robot":
        raise URDFError(f"{path}: the top element is <{root.tag}>; allowed: <robot>")
    return root


#: a number as XML Schema's xs:double writes it (URDF's attributes): no '_' digit separators, no 'nan' or 'inf'
#: spelled as Python reads them, no hexadecimal; float() alone accepts '2_0' as 20
XML_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?")


def _numbers(el, attr, default, where, count=3):
    text = el.get(attr) if el is not None else None
    if text is None:
        return np.array(default, dtype=float)
    parts = text.split()
    if not all(XML_NUMBER.fullmatch(s) for s in parts):
        raise URDFError(f"{where}: {attr}={text!r}; allowed: {count} numbers (decimal, as XML writes them)")
    v = np.array([float(s) for s in parts], dtype=float)
    if v.shape != (count,) or not np.all(np.isfinite(v)):
        raise URDFError(f"{where}: {attr}={text!r}; allowed: {count} finite numbers")
    return v


def rpy_matrix(rpy) -> np.ndarray:
    """URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    (cr, cp, cy), (sr, sp_, sy) = np.cos(rpy), np.sin(rpy)
    return np.array([[cy * cp, cy * sp_ * sr - sy * cr, cy * sp_ * cr + sy * sr],
                     [sy * cp, sy * sp_ * sr + cy * cr, sy * sp_ * cr - cy * sr],
                     [-sp_, cp * sr, cp * cr]])


def _origin(el, where):
    o = el.find("origin")
    return _numbers(o, "xyz", (0, 0, 0), f"{where} <origin>"), rpy_matrix(_numbers(o, "rpy", (0, 0, 0),
                                                                                   f"{where} <origin>"))


def _inertial(link, where):
    """The link's <inertial>, or None without one (a massless frame)."""
    el = link.find("inertial")
    if el is None:
        return None
    xyz, R = _origin(el, f"{where} <inertial>")
    m = el.find("mass")
    mass = _numbers(m, "value", (math.nan,), f"{where} <mass>", count=1)[0]
    if not (math.isfinite(mass) and mass >= 0):
        raise URDFError(f"{where}: <mass value> missing or not a finite number >= 0")
    i = el.find("inertia")
    if i is None:
        raise URDFError(f"{where}: <inertial> has no <inertia>; allowed: ixx ixy ixz iyy iyz izz")
    c = {k: _numbers(i, k, (math.nan,), f"{where} <inertia>", count=1)[0]
         for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
    if not all(math.isfinite(v) for v in c.values()):
        raise URDFError(f"{where}: <inertia> needs finite ixx, ixy, ixz, iyy, iyz, izz")
    tensor = np.array([[c["ixx"], c["ixy"], c["ixz"]], [c["ixy"], c["iyy"], c["iyz"]],
                       [c["ixz"], c["iyz"], c["izz"]]])
    _check_tensor(tensor, where)
    return Inertial(float(mass), xyz, R @ tensor @ R.T)


def _check_tensor(tensor, where):
    """A body's inertia tensor: positive semi-definite (zero moments: a point mass or a thin rod, the
    idealisations URDFs use) and its principal moments within the triangle inequality (I1 + I2 >= I3), to
    rounding; URDFError otherwise: no body has such a tensor."""
    moments = np.linalg.eigvalsh(tensor)
    tol = 1e-9 * max(float(np.abs(moments).max()), 1e-300)
    if moments[0] < -tol:
        raise URDFError(f"{where}: <inertia> has a negative principal moment ({', '.join(f'{v:.6g}' for v in moments)}"
                        f"); no body has it")
    if moments[0] + moments[1] < moments[2] - tol:
        raise URDFError(f"{where}: <inertia>'s principal moments {', '.join(f'{v:.6g}' for v in moments)} break "
                        f"the triangle inequality I1 + I2 >= I3; no body has them")


def _joint(el):
    name = el.get("name")
    where = f"joint {name!r}"
    kind = el.get("type")
    if kind not in JOINT_TYPES:
        raise URDFError(f"{where}: type {kind!r}; allowed: {', '.join(JOINT_TYPES)}")
    ends = [el.find(t) for t in ("parent", "child")]
    if any(e is None or not e.get("link") for e in ends):
        raise URDFError(f"{where}: needs <parent link=...> and <child link=...>")
    xyz, R = _origin(el, where)
    axis = _numbers(el.find("axis"), "xyz", (1, 0, 0), f"{where} <axis>")
    norm = np.linalg.norm(axis)
    if kind in MOVING and norm < TOL:
        raise URDFError(f"{where}: <axis xyz> is zero; allowed: a non-zero direction")
    if kind in MOVING and el.find("mimic") is not None:
        raise URDFError(f"{where}: <mimic> couples it to another joint; allowed: independent joints")
    return Joint(name, kind, ends[0].get("link"), ends[1].get("link"), xyz, R, axis / (norm or 1.0))


def read_robot(root: ET.Element) -> tuple:
    """({link: Inertial or None}, {child link: Joint}, {parent link: [Joint]}), checked to be a tree."""
    links = {}
    for el in root.findall("link"):
        name = el.get("name")
        if not name:
            raise URDFError("a <link> has no name; allowed: named links")
        if name in links:
            raise URDFError(f"link {name!r}: defined twice; allowed: unique link names")
        links[name] = _inertial(el, f"link {name!r}")
    by_child, children, seen = {}, {}, set()
    for el in root.findall("joint"):
        if not el.get("name") or el.get("name") in seen:
            raise URDFError(f"joint {el.get('name')!r}: unnamed or defined twice; allowed: unique joint names")
        seen.add(el.get("name"))
        j = _joint(el)
        for end in (j.parent, j.child):
            if end not in links:
                raise URDFError(f"joint {j.name!r}: link {end!r} is not defined; allowed: {_some(links)}")
        if j.child in by_child:
            raise URDFError(f"link {j.child!r}: child of joints {by_child[j.child].name!r} and {j.name!r}; "
                            f"allowed: one parent joint per link (a tree)")
        by_child[j.child] = j
        children.setdefault(j.parent, []).append(j)
    return links, by_child, children


def _some(names, k=8):
    names = sorted(names)
    return ", ".join(map(repr, names[:k])) + (", ..." if len(names) > k else "")


# ---------------------------------------------------------------------------- the chain

def chain_path(links: dict, by_child: dict, root: str, tip: str) -> list:
    """The joints from link root down to link tip, in order."""
    for end in (root, tip):
        if end not in links:
            raise URDFError(f"--chain: link {end!r} is not in the URDF; allowed: {_some(links)}")
    path, at = [], tip
    while at != root:
        j = by_child.get(at)
        if j is None or len(path) > len(by_child):
            raise URDFError(f"--chain {root}:{tip}: link {root!r} is not an ancestor of {tip!r}; allowed: ROOT:TIP "
                            f"with TIP below ROOT")
        path.append(j)
        at = j.parent
    path.reverse()
    for j in path:
        if j.kind not in MOVING + ("fixed",):
            raise URDFError(f"joint {j.name!r}: {j.kind} joint in the chain; allowed: revolute and continuous "
                            f"(the model's joints), fixed (merged into the link it hangs from)")
    if not any(j.kind in MOVING for j in path):
        raise URDFError(f"--chain {root}:{tip}: no revolute joint between them; allowed: a chain with at least one")
    return path


def place_links(children: dict, path: list, root: str) -> dict:
    """{link: (body index, position, rotation)} at q = 0 in root's frame for every link below root.

    Body k is what joint k of the chain moves: its child and every link fixed to it. Links before the
    first moving joint are the fixed base (-1). A link that moves off the chain is an error (its mass
    would be missing from the model).
    """
    on_chain = {j.name for j in path}
    placed = {root: (-1, np.zeros(3), np.eye(3))}
    stack, moving = [root], [j.name for j in path if j.kind in MOVING]
    while stack:
        parent = stack.pop()
        body, p, R = placed[parent]
        for j in children.get(parent, ()):
            if j.name in on_chain and j.kind in MOVING:
                sub = moving.index(j.name)
            elif j.name in on_chain or j.kind == "fixed" or body < 0:
                sub = body
            else:
                raise URDFError(f"joint {j.name!r}: {j.kind} joint moving link {j.child!r} off the chain; its "
                                f"mass would be missing from the model; allowed off the chain: fixed joints")
            if j.child in placed:
                raise URDFError(f"joint {j.name!r}: closes a loop at link {j.child!r}; allowed: a tree")
            placed[j.child] = (sub, p + R @ j.xyz, R @ j.R)
            stack.append(j.child)
    return placed


@dataclass
class Plane:
    """The chain's plane: origin o (the first joint), normal n (its axis), x forward, y up (design.md sec. 1)."""

    o: np.ndarray
    n: np.ndarray
    x: np.ndarray
    y: np.ndarray
    lateral: bool

    def point(self, p, where):
        """p in the plane's (x, y); off the plane along n only with lateral=True."""
        off = float((p - self.o) @ self.n)
        if abs(off) > TOL and not self.lateral:
            raise URDFError(f"{where}: {abs(off):.6g} m off the chain's plane (along the joint axes); allowed: points "
                            f"in the plane of the first joint, or --allow-lateral (links in parallel planes)")
        return np.array([(p - self.o) @ self.x, (p - self.o) @ self.y])


def chain_plane(path: list, placed: dict, gravity: np.ndarray, lateral: bool) -> tuple:
    """The Plane, and each moving joint's sign (+1: axis parallel to the first joint's, -1: antiparallel)."""
    moving = [j for j in path if j.kind in MOVING]
    axes = [placed[j.child][2] @ j.axis for j in moving]
    n, signs = axes[0], []
    for j, a in zip(moving, axes):
        if np.linalg.norm(np.cross(a, n)) > TOL:
            raise URDFError(f"joint {j.name!r}: axis {_vec(a)} (in the root's frame) is not parallel to joint "
                            f"{moving[0].name!r}'s {_vec(n)}; allowed: parallel axes (a planar chain)")
        signs.append(1 if a @ n > 0 else -1)
    g = float(np.linalg.norm(gravity))
    if abs(gravity @ n) > TOL * g:
        raise URDFError(f"--gravity {_vec(gravity)} is not perpendicular to the joint axes {_vec(n)}; allowed: "
                        f"gravity in the chain's plane")
    up = -(gravity - (gravity @ n) * n)
    up /= np.linalg.norm(up)
    return Plane(placed[moving[0].child][1], n, np.cross(up, n), up, lateral), signs


def _vec(v):
    return "(" + " ".join(f"{x:.6g}" for x in v) + ")"


def _clean(x):
    """x without the last bits of rounding noise of the frame products (15 significant digits)."""
    return float(f"{x:.15g}") + 0.0


def body_inertia(links: dict, placed: dict, body: int, plane: Plane, where: str) -> tuple:
    """(mass, centre of mass, inertia about the centre of mass along the axes) of one body."""
    parts = []
    for name, (b, p, R) in placed.items():
        if b == body and links[name] is not None:
            inert = links[name]
            c = p + R @ inert.xyz
            plane.point(c, f"link {name!r}: centre of mass")
            axial = float(plane.n @ R @ inert.I @ R.T @ plane.n)
            if axial < 0:
                raise URDFError(f"link {name!r}: inertia {axial:.6g} kg m^2 about the joint axis; allowed: >= 0")
            parts.append((inert.mass, c, axial))
    mass = sum(m for m, _, _ in parts)
    if not mass > 0:
        raise URDFError(f"{where}: mass 0; allowed: a moving link with mass > 0")
    com = sum(m * c for m, c, _ in parts) / mass
    inertia = 0.0
    for m, c, axial in parts:
        r = c - com
        inertia += axial + m * float(r @ r - (r @ plane.n) ** 2)
    if not inertia > 0:
        raise URDFError(f"{where}: inertia 0 about the joint axis; allowed: > 0 (the model format's inertia)")
    return mass, com, inertia


@dataclass
class Imported:
    """The model file's numbers, from the hip down (docs/design.md section 9)."""

    links: list            # [{name, mass, length, com, inertia}]
    joints: list           # [{name, sign, rest_deg}]
    g: float


def _link(links, placed, plane, k, joint, distal, last):
    """Link k's model numbers: the line from its joint to `distal` (the next joint or the end point)."""
    where = f"link {joint.child!r} (joint {joint.name!r})"
    start = plane.point(placed[joint.child][1], f"joint {joint.name!r}: origin")
    v = plane.point(distal, f"{where}: end point" if last else f"{where}: next joint's origin") - start
    length = float(np.hypot(*v))
    if length <= TOL:
        raise URDFError(f"{where}: length 0 (its joint and its {'end point' if last else 'next joint'} coincide "
                        f"in the plane); allowed: length > 0")
    u = v / length
    mass, com, inertia = body_inertia(links, placed, k, plane, where)
    r = plane.point(com, f"{where}: centre of mass") - start
    along, across = float(r @ u), float(u[0] * r[1] - u[1] * r[0])
    if abs(across) > TOL:
        raise URDFError(f"{where}: centre of mass {abs(across):.6g} m off the line from its joint to its "
                        f"{'end point' if last else 'next joint'}; allowed: a centre of mass on that line (the "
                        f"model format's com is a distance along it)")
    if not TOL < along <= length + TOL:
        raise URDFError(f"{where}: centre of mass {along:.6g} m along the link of length {length:.6g} m; allowed: "
                        f"0 < com <= length")
    phi = math.atan2(u[0], -u[1])          # the link's absolute angle from the downward vertical, e = (sin, -cos)
    return {"name": joint.child, "mass": _clean(mass), "length": _clean(length), "com": _clean(min(along, length)),
            "inertia": _clean(inertia)}, phi


def import_chain(root_el: ET.Element, root: str, tip: str, gravity: np.ndarray, lateral: bool = False) -> Imported:
    """The model numbers of the URDF chain root:tip, joint angles equal to the URDF's positions (docs/urdf.md)."""
    links, by_child, children = read_robot(root_el)
    path = chain_path(links, by_child, root, tip)
    placed = place_links(children, path, root)
    moving = [j for j in path if j.kind in MOVING]
    for j in moving:
        if links[j.child] is None:
            raise URDFError(f"link {j.child!r} (moved by joint {j.name!r}): no <inertial>; allowed: moving links "
                            f"with <inertial> (links fixed to them may omit it: massless frames)")
    if path[-1].kind in MOVING:
        raise URDFError(f"link {tip!r}: the chain's last link needs an end point; allowed: a TIP link fixed to it "
                        f"(a <joint type=\"fixed\"> to a frame at the link's end, e.g. a toe or tool frame)")
    plane, signs = chain_plane(path, placed, gravity, lateral)
    for j in moving:
        plane.point(placed[j.child][1], f"joint {j.name!r}: origin")
    plane.point(placed[tip][1], f"link {tip!r} (the end point): origin")
    out_links, joints, before = [], [], 0.0
    for k, j in enumerate(moving):
        last = k == len(moving) - 1
        distal = placed[tip if last else moving[k + 1].child][1]
        link, phi = _link(links, placed, plane, k, j, distal, last)
        rest = math.degrees(math.remainder(phi - before, 2 * math.pi))
        before = phi
        out_links.append(link)
        joints.append({"name": j.name, "sign": signs[k], "rest_deg": _clean(round(rest, 12))})
    return Imported(out_links, joints, _clean(float(np.linalg.norm(gravity))))


# ---------------------------------------------------------------------------- writing

def _comment(s):
    """Text made safe for one TOML comment line: printable ASCII, no line break (a user's file name or
    --chain could otherwise end the comment and write a live key)."""
    return "".join(ch if " " <= ch <= "~" else f"\\u{ord(ch):04x}" for ch in str(s))


def _toml_str(s):
    return json.dumps(str(s), ensure_ascii=False).replace("\x7f", "\\u007f")


def model_toml(name: str, model: Imported, source: str, chain: str, contact: tuple) -> str:
    """The model file's text (the format of derive/model_file.py)."""
    n = len(model.links)
    lines = [f"# Imported from {_comment(source)} by `exogen-urdf` (docs/urdf.md), chain {_comment(chain)}:",
             "# the joint angles q_i are the URDF's joint positions.",
             f"name = {_toml_str(name)}",
             f"description = {_toml_str(f'imported from {source}, chain {chain}')}",
             f"g = {model.g!r}"]
    for link in model.links:
        lines += ["", "[[links]]", f"name = {_toml_str(link['name'])}"]
        lines += [f"{k} = {link[k]!r}" for k in ("mass", "length", "com", "inertia")]
    for joint in model.joints:
        lines += ["", "[[joints]]", f"name = {_toml_str(joint['name'])}", f"sign = {joint['sign']}",
                  f"rest_deg = {joint['rest_deg']!r}"]
    lines += ["", "# Not in the URDF: where the wearer's force acts (--contact) and its stiffness k, zero here;",
              "# set k in this file or in a scenario's [interaction].",
              "[interaction]", f"link = {_toml_str(contact[0])}", f"point = {_toml_str(contact[1])}",
              "k = [" + ", ".join(["[0.0, 0.0]"] * n) + "]", ""]
    return "\n".join(lines)


def check_toml(name: str, text: str) -> ModelSpec:
    """The text as derive.model_file reads it (a ModelFileError if the two ever disagree); nothing written."""
    return load_model(Path(f"{name}.toml"), text)


def write_new(path: Path, text: str, force: bool = False) -> None:
    """Write text to path atomically (a temporary file renamed); an existing file only with force."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)
        if force:
            if path.is_dir() and not path.is_symlink():
                raise URDFError(f"{path}: is a folder; allowed: a model file's path")
            os.replace(tmp, path)
        else:
            try:
                os.link(tmp, path)                       # fails if path exists: never replaced
            except FileExistsError:
                raise URDFError(f"{path} exists; pass --force to replace it") from None
            except OSError:                              # no hard links here: a rename, checked just before
                if os.path.lexists(path):
                    raise URDFError(f"{path} exists; pass --force to replace it") from None
                os.rename(tmp, path)
    finally:
        if os.path.lexists(tmp):
            os.unlink(tmp)


# ---------------------------------------------------------------------------- command line

class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise URDFError(f"{message} (see {self.prog} --help)")


def _args(argv):
    ap = _Parser(prog="exogen-urdf", description=__doc__.split("\n")[0])
    ap.add_argument("urdf", type=Path, help="the robot's URDF (plain XML: run xacro first)")
    ap.add_argument("--chain", required=True, help="ROOT_LINK:TIP_LINK, TIP fixed to the last moving link")
    ap.add_argument("--name", required=True, help="the model's name: lower-case letters and digits")
    ap.add_argument("--out", type=Path, default=Path("models"), help="folder of model files (default: models)")
    ap.add_argument("--gravity", default="0,0,-9.81", help="gravity in ROOT's frame [m/s^2] (default: 0,0,-9.81)")
    ap.add_argument("--contact", help="LINK:POINT where the wearer's force acts, POINT end or com (default: the "
                                      "last link's end)")
    ap.add_argument("--allow-lateral", action="store_true",
                    help="accept points off the plane along the axes (links in parallel planes)")
    ap.add_argument("--force", action="store_true", help="replace an existing model file")
    return ap.parse_args(argv)


def _options(args):
    """(root, tip, gravity, target path) from the command line, checked."""
    if not NAME_RE.fullmatch(args.name) or args.name in RESERVED:
        raise URDFError(f"--name {args.name!r}; allowed: lower-case letters and digits, starting with a letter, "
                        f"not {', '.join(RESERVED)} (the kernels' C prefix)")
    ends = args.chain.split(":")
    if len(ends) != 2 or not all(ends):
        raise URDFError(f"--chain {args.chain!r}; allowed: ROOT_LINK:TIP_LINK")
    try:
        gravity = np.array([float(s) for s in args.gravity.split(",")])
    except ValueError:
        gravity = np.array([])
    if gravity.shape != (3,) or not np.all(np.isfinite(gravity)) or not np.linalg.norm(gravity) > 0:
        raise URDFError(f"--gravity {args.gravity!r}; allowed: three finite numbers GX,GY,GZ, not all zero")
    target = args.out / f"{args.name}.toml"
    if args.out.exists() and not args.out.is_dir():
        raise URDFError(f"--out {args.out}: not a folder; allowed: a folder of model files")
    if os.path.lexists(target) and not args.force:
        raise URDFError(f"{target} exists; pass --force to replace it")
    return ends[0], ends[1], gravity, target


def _contact(spec, model: Imported):
    names = [link["name"] for link in model.links]
    if spec is None:
        return names[-1], "end"
    link, _, point = spec.rpartition(":")
    if link not in names or point not in ("end", "com"):
        raise URDFError(f"--contact {spec!r}; allowed: LINK:end or LINK:com, LINK one of {', '.join(names)}")
    return link, point


def run(argv=None) -> None:
    """Import, check and write; URDFError (or ModelFileError) on any problem, before anything is written."""
    args = _args(argv)
    root, tip, gravity, target = _options(args)
    model = import_chain(read_xml(args.urdf), root, tip, gravity, args.allow_lateral)
    text = model_toml(args.name, model, args.urdf.name, args.chain, _contact(args.contact, model))
    try:
        check_toml(args.name, text)
    except ModelFileError as e:
        raise URDFError(f"the imported model is not a valid model file: {str(e).split(': ', 1)[-1]}") from None
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        write_new(target, text, args.force)
    except OSError as e:
        raise URDFError(f"{target}: cannot write it ({e.strerror or e}); nothing written") from None
    print(f"wrote {target}: {len(model.links)} links ({', '.join(j['name'] for j in model.joints)})",
          file=sys.stderr)


def main(argv=None) -> int:
    """The command: 0 written, 2 bad input (one `error:` line on stderr, nothing written)."""
    try:
        run(argv)
    except URDFError as e:
        print("error: " + " ".join(str(e).split()), file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
