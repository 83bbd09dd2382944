"""`exogen-urdf ROBOT.urdf --chain ROOT:TIP --name NAME [--lock JOINT[=POSITION] ...]`: a URDF chain as a model
file (docs/urdf.md).

The chain from link ROOT (fixed) down to link TIP must be planar once the
joints named by --lock are held rigid: its moving (revolute or continuous)
joints have parallel axes; fixed and locked joints merge the bodies they
join; moving joints off the chain that hang from a moving link are held at 0
and merged. Each moving joint's body becomes one [[links]] entry of NAME.toml
(docs/design.md sections 1 and 9) such that the model's joint angles q_i are
the URDF's joint positions: the plane's normal is the first moving joint's
axis, the model's "down" is the gravity direction given in ROOT's frame
(default -z), sign_i is +1 or -1 as joint i's axis is parallel or
antiparallel to the first, rest_deg is the link's angle at q = 0 and com is
[along, across] the link. Hostile or unsupported input is one line naming the
link or joint, exit 2, nothing written.
"""
import argparse
import json
import math
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .model_file import NAME_RE, RESERVED, ModelFileError, ModelSpec, load_model

#: largest URDF read [bytes]; real robots' files are well under 1 MB
MAX_BYTES = 16 * 2 ** 20
#: a URDF joint's name as --lock takes it: a letter, then up to 63 letters, digits, '_', '-' or '.'
JOINT_NAME_RE = re.compile(r"[A-Za-z][A-Za-z0-9_.\-]{0,63}")
#: geometric tolerance: unit vectors (parallel axes, gravity in the plane) and metres (offsets)
TOL = 1e-9
#: relative tolerance of an inertia tensor's triangle inequality (of its trace)
TRIANGLE_TOL = 1e-9
MOVING = ("revolute", "continuous")
LOCKABLE = ("revolute", "continuous", "prismatic")
JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
#: a number as URDF writes it (XML Schema's xs:double without INF and NaN): no '_', no 'inf', no other digits
NUMBER_RE = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
#: XML's white space, which separates a list's numbers
XML_SPACE = " \t\r\n"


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
    limits: tuple = None   # (lower, upper) of a revolute or prismatic joint's <limit>, when it gives both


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


def parse_number(text):
    """A float of URDF's number grammar (NUMBER_RE), or None: Python's float() would take '2_0', 'inf', '١'."""
    return float(text) if NUMBER_RE.fullmatch(text) else None


def _numbers(el, attr, default, where, count=3):
    text = el.get(attr) if el is not None else None
    if text is None:
        return np.array(default, dtype=float)
    parts = [parse_number(t) for t in re.split(f"[{XML_SPACE}]+", text.strip(XML_SPACE))]
    if len(parts) != count or None in parts or not all(math.isfinite(v) for v in parts):
        raise URDFError(f"{where}: {attr}={_shown(text)}; allowed: {count} finite number{'s' * (count > 1)} "
                        f"(digits, '.', an exponent; no '_', inf or nan)")
    return np.array(parts, dtype=float)


def _shown(text, width=60):
    """A user's text for a one-line message: its repr, cut to `width` characters."""
    r = repr(text)
    return r if len(r) <= width else r[:width - 3] + "..."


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
    """The link's <inertial>, or None without one (a massless frame); its tensor checked (check_tensor)."""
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
    return Inertial(float(mass), xyz, R @ tensor @ R.T)


def check_tensor(inert, where):
    """A body's inertia tensor: positive definite with principal moments that satisfy the triangle inequality
    (each at most the sum of the other two), or zero (a point mass; with mass 0, a massless frame)."""
    if not np.any(inert.I):
        return
    if inert.mass == 0:
        raise URDFError(f"{where}: mass 0 with a non-zero inertia; allowed: mass > 0, or a zero tensor (a frame)")
    moments = np.linalg.eigvalsh(inert.I)
    if not moments[0] > 0:
        raise URDFError(f"{where}: inertia tensor not positive definite (principal moments {_vec(moments)} "
                        f"kg m^2); allowed: a body's tensor, all moments > 0")
    if moments[2] > moments[0] + moments[1] + TRIANGLE_TOL * moments.sum():
        raise URDFError(f"{where}: inertia tensor's principal moments {_vec(moments)} kg m^2 break the triangle "
                        f"inequality ({moments[2]:.6g} > {moments[0]:.6g} + {moments[1]:.6g}); no body has it; "
                        f"allowed: each moment at most the sum of the other two")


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
    if kind in LOCKABLE and norm < TOL:
        raise URDFError(f"{where}: <axis xyz> is zero; allowed: a non-zero direction")
    if kind in LOCKABLE and el.find("mimic") is not None:
        raise URDFError(f"{where}: <mimic> couples it to another joint; allowed: independent joints")
    return Joint(name, kind, ends[0].get("link"), ends[1].get("link"), xyz, R, axis / (norm or 1.0),
                 _limits(el, kind, where))


