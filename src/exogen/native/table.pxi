# A model's kernel tables (native/table.h), declared for _native.pyx and _lanes.pyx: the runtime reaches
# every kernel of a model through these, never by its name.

ctypedef void (*block_fn)(const double *, const void *, double *) noexcept nogil
ctypedef void (*loop_fn)(double, const double *, const void *, int, const double *, const double *, const double *,
                         double *, double *) noexcept nogil
ctypedef int (*consts_fn)(const void *, double *) noexcept nogil
ctypedef void (*lanes_fn)(double, const double *, const double *, const double *, const double *, const double *,
                          const double *, double *, double *, double *) noexcept nogil
ctypedef int (*ctrl_params_fn)(void *, const double *, int, int, int) noexcept nogil
ctypedef int (*ctrl_init_fn)(void *, const void *, const double *) noexcept nogil
ctypedef int (*ctrl_step_fn)(void *, const void *, const double *, const double *, const double *, const double *,
                             const double *, double *) noexcept nogil
ctypedef int (*ctrl_log_fn)(const void *, double *) noexcept nogil
ctypedef int (*ctrl_set_fn)(void *, const double *) noexcept nogil

cdef extern from "native/table.h" nogil:
    enum:
        EXO_TABLE_ABI
    ctypedef struct LoopEntry "exo_loop_entry":
        loop_fn f
        consts_fn consts
        int n_angles
        const int *angles
    ctypedef struct CtrlEntry "exo_ctrl_entry":
        size_t params_size
        size_t state_size
        ctrl_params_fn params
        ctrl_init_fn init
        ctrl_init_fn reset
        ctrl_step_fn step
        ctrl_log_fn log
        ctrl_set_fn set_observer
        ctrl_set_fn set_torque
    ctypedef struct ModelTable "exo_model_table":
        int abi
        const char *hash
        const char *name
        int joints
        size_t params_size
        int n_blocks
        const block_fn *blocks
        int n_loops
        const LoopEntry *loops
        CtrlEntry ctrl[2]
    ctypedef struct LanesTable "exo_lanes_table":
        int abi
        const char *hash
        int width
        int n_lanes
        const lanes_fn *f
        const consts_fn *consts


cdef const void *_table_at(size_t address, int abi) except NULL:
    """The table at address (exogen.models.build reads it from the library's exo_*_table_get), its ABI checked."""
    cdef const int *at = <const int *>address
    if at == NULL:
        raise ImportError("a model library returned no kernel table")
    if at[0] != EXO_TABLE_ABI:
        raise ImportError(f"a model library of table ABI {at[0]}, this exogen reads {EXO_TABLE_ABI}: rebuild it")
    return at
