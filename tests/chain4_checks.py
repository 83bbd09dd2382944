"""Every feature of exogen on the model file chain4.toml that a scenario names by path (tests/test_one_path.py),
built into the cache on first use, printed as one JSON object for the test to assert on.

    python chain4_checks.py SCENARIO.toml POINTS.json
"""
import json
import sys

import numpy as np

import exogen
import exogen._native
import exogen.sim.batch


def rmse(r, t0, t1=np.inf):
    k = (r.t >= t0) & (r.t < t1)
    return np.sqrt(np.mean(r.error[k] ** 2, axis=0)).tolist()


def modes(base):
    """Every scenario mode through exogen.simulate, and the passive loop through the compiled run loop."""
    out = {}
    for label, over in (("nominal", ["mode=nominal"]), ("do_full_state", []), ("hgo_do", ["mode=hgo-do"]),
                        ("do_full_state_momentum", ["controller.do=momentum"]),
                        ("hgo_do_momentum", ["mode=hgo-do", "controller.do=momentum"])):
        sc = base.replace(over)
        r = exogen.simulate(sc)
        out[label] = {"kernel_mode": sc.kernel_mode, "finite": bool(np.all(np.isfinite(r.state))),
                      "before": rmse(r, 3.0, 5.0), "after": rmse(r, 9.0)}
    m = exogen.model(base.model_file)
    p = m.params()
    p["k"] = 0.0
    x0 = np.array([0.6, 1.0, 0.4, 0.5, -0.3, -0.5, 0.2, -1.0])
    spec = exogen._native.Run(m.kernels, m.loop_index("passive"), exogen.models.check_record(m.id, p), x0,
                              n_out=len(m.outputs), h=1e-3, k_on=10**9,
                              reference=exogen.scenario.desired.Desired("sine", m.n).native(m.dtype))
    _, x, _, _, bad = exogen._native.run(spec, 5000, 10)
    out["passive"] = {"bad": bad is not None, "x": x.tolist()}
    return out


def stepper(sc):
    res = exogen.simulate(sc)
    st = exogen.Stepper(sc)
    states = [st.state]
    while st.step():
        states.append(st.state)
    return bool(np.array_equal(np.array(states), res.state))


def simd_vs_scalar(base, q):
    """max over states of |SIMD - scalar| / the state's scale, and the same for a 1-ulp change of x0."""
    a = exogen.simulate_batch(base, q, trajectories=True, decimate=10)
    b = exogen.simulate_batch(base, q, trajectories=True, decimate=10, simd=True)
    scale = np.abs(a.states).max(axis=(0, 1))
    x0, ulp = exogen.sim.batch.initial_states(base, q), 0.0
    for i in range(x0.shape[1]):
        nudged = x0.copy()
        nudged[:, i] = np.nextafter(nudged[:, i], np.inf)
        c = exogen.simulate_batch(base, q, trajectories=True, decimate=10, x0=nudged)
        ulp = max(ulp, float((np.abs(a.states - c.states).max(axis=(0, 1)) / scale).max()))
    return float((np.abs(a.states - b.states).max(axis=(0, 1)) / scale).max()), ulp


def batches(base):
    scs = [base.replace(o) for o in ({}, {"plant": {"friction_b": 0.05}}, {"actuator": {"tau_max": 3.0}},
                                     {"disturbance": {"tau_load": 0.3}})]
    p = np.array([s.params() for s in scs])
    a = exogen.simulate_batch(base, p, trajectories=True)
    scalar = all(np.array_equal(a.states[i], exogen.simulate(s).state) for i, s in enumerate(scs))
    mixed, ulp = simd_vs_scalar(base, p)
    ideal = np.repeat(base.params()[None], 9)
    ideal["tau_load"] *= np.linspace(0.5, 2.0, 9)[:, None]
    return {"scalar_equal": bool(scalar), "simd_mixed": mixed, "ulp_mixed": ulp,
            "simd_ideal": simd_vs_scalar(base, ideal)[0]}


def delays(base):
    errs = []
    for r in (0.1, 0.05, 0.025):
        R = base.replace([f"interaction.r=[[{r}, {r}], [{r}, {r}], [{r}, {r}], [{r}, {r}]]"])
        taylor, exact = exogen.simulate(R), exogen.simulate(R.replace(["interaction.delay=exact"]))
        on = exact.t >= exact.scenario.t_on
        load = np.array(exact.scenario.data["disturbance"]["tau_load"])
        a, b = (taylor.tau_d - load)[on], (exact.tau_d - load)[on]
        errs.append(float(np.abs(a - b).max() / np.abs(b).max()))
    return errs


def limits(base):
    free = exogen.simulate(base)
    limit = 0.6 * np.abs(free.tau).max(axis=0)
    r = exogen.simulate(base.replace({"actuator": {"tau_max": limit.tolist()}, "plant": {"friction_b": 0.05}}))
    return {"within": bool(np.all(np.abs(r.tau) <= limit * (1 + 1e-15))),
            "hit": (np.abs(r.tau) >= limit * (1 - 1e-12)).any(axis=0).tolist(),
            "changed": float(np.abs(r.x - free.x).max())}


def terms(points, model_file):
    m = exogen.model(model_file)
    out = {"M": [], "c": [], "G": []}
    for pt in points:
        p = m.params(**pt["links"])
        out["M"].append(m.M(pt["q"], params=p).tolist())
        out["c"].append(m.c(pt["q"], pt["qdot"], params=p).tolist())
        out["G"].append(m.G(pt["q"], params=p).tolist())
    return out


def main(scenario, points):
    base = exogen.load_scenario(scenario)
    exact = base.replace(["interaction.delay=exact", "mode=hgo-do", "controller.do=momentum"])
    m = exogen.model(base.model_file)
    result = {"model_file": base.model_file, "library": str(m._libraries(None)),
              "models": list(exogen.models.names()), "n": m.n,
              "modes": modes(base), "stepper": stepper(base.replace(["mode=hgo-do"])),
              "stepper_exact": stepper(exact), "batch": batches(base), "delays": delays(base),
              "limits": limits(base), "terms": terms(json.loads(open(points).read()), base.model_file)}
    print(json.dumps(result))


if __name__ == "__main__":
    main(*sys.argv[1:])
