"""`exogen-run --animate`: a stick-figure animation of a run (needs exogen[plot], matplotlib).

Each frame draws the chain from Model.positions (docs/design.md section 1): the joints from the hip,
the links between them, the centres of mass, and the reference posture q_d dashed; written as
animation.gif (matplotlib's PillowWriter, when Pillow is installed), else animation.mp4 (ffmpeg), else
nothing and a one-line note.
"""
from pathlib import Path

import numpy as np

from .. import models

#: frames per second of the animation (the run's samples picked at this rate)
FPS = 25


def writer():
    """(file name, matplotlib writer) for the animation, or (None, the reason) when neither can be written."""
    from matplotlib import animation
    if animation.PillowWriter.isAvailable():
        return "animation.gif", animation.PillowWriter(fps=FPS)
    if animation.FFMpegWriter.isAvailable():
        return "animation.mp4", animation.FFMpegWriter(fps=FPS)
    return None, "no animation written: it needs Pillow (pip install pillow) or ffmpeg"


def frames(result) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(t, joints, coms, reference joints) at FPS frames per second of simulated time: (F,), (F, n + 1, 2),
    (F, n, 2), (F, n + 1, 2), from Model.positions with the scenario's plant."""
    sc = result.scenario
    m, p = models.model(sc.model_file), sc.params()
    pick = np.unique(np.searchsorted(result.t, np.arange(result.t[0], result.t[-1] + 1e-12, 1.0 / FPS)))
    pick = pick[pick < len(result.t)]
    at = [m.positions(result.x[k, 0::2], p) for k in pick]
    ref = [m.positions(result.x_ref[k, 0::2], p)[0] for k in pick]
    return result.t[pick], np.array([a[0] for a in at]), np.array([a[1] for a in at]), np.array(ref)


def write(result, folder) -> str:
    """Write the run's stick-figure animation into folder; returns the file's name or a one-line note."""
    name, how = writer()
    if name is None:
        return how
    from matplotlib import animation
    from .plot import _figure
    t, joints, coms, ref = frames(result)
    reach = float(np.abs(np.concatenate([joints, ref]) - joints[0, 0]).max()) * 1.1
    fig = _figure(figsize=(5, 5))
    ax = fig.subplots()
    ax.set(xlim=(joints[0, 0, 0] - reach, joints[0, 0, 0] + reach), ylim=(joints[0, 0, 1] - reach,
           joints[0, 0, 1] + reach), aspect="equal", xlabel="x [m] (forward)", ylabel="y [m] (up)")
    ax.grid(alpha=0.3)
    wanted, = ax.plot([], [], "k--", lw=1, label="reference $q_d$")
    chain, = ax.plot([], [], "o-", color="C0", lw=3, ms=6, label="joints")
    centres, = ax.plot([], [], "s", color="C3", ms=5, label="centres of mass")
    label = ax.set_title("")
    ax.legend(loc="upper right", fontsize=8)

    def draw(k):
        wanted.set_data(ref[k, :, 0], ref[k, :, 1])
        chain.set_data(joints[k, :, 0], joints[k, :, 1])
        centres.set_data(coms[k, :, 0], coms[k, :, 1])
        label.set_text(f"{result.scenario.name}: t = {t[k]:.2f} s")
        return wanted, chain, centres, label

    animation.FuncAnimation(fig, draw, frames=len(t), blit=False).save(str(Path(folder) / name), writer=how)
    return name