def _limits(el, kind, where):
    """(lower, upper) of a revolute or prismatic joint whose <limit> gives both, else None (not checked)."""
    lim = el.find("limit")
    if kind not in ("revolute", "prismatic") or lim is None or lim.get("lower") is None or lim.get("upper") is None:
        return None
    return tuple(_numbers(lim, k, (0.0,), f"{where} <limit>", count=1)[0] for k in ("lower", "upper"))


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

def chain_path(links: dict, by_child: dict, root: str, tip: str, locked: dict) -> list:
    """The joints from link root down to link tip, in order; locked ({joint: position}) checked against it."""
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
    on_chain = {j.name: j for j in path}
    for name, position in locked.items():
        j = on_chain.get(name)
        if j is None or j.kind not in LOCKABLE:
            raise URDFError(f"--lock {name}: not a revolute, continuous or prismatic joint of the chain {root}:{tip}; "
                            f"allowed: {_some(j.name for j in path if j.kind in LOCKABLE) or 'none'}")
        if j.limits is not None and not j.limits[0] <= position <= j.limits[1]:
            raise URDFError(f"--lock {name}={position:g}: outside the joint's limits [{j.limits[0]:g}, "
                            f"{j.limits[1]:g}]; allowed: a position within them")
    for j in path:
        if j.kind == "prismatic" and j.name not in locked:
            raise URDFError(f"joint {j.name!r}: a moving prismatic joint is not supported yet; allowed: revolute and "
                            f"continuous joints, or hold it with --lock {j.name}[=POSITION]")
        if j.kind not in LOCKABLE + ("fixed",):
            raise URDFError(f"joint {j.name!r}: {j.kind} joint in the chain; allowed: revolute and continuous "
                            f"(the model's joints), fixed (merged into the link it hangs from), --lock-ed ones")
    if not any(j.kind in MOVING and j.name not in locked for j in path):
        raise URDFError(f"--chain {root}:{tip}: no moving joint between them (locked: {', '.join(locked) or 'none'}); "
                        f"allowed: a chain with at least one revolute or continuous joint not locked")
    return path


def joint_motion(j: Joint, position: float) -> tuple:
    """(translation, rotation) of joint j's child frame in its joint frame at `position` (rad or m)."""
    if j.kind == "prismatic":
        return j.axis * position, np.eye(3)
    k = np.array([[0, -j.axis[2], j.axis[1]], [j.axis[2], 0, -j.axis[0]], [-j.axis[1], j.axis[0], 0]])
    return np.zeros(3), np.eye(3) + math.sin(position) * k + (1 - math.cos(position)) * (k @ k)   # Rodrigues


@dataclass
class Placed:
    """Every link below ROOT at q = 0 in ROOT's frame, and the joints held rigid."""

    at: dict                                       # {link: (body index, position, rotation)}; -1: the base
    moving: list                                   # the chain's moving joints, in order
    held: list = field(default_factory=list)       # moving joints off the chain hanging from a moving body


