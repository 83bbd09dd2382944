"""One naming scheme for every output's signals and entries (docs/design.md section 1, docs/results.md).

Joints are numbered from 1, as in the paper (q1, q2). A signal is its symbol,
the joint number, then its decorations in this order: `dot` (time
derivative), `hat` (estimate), `_d` (the paper's subscript d: desired for q,
disturbance for tau), `_w` (the wearer's, tau1_w) or `_0` (initial value):

    q1  q1dot  q1hat  q1dothat  q1_d  q1dot_d  q1ddot_d  tau1  tau1_d  tau1hat  tau1hat_d  z1  xi1  eta1  u1

An entry of a parameter or scenario key is the key, then its joint (or entry)
number, then x or y for a matrix's force component: plant.m1, kp2, k1_x,
interaction.r2_y. The generated layouts (exogen.model(NAME).states(mode),
.outputs) keep the C names; public() maps them. Old names (qhat1, what1,
q1d_dot, tau_d1, plant.m[0], k[0][1]) are read for one release with a
DeprecationWarning (legacy_entry).
"""
import re
import warnings

#: generated layout name (symbol, then joint number i) -> public name
_LAYOUT = {"qhat": "q{i}hat", "what": "q{i}dothat", "tau_d": "tau{i}_d", "tauhat": "tau{i}hat",
           "tauhat_d": "tau{i}hat_d"}
_LAYOUT_RE = re.compile(r"(qhat|what|tauhat_d|tauhat|tau_d)(\d+)")
_REFERENCE_RE = re.compile(r"q(\d+)d(_dot)?")
_OLD_ENTRY_RE = re.compile(r"(.*?)((?:\[\d+\])+)")


def public(name: str) -> str:
    """The public name of a generated layout's signal: what1 -> q1dothat, q1d_dot -> q1dot_d, tau_d2 -> tau2_d;
    the names already public (q1, q1dot, tau1, z1, xi1, eta1, u1) as they are."""
    m = _LAYOUT_RE.fullmatch(name)
    if m:
        return _LAYOUT[m[1]].format(i=m[2])
    m = _REFERENCE_RE.fullmatch(name)
    if m:
        return f"q{m[1]}{'dot' if m[2] else ''}_d"
    return name


def entry(key: str, index: tuple) -> str:
    """The name of one entry of a key's value: ('plant.m', (0,)) -> plant.m1, ('k', (0, 1)) -> k1_y, a key
    that ends in a digit takes an underscore ('reference.a0', (1,)) -> reference.a0_2; a scalar (index ())
    is the key itself."""
    if not index:
        return key
    sep = "_" if key[-1:].isdigit() else ""          # reference.a0's joint 2 is a0_2, not a02
    if len(index) == 1:
        return f"{key}{sep}{index[0] + 1}"
    if len(index) == 2 and index[1] in (0, 1):
        return f"{key}{sep}{index[0] + 1}_{'xy'[index[1]]}"
    raise ValueError(f"{key}: no entry name for index {index}; allowed: per joint (i,) or per joint and force (i, j)")


def legacy_entry(name: str) -> str:
    """A 0-based entry name of exogen 0.2 (plant.m[0], k[0][1]) as its public name (plant.m1, k1_y), with a
    DeprecationWarning; any other name as it is."""
    m = _OLD_ENTRY_RE.fullmatch(name)
    if not m:
        return name
    new = entry(m[1], tuple(int(i) for i in re.findall(r"\[(\d+)\]", m[2])))
    warnings.warn(f"{name!r} is exogen 0.2's 0-based name; it is {new!r} now (joints numbered from 1); "
                  f"the old name is read until exogen 0.4", DeprecationWarning, stacklevel=3)
    return new
