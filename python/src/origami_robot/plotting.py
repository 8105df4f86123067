"""One figure of a run: the path of G, the wheel radii, the SMA temperatures, the currents."""

from pathlib import Path

import numpy as np

# (panel title, y label, [(column, legend)]); x is time except for the path.
PANELS = (
    ("wheel radii", "R [mm]", (("R_A", "R_A"), ("R_B", "R_B"))),
    ("SMA temperatures", "T [K]", (("T_A", "T_A"), ("T_B", "T_B"))),
    ("heating currents", "I [A]", (("I_A", "I_A"), ("I_B", "I_B"))),
)
SCALE = {"R_A": 1e3, "R_B": 1e3}  # m -> mm


def column(result, name: str):
    """The column `name` of a structured array, or of a component (`robot.R_A`); None if absent."""
    names = result.dtype.names
    if name in names:
        return np.asarray(result[name], dtype=float)
    for n in names:
        if n.endswith("." + name):
            return np.asarray(result[n], dtype=float)
    return None


def plot(result, path, title: str | None = None) -> Path:
    """Draw `result` (a structured array from `simulate_system` or fmpy's `simulate_fmu`, with
    a `time` column) to `path` (PNG, or any format matplotlib writes, by its suffix): the path
    of G in the plane, and against time the radii, temperatures and currents it has. Returns
    the path written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if result.dtype.names is None or "time" not in result.dtype.names:
        raise ValueError("plot needs a structured array with a 'time' column (from simulate_system or fmpy)")
    t = np.asarray(result["time"], dtype=float)
    x, y = column(result, "x_G"), column(result, "y_G")
    panels = [(title_, label, [(column(result, c), leg, SCALE.get(c, 1.0)) for c, leg in cols])
              for title_, label, cols in PANELS]
    panels = [(a, b, [s for s in series if s[0] is not None]) for a, b, series in panels]
    panels = [p for p in panels if p[2]]
    if x is None and not panels:
        raise ValueError(f"nothing to plot: no x_G, y_G, R_*, T_* or I_* among {result.dtype.names}")
    n = len(panels) + (x is not None and y is not None)
    rows = 1 if n <= 3 else 2
    cols = -(-n // rows)
    fig, grid = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.8 * rows), squeeze=False)
    axes = list(grid.flat)
    for ax in axes[n:]:
        ax.remove()
    axes = axes[:n]
    if x is not None and y is not None:
        ax = axes.pop(0)
        ax.plot(x, y, color="tab:blue")
        ax.plot(x[:1], y[:1], "o", color="tab:green", label="start")
        ax.plot(x[-1:], y[-1:], "s", color="tab:red", label="end")
        ax.set_xlabel("x_G [m]")
        ax.set_ylabel("y_G [m]")
        ax.set_title("path of G")
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(loc="best", fontsize="small")
    for ax, (title_, label, series) in zip(axes, panels):
        for values, legend, scale in series:
            ax.plot(t, values * scale, label=legend)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(label)
        ax.set_title(title_)
        ax.legend(loc="best", fontsize="small")
    for ax in fig.axes:
        ax.grid(True, alpha=0.3)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