def place_links(children: dict, path: list, root: str, locked: dict) -> Placed:
    """The links' bodies and poses: body k is what moving joint k of the chain moves (its child and everything
    fixed, locked or held to it); links before the first moving joint are the fixed base (-1). Locked joints
    sit at their positions, moving joints off the chain at 0 (held: listed)."""
    on_chain = {j.name for j in path}
    moving = [j for j in path if j.kind in MOVING and j.name not in locked]
    index = {j.name: k for k, j in enumerate(moving)}
    out = Placed({root: (-1, np.zeros(3), np.eye(3))}, moving)
    stack = [root]
    while stack:
        parent = stack.pop()
        body, p, R = out.at[parent]
        for j in children.get(parent, ()):
            sub = index.get(j.name, body)
            if j.name not in on_chain and j.kind != "fixed" and body >= 0:
                out.held.append(j)
            if j.child in out.at:
                raise URDFError(f"joint {j.name!r}: closes a loop at link {j.child!r}; allowed: a tree")
            t, Rm = joint_motion(j, locked.get(j.name, 0.0)) if j.kind in LOCKABLE else (np.zeros(3), np.eye(3))
            out.at[j.child] = (sub, p + R @ (j.xyz + j.R @ t), R @ j.R @ Rm)
            stack.append(j.child)
    return out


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


def chain_plane(placed: Placed, gravity: np.ndarray, lateral: bool) -> tuple:
    """The Plane, and each moving joint's sign (+1: axis parallel to the first joint's, -1: antiparallel)."""
    moving = placed.moving
    axes = [placed.at[j.child][2] @ j.axis for j in moving]
    n, signs = axes[0], []
    for j, a in zip(moving, axes):
        if np.linalg.norm(np.cross(a, n)) > TOL:
            raise URDFError(f"joint {j.name!r}: axis {_vec(a)} (in the root's frame) is not parallel to joint "
                            f"{moving[0].name!r}'s {_vec(n)}; allowed: parallel axes (a planar chain), or hold it "
                            f"with --lock {j.name}[=POSITION]")
        signs.append(1 if a @ n > 0 else -1)
    g = float(np.linalg.norm(gravity))
    if abs(gravity @ n) > (1 - TOL) * g:
        raise URDFError(f"--gravity {_vec(gravity)} is along the joint axes {_vec(n)}: no torque in the chain's plane; "
                        f"allowed: gravity in the plane (say it in ROOT's frame with --gravity GX,GY,GZ)")
    if abs(gravity @ n) > TOL * g:
        raise URDFError(f"--gravity {_vec(gravity)} is not perpendicular to the joint axes {_vec(n)}; allowed: "
                        f"gravity in the chain's plane (--gravity GX,GY,GZ in ROOT's frame)")
    up = -(gravity - (gravity @ n) * n)
    up /= np.linalg.norm(up)
    return Plane(placed.at[moving[0].child][1], n, np.cross(up, n), up, lateral), signs


def _vec(v):
    return "(" + " ".join(f"{x:.6g}" for x in v) + ")"


def _clean(x):
    """x without the last bits of rounding noise of the frame products (15 significant digits)."""
    return float(f"{x:.15g}") + 0.0


def body_inertia(links: dict, placed: Placed, body: int, plane: Plane, where: str) -> tuple:
    """(mass, centre of mass, inertia about it along the axes) of one body: masses summed, the centre of mass
    their mean, the tensors about it by the parallel-axis theorem, I_c = sum_p R I_p R^T + m_p (|r_p|^2 E -
    r_p r_p^T), r_p = c_p - c; the model's inertia n^T I_c n."""
    parts = []
    for name, (b, p, R) in placed.at.items():
        if b == body and links[name] is not None:
            inert = links[name]
            check_tensor(inert, f"link {name!r}")
            c = p + R @ inert.xyz
            plane.point(c, f"link {name!r}: centre of mass")
            parts.append((inert.mass, c, R @ inert.I @ R.T))
    mass = sum(m for m, _, _ in parts)
    if not mass > 0:
        raise URDFError(f"{where}: mass 0; allowed: a moving body with mass > 0 (M positive definite)")
    com = sum(m * c for m, c, _ in parts) / mass
    tensor = sum(I + m * (float(r @ r) * np.eye(3) - np.outer(r, r)) for m, c, I in parts for r in [c - com])
    inertia = float(plane.n @ tensor @ plane.n)
    if not inertia > 0:
        raise URDFError(f"{where}: inertia 0 about the joint axis; allowed: > 0 (M positive definite)")
    return mass, com, inertia


