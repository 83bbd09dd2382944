# The reference evaluator (native/reference.h), declared for _native.pyx and _lanes.pyx: a _Reference
# holds one exo_reference and the arrays it points into (exogen.desired builds it from a scenario).

cdef extern from "native/reference.h" nogil:
    enum:
        EXO_MAX_JOINTS
        EXO_REF_SINE
        EXO_REF_FOURIER
        EXO_REF_TABLE
    ctypedef struct Reference "exo_reference":
        int kind
        int joints
        const double *amp
        const double *freq
        const double *offset
        double w
        int harmonics
        const double *a0
        const double *a
        const double *b
        long pieces
        int order
        const double *breaks
        const double *coef
        int periodic
        double blend
        const double *q0
    void reference_eval "exo_reference_eval"(const Reference *r, double t, double *ref)
    void reference_eval_at "exo_reference_eval_at"(const Reference *r, long n, const double *t, double *ref)


cdef inline Reference ref_bound(Reference r, const Py_ssize_t *fields, const unsigned char *record) noexcept nogil:
    """r pointing (a sine reference) at one run's record (NAME_params): its ref_amp, ref_freq, ref_offset
    at the byte offsets fields. A copy, so that threads running different records share nothing."""
    if r.kind == EXO_REF_SINE:
        r.amp = <const double *>(record + fields[0])
        r.freq = <const double *>(record + fields[1])
        r.offset = <const double *>(record + fields[2])
    return r


cdef class _Reference:
    """One reference (reference.h): kind 0 sine (amp, freq, offset read from each run's parameter record at
    the byte offsets `fields`), 1 fourier (w, a0 (J,), a, b (J, K)), 2 table (breaks (m + 1,), coef
    (m, J, order + 1), periodic); fourier and table blended from q0 (J,) over [0, blend) when blend > 0."""
    cdef Reference r
    cdef object keep
    cdef Py_ssize_t fields[3]
    cdef readonly int joints

    def __cinit__(self, int kind, int joints, fields, double w=0.0, a0=None, a=None, b=None, breaks=None,
                  coef=None, bint periodic=False, double blend=0.0, q0=None):
        if (joints < 1 or joints > EXO_MAX_JOINTS or len(fields) != 3
                or kind not in (EXO_REF_SINE, EXO_REF_FOURIER, EXO_REF_TABLE)):
            raise ValueError(f"reference: kind 0, 1 or 2, 1 to {EXO_MAX_JOINTS} joints, 3 field offsets")
        self.joints = joints
        self.r.kind, self.r.joints, self.r.periodic = kind, joints, periodic
        for i in range(3):
            self.fields[i] = fields[i]
        self.r.amp = self.r.freq = self.r.offset = NULL
        self.r.blend, self.r.q0 = 0.0, NULL
        cdef double[::1] v0
        cdef double[::1] vq
        cdef double[:, ::1] va
        cdef double[:, ::1] vb
        cdef double[::1] vx
        cdef double[:, :, ::1] vc
        if kind == EXO_REF_FOURIER:
            v0, va, vb = a0, a, b
            if v0.shape[0] != joints or va.shape[0] != joints or vb.shape[0] != joints or va.shape[1] != vb.shape[1]:
                raise ValueError("fourier reference: a0 (J,), a and b (J, K)")
            self.keep = (a0, a, b)
            self.r.w, self.r.harmonics, self.r.a0 = w, va.shape[1], &v0[0]
            self.r.a = &va[0, 0] if va.shape[1] else NULL
            self.r.b = &vb[0, 0] if vb.shape[1] else NULL
        elif kind == EXO_REF_TABLE:
            vx, vc = breaks, coef
            if vx.shape[0] < 2 or vc.shape[0] != vx.shape[0] - 1 or vc.shape[1] != joints or vc.shape[2] < 1:
                raise ValueError("table reference: breaks (m + 1,), coef (m, J, order + 1)")
            self.keep = (breaks, coef)
            self.r.pieces, self.r.order, self.r.breaks, self.r.coef = vc.shape[0], vc.shape[2] - 1, &vx[0], &vc[0, 0, 0]
        if blend > 0.0 and kind != EXO_REF_SINE:
            vq = np.ascontiguousarray(q0, dtype=np.float64)
            if vq.shape[0] != joints or not blend < float("inf"):
                raise ValueError("reference blend: q0 (J,) and a finite blend > 0")
            self.keep = (self.keep, vq)
            self.r.blend, self.r.q0 = blend, &vq[0]

    cdef Reference bound(self, const unsigned char *record) noexcept nogil:
        """This reference for one run's record (ref_bound)."""
        return ref_bound(self.r, self.fields, record)

    def eval(self, double[::1] t, raw):
        """(len(t), 3 J): q_d per joint, then qdot_d, then qddot_d at each t; raw: a record's bytes (sine)."""
        cdef const unsigned char[::1] rec = raw
        if rec.shape[0] < self.fields[2] + 8 * self.joints:
            raise ValueError("reference: the record is too short")
        out = np.empty((t.shape[0], 3 * self.joints))
        cdef double[:, ::1] ov = out
        cdef Reference r = self.bound(&rec[0])
        if t.shape[0] == 0:
            return out
        with nogil:
            reference_eval_at(&r, t.shape[0], &t[0], &ov[0, 0])
        return out
