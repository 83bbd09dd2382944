"""Embedded C backend: the standalone sampled-data controller (exo_controller.{h,c}, float: exo_controller_f32).

Plain C99 for a controller board: no allocation, no globals, no I/O, nothing
from libc but sin and cos (sinf and cosf in single precision). The kernels of
derive/embedded.py are printed by the C99 backend as static functions; the
sample step around them (zero-order hold, RK4 or forward Euler over one
sample period) is the template below.
"""
from string import Template

from .emit import CGenerator, banner
from .embedded import CONFIGS, N_OBS, N

HEADER = Template('''#ifndef ${NS}_CONTROLLER_H
#define ${NS}_CONTROLLER_H

typedef ${real} ${ns}_real;

/* Controller configurations (the scenarios' four) and observer discretizations. */
enum { ${configs} };
enum { ${NS}_RK4 = 0, ${NS}_EULER = 1 };
enum { ${NS}_HGO = 0, ${NS}_FILTERED_HGO = 1 };

typedef struct {
${model}} ${ns}_controller_model;

typedef struct {
${params}    int config;   /* ${NS}_CTRL_NOMINAL, _DO (measured qdot), _HGO_DO (as printed), _HGO_DO_FB (HGO fed tauhat) */
    int method;   /* ${NS}_RK4 (default) or ${NS}_EULER: the observers' integration over one sample */
    int observer; /* ${NS}_HGO (27) or ${NS}_FILTERED_HGO (low-pass filtered innovation) */
} ${ns}_controller_params;

typedef struct {
    ${ns}_real s[${n_obs}];        /* observer state: qhat1, what1, ..., then z1, ..., then eta1, ... */
    ${ns}_real tau[${n}];          /* torque applied since the last sample (zero-order hold) */
    ${ns}_real tauhat[${n}];       /* DO estimate, acceleration units */
    ${ns}_real tauhat_d[${n}];     /* its torque-unit form M tauhat */
    long k;                   /* samples taken */
} ${ns}_controller;

/* Start the estimates at the first measured angles q0, velocities and disturbance at zero. */
void ${ns}_controller_init(${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real q0[${n}]);

/* One sample at time t: advance the observers over Ts with the held torque, then the flatness law.
 * qdot_meas is read by the full-state configurations only (NULL is fine with an HGO). */
void ${ns}_controller_step(${ns}_controller *c, const ${ns}_controller_params *p, ${ns}_real t,
                        const ${ns}_real q_meas[${n}], const ${ns}_real qdot_meas[${n}], ${ns}_real tau_out[${n}]);

#endif
''')

