"""Figures in the paper's layout (Figs 3-11). Needs the optional extra exogen[plot] (matplotlib)."""
INSTALL_HINT = "plots need matplotlib: pip install 'exogen[plot]' (or pip install matplotlib)"


def available():
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def figures(result):
    """{file name: matplotlib Figure}: angles vs reference, torques, disturbance vs estimate, velocities."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    t, name = result.t, result.scenario.name
    figs = {}

    joints = result.tau.shape[1]

    def pair(title, ylabel):
        """One panel per joint (a pair on the paper's leg)."""
        fig = Figure(figsize=(8, 2.75 * joints), dpi=80, layout="constrained")
        axes = fig.subplots(joints, 1, sharex=True)
        fig.suptitle(f"{name}: {title}")
        for i, ax in enumerate(axes):
            ax.set_ylabel(ylabel.format(i + 1))
            ax.grid(alpha=0.3)
        axes[-1].set_xlabel("t [s]")
        return fig, axes

    fig, axes = pair("joint angles and references", "q{} [rad]")
    for i, ax in enumerate(axes):
        ax.plot(t, result.x_ref[:, 2 * i], "k--", lw=1, label="reference")
        ax.plot(t, result.x[:, 2 * i], lw=1.2, label="q")
        if result.xhat is not None:
            ax.plot(t, result.xhat[:, 2 * i], ":", lw=1, label="HGO estimate")
        ax.legend(loc="upper right", fontsize=8)
    figs["angles.png"] = fig

    fig, axes = pair("control torques", "tau{} [N m]")
    for i, ax in enumerate(axes):
        ax.plot(t, result.tau[:, i], lw=1.2)
    figs["torques.png"] = fig

    if result.tauhat_d is not None:
        fig, axes = pair("disturbance torque and its estimate", "tau_d{} [N m]")
        for i, ax in enumerate(axes):
            ax.plot(t, result.tau_d[:, i], "k", lw=1.2, label="tau_d")
            ax.plot(t, result.tauhat_d[:, i], "--", lw=1.2, label="DO estimate M tauhat")
            ax.legend(loc="upper left", fontsize=8)
        figs["disturbance.png"] = fig

    if result.xhat is not None:
        fig, axes = pair("joint velocities and HGO estimates", "q{}dot [rad/s]")
        for i, ax in enumerate(axes):
            ax.plot(t, result.x[:, 2 * i + 1], "k", lw=1.2, label="velocity")
            ax.plot(t, result.xhat[:, 2 * i + 1], "--", lw=1.2, label="HGO estimate")
            ax.legend(loc="upper right", fontsize=8)
        figs["velocity.png"] = fig
    return figs


def sweep_figures(result, spec):
    """{file name: Figure}: histograms of the tracking RMSE after t_on; a heatmap for a 2-D grid."""
    import matplotlib
    matplotlib.use("Agg")
    import numpy as np
    from matplotlib.figure import Figure

    ok = [r for r in result.rows if r["status"] == "ok"]
    figs = {}
    fig = Figure(figsize=(8, 3.5), dpi=80, layout="constrained")
    axes = fig.subplots(1, 2)
    for j, ax in enumerate(axes, start=1):
        ax.hist([r[f"rmse_on{j}"] for r in ok], bins=40)
        ax.set_xlabel(f"tracking RMSE after t_on, joint {j} [rad]")
        ax.set_ylabel("runs")
    fig.suptitle(f"{spec.name}: {len(ok)} runs")
    figs["histograms.png"] = fig
    grids = [v for v in spec.vary if v.dist == "grid"]
    if len(grids) == 1 and len(spec.vary) == 1 and spec.samples == 1 and ok:
        col = [k for k in ok[0] if k.startswith(grids[0].key)][0]
        xs = [r[col] for r in ok]
        fig = Figure(figsize=(6, 3.8), dpi=80, layout="constrained")
        ax = fig.subplots()
        for j in (1, 2):
            ax.plot(xs, [r[f"rmse_on{j}"] for r in ok], "o-", label=f"joint {j}")
        ax.set_xlabel(grids[0].key + (" (factor on the base)" if grids[0].scale == "relative" else ""))
        ax.set_ylabel("tracking RMSE after t_on [rad]")
        ax.grid(alpha=0.3)
        ax.legend()
        fig.suptitle(spec.name)
        figs["sweep.png"] = fig
    if len(grids) == 2 and spec.samples == 1:
        a, b = grids
        cols = [k for k in ok[0] if k.startswith(a.key)][:1] + [k for k in ok[0] if k.startswith(b.key)][:1]
        xs, ys = sorted({r[cols[0]] for r in ok}), sorted({r[cols[1]] for r in ok})
        grid = np.full((len(ys), len(xs)), np.nan)
        for r in ok:
            grid[ys.index(r[cols[1]]), xs.index(r[cols[0]])] = max(r["rmse_on1"], r["rmse_on2"])
        fig = Figure(figsize=(6, 4.5), dpi=80, layout="constrained")
        ax = fig.subplots()
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis",
                       extent=(-0.5, len(xs) - 0.5, -0.5, len(ys) - 0.5))
        ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
        ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
        ax.set_xlabel(cols[0])
        ax.set_ylabel(cols[1])
        fig.colorbar(im, label="max tracking RMSE after t_on [rad]")
        figs["heatmap.png"] = fig
    return figs
