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
    """(m, d, d_perp, I) of a link (m_e, d_e, d_perp_e, I_e) and a segment (m_w, d_w, d_perp_w, I_w) as one rigid
    body in the plane: the centre of mass by first moments along and across the link, the inertia about it by
    the parallel-axis theorem, I = sum_k I_k + m_k |r_k - r|^2 (docs/wearer.md)."""
    (me, de, pe, Ie), (mw, dw, pw, Iw) = link, segment
    m = me + mw
    if m == 0:                                       # no mass: the centre of mass is the link's
        return 0.0, de, pe, Ie + Iw
    d, p = (me * de + mw * dw) / m, (me * pe + mw * pw) / m
    return m, d, p, Ie + me * ((de - d) ** 2 + (pe - p) ** 2) + Iw + mw * ((dw - d) ** 2 + (pw - p) ** 2)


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
    """The links' m, d, d_perp, I of the exoskeleton's links `link` ({m, l, d, d_perp, I} per joint) with the
    wearer's segments attached, the mass and inertia of the segments on link i scaled by share (one number or
    one per link) (docs/wearer.md)."""
    names = models.meta(model_file)["links"]
    segs = wearer_segments(wearer["mass"], wearer["height"])
    share = np.broadcast_to(np.asarray(share, dtype=float), (len(names),))
    m, d, p, I = (list(map(float, link[k])) for k in ("m", "d", "d_perp", "I"))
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
        m[i], d[i], p[i], I[i] = combine((m[i], d[i], p[i], I[i]), (share[i] * s["mass"], dw, 0.0,
                                                                    share[i] * s["inertia"]))
        last = i if at is not None else last
    return {"m": m, "d": d, "d_perp": p, "I": I}


def _check_spasticity(scenario, w, fail):
    """spasticity needs its threshold speed, and shares the record's one tanh scale with plant friction."""
    if "spasticity_speed" in w and "spasticity" not in w:
        fail("spasticity_speed", "without wearer.spasticity (the resistance's gain) it does nothing")
    if "spasticity" not in w:
        return
    if "spasticity_speed" not in w:
        fail("spasticity_speed", "missing: wearer.spasticity needs the threshold speed v [rad/s]")
    plant = scenario.data.get("plant", {})
    if any(plant.get("friction_fc", [])) and plant.get("friction_eps", 0.01) != w["spasticity_speed"]:
        fail("spasticity_speed", f"{w['spasticity_speed']:g} rad/s with plant Coulomb friction of eps = "
                                 f"{plant.get('friction_eps', 0.01):g} rad/s; allowed: equal (one tanh scale)")


def apply(scenario, p) -> None:
    """Attach the scenario's [wearer] to the record p at t = 0: the plant with (1 - capability) of the leg and
    the spastic resistance, the controller's model with all of the leg when in_model (docs/wearer.md)."""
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
    _check_spasticity(scenario, w, fail)
    try:
        set_capability(scenario, p, capability_at(scenario, 0))
        exo = links(scenario)["ctrl"]
        share = 1.0 if w.get("in_model", False) else 0.0
        for k, v in body_parameters(scenario.model_file, exo, w, share).items():
            p["ctrl"][k] = v
    except ValueError as e:
        fail("segments", str(e).removeprefix("wearer.segments: "))
    if "spasticity" in w:                         # B (qdot - v tanh(qdot / v)) as friction (docs/wearer.md)
        B, v = np.asarray(w["spasticity"]), w["spasticity_speed"]
        p["friction_b"] = p["friction_b"] + B
        p["friction_fc"] = p["friction_fc"] - B * v
        p["friction_eps"] = v


def links(scenario):
    """{plant, ctrl: {m, l, d, d_perp, I, g}}: the exoskeleton's links of the plant ([parameters] under
    [plant]) and of the controller's model ([parameters]), the wearer's segments not attached."""
    base = scenario.parameters
    return {"plant": {**base, **scenario.data.get("plant", {})}, "ctrl": base}


def set_capability(scenario, p, capability) -> None:
    """The record p's plant links: the exoskeleton's with (1 - c_i) of the segments on link i (exact: tau_w =
    sum_i c_i ID_w^(i), the inverse dynamics of link i's segments, docs/wearer.md)."""
    w = scenario.data["wearer"]
    exo = links(scenario)["plant"]
    for k, v in body_parameters(scenario.model_file, exo, w, 1.0 - np.asarray(capability, dtype=float)).items():
        p["plant"][k] = v


#: the capability ramp's staircase: c held over RAMP_S, its value the ramp's at the middle of the stair [s]
RAMP_S = 0.01


def ramp_steps(scenario) -> int:
    """Steps of one stair of the capability ramp (at least one)."""
    return max(1, int(round(RAMP_S / scenario.h)))


def ramps(scenario) -> bool:
    """Does the scenario's capability change over the run (wearer.capability_end)?"""
    return "capability_end" in (scenario.data.get("wearer") or {})


