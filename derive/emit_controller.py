"""Embedded C backend: a firmware-ready sampled-data controller per model file (NAME_controller{,_f32}.{c,h}).

Plain C99 for a controller board: no allocation, no globals, no I/O, nothing
from libc but sin and cos (sinf and cosf in single precision). The kernels of
derive/embedded.py (HGO eq. 27, DO eq. 12, flatness law eq. 18-19, 28-29) are
printed by the C99 backend as static functions; the sample step around them
(zero-order hold, RK4 or forward Euler over one sample period, the actuator
limit, the finiteness checks) is the template below, written for n joints.

controller_files(spec) gives the four files of a model, controller_meta(spec)
the layouts a runtime needs (its type-erased shims: derive/emit_table.py).
"""
import textwrap
from string import Template

from .emit import CGenerator, banner, c_comment
from .embedded import CONFIGS, STATUS, controller_kernels, param_fields
from .kernels import model_fields


def namespaces(spec):
    """[(namespace, file stem, C floating type)] of the double and the float build."""
    return [(spec.name, f"{spec.name}_controller", "double"),
            (f"{spec.name}_f32", f"{spec.name}_controller_f32", "float")]


CTRL_HEADER = Template('''#ifndef ${NS}_CONTROLLER_H
#define ${NS}_CONTROLLER_H

typedef ${real} ${ns}_real;

/* Joints, in the order of every array of ${n}: ${joints}. */

/* Controller configurations (the scenarios' four), observer discretizations and observers. */
enum { ${configs} };
enum { ${NS}_RK4 = 0, ${NS}_EULER = 1 };
enum { ${NS}_HGO = 0, ${NS}_FILTERED_HGO = 1 };

/* What a step did: OK; SATURATED: some joint's torque was clipped to its limit; BAD_MEASUREMENT:
 * a measurement it reads was not finite, nothing advanced, the last torque held; BAD_STATE: the
 * update was not finite, rolled back, the last torque held. */
typedef enum { ${status} } ${ns}_status;

typedef struct {
${model}} ${ns}_controller_model;

typedef struct {
${params}    int config;   /* ${NS}_CTRL_NOMINAL, _DO (measured qdot), _HGO_DO (as printed),
                     _HGO_DO_FB (HGO fed tauhat) */
    int method;   /* ${NS}_RK4 (default) or ${NS}_EULER: the observers' integration over one sample */
    int observer; /* ${NS}_HGO (27) or ${NS}_FILTERED_HGO (low-pass filtered innovation) */
} ${ns}_controller_params;

typedef struct {
    ${ns}_real s[${n_obs}];        /* observer state: qhat1, what1, ..., qhat${n}, what${n}, then z1..z${n},
                                then eta1..eta${n} (filtered HGO) */
    ${ns}_real tau[${n}];          /* torque applied (after the limit) since the last sample: zero-order hold */
    ${ns}_real tauhat[${n}];       /* DO estimate, acceleration units (12) */
    ${ns}_real tauhat_d[${n}];     /* its torque-unit form M tauhat (17) */
    long k;                   /* samples taken since init or reset (stops at LONG_MAX) */
} ${ns}_controller;

/* Start the estimates at the first measured angles q0, velocities and disturbance at zero. */
void ${ns}_controller_init(${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real q0[${n}]);

/* Restart the observers from the measurement q (as init): qhat = q, what = 0, tauhat = 0, torque 0. */
void ${ns}_controller_reset(${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real q[${n}]);

/* One sample: advance the observers over Ts with the held torque, then the flatness law toward the
 * reference q_d, qdot_d, qddot_d of this sample, clipped to [-tau_max, tau_max]. qdot_meas is read by
 * the NOMINAL and DO configurations only (NULL is fine with an HGO). tau_out: the torque to apply. */
${ns}_status ${ns}_controller_step(${ns}_controller *c, const ${ns}_controller_params *p,
    const ${ns}_real q_meas[${n}], const ${ns}_real qdot_meas[${n}], const ${ns}_real q_d[${n}],
    const ${ns}_real qdot_d[${n}], const ${ns}_real qddot_d[${n}], ${ns}_real tau_out[${n}]);

/* Optional helper, not called by step: q_d = amp sin(freq t) + offset and its exact derivatives. */
void ${ns}_controller_sine_reference(${ns}_real t, const ${ns}_real amp[${n}], const ${ns}_real freq[${n}],
    const ${ns}_real offset[${n}], ${ns}_real q_d[${n}], ${ns}_real qdot_d[${n}], ${ns}_real qddot_d[${n}]);

#endif
''')

