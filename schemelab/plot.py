"""Pictures of a run: density snapshots, diagnostics over time, and an animation of the density.

1D runs are drawn as profiles (density and velocity) over time, 2D runs as images on a shared
colour scale (3D: averaged over z). ``schemelab plot DIR`` draws all three from a run's output
directory; ``schemelab run`` leaves density.png behind.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.animation import FuncAnimation, PillowWriter

from .grid import Grid

MAX_FRAMES = 200
MAX_SNAPSHOTS = 12


def _velocity(rho, momentum):
    return np.where(rho > 1e-8, momentum / np.where(rho > 0, rho, 1), np.nan)


def _images(grid: Grid, density: np.ndarray) -> np.ndarray:
    """(n, nx, ny) images of the density: 2D as is, 3D averaged over z."""
    return density if grid.dim == 2 else density.mean(axis=-1)


def plot_snapshots(grid: Grid, times, density, momentum, path) -> Path:
    """Density snapshots at (at most 12 of) the output times; arrays have the grid's shape after axis 0."""
    path = Path(path)
    chosen = np.unique(np.linspace(0, len(times) - 1, min(len(times), MAX_SNAPSHOTS)).round().astype(int))
    times, density, momentum = np.asarray(times)[chosen], density[chosen], momentum[chosen]
    if grid.dim == 1:
        fig, (ax_rho, ax_u) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, layout="constrained")
        x = grid.axes[0]
        colours = plt.cm.viridis(np.linspace(0, 1, len(times)))
        for t, rho, E, colour in zip(times, density, momentum[..., 0], colours):
            ax_rho.plot(x, rho, color=colour, label=f"t = {t:.3g}")
            ax_u.plot(x, _velocity(rho, E), color=colour)
        ax_rho.set_ylabel("density ρ")
        ax_u.set_ylabel("velocity u (ρ > 1e-8)")
        ax_u.set_xlabel("x")
        ax_rho.legend(fontsize="small", ncol=2)
    else:
        images = _images(grid, density)
        n = len(times)
        cols = min(n, 4)
        rows = -(-n // cols)
        fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols + 1, 3.2 * rows), squeeze=False,
                                 layout="constrained")
        extent = (grid.lower[0], grid.upper[0], grid.lower[1], grid.upper[1])
        vmax = max(1.0, float(images.max()))
        for ax, t, rho in zip(axes.flat, times, images):
            image = ax.imshow(rho.T, origin="lower", extent=extent, vmin=0, vmax=vmax, cmap="viridis")
            ax.set_title(f"t = {t:.3g}")
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        fig.colorbar(image, ax=axes, shrink=0.8, label="density ρ" + (" (z-average)" if grid.dim == 3 else ""))
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot_density(result, path) -> Path:
    """Snapshots of a :class:`~schemelab.runner.Result`."""
    return plot_snapshots(result.grid, result.times, result.density, result.momentum, path)


def plot_diagnostics(diagnostics: dict[str, np.ndarray], path) -> Path:
    """Mass drift, momentum, kinetic energy, max density and step timings against t."""
    path = Path(path)
    t = np.asarray(diagnostics["t"], dtype=float)
    fig, axes = plt.subplots(5, 1, figsize=(8, 11), sharex=True, layout="constrained")
    mass = np.asarray(diagnostics["mass"], dtype=float)
    axes[0].plot(t, np.abs(mass - mass[0]) / mass[0] + 1e-17)
    axes[0].set_yscale("log")
    axes[0].set_ylabel("|mass - mass₀| / mass₀")
    for key in (k for k in diagnostics if k.startswith("momentum_") and k != "momentum_drift"):
        axes[1].plot(t, diagnostics[key], label=key)
    axes[1].set_ylabel("momentum")
    axes[1].legend(fontsize="small")
    axes[2].plot(t, diagnostics["kinetic_energy"])
    axes[2].set_ylabel("kinetic energy")
    axes[3].plot(t, diagnostics["max_density"])
    axes[3].axhline(1.0, color="grey", lw=0.8, ls="--")
    axes[3].set_ylim(0, max(1.05, float(np.max(diagnostics["max_density"])) * 1.02))
    axes[3].set_ylabel("max density")
    timed = [k for k in diagnostics if k.startswith("time_")]
    for key in timed:
        axes[4].plot(t[1:], np.asarray(diagnostics[key][1:], dtype=float) + 1e-7, label=key[5:])
    if timed:
        axes[4].set_yscale("log")
        axes[4].legend(fontsize="small")
    axes[4].set_ylabel("wall time per step (s)")
    axes[4].set_xlabel("t")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def animate_density(grid: Grid, times, density, path, fps: int = 10) -> Path:
    """An animated GIF of the density (at most 200 frames, evenly chosen among the outputs)."""
    path = Path(path)
    frames = np.unique(np.linspace(0, len(times) - 1, min(len(times), MAX_FRAMES)).round().astype(int))
    fig, ax = plt.subplots(figsize=(6, 4.5) if grid.dim == 1 else (5.5, 5), layout="constrained")
    if grid.dim == 1:
        (line,) = ax.plot(grid.axes[0], density[0])
        ax.set_ylim(0, max(1.05, float(density.max()) * 1.05))
        ax.set_xlabel("x")
        ax.set_ylabel("density ρ")

        def draw(k):
            line.set_ydata(density[k])
            ax.set_title(f"t = {times[k]:.4g}")
            return (line,)
    else:
        images = _images(grid, density)
        extent = (grid.lower[0], grid.upper[0], grid.lower[1], grid.upper[1])
        image = ax.imshow(images[0].T, origin="lower", extent=extent, vmin=0, vmax=max(1.0, float(images.max())),
                          cmap="viridis")
        fig.colorbar(image, ax=ax, shrink=0.8, label="density ρ")

        def draw(k):
            image.set_data(images[k].T)
            ax.set_title(f"t = {times[k]:.4g}")
            return (image,)
    FuncAnimation(fig, draw, frames=frames, blit=False).save(path, writer=PillowWriter(fps=fps))
    plt.close(fig)
    return path


def plot_run(directory) -> list[Path]:
    """density.png, diagnostics.png and density.gif for the run in ``directory``."""
    from .metrics import CaseOutputs

    run = CaseOutputs(Path(directory))
    grid, (times, density, momentum) = run.grid, run.fields
    density = density.reshape((len(times), *grid.shape))
    momentum = momentum.reshape((len(times), *grid.shape, grid.dim))
    return [plot_snapshots(grid, times, density, momentum, run.directory / "density.png"),
            plot_diagnostics(run.diagnostics, run.directory / "diagnostics.png"),
            animate_density(grid, times, density, run.directory / "density.gif")]
