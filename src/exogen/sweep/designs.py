"""Sampling designs of a sweep (scipy.stats.qmc) and Sobol sensitivity indices of its metrics (SALib).

A design gives points u in (0, 1)^D, one coordinate per varied entry (a
per-joint key has one per joint); a uniform key maps u to low + (high - low) u,
a normal key to mean + std Phi^-1(u). "random" keeps numpy's seeded draws.
sensitivity = true runs Saltelli's design (N (D + 2) runs: the blocks A,
AB_1..AB_D, B of each base point) and estimates per metric the first-order
index S1 (Saltelli et al. 2010) and the total index ST (Jansen 1999) with
SALib. scipy and SALib are the extra exogen[sweep].
"""
import importlib
import inspect

import numpy as np

from ..errors import UsageError

DESIGNS = ("random", "lhs", "sobol", "halton")
INSTALL = "pip install 'exogen[sweep]'"


def need(module: str, what: str):
    """Import module, or UsageError in one line naming the extra."""
    try:
        return importlib.import_module(module)
    except ImportError:
        raise UsageError(f"{what} needs {module.split('.')[0]}: {INSTALL}") from None


def unit_points(design: str, n: int, d: int, seed: int) -> np.ndarray:
    """(n, d) points in (0, 1): a Latin hypercube, a scrambled Sobol or a scrambled Halton sequence
    (scipy.stats.qmc), seeded."""
    qmc = need("scipy.stats", f"design = {design!r}").qmc
    engine = {"lhs": qmc.LatinHypercube, "sobol": qmc.Sobol, "halton": qmc.Halton}[design]
    key = "rng" if "rng" in inspect.signature(engine).parameters else "seed"    # scipy >= 1.15 names it rng
    return engine(d=d, **{key: seed}).random(n)


def _problem(names: list) -> dict:
    return {"num_vars": len(names), "names": list(names), "bounds": [[0.0, 1.0]] * len(names)}


def saltelli_points(n: int, names: list, seed: int) -> np.ndarray:
    """(n (D + 2), D) points in (0, 1): Saltelli's design without second-order terms (SALib.sample.sobol),
    per base point the rows A, AB_1..AB_D (A with column i from B), B."""
    sample = need("SALib.sample.sobol", "sensitivity = true")
    return np.asarray(sample.sample(_problem(names), n, calc_second_order=False, scramble=True, seed=seed))


def indices(y, names: list, seed: int = 0) -> dict:
    """{"S1", "S1_conf", "ST", "ST_conf": {name: value}} of outputs y on saltelli_points' rows (SALib's
    Saltelli 2010 S1 and Jansen ST; _conf: half the bootstrap's 95 % interval)."""
    analyze = need("SALib.analyze.sobol", "sensitivity = true")
    y = np.asarray(y, dtype=float)
    if y.ndim != 1 or len(y) % (len(names) + 2) or not np.all(np.isfinite(y)):
        raise ValueError(f"sensitivity: expected finite outputs, a multiple of D + 2 = {len(names) + 2} of them; "
                         f"got {y.shape}")
    s = analyze.analyze(_problem(names), y, calc_second_order=False, seed=seed, print_to_console=False)
    return {k: dict(zip(names, np.asarray(s[k], dtype=float).tolist())) for k in ("S1", "S1_conf", "ST", "ST_conf")}


def to_value(dist: str, u: np.ndarray, low=None, high=None, mean=None, std=None) -> np.ndarray:
    """A design's u in (0, 1) as a draw of the distribution: uniform low + (high - low) u; normal
    mean + std Phi^-1(u) (scipy.stats.norm)."""
    if dist == "uniform":
        return low + (high - low) * u
    norm = need("scipy.stats", "a normal key in a quasi-random design").norm
    return mean + std * norm.ppf(u)
