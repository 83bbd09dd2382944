"""Figures in the paper's layout (Figs 3-11) and of sweeps. Needs the optional extra exogen[plot] (matplotlib).

figures() and sweep_figures() return {file stem: Figure}; save() writes them at DPI as png, svg or pdf.
"""
import re
from pathlib import Path

import numpy as np

from .. import models

INSTALL_HINT = "plots need matplotlib: pip install 'exogen[plot]' (or pip install matplotlib)"
DPI = 150
FORMATS = ("png", "svg", "pdf")
T_ON = r"load onset $t_{\mathrm{on}}$"
RMSE_ON = r"tracking RMSE after $t_{\mathrm{on}}$"


def available():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def save(figures, folder, fmt: str = "png") -> None:
    """Write {stem: Figure} as folder/STEM.FMT at DPI dots per inch (fmt one of FORMATS)."""
    if fmt not in FORMATS:
        raise ValueError(f"figure format {models.shown(fmt)} is not allowed; allowed: {', '.join(FORMATS)}")
    for stem, fig in (figures or {}).items():
        fig.savefig(Path(folder) / f"{stem}.{fmt}", dpi=DPI, format=fmt)


def _figure(**kw):
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    return Figure(dpi=DPI, layout="constrained", **kw)


def _joint(m, i):
    return f"joint {i + 1} ({m.joints[i]})"


def figures(result):
    """{file stem: Figure}: angles vs reference, torques, disturbance vs estimate, velocities (Figs 3-11),
    the load onset t_on marked on each panel."""
    t, sc = result.t, result.scenario
    m = models.model(sc.model_file)
    figs = {}

    def panels(title, ylabel):
        """One panel per joint, each with the load onset marked."""
        fig = _figure(figsize=(8, 2.75 * m.n))
        axes = fig.subplots(m.n, 1, sharex=True, squeeze=False)[:, 0]
        fig.suptitle(f"{sc.name}: {title}")
        for i, ax in enumerate(axes):
            ax.set_ylabel(ylabel.format(i=i + 1))
            ax.set_title(_joint(m, i), fontsize=9, loc="left")
            ax.grid(alpha=0.3)
            if t[0] <= sc.t_on <= t[-1]:
                ax.axvline(sc.t_on, color="0.45", ls="-.", lw=1, label=T_ON)
        axes[-1].set_xlabel(r"$t$ [s]")
        return fig, axes

    fig, axes = panels("joint angles and references", r"$q_{{{i}}}$ [rad]")
    for i, ax in enumerate(axes):
        ax.plot(t, result.x_ref[:, 2 * i], "k--", lw=1, label=rf"reference $q_{{d,{i + 1}}}$")
        ax.plot(t, result.x[:, 2 * i], lw=1.2, label=rf"$q_{{{i + 1}}}$")
        if result.xhat is not None:
            ax.plot(t, result.xhat[:, 2 * i], ":", lw=1, label=rf"HGO estimate $\hat{{q}}_{{{i + 1}}}$")
        ax.legend(loc="upper right", fontsize=8)
    figs["angles"] = fig

    fig, axes = panels("control torques", r"$\tau_{{{i}}}$ [N m]")
    for i, ax in enumerate(axes):
        ax.plot(t, result.tau[:, i], lw=1.2, label=rf"$\tau_{{{i + 1}}}$")
        ax.legend(loc="upper right", fontsize=8)
    figs["torques"] = fig

    if result.tauhat_d is not None:
        fig, axes = panels("disturbance torque and its estimate", r"$\tau_{{d,{i}}}$ [N m]")
        for i, ax in enumerate(axes):
            ax.plot(t, result.tau_d[:, i], "k", lw=1.2, label=rf"$\tau_{{d,{i + 1}}}$")
            ax.plot(t, result.tauhat_d[:, i], "--", lw=1.2,
                    label=rf"DO estimate $\hat{{\tau}}_{{d,{i + 1}}} = (M \hat{{\tau}})_{{{i + 1}}}$")
            ax.legend(loc="upper left", fontsize=8)
        figs["disturbance"] = fig

    if result.xhat is not None:
        fig, axes = panels("joint velocities and HGO estimates", r"$\dot{{q}}_{{{i}}}$ [rad/s]")
        for i, ax in enumerate(axes):
            ax.plot(t, result.x[:, 2 * i + 1], "k", lw=1.2, label=rf"$\dot{{q}}_{{{i + 1}}}$")
            ax.plot(t, result.xhat[:, 2 * i + 1], "--", lw=1.2, label=rf"HGO estimate $\hat{{w}}_{{{i + 1}}}$")
            ax.legend(loc="upper right", fontsize=8)
        figs["velocity"] = fig
    if sc.data["reference"].get("kind") == "gait" and result.t[-1] >= sc.data["reference"].get("cycle_s", 1.1):
        figs["cycle"] = gait_cycle(result)
    return figs


