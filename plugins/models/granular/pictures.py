"""The granular model's picture: the coarse-grained density beside the grains it comes from
(Figures 3–6 of the paper), grains.png of a run, a study's snapshots of a granular case, and the
micro half of the macro–micro snapshots (the ``macro-micro`` metric draws it beside another model's
density). Public: the metric imports :func:`plot_grains`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from schemelab import rundir
from schemelab.grid import Grid
from schemelab.plot import OVERSHOOT, bar_beside, choose_outputs, density_map, extent, panels, plt

MAX_ROWS = 6  # rows of density beside grains, when the times are not given


def plot_grains(grid: Grid, times, density, positions, velocities, radius: float, path, wanted=None,
                title: str = "", density_label: str = "coarse-grained density", group=None) -> Path:
    """The coarse-grained density beside the grains it comes from (Figures 3–6 of the paper).

    2D: one row per chosen output, the density on the left and the discs on the right (drawn to
    scale, coloured by speed on one scale for every row). 1D: the density profiles on the left and
    a space–time diagram of the rods on the right (each output's rods as segments at height t).
    ``positions`` and ``velocities`` are (n_out, N, d); ``density`` (n_out, *grid.shape) may be another
    model's (the macro–micro comparison), at the same output times. ``group`` (N,): colour the 2D
    discs by group (one colour per group) instead of by speed.
    """
    from matplotlib.collections import EllipseCollection, LineCollection
    from matplotlib.colors import ListedColormap

    path = Path(path)
    chosen = choose_outputs(times, wanted, MAX_ROWS)
    times = np.asarray(times)
    if grid.dim == 1:
        fig, (ax_rho, ax_rods) = plt.subplots(1, 2, figsize=(12, 4.8), layout="constrained")
        colours = plt.cm.viridis(np.linspace(0, 1, len(chosen)))
        for k, colour in zip(chosen, colours):
            ax_rho.plot(grid.axes[0], density[k], color=colour, label=f"t = {times[k]:.3g}")
        ax_rho.axhline(1.0, color="grey", lw=0.8, ls="--")
        ax_rho.set_ylim(0, max(1.05, float(density[chosen].max()) * 1.02))
        ax_rho.set(xlabel="x", ylabel=density_label)
        ax_rho.legend(fontsize="small", ncol=2)
        x = positions[..., 0]
        segments = np.stack([np.stack([x - radius, x + radius], axis=-1),
                             np.broadcast_to(times[:, None, None], x.shape + (2,))], axis=-1).reshape(-1, 2, 2)
        u = velocities[..., 0].ravel()
        fastest = float(np.abs(u).max()) or 1.0
        rods = LineCollection(segments, array=u, cmap="coolwarm", norm=plt.Normalize(-fastest, fastest),
                              linewidths=2)
        ax_rods.add_collection(rods)
        ax_rods.set(xlim=(grid.lower[0], grid.upper[0]), ylim=(times[0], times[-1] + 1e-12), xlabel="x",
                    ylabel="t", title="rods (space–time)")
        fig.colorbar(rods, ax=ax_rods, label="velocity u")
    else:
        rows = len(chosen)
        fig, axes = panels(grid, rows, 2, gap=2.0, right=1.4)
        ticks = None
        if group is None:
            values, cmap = np.linalg.norm(velocities[chosen], axis=-1), "plasma"
            norm, label = plt.Normalize(0.0, float(values.max()) or 1.0), "grain speed |u|"
        else:
            groups = np.unique(group).astype(int)
            values = np.broadcast_to(np.searchsorted(groups, group), (len(chosen), group.size))
            cmap = ListedColormap([plt.cm.tab10(n % 10) for n in range(groups.size)])
            norm, label, ticks = plt.Normalize(-0.5, groups.size - 0.5), "group (granular.groups index)", groups
        for (ax_rho, ax_grains), k, s in zip(axes, chosen, values):
            image = ax_rho.imshow(density[k].T, origin="lower", extent=extent(grid), vmin=0, vmax=OVERSHOOT,
                                  cmap=density_map(), interpolation="nearest")
            ax_rho.set_title(f"t = {times[k]:.3g}: {density_label}", fontsize="small")
            discs = EllipseCollection(2 * radius, 2 * radius, 0.0, units="xy", offsets=positions[k],
                                      offset_transform=ax_grains.transData, array=s, cmap=cmap, norm=norm)
            ax_grains.add_collection(discs)
            ax_grains.set(xlim=(grid.lower[0], grid.upper[0]), ylim=(grid.lower[1], grid.upper[1]), aspect="equal")
            ax_grains.set_title(f"t = {times[k]:.3g}: {positions.shape[1]} grains", fontsize="small")
            for ax in (ax_rho, ax_grains):
                ax.set(xlabel="x", ylabel="y")
        bar_beside(fig, axes[:, 0], image, extend="max", label="density; red: > 1")
        bar = bar_beside(fig, axes[:, 1], discs, label=label)
        if ticks is not None:
            bar.set_ticks(range(ticks.size), labels=[str(n) for n in ticks])
    fig.suptitle(title or "coarse-grained density and grains")
    fig.savefig(rundir.target(path), dpi=100)
    plt.close(fig)
    return path