CTRL_SOURCE = Template('''#include <limits.h>
#include <math.h>
#include <stdint.h>

#include "${stem}.h"

${kernels}
${copies}
/* Observer state derivative ds[${n_obs}] at s: HGO (27) or filtered HGO with the DO (12), or the DO alone on
 * the measurements (qm, wm); the torque held at u. */
static void ${ns}_ctrl_observe(const ${ns}_controller_params *p, const ${ns}_real *s, const ${ns}_real *qm,
                               const ${ns}_real *wm, const ${ns}_real *u, ${ns}_real *ds)
{
    if (p->config == ${NS}_CTRL_DO) {
        ${ns}_ctrl_obs_do(s, qm, wm, u, p, ds);
    } else if (p->observer == ${NS}_FILTERED_HGO) {
        ${ns}_ctrl_obs_fhgo(s, qm, wm, u, p, ds);
    } else {
        ${ns}_ctrl_obs_hgo(s, qm, wm, u, p, ds);
    }
}

/* The observers over one sample period Ts from src into dst, torque u held: RK4 or forward Euler. */
static void ${ns}_ctrl_advance(const ${ns}_controller_params *p, const ${ns}_real *qm, const ${ns}_real *wm,
                               const ${ns}_real *u, const ${ns}_real *src, ${ns}_real *dst)
{
    ${ns}_real k1[${n_obs}], k2[${n_obs}], k3[${n_obs}], k4[${n_obs}], xs[${n_obs}];
    const ${ns}_real h = p->Ts;
    const ${ns}_real half = h / 2;
    int i;
    ${ns}_ctrl_observe(p, src, qm, wm, u, k1);
    if (p->method == ${NS}_EULER) {
        for (i = 0; i < ${n_obs}; ++i) {
            dst[i] = src[i] + h * k1[i];
        }
        return;
    }
    for (i = 0; i < ${n_obs}; ++i) {
        xs[i] = src[i] + half * k1[i];
    }
    ${ns}_ctrl_observe(p, xs, qm, wm, u, k2);
    for (i = 0; i < ${n_obs}; ++i) {
        xs[i] = src[i] + half * k2[i];
    }
    ${ns}_ctrl_observe(p, xs, qm, wm, u, k3);
    for (i = 0; i < ${n_obs}; ++i) {
        xs[i] = src[i] + h * k3[i];
    }
    ${ns}_ctrl_observe(p, xs, qm, wm, u, k4);
    for (i = 0; i < ${n_obs}; ++i) {
        dst[i] = src[i] + (h / 6) * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
}

/* Estimates (12, 17) and the flatness torque (18-19, 28-29) at the controller's view of the state
 * (the estimates with an HGO, the measurements otherwise), clipped to the limit: 1 if any joint clipped. */
static int ${ns}_ctrl_law(const ${ns}_controller_params *p, const ${ns}_real *s, const ${ns}_real *qm,
                          const ${ns}_real *wm, const ${ns}_real *const ref[3], ${ns}_real *tauhat,
                          ${ns}_real *tauhat_d, ${ns}_real *tau)
{
    ${ns}_real xm[2 * ${n}], out[2 * ${n}];
    const ${ns}_real *x = s;
    const int nominal = p->config == ${NS}_CTRL_NOMINAL;
    int i, sat = 0;
    if (nominal || p->config == ${NS}_CTRL_DO) {
        for (i = 0; i < ${n}; ++i) {
            xm[2 * i] = qm[i];
            xm[2 * i + 1] = wm[i];
        }
        x = xm;
    }
    ${ns}_ctrl_estimates(x, s + 2 * ${n}, p, out);
    for (i = 0; i < ${n}; ++i) {
        tauhat[i] = nominal ? 0 : out[i];
        tauhat_d[i] = nominal ? 0 : out[${n} + i];
    }
    ${ns}_ctrl_flatness(x, tauhat, ref[0], ref[1], ref[2], p, out);
    for (i = 0; i < ${n}; ++i) {
        const ${ns}_real lim = p->tau_max[i];
        const ${ns}_real t = out[i];
        sat |= (t > lim) | (t < -lim);
        tau[i] = t > lim ? lim : (t < -lim ? -lim : t);
    }
    return sat;
}

/* 1 if x[0..m-1] are all finite: no entry has the IEEE 754 exponent of all ones (inf, NaN). A test of the
 * bits through a union (C99 6.5.2.3), not isfinite(): -ffast-math and -ffinite-math-only let a compiler
 * fold isfinite() to 1, never an integer mask. */
static int ${ns}_ctrl_finite(const ${ns}_real *x, int m)
{
    union {
        ${ns}_real f;
        ${uint} u;
    } b;
    int i, ok = 1;
    for (i = 0; i < m; ++i) {
        b.f = x[i];
        ok &= (b.u & ${exp_mask}) != ${exp_mask};
    }
    return ok;
}

void ${ns}_controller_reset(${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real q[${n}])
{
    /* qhat = q, what = 0, z = -alpha what = 0 (tauhat(0) = 0), eta = 0; no torque applied yet */
    (void)p;
${reset}    c->k = 0;
}

void ${ns}_controller_init(${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real q0[${n}])
{
    ${ns}_controller_reset(c, p, q0);
}

${ns}_status ${ns}_controller_step(${ns}_controller *c, const ${ns}_controller_params *p,
    const ${ns}_real q_meas[${n}], const ${ns}_real qdot_meas[${n}], const ${ns}_real q_d[${n}],
    const ${ns}_real qdot_d[${n}], const ${ns}_real qddot_d[${n}], ${ns}_real tau_out[${n}])
{
    ${ns}_real s[${n_obs}], tau[${n}], tauhat[${n}], tauhat_d[${n}];
    const ${ns}_real *const ref[3] = {q_d, qdot_d, qddot_d};
    const int full = p->config == ${NS}_CTRL_NOMINAL || p->config == ${NS}_CTRL_DO;   /* reads qdot_meas */
    int i, sat, ok;
    ok = ${ns}_ctrl_finite(q_meas, ${n}) && (!full || ${ns}_ctrl_finite(qdot_meas, ${n}));
    if (!ok) {
        ${ns}_ctrl_copy_joints(tau_out, c->tau);   /* hold the last good torque */
        return ${NS}_BAD_MEASUREMENT;
    }
    if (c->k > 0 && p->config != ${NS}_CTRL_NOMINAL) {
        ${ns}_ctrl_advance(p, q_meas, qdot_meas, c->tau, c->s, s);
    } else {
        ${ns}_ctrl_copy_obs(s, c->s);
        if (p->config == ${NS}_CTRL_DO) {
            for (i = 0; i < ${n}; ++i) {
                s[2 * ${n} + i] = -p->alpha[i] * qdot_meas[i];   /* tauhat(0) = 0 at the measured qdot */
            }
        }
    }
    sat = ${ns}_ctrl_law(p, s, q_meas, qdot_meas, ref, tauhat, tauhat_d, tau);
    ok = ${ns}_ctrl_finite(s, ${n_obs}) & ${ns}_ctrl_finite(tau, ${n}) & ${ns}_ctrl_finite(tauhat, ${n}) &
         ${ns}_ctrl_finite(tauhat_d, ${n});
    if (!ok) {
        ${ns}_ctrl_copy_joints(tau_out, c->tau);   /* c untouched: the state as before this step */
        return ${NS}_BAD_STATE;
    }
    ${ns}_ctrl_copy_obs(c->s, s);
    ${ns}_ctrl_copy_joints(c->tau, tau);
    ${ns}_ctrl_copy_joints(c->tauhat, tauhat);
    ${ns}_ctrl_copy_joints(c->tauhat_d, tauhat_d);
    ${ns}_ctrl_copy_joints(tau_out, tau);
    c->k += c->k < LONG_MAX;   /* stops at LONG_MAX (24 days at 1 kHz with a 32-bit long): no overflow */
    return sat ? ${NS}_SATURATED : ${NS}_OK;
}

void ${ns}_controller_sine_reference(${ns}_real t, const ${ns}_real amp[${n}], const ${ns}_real freq[${n}],
    const ${ns}_real offset[${n}], ${ns}_real q_d[${n}], ${ns}_real qdot_d[${n}], ${ns}_real qddot_d[${n}])
{
    int i;
    for (i = 0; i < ${n}; ++i) {
        const ${ns}_real sn = ${sin}(freq[i] * t);
        const ${ns}_real cs = ${cos}(freq[i] * t);
        q_d[i] = amp[i] * sn + offset[i];
        qdot_d[i] = amp[i] * freq[i] * cs;
        qddot_d[i] = -amp[i] * freq[i] * freq[i] * sn;
    }
}
''')