@dataclass
class Imported:
    """The model file's numbers, from the hip down (docs/design.md section 9), and what was held rigid."""

    links: list            # [{name, mass, length, com, inertia}]
    joints: list           # [{name, sign, rest_deg}]
    g: float
    locked: dict = field(default_factory=dict)     # {joint: position} on the chain, --lock
    held: list = field(default_factory=list)       # moving joints off the chain held at 0: [name]
    end: str = "tip"       # the last link's end point: "tip" (TIP's origin) or "com" (its centre of mass)


def _link(links, placed, plane, k, distal):
    """Link k's model numbers: its line runs from its joint to `distal` (the next joint, or the end point; None:
    through its centre of mass, which is then its end). Returns (link, its absolute angle phi)."""
    joint = placed.moving[k]
    where = f"link {joint.child!r} (joint {joint.name!r})"
    start = plane.point(placed.at[joint.child][1], f"joint {joint.name!r}: origin")
    mass, com, inertia = body_inertia(links, placed, k, plane, where)
    r = plane.point(com, f"{where}: centre of mass") - start
    v = r if distal is None else plane.point(distal, f"{where}: next joint's origin") - start
    length = float(np.hypot(*v))
    if length <= TOL:
        raise URDFError(f"{where}: length 0 (its joint and its {'centre of mass' if distal is None else 'next joint'}"
                        f" coincide in the plane); allowed: length > 0 (for the last link: a TIP frame at its end)")
    u = v / length
    along, across = float(r @ u), float(u[0] * r[1] - u[1] * r[0])    # across: along e' = u turned by +90 deg
    phi = math.atan2(u[0], -u[1])          # the link's absolute angle from the downward vertical, e = (sin, -cos)
    noise = 1e-15 * max(length, abs(along))           # the frame products' rounding: on the line
    com_out = _clean(along) if abs(across) <= noise else [_clean(along), _clean(across)]
    return {"name": joint.child, "mass": _clean(mass), "length": _clean(length), "com": com_out,
            "inertia": _clean(inertia)}, phi


def import_chain(root_el: ET.Element, root: str, tip: str, gravity: np.ndarray, lateral: bool = False,
                 locked: dict = None) -> Imported:
    """The model numbers of the URDF chain root:tip with the joints of `locked` ({name: position}) held rigid,
    joint angles equal to the URDF's positions (docs/urdf.md)."""
    locked = dict(locked or {})
    links, by_child, children = read_robot(root_el)
    path = chain_path(links, by_child, root, tip, locked)
    placed = place_links(children, path, root, locked)
    for j in placed.moving:
        if links[j.child] is None:
            raise URDFError(f"link {j.child!r} (moved by joint {j.name!r}): no <inertial>; allowed: moving links "
                            f"with <inertial> (links fixed to them may omit it: massless frames)")
    plane, signs = chain_plane(placed, gravity, lateral)
    for j in placed.moving:
        plane.point(placed.at[j.child][1], f"joint {j.name!r}: origin")
    end = plane.point(placed.at[tip][1], f"link {tip!r} (the end point): origin")
    last = plane.point(placed.at[placed.moving[-1].child][1], "the last joint's origin")
    at_com = bool(np.hypot(*(end - last)) <= TOL)     # TIP at the last joint: the line through its centre of mass
    out_links, joints, before = [], [], 0.0
    for k, j in enumerate(placed.moving):
        distal = placed.at[placed.moving[k + 1].child][1] if k + 1 < len(placed.moving) else (
            None if at_com else placed.at[tip][1])
        link, phi = _link(links, placed, plane, k, distal)
        rest = math.degrees(math.remainder(phi - before, 2 * math.pi))
        before = phi
        out_links.append(link)
        joints.append({"name": j.name, "sign": signs[k], "rest_deg": _clean(round(rest, 12))})
    return Imported(out_links, joints, _clean(float(np.linalg.norm(gravity))), locked,
                    [j.name for j in placed.held], "com" if at_com else "tip")


# ---------------------------------------------------------------------------- writing

def _toml_str(s):
    return json.dumps(str(s), ensure_ascii=False).replace("\x7f", "\\u007f")


def comment(text):
    """text for a TOML comment line: every character outside printable ASCII escaped (\\n, \\u2028, ...), so
    that nothing a user wrote can end the comment and start a key."""
    return json.dumps(str(text), ensure_ascii=True)[1:-1].replace("\x7f", "\\u007f")


