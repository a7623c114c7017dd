"""The picture a run leaves behind: density snapshots (1D profiles, 2D images on a shared scale)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from .runner import Result


def plot_density(result: Result, path) -> Path:
    """Write density snapshots at the output times to ``path`` (PNG)."""
    path = Path(path)
    grid = result.grid
    if grid.dim == 1:
        fig, (ax_rho, ax_u) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, layout="constrained")
        x = grid.axes[0]
        colours = plt.cm.viridis(np.linspace(0, 1, len(result.times)))
        for t, rho, E, colour in zip(result.times, result.density, result.momentum[..., 0], colours):
            ax_rho.plot(x, rho, color=colour, label=f"t = {t:.3g}")
            u = np.where(rho > 1e-8, E / np.where(rho > 0, rho, 1), np.nan)
            ax_u.plot(x, u, color=colour)
        ax_rho.set_ylabel("density ρ")
        ax_u.set_ylabel("velocity u (ρ > 1e-8)")
        ax_u.set_xlabel("x")
        ax_rho.legend(fontsize="small", ncol=2)
    else:
        density = result.density if grid.dim == 2 else result.density.sum(axis=-1) / result.density.shape[-1]
        n = len(result.times)
        cols = min(n, 4)
        rows = -(-n // cols)
        fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols + 1, 3.2 * rows), squeeze=False,
                                 layout="constrained")
        extent = (grid.lower[0], grid.upper[0], grid.lower[1], grid.upper[1])
        vmax = max(1.0, float(density.max()))
        for ax, t, rho in zip(axes.flat, result.times, density):
            image = ax.imshow(rho.T, origin="lower", extent=extent, vmin=0, vmax=vmax, cmap="viridis")
            ax.set_title(f"t = {t:.3g}")
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        fig.colorbar(image, ax=axes, shrink=0.8, label="density ρ" + (" (z-average)" if grid.dim == 3 else ""))
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
