"""The wearer's leg inside the exoskeleton: segments from an anthropometric table, strapped to the links
(docs/wearer.md).

Segment parameters from D. A. Winter, *Biomechanics and Motor Control of Human Movement*, 4th ed.,
Wiley 2009, Table 4.1 (segment mass / body mass, centre of mass / segment length from the proximal end,
radius of gyration about the centre of mass / segment length) and Fig. 4.1 (segment lengths / height H).

A wearer's segment strapped to a link turns at the link's joint: the link and the segment are one rigid
body, of mass m = m_e + m_w, centre of mass d = (m_e d_e + m_w d_w) / m from the proximal joint and
inertia about it I = I_e + m_e (d_e - d)^2 + I_w + m_w (d_w - d)^2 (parallel-axis theorem). A segment
without a link of its own (the foot of a hip-knee leg) is carried rigidly at the distal end of the last
attached link (its mass at that joint, its own inertia added).

capability c in [0, 1]: the wearer's muscles supply tau_w = c ID_w(q, qdot, qddot), that share of the
inverse dynamics of their own segments along the leg's motion. M, c and G are linear in each body's
mass, first moment and inertia, so the plant with tau_w is the plant whose wearer segments have
(1 - c) times their mass and inertia (the centres of mass unchanged): a change of the record's `plant`
links, exact, with no new kernel. The controller's model (`ctrl`) gets the whole leg when
[wearer] in_model = true (it does not know c), the exoskeleton alone otherwise.
"""
import math

import numpy as np

from .. import models
from ..errors import ScenarioError

#: Winter (2009) Table 4.1 and Fig. 4.1: segment -> (mass / body mass, length / height,
#: centre of mass / length from the proximal joint, radius of gyration about the centre of mass / length)
WINTER = {"thigh": (0.100, 0.245, 0.433, 0.323),     # greater trochanter to knee joint centre
          "shank": (0.0465, 0.246, 0.433, 0.302),    # Winter's "leg": femoral condyles to medial malleolus
          "foot": (0.0145, 0.152, 0.50, 0.475)}      # lateral malleolus to head of metatarsal II
SEGMENTS = tuple(WINTER)
#: the ranges the table is meant for (adults and children of school age) [kg], [m]
MASS_RANGE, HEIGHT_RANGE = (20.0, 250.0), (0.9, 2.3)


def _check_range(key, value, allowed):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{key}: expected a finite number, got {value!r}")
    if not allowed[0] <= value <= allowed[1]:
        raise ValueError(f"{key}: {value!r} is outside {allowed[0]:g} to {allowed[1]:g}")


def wearer_segments(mass: float, height: float) -> dict[str, dict[str, float]]:
    """{thigh, shank, foot: {mass [kg], length [m], com [m from the proximal joint], inertia [kg m^2 about
    the centre of mass]}} of a wearer of body mass [kg] and height [m] (Winter 2009, Table 4.1)."""
    _check_range("mass", mass, MASS_RANGE)
    _check_range("height", height, HEIGHT_RANGE)
    out = {}
    for name, (fm, fl, fc, fr) in WINTER.items():
        m, L = fm * mass, fl * height
        out[name] = {"mass": m, "length": L, "com": fc * L, "inertia": m * (fr * L) ** 2}
    return out


def combine(link: tuple, segment: tuple) -> tuple:
    """(m, d, I) of a link (m_e, d_e, I_e) and a segment (m_w, d_w, I_w) as one rigid body: the centre of
    mass by first moments, the inertia about it by the parallel-axis theorem."""
    (me, de, Ie), (mw, dw, Iw) = link, segment
    m = me + mw
    d = (me * de + mw * dw) / m
    return m, d, Ie + me * (de - d) ** 2 + Iw + mw * (dw - d) ** 2


def attachment(model_file: str, segments=None) -> list[str | None]:
    """The link index (as a name) each wearer segment attaches to: [wearer] segments, or the model's links
    named thigh, shank, foot; None: carried at the end of the last attached link."""
    links = models.meta(model_file)["links"]
    if segments is None:
        return [s if s in links else None for s in SEGMENTS]
    bad = [s for s in segments if s not in links]
    if bad:
        raise ValueError(f"wearer.segments: {', '.join(map(repr, bad))} not a link of {model_file!r}; "
                         f"allowed: {', '.join(links)}")
    if len(set(segments)) != len(segments):
        raise ValueError(f"wearer.segments: {segments!r} names a link twice; allowed: one segment per link")
    return list(segments) + [None] * (len(SEGMENTS) - len(segments))