def capability_at(scenario, k) -> np.ndarray:
    """(n,) c at step k: wearer.capability, or on a ramp to capability_end at the end of the run, the ramp's
    value at the middle of k's stair of ramp_steps steps (docs/wearer.md)."""
    w = scenario.data.get("wearer") or {}
    c0 = np.broadcast_to(np.asarray(w.get("capability", 0.0), dtype=float), (scenario.n_joints,))
    if not ramps(scenario):
        return c0.copy()
    K = ramp_steps(scenario)
    s = min(1.0, ((np.asarray(k) // K + 0.5) * K) / scenario.n_steps)
    return c0 + (np.asarray(w["capability_end"], dtype=float) - c0) * s


def wearer_records(scenario, share=1.0) -> tuple[np.ndarray, np.ndarray]:
    """Two records whose plants differ by the wearer's segments (those on link i scaled by share_i): the
    exoskeleton's links with them, and without. M, c and G are linear in each body's mass, first moment and
    inertia, so the difference of the two records' dynamics is the segments' alone."""
    p = scenario.params()
    exo = links(scenario)["plant"]
    for k in ("m", "d", "d_perp", "I"):
        p["plant"][k] = exo[k]
    with_leg = p.copy()
    for k, v in body_parameters(scenario.model_file, exo, scenario.data["wearer"], share).items():
        with_leg["plant"][k] = v
    return with_leg, p


def inverse_dynamics_wearer(scenario, q, qdot, qddot, share=1.0) -> np.ndarray:
    """(n,) sum_i share_i ID_w^(i): the torque share_i of the segments on link i need at (q, qdot, qddot), the
    difference of exogen.Model.inverse_dynamics of wearer_records."""
    m = models.model(scenario.model_file)
    with_leg, without = wearer_records(scenario, share)
    return m.inverse_dynamics(q, qdot, qddot, params=with_leg) - m.inverse_dynamics(q, qdot, qddot, params=without)


def spastic_torque(scenario, qdot) -> np.ndarray:
    """(..., n) the spastic resistance B (qdot - v tanh(qdot / v)) (docs/wearer.md); zeros without it."""
    w = scenario.data.get("wearer") or {}
    if "spasticity" not in w:
        return np.zeros_like(qdot)
    v = w["spasticity_speed"]
    return np.asarray(w["spasticity"]) * (qdot - v * np.tanh(qdot / v))


def wearer_torque(result) -> np.ndarray:
    """(samples, n) tau_w: the wearer's muscles' torque along a run, sum_i c_i(t) ID_w^(i)(q, qdot, qddot) less
    the spastic resistance, qddot the plant's exact acceleration at each sample (the record's forward dynamics
    with the recorded tau + tau_d and friction); zeros without [wearer] (docs/wearer.md)."""
    sc = result.scenario
    q, qdot = result.x[:, 0::2], result.x[:, 1::2]
    if not sc.data.get("wearer"):
        return np.zeros_like(q)
    m = models.model(sc.model_file)
    k = np.rint(result.t / sc.h).astype(int)
    c = np.array([capability_at(sc, kj) for kj in k]) if ramps(sc) else np.tile(capability_at(sc, 0), (len(k), 1))
    out = np.zeros_like(q)
    for key in {tuple(row) for row in c if np.any(row)}:
        at = np.flatnonzero(np.all(c == key, axis=1))
        plant = sc.params()
        set_capability(sc, plant, key)
        x = np.empty((len(at), 2 * m.n))
        x[:, 0::2], x[:, 1::2] = q[at], qdot[at]
        w = qdot[at]
        friction = plant["friction_b"] * w + plant["friction_fc"] * np.tanh(w / plant["friction_eps"])
        qddot = m.rows("qddot", np.hstack([x, result.tau[at] + result.tau_d[at] - friction]), plant)
        for rec, sign in zip(wearer_records(sc, key), (1.0, -1.0)):     # the segments' ID: with less without
            M = m.rows("M", q[at], rec).reshape(len(at), m.n, m.n)
            out[at] += sign * (np.einsum("kij,kj->ki", M, qddot) + m.rows("c", x, rec) + m.rows("G", q[at], rec))
    return out - spastic_torque(sc, qdot)


def cycle_metrics(result) -> list[dict]:
    """Per whole gait cycle k (t in [k T, (k + 1) T), T = reference.cycle_s): tracking RMSE per joint [rad],
    RMS exoskeleton torque and RMS wearer torque per joint [N m], the assistance ratio per joint, rms_exo /
    (rms_exo + rms_w), the exoskeleton's share; with controller.assist = "as-needed" the assistance level
    lambda it ran the cycle with."""
    T = result.scenario.data["reference"].get("cycle_s", 1.1)
    tau_w = result.tau_w if getattr(result, "tau_w", None) is not None else wearer_torque(result)
    level = (getattr(result, "schedule", None) or {}).get("level")
    rows = []
    for k in range(int(result.t[-1] / T + 1e-9)):
        sel = (result.t >= k * T - 1e-12) & (result.t < (k + 1) * T - 1e-12)
        rms = lambda v: np.sqrt(np.mean(v[sel] ** 2, axis=0))   # noqa: E731
        exo, wt = rms(result.tau), rms(tau_w)
        with np.errstate(invalid="ignore"):
            ratio = np.where(exo + wt > 0, exo / (exo + wt), np.nan)
        row = {"cycle": k + 1, "rmse": rms(result.error).tolist(), "tau_rms": exo.tolist(),
               "tau_w_rms": wt.tolist(), "assistance": ratio.tolist()}
        if level is not None and k < len(level):
            row["level"] = list(level[k])
        rows.append(row)
    return rows