SOURCE = Template('''#include <math.h>

#include "${stem}.h"

${kernels}
/* Observer state derivative with the torque held at c->tau and the latest measurement. */
static void ${ns}_ctrl_observe(const ${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real *s,
                            const ${ns}_real *qm, const ${ns}_real *wm, ${ns}_real *ds)
{
    ${ns}_real in[${n_in}];
    int i;
    for (i = 0; i < ${n_obs}; ++i) {
        ds[i] = 0;
    }
    if (p->config == ${NS}_CTRL_HGO_DO || p->config == ${NS}_CTRL_HGO_DO_FB) {
        for (i = 0; i < ${n_obs}; ++i) {
            in[i] = s[i];
        }
        const int m = p->observer == ${NS}_FILTERED_HGO ? ${n_obs} : 3 * ${n};   /* states the observer uses */
        for (i = 0; i < ${n}; ++i) {
            in[m + i] = qm[i];
            in[m + ${n} + i] = c->tau[i];
        }
        in[m + 2 * ${n}] = p->config == ${NS}_CTRL_HGO_DO_FB ? 1 : 0;
        if (p->observer == ${NS}_FILTERED_HGO) {
            ${ns}_ctrl_obs_fhgo(in, p, ds);
        } else {
            ${ns}_ctrl_obs_hgo(in, p, ds);
        }
    } else if (p->config == ${NS}_CTRL_DO) {
        for (i = 0; i < ${n}; ++i) {
            in[i] = s[2 * ${n} + i];
            in[${n} + 2 * i] = qm[i];
            in[${n} + 2 * i + 1] = wm[i];
            in[3 * ${n} + i] = c->tau[i];
        }
        ${ns}_ctrl_obs_do(in, p, ds + 2 * ${n});
    }
}

void ${ns}_controller_init(${ns}_controller *c, const ${ns}_controller_params *p, const ${ns}_real q0[${n}])
{
    int i;
    (void)p;
    for (i = 0; i < ${n}; ++i) {
        c->s[2 * i] = q0[i];
        c->s[2 * i + 1] = 0;
        c->s[2 * ${n} + i] = 0;   /* z = -alpha what: tauhat(0) = 0 */
        c->s[3 * ${n} + i] = 0;   /* filtered innovation */
        c->tau[i] = 0;
        c->tauhat[i] = 0;
        c->tauhat_d[i] = 0;
    }
    c->k = 0;
}

void ${ns}_controller_step(${ns}_controller *c, const ${ns}_controller_params *p, ${ns}_real t,
                        const ${ns}_real q_meas[${n}], const ${ns}_real qdot_meas[${n}], ${ns}_real tau_out[${n}])
{
    ${ns}_real k1[${n_obs}], k2[${n_obs}], k3[${n_obs}], k4[${n_obs}], xs[${n_obs}], in[${n_in}], out[2 * ${n}];
    const ${ns}_real h = p->Ts;
    const ${ns}_real half = h / 2;
    const int hgo = p->config == ${NS}_CTRL_HGO_DO || p->config == ${NS}_CTRL_HGO_DO_FB;
    int i;
    if (c->k == 0 && p->config == ${NS}_CTRL_DO) {
        for (i = 0; i < ${n}; ++i) {
            c->s[2 * ${n} + i] = -p->alpha[i] * qdot_meas[i];
        }
    }
    if (c->k > 0 && p->config != ${NS}_CTRL_NOMINAL) {
        ${ns}_ctrl_observe(c, p, c->s, q_meas, qdot_meas, k1);
        if (p->method == ${NS}_EULER) {
            for (i = 0; i < ${n_obs}; ++i) {
                c->s[i] += h * k1[i];
            }
        } else {
            for (i = 0; i < ${n_obs}; ++i) {
                xs[i] = c->s[i] + half * k1[i];
            }
            ${ns}_ctrl_observe(c, p, xs, q_meas, qdot_meas, k2);
            for (i = 0; i < ${n_obs}; ++i) {
                xs[i] = c->s[i] + half * k2[i];
            }
            ${ns}_ctrl_observe(c, p, xs, q_meas, qdot_meas, k3);
            for (i = 0; i < ${n_obs}; ++i) {
                xs[i] = c->s[i] + h * k3[i];
            }
            ${ns}_ctrl_observe(c, p, xs, q_meas, qdot_meas, k4);
            for (i = 0; i < ${n_obs}; ++i) {
                c->s[i] += (h / 6) * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
            }
        }
    }
    /* the controller's view of the state: estimates with an HGO, measurements otherwise */
    for (i = 0; i < ${n}; ++i) {
        in[i] = c->s[2 * ${n} + i];
        in[${n} + 2 * i] = hgo ? c->s[2 * i] : q_meas[i];
        in[${n} + 2 * i + 1] = hgo ? c->s[2 * i + 1] : qdot_meas[i];
    }
    ${ns}_ctrl_estimates(in, p, out);
    for (i = 0; i < ${n}; ++i) {
        c->tauhat[i] = p->config == ${NS}_CTRL_NOMINAL ? 0 : out[i];
        c->tauhat_d[i] = p->config == ${NS}_CTRL_NOMINAL ? 0 : out[${n} + i];
    }
    in[0] = t;
    for (i = 0; i < 2 * ${n}; ++i) {
        in[1 + i] = in[${n} + i];
    }
    for (i = 0; i < ${n}; ++i) {
        in[1 + 2 * ${n} + i] = c->tauhat[i];
    }
    ${ns}_ctrl_flatness(in, p, out);
    for (i = 0; i < ${n}; ++i) {
        c->tau[i] = out[i];
        tau_out[i] = out[i];
    }
    c->k += 1;
}
''')


class ControllerGenerator(CGenerator):
    """Prints the embedded controller in one precision: ns 'exo' (double) or 'exof' (float)."""

    def __init__(self, ns="exo", single=False):
        super().__init__(prefix=f"{ns}_ctrl_", real_type=f"{ns}_real", single=single)
        self.ns, self.single = ns, single
        self.SIGNATURES = {**CGenerator.SIGNATURES,
                           "ctrl": [("in", f"const {ns}_real *"), ("p", f"const {ns}_controller_params *"),
                                    ("out", f"{ns}_real *")]}

    def files(self, stem, kernels):
        """{file name: text} of the header and source."""
        ns, NS = self.ns, self.ns.upper()

        def members(fields, indent="    "):
            out = ""
            for name, shape, doc in fields:
                if shape == "model":
                    out += f"{indent}{ns}_controller_model {name};  /* {doc} */\n"
                else:
                    out += f"{indent}{ns}_real {name}{'' if shape is None else f'[{shape}]'};  /* {doc} */\n"
            return out

        from .embedded import MODEL_FIELDS, PARAM_FIELDS
        what = (f"Embedded sampled-data controller, {'single' if self.single else 'double'} precision: "
                f"HGO (27), DO (12), flatness law (18-19, 28-29).")
        header = banner(what) + HEADER.substitute(
            ns=ns, NS=NS, real="float" if self.single else "double",
            configs=", ".join(f"{NS}_CTRL_{c} = {i}" for i, c in enumerate(CONFIGS)),
            model=members(MODEL_FIELDS), params=members(PARAM_FIELDS), n=N, n_obs=N_OBS)
        parts = []
        for k in kernels:
            text, _ = self.function(k)
            parts.append(text.replace(f"void {self.prefix}", f"static void {self.prefix}", 1))
        n_in = max(k.n_in for k in kernels)
        source = banner(what) + SOURCE.substitute(ns=ns, NS=NS, stem=stem, kernels="\n".join(parts), n=N,
                                                  n_obs=N_OBS, n_in=n_in)
        return {f"{stem}.h": header, f"{stem}.c": source}