def body_parameters(model_file, link, wearer, share=1.0) -> dict[str, list[float]]:
    """The links' m, d, I of the exoskeleton's links `link` ({m, l, d, I} per joint) with the wearer's
    segments attached, their mass and inertia scaled by share (docs/wearer.md)."""
    names = models.meta(model_file)["links"]
    segs = wearer_segments(wearer["mass"], wearer["height"])
    m, d, I = (list(map(float, link[k])) for k in ("m", "d", "I"))
    last = None
    for seg, at in zip(SEGMENTS, attachment(model_file, wearer.get("segments"))):
        s = segs[seg]
        if at is None and last is None:
            continue                                      # nothing above it to carry it
        i = names.index(at) if at is not None else last
        dw = s["com"] if at is not None else float(link["l"][i])   # unattached: at the link's distal end
        if dw > link["l"][i]:
            raise ValueError(f"wearer: the {seg}'s centre of mass ({dw:.3g} m from its joint) lies beyond "
                             f"link {names[i]!r} (l = {link['l'][i]:g} m); allowed: a wearer whose segment fits")
        m[i], d[i], I[i] = combine((m[i], d[i], I[i]), (share * s["mass"], dw, share * s["inertia"]))
        last = i if at is not None else last
    return {"m": m, "d": d, "I": I}


def apply(scenario, p) -> None:
    """Attach the scenario's [wearer] to the record p: the plant with (1 - capability) of the leg, the
    controller's model with all of it when in_model (docs/wearer.md)."""
    w = scenario.data.get("wearer")
    if not w:
        return

    def fail(key, message):
        raise ScenarioError(f"{scenario.source}: wearer.{key}: {message}")

    for key, allowed in (("mass", MASS_RANGE), ("height", HEIGHT_RANGE)):
        if key not in w:
            fail(key, "missing: [wearer] needs mass [kg] and height [m]")
        if not allowed[0] <= w[key] <= allowed[1]:
            fail(key, f"{w[key]:g} is outside the table's range; allowed {allowed[0]:g} to {allowed[1]:g}")
    cap = w.get("capability", 0.0)
    if not 0.0 <= cap <= 1.0:
        fail("capability", f"{cap:g}; allowed 0 (a passive leg) to 1 (a leg that walks alone)")
    try:
        for where, share in (("plant", 1.0 - cap), ("ctrl", 1.0 if w.get("in_model", False) else 0.0)):
            link = {k: p[where][k] for k in ("m", "l", "d", "I")}
            for k, v in body_parameters(scenario.model_file, link, w, share).items():
                p[where][k] = v
    except ValueError as e:
        fail("segments", str(e).removeprefix("wearer.segments: "))


def inverse_dynamics_wearer(scenario, q, qdot, qddot) -> np.ndarray:
    """(n,) ID_w: the torque the wearer's own segments need at (q, qdot, qddot): M_w qddot + c_w + G_w of the
    model with the segments alone (exoskeleton links massless), exogen.Model.inverse_dynamics."""
    m = models.model(scenario.model_file)
    link = {k: np.zeros(m.n) for k in ("m", "d", "I")}
    link["l"] = scenario.params()["plant"]["l"]
    p = scenario.params()
    body = body_parameters(scenario.model_file, link, scenario.data["wearer"])
    return m.inverse_dynamics(q, qdot, qddot, params=_record(p, body))


def _record(p, body):
    p = p.copy()
    for k, v in body.items():
        p["plant"][k] = p["ctrl"][k] = v
    return p


def wearer_torque(result) -> np.ndarray:
    """(n, J) tau_w = c ID_w(q, qdot, qddot) along a run's plant motion, qddot by central differences of the
    recorded qdot (second order in h); zeros without [wearer] (docs/wearer.md)."""
    sc = result.scenario
    w = sc.data.get("wearer")
    q, qdot = result.x[:, 0::2], result.x[:, 1::2]
    if not w or w.get("capability", 0.0) == 0.0:
        return np.zeros_like(q)
    qddot = np.gradient(qdot, result.t, axis=0)
    cap = w["capability"]
    return np.array([cap * inverse_dynamics_wearer(sc, *row) for row in zip(q, qdot, qddot)])


def cycle_metrics(result) -> list[dict]:
    """Per whole gait cycle k (t in [k T, (k + 1) T), T = reference.cycle_s): tracking RMSE per joint [rad],
    RMS exoskeleton torque and RMS wearer torque per joint [N m], and the assistance ratio per joint,
    rms_exo / (rms_exo + rms_w), the exoskeleton's share."""
    T = result.scenario.data["reference"].get("cycle_s", 1.1)
    tau_w = wearer_torque(result)
    rows = []
    for k in range(int(result.t[-1] / T + 1e-9)):
        sel = (result.t >= k * T - 1e-12) & (result.t < (k + 1) * T - 1e-12)
        rms = lambda v: np.sqrt(np.mean(v[sel] ** 2, axis=0))   # noqa: E731
        exo, wt = rms(result.tau), rms(tau_w)
        with np.errstate(invalid="ignore"):
            ratio = np.where(exo + wt > 0, exo / (exo + wt), np.nan)
        rows.append({"cycle": k + 1, "rmse": rms(result.error).tolist(), "tau_rms": exo.tolist(),
                     "tau_w_rms": wt.tolist(), "assistance": ratio.tolist()})
    return rows
