"""FMI 2.0 Co-Simulation FMUs of a scenario, built from the generated C and a small FMI layer.

    python -m exogen.fmu hgo-do-fb --set controller.rate_hz=1000 --kind closed-loop --out hgo.fmu
    exogen-fmu hgo-do-fb --set controller.rate_hz=1000 --out hgo.fmu --force    # replace hgo.fmu

Three kinds:

- closed-loop: the plant (the scenario's variant, the extended kernel with
  friction or a finite tau_max), its interaction and load, and its embedded
  controller sampled every Ts = 1/controller.rate_hz on the measured angles,
  its torque held: the run loop of exogen.simulate (native/loop.h
  exo_advance with the sampler), so the numbers agree to rounding. Any
  communication step that is a whole number of steps h. Outputs q1, q1dot,
  tau1, tau1_d, ... per joint; the output tau at t is the sample taken at t.
  [sensor] quantization is a parameter; [sensor] noise is the scenario's
  seeded table (resources/noise.bin), which ends at simulation.duration.
- controller: the embedded controller alone, one sample per communication
  step of exactly Ts: inputs q1 (and q1dot for the NOMINAL and DO
  configurations), optionally the reference q1_d, q1dot_d, q1ddot_d
  (reference_inputs = true; default: the scenario's sine at the FMU's
  time); output tau1, the torque of the sample taken at the step's start,
  held over the step. No sensor noise (the inputs are the measurement).
- plant: the plant alone: input tau held over a communication step of a
  whole number of RK4 steps h; outputs q1, q1dot.

Parameters: the scenario's record (exogen.Scenario.params(), NAME_params)
as tunable parameters (the delays r and t_on fixed), the FMU's own h, Ts,
quantization and initial states (q1_0, q1dot_0, q1hat_0, q1dothat_0).
Variable names follow exogen.names (joints from 1). Needs FMPy (its FMI headers) and gcc.
"""
import hashlib
import re
import shutil
import tempfile
import uuid
from pathlib import Path

from ..errors import ScenarioError, UsageError
from ..folders import atomic_file, check_file_target
from ..scenario.file import Scenario, load_scenario
from ..sim import schedule, stability
from ._build import FmuError, compile_binary, config_header, noise_table, write_sources, zip_folder
from ._layout import KINDS, layout
from ._xml import model_description

__all__ = ["FmuError", "KINDS", "build", "identifier"]


def identifier(sc, kind):
    """The modelIdentifier (a C identifier): the scenario's name and the kind."""
    ident = re.sub(r"\W", "_", f"{sc.name}_{kind}")
    return ident if re.match(r"[A-Za-z_]", ident) else f"exo_{ident}"


def check(sc, kind):
    """ScenarioError unless the scenario can become an FMU of this kind."""
    if kind not in KINDS:
        raise ValueError(f"kind: {kind!r}; allowed: {', '.join(KINDS)}")
    try:                              # a capability ramp or assist-as-needed changes the record between chunks
        schedule.refuse(sc, f"the {kind} FMU")
    except ValueError as e:
        raise ScenarioError(f"{sc.source}: {e}") from None
    if kind == "controller" and sc.state_feedback:
        raise ScenarioError(f"{sc.source}: controller.mode: the controller FMU runs the flatness law; a "
                            f"state-feedback law runs in the closed-loop FMU (--kind closed-loop)")
    if kind != "plant" and not sc.sampled:
        raise ScenarioError(f"{sc.source}: controller.rate_hz: missing; the {kind} FMU runs the embedded "
                            f"controller (e.g. --set controller.rate_hz=1000)")
    ref_kind = sc.data["reference"].get("kind", "sine")
    if ref_kind != "sine":
        raise ScenarioError(f"{sc.source}: reference.kind: {ref_kind!r}; the FMUs take kind = 'sine' only (its amp, "
                            f"freq, offset are FMU parameters; the controller FMU also reads q_d from its inputs)")
    if kind == "closed-loop":
        stability.check(sc)           # as exogen.simulate


def build(scenario, kind="closed-loop", out=None, overrides=None, force=False):
    """Build the FMU of a scenario (a Scenario, a name or a path) as `out` (default IDENTIFIER.fmu).

    Returns the path of the .fmu. Raises ScenarioError for a scenario that
    does not fit the kind, UsageError (before the build) when `out` cannot
    take it (a folder, under a file, an unwritable folder, an existing file
    without force=True) and FmuError when the C cannot be compiled. The file
    appears whole or not at all, with the mode the umask gives.
    """
    if isinstance(scenario, Scenario):
        sc = scenario.replace(overrides) if overrides else scenario
    else:
        sc = load_scenario(scenario, overrides)
    check(sc, kind)
    ident = identifier(sc, kind)
    out = Path(out if out is not None else f"{ident}.fmu")
    check_file_target(out, force)
    lay = layout(sc, kind)
    noise = noise_table(sc, kind)
    digest = hashlib.sha256((sc.to_toml() + kind + lay.start.tobytes().hex()).encode()).hexdigest()
    guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, "exogen.fmu:" + digest)) + "}"
    config = config_header(sc, kind, lay, ident, guid, 0 if noise is None else len(noise))
    with tempfile.TemporaryDirectory(prefix="exogen-fmu-") as tmp:
        tree = Path(tmp) / "fmu"
        c_files = write_sources(tree, sc, kind, config)
        compile_binary(tree, ident, c_files)
        (tree / "modelDescription.xml").write_text(
            model_description(sc, kind, lay, ident, guid, c_files, noise is not None), encoding="utf-8")
        if noise is not None:
            (tree / "resources").mkdir()
            (tree / "resources" / "noise.bin").write_bytes(noise.tobytes())
        return _place(zip_folder(tree, Path(tmp) / "zip" / out.name), out, force)


def _place(staged, out, force):
    """Copy the zipped FMU to `out` atomically (a temporary file beside it, fsync, rename)."""
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        with atomic_file(out, replace=force) as part:
            shutil.copyfile(staged, part)
    except FileExistsError:
        raise UsageError(f"--out {out}: appeared while the FMU was built; kept it (pass --force to replace "
                         f"a file)") from None
    except IsADirectoryError:
        raise UsageError(f"--out {out}: became a folder while the FMU was built; kept it") from None
    except OSError as e:
        raise UsageError(f"--out {out}: cannot write the FMU ({e.strerror or e}); nothing written") from None
    return out
