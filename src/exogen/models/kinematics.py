"""The chain's geometry in numpy (docs/design.md section 1): link angles, joints, centres of mass, V.

    phi_i = sum_{j <= i} (s_j q_j + rest_j)
    p_0 = (0, H), H = sum_i l_i;   p_i = p_{i-1} + l_i e(phi_i)
    c_i = p_{i-1} + d_i e(phi_i) + d_perp_i e'(phi_i),   e = (sin, -cos), e' = (cos, sin)
    V = sum_i m_i g y(c_i)                                  (section 2)

The signs s and rest angles come from the model file (exogen.derive.model_file, the file the kernels were
derived from); Model.positions and Model.energy evaluate these with a parameter record's plant numbers.
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Chain:
    """A chain's joint signs s_j, rest angles rest_j [rad] and interaction point (link index, "end" | "com")."""

    signs: np.ndarray
    rest: np.ndarray
    contact: tuple


def chain_of(path: str, text: bytes) -> Chain:
    """The Chain of a model file's text (checked by exogen.derive.model_file, the derivation's reader)."""
    from ..derive.model_file import load_model
    spec = load_model(path, text.decode("utf-8"))
    return Chain(np.array(spec.chain.signs, dtype=float), np.array([float(r) for r in spec.chain.rest]),
                 tuple(spec.chain.contact))


def points(chain: Chain, link, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(joints (n + 1, 2) from the base p_0 to the last link's end, centres of mass (n, 2)) at q (section 1);
    link: one record's plant (or ctrl) numbers, fields l, d, d_perp."""
    l, d, d_perp = (np.asarray(link[k], dtype=float) for k in ("l", "d", "d_perp"))
    phi = np.cumsum(chain.signs * q + chain.rest)
    e = np.stack([np.sin(phi), -np.cos(phi)], axis=1)
    e_across = np.stack([np.cos(phi), np.sin(phi)], axis=1)
    joints = np.empty((len(q) + 1, 2))
    joints[0] = (0.0, l.sum())
    joints[1:] = joints[0] + np.cumsum(l[:, None] * e, axis=0)
    coms = joints[:-1] + d[:, None] * e + d_perp[:, None] * e_across
    return joints, coms


def contact_point(chain: Chain, joints: np.ndarray, coms: np.ndarray) -> np.ndarray:
    """The interaction point (section 1): the named link's distal end or its centre of mass."""
    k, where = chain.contact
    return joints[k + 1] if where == "end" else coms[k]


def potential(link, coms: np.ndarray) -> float:
    """V = sum_i m_i g y(c_i) (section 2), y measured from the ground (the hip at height H = sum l)."""
    return float(np.dot(np.asarray(link["m"], dtype=float), coms[:, 1]) * float(link["g"]))
