# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, initializedcheck=False
"""Batches in SIMD lanes: one lane loop over any model's structure-of-arrays kernels (a LaneKernels table).

Built apart from exogen._native with vectorising flags and glibc's vector
sin/cos (setup.py); see native/lanes.pxi.
"""
from libc.math cimport NAN

import numpy as np
from libc.stdint cimport uintptr_t
from libc.stdlib cimport free, malloc
from libc.string cimport memset

include "native/table.pxi"
include "native/metrics.pxi"
include "native/reference.pxi"
include "native/lanes.pxi"