def gait_cycle(result):
    """The last whole gait cycle over percent of gait: per joint, the recorded data (exogen.scenario.gait), the
    reference and the simulated angle [deg]; then the exoskeleton's torque tau_i and the wearer's tau_i_w."""
    from ..scenario import gait
    sc = result.scenario
    m = models.model(sc.model_file)
    T = sc.data["reference"].get("cycle_s", 1.1)
    k = int(result.t[-1] / T + 1e-9) - 1
    sel = (result.t >= k * T - 1e-12) & (result.t < (k + 1) * T - 1e-12)
    pct = 100.0 * (result.t[sel] - k * T) / T
    fig = _figure(figsize=(8, 2.5 * m.n))
    axes = fig.subplots(m.n, 2, sharex=True, squeeze=False)
    fig.suptitle(f"{sc.name}: gait cycle {k + 1} over percent of gait")
    for i, (ax, tax) in enumerate(axes):
        ax.plot(100.0 * gait.phase(), np.degrees(gait.data()[gait.COLUMNS[m.joints[i]]]), "0.6", lw=3,
                label="recorded (MyoSuite)")
        ax.plot(pct, np.degrees(result.x_ref[sel, 2 * i]), "k--", lw=1, label="reference")
        ax.plot(pct, np.degrees(result.x[sel, 2 * i]), lw=1.2, label="simulated")
        ax.set_ylabel(f"$q_{{{i + 1}}}$ [deg]")
        tax.plot(pct, result.tau[sel, i], lw=1.2, label=rf"exoskeleton $\tau_{{{i + 1}}}$")
        if result.tau_w is not None:
            tax.plot(pct, result.tau_w[sel, i], lw=1.2, label=rf"wearer $\tau_{{{i + 1},w}}$")
        tax.set_ylabel("[N m]")
        for a in (ax, tax):
            a.set_title(_joint(m, i), fontsize=9, loc="left")
            a.grid(alpha=0.3)
            a.legend(loc="upper right", fontsize=7)
    for a in axes[-1]:
        a.set_xlabel("gait cycle [%]")
    return fig


def _column(rows, key):
    """The first sample column of a varied key: the key itself, or its first entry key1, key1_x
    (exogen.names.entry)."""
    return next(k for k in rows[0] if k == key or re.fullmatch(re.escape(key) + r"\d+(_[xy])?", k))


