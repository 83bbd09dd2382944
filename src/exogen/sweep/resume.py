"""--resume: the finished samples of an earlier run, checked to come from the same spec and to be intact."""
import json
import os

from . import METRICS, _flat, draws, read_rows, spec_hash
from ..errors import ScenarioError, UsageError
from ..folders import owned


def load_done(target, spec, checkpoint=None):
    """The rows finished for this spec in target/ and in the checkpoint (a killed run's); UsageError or
    ScenarioError (one line) unless they are this spec's and intact."""
    inputs = draws(spec)
    rows = {}
    if os.path.lexists(target):
        path = target / "samples.csv"
        kept = _result_rows(target, spec)
        check_rows(path, kept, inputs)
        rows.update((r["sample"], r) for r in kept)
    if checkpoint is not None and checkpoint.exists():
        for path, kept in checkpoint.chunks():
            check_rows(path, kept, inputs)
            rows.update((r["sample"], r) for r in kept)
    elif not os.path.lexists(target):
        raise UsageError(f"--resume: no {target} to resume from")
    return [rows[i] for i in sorted(rows)]


def _result_rows(target, spec):
    """The rows of an earlier result folder target/ of this spec."""
    if not owned(target, "sweep"):
        raise UsageError(f"--resume: {target} is not a sweep result exogen wrote; nothing to resume")
    try:
        summary = json.loads((target / "summary.json").read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise ScenarioError(f"--resume: {target / 'summary.json'}: unreadable ({e}); cannot resume") from None
    if not isinstance(summary, dict) or summary.get("spec_sha256") != spec_hash(spec):
        raise UsageError(f"--resume: {target} was written from a different spec (its spec_sha256 differs); "
                         f"rerun with --force to start over, or use the spec that wrote it")
    return read_rows(target / "samples.csv")


def check_rows(path, rows, inputs):
    """ScenarioError unless every row is a distinct sample of inputs with its own inputs and metrics."""
    seen = set()
    for line, r in enumerate(rows, start=2):
        i = r["sample"]
        if not 0 <= i < len(inputs) or i in seen:
            raise ScenarioError(f"{path}: line {line}: sample {i} is out of range 0..{len(inputs) - 1} or repeated; "
                                f"cannot resume")
        seen.add(i)
        want = {}
        for key, value in inputs[i].items():
            want.update(_flat(key, value))
        if any(r.get(k) != v for k, v in want.items()):
            raise ScenarioError(f"{path}: line {line}: sample {i}'s inputs differ from the spec's draws; "
                                f"cannot resume")
        needs = [f"{m}{j}" for m in METRICS for j in (1, 2)] if r["status"] != "invalid" else ["error"]
        missing = [k for k in needs if k not in r]
        if missing:
            raise ScenarioError(f"{path}: line {line}: sample {i} ({r['status']}) lacks {', '.join(missing)}; "
                                f"cannot resume")