def _number_toml(v):
    return f"[{v[0]!r}, {v[1]!r}]" if isinstance(v, list) else repr(v)


def model_toml(name: str, model: Imported, source: str, chain: str, contact: tuple) -> str:
    """The model file's text (the format of derive/model_file.py); what came from the user escaped in comments."""
    n = len(model.links)
    lines = [f"# Imported from {comment(source)} by `exogen-urdf` (docs/urdf.md), chain {comment(chain)}:",
             "# the joint angles q_i are the URDF's joint positions."]
    if model.locked:
        lines.append("# Locked (held rigid, bodies merged): " + ", ".join(
            f"{comment(k)} = {v!r}" for k, v in model.locked.items()) + ".")
    if model.held:
        lines.append("# Off the chain, held at 0 and merged: " + ", ".join(comment(k) for k in model.held) + ".")
    if model.end == "com":
        lines.append("# The last link's end is its centre of mass (TIP is its joint's frame): its length is the "
                     "distance to it.")
    lines += [f"name = {_toml_str(name)}",
              f"description = {_toml_str(f'imported from {source}, chain {chain}')}",
              f"g = {model.g!r}"]
    for link in model.links:
        lines += ["", "[[links]]", f"name = {_toml_str(link['name'])}"]
        lines += [f"{k} = {_number_toml(link[k])}" for k in ("mass", "length", "com", "inertia")]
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
    ap.add_argument("--chain", required=True, help="ROOT_LINK:TIP_LINK, TIP a link of the chain (a frame at the "
                                                   "last moving link's end, or that link: then its end is its "
                                                   "centre of mass)")
    ap.add_argument("--lock", action="append", default=[], metavar="JOINT[=POSITION]",
                    help="hold a revolute, continuous or prismatic joint of the chain rigid at POSITION (rad or m, "
                         "default 0), its bodies merged; repeatable")
    ap.add_argument("--name", required=True, help="the model's name: lower-case letters and digits")
    ap.add_argument("--out", type=Path, default=Path("models"), help="folder of model files (default: models)")
    ap.add_argument("--gravity", default="0,0,-9.81", help="gravity in ROOT's frame [m/s^2] (default: 0,0,-9.81)")
    ap.add_argument("--contact", help="LINK:POINT where the wearer's force acts, POINT end or com (default: the "
                                      "last link's end)")
    ap.add_argument("--allow-lateral", action="store_true",
                    help="accept points off the plane along the axes (links in parallel planes)")
    ap.add_argument("--force", action="store_true", help="replace an existing model file")
    return ap.parse_args(argv)


def _locks(specs):
    """{joint: position} of the --lock options."""
    out = {}
    for spec in specs:
        name, eq, value = spec.partition("=")
        position = parse_number(value.strip(XML_SPACE)) if eq else 0.0
        if not JOINT_NAME_RE.fullmatch(name) or position is None or not math.isfinite(position):
            raise URDFError(f"--lock {_shown(spec)}; allowed: JOINT or JOINT=POSITION (a finite number, rad or m)")
        if name in out:
            raise URDFError(f"--lock {name}: given twice; allowed: each joint once")
        out[name] = position
    return out


def _options(args):
    """(root, tip, gravity, target path) from the command line, checked."""
    if not NAME_RE.fullmatch(args.name) or args.name in RESERVED:
        raise URDFError(f"--name {args.name!r}; allowed: lower-case letters and digits, starting with a letter, "
                        f"not {', '.join(RESERVED)} (the kernels' C prefix)")
    ends = args.chain.split(":")
    if len(ends) != 2 or not all(ends):
        raise URDFError(f"--chain {args.chain!r}; allowed: ROOT_LINK:TIP_LINK")
    parts = [parse_number(s.strip(XML_SPACE)) for s in args.gravity.split(",")]
    gravity = np.array(parts if None not in parts else [], dtype=float)
    if gravity.shape != (3,) or not np.all(np.isfinite(gravity)) or not np.linalg.norm(gravity) > 0:
        raise URDFError(f"--gravity {_shown(args.gravity)}; allowed: three finite numbers GX,GY,GZ, not all zero")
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
    model = import_chain(read_xml(args.urdf), root, tip, gravity, args.allow_lateral, _locks(args.lock))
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