def _copy_function(ns, name, doc, m):
    # straight-line: a copy loop may be compiled to a memcpy call, which the board's code must not need
    body = "".join(f"    dst[{i}] = src[{i}];\n" for i in range(m))
    return (f"/* {doc} (straight-line: no library copy) */\n"
            f"static void {ns}_ctrl_{name}({ns}_real *dst, const {ns}_real *src)\n{{\n{body}}}\n")


def _reset_body(n):
    lines = [f"    c->s[{2 * i}] = q[{i}];\n    c->s[{2 * i + 1}] = 0;\n" for i in range(n)]
    lines += [f"    c->s[{i}] = 0;\n" for i in range(2 * n, 4 * n)]
    lines += [f"    c->{a}[{i}] = 0;\n" for a in ("tau", "tauhat", "tauhat_d") for i in range(n)]
    return "".join(lines)


class SpecControllerGenerator(CGenerator):
    """Prints one model's controller in one precision (namespace ns, C type real)."""

    def __init__(self, ns, real):
        super().__init__(prefix=f"{ns}_ctrl_", real_type=f"{ns}_real", single=real == "float")
        self.ns, self.real_name = ns, real
        r, cr, P = f"{ns}_real *", f"const {ns}_real *", ("p", f"const {ns}_controller_params *")
        self.SIGNATURES = {**CGenerator.SIGNATURES,
                           "obs": [("s", cr), ("qm", cr), ("wm", cr), ("u", cr), P, ("out", r)],
                           "est": [("x", cr), ("z", cr), P, ("out", r)],
                           "flat": [("x", cr), ("tauhat", cr), ("qd", cr), ("qd_dot", cr), ("qd_ddot", cr), P,
                                    ("out", r)]}

    def _doc(self, k):
        reads = textwrap.wrap(c_comment(", ".join(k.in_names)), 100)
        outs = textwrap.wrap(c_comment(", ".join(k.out_names)), 100)
        return (f"/* {c_comment(k.doc)}\n *   reads: " + "\n *          ".join(reads) +
                f"\n *   out[{k.n_out}]: " + "\n *          ".join(outs) + "\n */\n")

    def _members(self, fields):
        out = ""
        for name, shape, doc in fields:
            kind = f"{self.ns}_controller_model" if shape == "model" else f"{self.ns}_real"
            dims = "" if shape in (None, "model") else f"[{shape}]"
            out += f"    {kind} {name}{dims};  /* {c_comment(doc)} */\n"
        return out

    def files(self, spec, stem, kernels):
        """{file name: text} of the header and the source."""
        ns, NS, n = self.ns, self.ns.upper(), spec.n
        what = c_comment(f"Embedded sampled-data controller of model {spec.name} ({spec.description}), "
                         f"{'single' if self.real_name == 'float' else 'double'} precision: "
                         f"HGO (27), DO (12), flatness law (18-19, 28-29); models/{spec.name}.toml.")
        joints = ", ".join(f"q{i + 1} {c_comment(j)} ({c_comment(lk)})"
                           for i, (j, lk) in enumerate(zip(spec.joint_names, spec.link_names)))
        header = banner(what) + CTRL_HEADER.substitute(
            ns=ns, NS=NS, real=self.real_name, n=n, n_obs=4 * n, joints=joints,
            configs=", ".join(f"{NS}_CTRL_{c} = {i}" for i, c in enumerate(CONFIGS)),
            status=", ".join(f"{NS}_{k} = {v}" for k, v in STATUS.items()),
            model=self._members(model_fields(n)), params=self._members(param_fields(n)))
        parts = []
        for k in kernels:
            text, _ = self.function(k)
            parts.append(text.replace(f"void {self.prefix}", f"static void {self.prefix}", 1))
        copies = (_copy_function(ns, "copy_obs", "dst = src, the observer state", 4 * n) + "\n" +
                  _copy_function(ns, "copy_joints", "dst = src, one value per joint", n))
        single = self.real_name == "float"
        source = banner(what) + CTRL_SOURCE.substitute(
            ns=ns, NS=NS, stem=stem, kernels="\n".join(parts), copies=copies, reset=_reset_body(n), n=n,
            n_obs=4 * n, sin="sinf" if single else "sin", cos="cosf" if single else "cos",
            uint="uint32_t" if single else "uint64_t", exp_mask="0x7F800000u" if single else "0x7FF0000000000000u")
        return {f"{stem}.h": header, f"{stem}.c": source}


def controller_files(spec):
    """{file name: text}: NAME_controller.{c,h} (double) and NAME_controller_f32.{c,h} (float) of model spec."""
    kernels = controller_kernels(spec)
    out = {}
    for ns, stem, real in namespaces(spec):
        out.update(SpecControllerGenerator(ns, real).files(spec, stem, kernels))
    return out


def controller_meta(spec):
    """Layouts of a model's controller for a runtime: observer size, the shims' values order, enums."""
    n = spec.n
    values = [(name, 1 if shape is None else shape) for name, shape, _ in model_fields(n)]
    values += [(name, 1 if shape is None else shape) for name, shape, _ in param_fields(n) if shape != "model"]
    return {"n": n, "n_obs": 4 * n, "param_values": values, "configs": list(CONFIGS),
            "methods": ["RK4", "EULER"], "observers": ["HGO", "FILTERED_HGO"], "status": dict(STATUS),
            "log": [("s", 4 * n), ("tauhat", n), ("tauhat_d", n), ("tau", n)],
            "namespaces": {real: ns for ns, _, real in namespaces(spec)}}
