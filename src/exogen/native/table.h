/* The kernel table of one model (docs/design.md section 9): the one seam between a model's compiled code
 * and the runtime. derive/ emits one instance per model (generated/NAME_table.c, NAME_lanes_table.c);
 * exogen's loader (src/exogen/models/build.py) compiles it with the model's kernels into a shared library, reads
 * the table through exo_model_table_get() (exo_lanes_table_get()) and refuses it unless its hash is the
 * derivation hash of the model's metadata. The runtime (_native, _lanes_*) reads kernels, sizes and angle
 * states from here only: it never names a model or a kernel.
 *
 * Plain C99, no globals but the const tables, no allocation. */
#ifndef EXOGEN_TABLE_H
#define EXOGEN_TABLE_H

#include <stddef.h>

#define EXO_TABLE_ABI 2          /* raised whenever a struct below changes */

/* The kernel ABI of generated/NAME_kernels.h (derive/emit.py SIGNATURES). */
typedef void (*exo_block_fn)(const double *in, const void *params, double *out);
typedef void (*exo_loop_fn)(double t, const double *state, const void *params, int dist_on, const double *trig,
                            const double *ref, const double *qdel, double *dx, double *out);
/* A closed loop's constants (generated NAME_LOOP_constants): its parameter-only values from the record into
 * c, which the kernel reads as its params; returns their count (c NULL: the count only). */
typedef int (*exo_consts_fn)(const void *params, double *c);
typedef void (*exo_lanes_fn)(double t, const double *state, const double *x_from, const double *sc_from,
                             const double *pc, const double *dist_on, const double *ref, double *dx, double *sc,
                             double *big);
/* The embedded controller's type-erased shims (generated NAME_table.c), on double arrays in both precisions. */
typedef int (*exo_ctrl_params_fn)(void *p, const double *values, int config, int method, int observer);
typedef int (*exo_ctrl_init_fn)(void *c, const void *p, const double *q0);
typedef int (*exo_ctrl_step_fn)(void *c, const void *p, const double *q, const double *w, const double *qd,
                                const double *qdd, const double *qddd, double *tau);
typedef int (*exo_ctrl_log_fn)(const void *c, double *out);
typedef int (*exo_ctrl_set_fn)(void *c, const double *s);

/* One closed loop: its kernel, its constants and the state entries that are angles (their sin and cos are
 * the kernel's trig input). */
typedef struct {
    exo_loop_fn f;
    exo_consts_fn consts;
    int n_angles;
    const int *angles;
} exo_loop_entry;

/* The embedded controller of one precision: its structs' sizes and its shims. */
typedef struct {
    size_t params_size, state_size;
    exo_ctrl_params_fn params;
    exo_ctrl_init_fn init, reset;
    exo_ctrl_step_fn step;
    exo_ctrl_log_fn log;
    exo_ctrl_set_fn set_observer;
    exo_ctrl_set_fn set_torque;  /* the held torque (the observers' u): a caller's own law's */
} exo_ctrl_entry;

/* A model's scalar kernels, in the order of its metadata's tables ("blocks", "loops"). */
typedef struct {
    int abi;                     /* EXO_TABLE_ABI */
    const char *hash;            /* the derivation hash, as in NAME_meta.py */
    const char *name;
    int joints;
    size_t params_size;          /* sizeof(NAME_params) */
    int n_blocks;
    const exo_block_fn *blocks;
    int n_loops;
    const exo_loop_entry *loops;
    exo_ctrl_entry ctrl[2];      /* 0: double, 1: float (NAME_f32_) */
} exo_model_table;

/* A model's lane kernels for one SIMD target, in the order of its metadata's "lanes" table. */
typedef struct {
    int abi;
    const char *hash;
    int width;                   /* EXO_LANES it was compiled with: runs per group */
    int n_lanes;
    const exo_lanes_fn *f;
    const exo_consts_fn *consts;
} exo_lanes_table;

#if defined(__GNUC__)
#define EXO_EXPORT __attribute__((visibility("default")))
#else
#define EXO_EXPORT
#endif

/* The one exported symbol of a model's library (of its lane library). */
EXO_EXPORT const exo_model_table *exo_model_table_get(void);
EXO_EXPORT const exo_lanes_table *exo_lanes_table_get(void);

#endif
