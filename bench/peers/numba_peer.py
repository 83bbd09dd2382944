"""numba @njit of bench/peers/equations.py's closed loop and the same RK4 loop (docs/design.md section 7)."""
import math
import time

import numpy as np

from . import Skipped, equations

LABEL = "numba @njit (closed loop + RK4)"


def build(workdir):
    try:
        import numba
    except ImportError:
        raise Skipped("numba is not installed (pip install -e '.[bench]')") from None
    rhs = equations.specialise(math.sin, math.cos, numba.njit(cache=False, fastmath=False))

    @numba.njit(cache=False)
    def loop(p, x0, n_steps, k_on, h):
        x = x0.copy()
        xs = np.empty(equations.N_STATE)
        n = equations.N_STATE
        for k in range(n_steps):
            t = k * h
            on = 1.0 if k >= k_on else 0.0
            half = 0.5 * h
            k1 = rhs(t, x, p, on)
            for i in range(n):
                xs[i] = x[i] + half * k1[i]
            k2 = rhs(t + half, xs, p, on)
            for i in range(n):
                xs[i] = x[i] + half * k2[i]
            k3 = rhs(t + half, xs, p, on)
            for i in range(n):
                xs[i] = x[i] + h * k3[i]
            k4 = rhs(t + h, xs, p, on)
            for i in range(n):
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        return x

    return Runner(loop)


class Runner:
    def __init__(self, loop):
        self.loop = loop

    def run(self, sc, reps=1):
        p, x0 = equations.vector(sc), np.ascontiguousarray(sc.initial_state(), dtype=float)
        self.loop(p, x0, 1, sc.k_on, sc.h)                 # compiles on the first call
        times = []
        for _ in range(reps):
            t0 = time.thread_time()
            x = self.loop(p, x0, sc.n_steps, sc.k_on, sc.h)
            times.append(time.thread_time() - t0)
        return x, float(np.median(times)) / sc.n_steps * 1e9