def sweep_figures(result, spec):
    """{file stem: Figure}: histograms of the tracking RMSE after t_on per joint; a line for a 1-D grid, a
    heatmap for a 2-D grid, diverged runs marked (docs/results.md)."""
    rows, n = result.rows, spec.base.n_joints
    m = models.model(spec.base.model_file)
    ok = [r for r in rows if r["status"] == "ok"]
    diverged = [r for r in rows if r["status"] == "diverged"]
    fig = _figure(figsize=(4 * n, 3.5))
    for j, ax in enumerate(fig.subplots(1, n, squeeze=False)[0]):
        ax.hist([r[f"rmse_on{j + 1}"] for r in ok], bins=40)
        ax.set_xlabel(f"{RMSE_ON}, {_joint(m, j)} [rad]")
        ax.set_ylabel("runs")
    fig.suptitle(f"{spec.name}: {len(ok)} runs" + (f"; {len(diverged)} diverged, not shown" if diverged else ""))
    figs = {"histograms": fig}
    grids = [v for v in spec.vary if v.dist == "grid"]
    if rows and len(grids) == 1 and len(spec.vary) == 1 and spec.samples == 1:
        figs["sweep"] = _line(spec, rows, grids[0], m)
    if rows and len(grids) == 2 and spec.samples == 1:
        figs["heatmap"] = _heatmap(spec, rows, grids)
    return figs


def _axis_label(key, col):
    """A varied key's sample column with the unit its schema text states: interaction.r1_x [s]."""
    from ..scenario.schema import SCHEMA
    from .tables import doc_unit
    section, sub = key.split(".")
    u = doc_unit(SCHEMA[section][sub].doc)
    return f"{col} [{u}]" if u else col


def _line(spec, rows, grid, m):
    """Tracking RMSE after t_on per joint over a 1-D grid of the varied key's values (what ran, in its unit);
    a diverged run is an x on the top edge."""
    col = _column(rows, grid.key)
    fig = _figure(figsize=(6, 3.8))
    ax = fig.subplots()
    ok = [r for r in rows if r["status"] == "ok"]
    for j in range(m.n):
        ax.plot([r[col] for r in ok], [r[f"rmse_on{j + 1}"] for r in ok], "o-", label=_joint(m, j))
    bad = [r[col] for r in rows if r["status"] == "diverged"]
    if bad:
        ax.plot(bad, np.ones(len(bad)), "x", color="tab:red", ms=10, mew=2, clip_on=False,
                transform=ax.get_xaxis_transform(), label="diverged")
    ax.set_xlabel(_axis_label(grid.key, col) + (" (the base's value x the grid's factor)"
                                                if grid.scale == "relative" else ""))
    ax.set_ylabel(f"{RMSE_ON} [rad]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle(spec.name)
    return fig


def _heatmap(spec, rows, grids):
    """The largest tracking RMSE after t_on over the joints on a 2-D grid; diverged cells hatched (xx) and
    invalid ones (//), both left out of the colour scale."""
    from matplotlib.patches import Patch, Rectangle

    from .metrics import worst_rmse_on
    a, b = (_column(rows, g.key) for g in grids)
    xs, ys = sorted({r[a] for r in rows}), sorted({r[b] for r in rows})
    grid = np.full((len(ys), len(xs)), np.nan)
    marks = {"diverged": ("xx", "diverged"), "invalid": ("//", "invalid (not run)")}
    fig = _figure(figsize=(6, 4.8))
    ax = fig.subplots()
    used = set()
    for r in rows:
        cell = (xs.index(r[a]), ys.index(r[b]))
        if r["status"] == "ok":
            grid[cell[1], cell[0]] = worst_rmse_on(spec, r)
        else:
            used.add(r["status"])
            ax.add_patch(Rectangle((cell[0] - 0.5, cell[1] - 0.5), 1, 1, facecolor="white", edgecolor="0.2",
                                   hatch=marks[r["status"]][0], lw=0, label=marks[r["status"]][1]))
    im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis", zorder=0,
                   extent=(-0.5, len(xs) - 0.5, -0.5, len(ys) - 0.5))
    ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
    ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
    ax.set_xlabel(_axis_label(grids[0].key, a))
    ax.set_ylabel(_axis_label(grids[1].key, b))
    fig.colorbar(im, label=f"max {RMSE_ON} [rad]")
    if used:
        ax.legend(handles=[Patch(facecolor="white", edgecolor="0.2", hatch=marks[s][0], label=marks[s][1])
                           for s in marks if s in used], loc="upper center", bbox_to_anchor=(0.5, -0.14),
                  ncol=2, fontsize=8)
    return fig
