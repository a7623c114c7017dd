"""Pictures of a run: density snapshots, the impulse pressure, diagnostics over time, animations.

1D runs are drawn as profiles (density and velocity), 2D runs as images with the velocity field
drawn over them (3D: averaged over z). Densities are drawn on the fixed scale [0, 1]: values above
1 + 1e-9 (an overshoot of the constraint ρ ≤ 1) show in red, beyond the colour bar's end, instead
of silently rescaling the picture. ``schemelab plot DIR`` draws everything from a run's output
directory; ``schemelab run`` leaves density.png behind.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from . import rundir
from .grid import Grid

MAX_FRAMES = 120
MAX_SNAPSHOTS = 12
OVERSHOOT = 1 + 1e-9  # densities above this are drawn as an overshoot
QUIVER_ARROWS = 18  # arrows per axis at most
PANEL_WIDTH = 3.2  # inches, of each map of a 2D domain
PANEL_GAP = 0.85  # inches between two maps: the tick labels and the axis label of the next, or a title


def _velocity(rho, momentum):
    return np.where(rho > 1e-8, momentum / np.where(rho > 0, rho, 1), np.nan)


def _images(grid: Grid, field: np.ndarray) -> np.ndarray:
    """(n, nx, ny, ...) images: 2D as is, 3D averaged over z."""
    return field if grid.dim == 2 else field.mean(axis=3)


def density_map():
    return plt.get_cmap("viridis").with_extremes(over="red")


def choose_outputs(times: np.ndarray, wanted=None, most: int = MAX_SNAPSHOTS) -> np.ndarray:
    """Indices of the outputs to draw: the nearest output to each of the ``wanted`` times, or at most
    ``most`` evenly spread. A wanted time with no output within half an output interval is a warning."""
    times = np.asarray(times, dtype=float)
    if wanted is None:
        return np.unique(np.linspace(0, len(times) - 1, min(len(times), most)).round().astype(int))
    wanted = np.asarray(wanted, dtype=float)
    chosen = np.abs(times[None, :] - wanted[:, None]).argmin(axis=1)
    spacing = np.diff(times).max(initial=0.0)
    for t, k in zip(wanted, chosen):
        if abs(times[k] - t) > 0.5 * spacing + 1e-12:
            warnings.warn(f"no output near t = {t:g}: drawing t = {times[k]:g} (outputs from {times[0]:g} to "
                          f"{times[-1]:g}; set time.output_every so that the times you want are outputs)",
                          stacklevel=2)
    return np.unique(chosen)


def extent(grid):
    return (grid.lower[0], grid.upper[0], grid.lower[1], grid.upper[1])


def panels(grid: Grid, rows: int, cols: int, gap: float = PANEL_GAP, right: float = PANEL_GAP):
    """A figure of rows × cols maps of the domain, PANEL_WIDTH inches wide and as tall as the domain's
    aspect makes them, ``gap`` inches apart across and PANEL_GAP down, with ``right`` inches on the
    right for a colour bar. A fixed geometry instead of constrained layout, whose measuring of every
    tick label took 2.7 of the 4.3 s that Example 2's ten snapshots took to draw."""
    width = PANEL_WIDTH
    height = float(np.clip(width * (grid.upper[1] - grid.lower[1]) / (grid.upper[0] - grid.lower[0]),
                           0.5 * width, 1.5 * width))
    left, bottom, top = 0.75, 0.55, 0.8
    fig_width = left + cols * width + (cols - 1) * gap + right
    fig_height = bottom + rows * height + (rows - 1) * PANEL_GAP + top
    fig = plt.figure(figsize=(fig_width, fig_height))
    cells = fig.add_gridspec(rows, cols, left=left / fig_width, right=1 - right / fig_width, bottom=bottom / fig_height,
                             top=1 - top / fig_height, wspace=gap / width, hspace=PANEL_GAP / height)
    return fig, np.array([[fig.add_subplot(cells[i, j]) for j in range(cols)] for i in range(rows)])


def bar_beside(fig, axes, mappable, **kwargs):
    """A colour bar 0.15 inch right of the column ``axes`` (top to bottom), 0.2 inch wide."""
    top, bottom = axes[0].get_position(), axes[-1].get_position()
    fig_width = fig.get_figwidth()
    height = 0.8 * (top.y1 - bottom.y0)
    bar = fig.add_axes((top.x1 + 0.15 / fig_width, bottom.y0 + 0.1 * (top.y1 - bottom.y0), 0.2 / fig_width, height))
    return fig.colorbar(mappable, cax=bar, **kwargs)


def _quiver(ax, grid, rho, momentum):
    """The velocity where ρ > 0.05, on a grid of at most QUIVER_ARROWS² arrows. The arrow of the 90th
    percentile speed is 1.5 arrow spacings long; faster ones (dust) are clipped at 3 times that."""
    stride = max(1, int(np.ceil(max(grid.shape[:2]) / QUIVER_ARROWS)))
    centres = grid.centres if grid.dim == 2 else grid.centres[:, :, 0, :]
    x, y = centres[::stride, ::stride, 0], centres[::stride, ::stride, 1]
    r = rho[::stride, ::stride]
    u = _velocity(r[..., None], momentum[::stride, ::stride, :2])
    shown = (r > 0.05) & np.all(np.isfinite(u), axis=-1)
    speed = np.linalg.norm(u[shown], axis=1)
    if not shown.any() or speed.max() == 0:
        return
    reference = float(np.percentile(speed, 90)) or float(speed.max())
    arrows = u[shown] * np.minimum(1.0, 3 * reference / np.maximum(speed, 1e-300))[:, None]
    ax.quiver(x[shown], y[shown], arrows[:, 0], arrows[:, 1], color="white", alpha=0.8, angles="xy",
              scale_units="xy", scale=reference / (1.5 * stride * grid.h), width=0.004)


def plot_snapshots(grid: Grid, times, density, momentum, path, wanted=None, title: str = "") -> Path:
    """Density snapshots (with the velocity) at the outputs nearest to ``wanted`` times, or at most 12.

    Arrays have the grid's shape after axis 0 (``momentum``: one more axis, the components).
    """
    path = Path(path)
    chosen = choose_outputs(times, wanted)
    times, density, momentum = np.asarray(times)[chosen], density[chosen], momentum[chosen]
    if grid.dim == 1:
        fig, (ax_rho, ax_u) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, layout="constrained")
        x = grid.axes[0]
        colours = plt.cm.viridis(np.linspace(0, 1, len(times)))
        for t, rho, E, colour in zip(times, density, momentum[..., 0], colours):
            ax_rho.plot(x, rho, color=colour, label=f"t = {t:.3g}")
            ax_u.plot(x, _velocity(rho, E), color=colour)
        ax_rho.axhline(1.0, color="grey", lw=0.8, ls="--")
        over = density.max() > OVERSHOOT
        ax_rho.set_ylim(0, max(1.05, float(density.max()) * 1.02))
        ax_rho.set_ylabel("density ρ" + (" (exceeds 1!)" if over else ""))
        ax_u.set_ylabel("velocity u (where ρ > 1e-8)")
        ax_u.set_xlabel("x")
        ax_rho.legend(fontsize="small", ncol=2)
        fig.suptitle(title or "density and velocity")
    else:
        images, flows = _images(grid, density), _images(grid, momentum)
        n = len(times)
        cols = min(n, 4)
        rows = -(-n // cols)
        fig, axes = panels(grid, rows, cols, right=1.4)
        for ax, t, rho, flow in zip(axes.flat, times, images, flows):
            image = ax.imshow(rho.T, origin="lower", extent=extent(grid), vmin=0, vmax=OVERSHOOT,
                              cmap=density_map(), interpolation="nearest")
            _quiver(ax, grid, rho, flow)
            ax.set_title(f"t = {t:.3g}" + (f", max ρ = {rho.max():.6g}" if rho.max() > OVERSHOOT else ""))
            ax.set_xlabel("x")
            ax.set_ylabel("y")
        for ax in list(axes.flat)[n:]:
            ax.axis("off")
        bar_beside(fig, axes[:, -1], image, extend="max",
                    label="density ρ" + (" (z-average)" if grid.dim == 3 else "") + "; red: ρ > 1")
        fig.suptitle(title or "density (arrows: velocity where ρ > 0.05)")
    fig.savefig(rundir.target(path), dpi=100)
    plt.close(fig)
    return path


def plot_density(result, path, wanted=None) -> Path:
    """Snapshots of a :class:`~schemelab.runner.Result`."""
    return plot_snapshots(result.grid, result.times, result.density, result.momentum, path, wanted)


def plot_pressure(grid: Grid, times, pressure, tau: float, stride: int, path, window=None) -> Path:
    """The impulse pressure P = Σ π/τ over the outputs in ``window`` = (t0, t1) (default: the whole run).

    The scheme's impulse π (r = Id + ∇π, a length²) is τ times a pressure; summed over every step of a
    collision it is the impulse pressure of Figure 1. Only output records are summed: the title says
    whether that is every step (``time.output_every`` = τ) or every ``stride``-th one.
    """
    path = Path(path)
    times = np.asarray(times, dtype=float)
    t0, t1 = window if window is not None else (times[0], times[-1])
    inside = (times >= t0 - 1e-12) & (times <= t1 + 1e-12)
    total = pressure[inside].sum(axis=0) / tau
    what = "every step" if stride == 1 else f"one step in {stride}: set time.output_every = τ for the impulse"
    fig, ax = plt.subplots(figsize=(7, 4.5) if grid.dim == 1 else (6, 5), layout="constrained")
    if grid.dim == 1:
        ax.plot(grid.axes[0], total)
        ax.set_xlabel("x")
        ax.set_ylabel("Σ π / τ")
    else:
        image = ax.imshow(_images(grid, total[None])[0].T, origin="lower", extent=extent(grid), cmap="magma")
        fig.colorbar(image, ax=ax, shrink=0.8, label="Σ π / τ")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
    ax.set_title(f"impulse pressure summed over t in [{t0:g}, {t1:g}] ({int(inside.sum())} outputs, {what})",
                 fontsize="small")
    fig.savefig(rundir.target(path), dpi=100)
    plt.close(fig)
    return path


def plot_diagnostics(diagnostics: dict[str, np.ndarray], path, title: str = "") -> Path:
    """Mass drift, momentum, kinetic energy, max density, its overshoot and step timings against t."""
    path = Path(path)
    t = np.asarray(diagnostics["t"], dtype=float)
    fig, axes = plt.subplots(6, 1, figsize=(8, 12.5), sharex=True, layout="constrained")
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
    max_density = np.asarray(diagnostics["max_density"], dtype=float)
    axes[3].plot(t, max_density)
    axes[3].axhline(1.0, color="grey", lw=0.8, ls="--")
    axes[3].set_ylim(0, max(1.05, float(max_density.max()) * 1.02))
    axes[3].set_ylabel("max density")
    axes[4].plot(t, np.maximum(max_density - 1.0, 1e-17))
    axes[4].axhline(OVERSHOOT - 1, color="red", lw=0.8, ls="--", label="tolerance 1e-9")
    axes[4].set_yscale("log")
    axes[4].set_ylabel("max(ρ) − 1 (overshoot)")
    axes[4].legend(fontsize="small")
    timed = [k for k in diagnostics if k.startswith("time_")]
    for key in timed:
        axes[5].plot(t[1:], np.asarray(diagnostics[key][1:], dtype=float) + 1e-7, label=key[5:])
    if timed:
        axes[5].set_yscale("log")
        axes[5].legend(fontsize="small")
    axes[5].set_ylabel("wall time per step (s)")
    axes[5].set_xlabel("t")
    fig.suptitle(title or "diagnostics per step")
    fig.savefig(rundir.target(path), dpi=100)
    plt.close(fig)
    return path


def _frames(grid: Grid, times, density, frames):
    """RGB frames (H, W, 3) of the density at the chosen outputs, drawn by blitting: the figure is laid
    out and drawn once, then each frame restores that background and redraws only the data and title
    (about 5 ms a frame, where a full redraw takes 120 ms)."""
    fig, ax = plt.subplots(figsize=(6, 4.5) if grid.dim == 1 else (5.5, 5), dpi=80)
    if grid.dim == 1:
        (artist,) = ax.plot(grid.axes[0], density[0], animated=True)
        ax.axhline(1.0, color="grey", lw=0.8, ls="--")
        ax.set_ylim(0, max(1.05, float(density.max()) * 1.05))
        ax.set_xlim(grid.lower[0], grid.upper[0])
        ax.set_xlabel("x")
        ax.set_ylabel("density ρ")
        data = density

        def update(values):
            artist.set_ydata(values)
    else:
        data = _images(grid, density)
        artist = ax.imshow(data[0].T, origin="lower", extent=extent(grid), vmin=0, vmax=OVERSHOOT,
                           cmap=density_map(), interpolation="nearest", animated=True)
        fig.colorbar(artist, ax=ax, shrink=0.8, extend="max", label="density ρ; red: ρ > 1")
        ax.set_xlabel("x")
        ax.set_ylabel("y")

        def update(values):
            artist.set_data(values.T)
    title = ax.set_title(" ", animated=True)
    fig.tight_layout()
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    for k in frames:
        canvas.restore_region(background)
        update(data[k])
        title.set_text(f"t = {times[k]:.4g}")
        ax.draw_artist(artist)
        ax.draw_artist(title)
        yield np.asarray(canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)


def animate_density(grid: Grid, times, density, path, fps: int = 10) -> Path:
    """An animation of the density (at most 120 frames evenly chosen among the outputs): a GIF (Pillow),
    or an MP4 when ``path`` ends in .mp4 (H.264 by the ffmpeg that the imageio-ffmpeg package ships)."""
    from PIL import Image

    path = Path(path)
    frames = np.unique(np.linspace(0, len(times) - 1, min(len(times), MAX_FRAMES)).round().astype(int))
    pictures = _frames(grid, times, density, frames)
    if path.suffix == ".mp4":
        try:
            import imageio_ffmpeg
        except ImportError:
            from .errors import ConfigError

            raise ConfigError(("--mp4", "needs ffmpeg from the imageio-ffmpeg package: pip install "
                                        "'schemelab[video]'")) from None
        first = next(pictures)
        height, width = (first.shape[0] // 2) * 2, (first.shape[1] // 2) * 2  # H.264 wants even sizes
        writer = imageio_ffmpeg.write_frames(str(rundir.target(path)), (width, height), fps=fps, codec="libx264",
                                             pix_fmt_out="yuv420p", macro_block_size=1, quality=7)
        writer.send(None)
        for picture in (first, *pictures):
            writer.send(np.ascontiguousarray(picture[:height, :width]))
        writer.close()
    else:
        images = [Image.fromarray(picture).quantize(colors=128, method=Image.Quantize.MEDIANCUT)
                  for picture in pictures]
        images[0].save(rundir.target(path), save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0)
    return path


def plot_run(directory, wanted=None, gif: bool = True, mp4: bool = False, pressure_window=None,
             **style) -> list[Path]:
    """density.png, pressure.png, diagnostics.png, the model's own picture if it has one
    (:meth:`schemelab.model.Model.draw`, with ``style``) and (optionally) density.gif / density.mp4 of
    a run."""
    from .metrics import CaseOutputs

    run = CaseOutputs(Path(directory))
    grid, (times, density, momentum) = run.grid, run.fields
    density = density.reshape((len(times), *grid.shape))
    momentum = momentum.reshape((len(times), *grid.shape, grid.dim))
    pressure = run.pressure.reshape((len(times), *grid.shape))
    time = run.config["time"]
    stride = max(1, round(time["output_every"] / time["tau"]))
    model = run.model
    name = f"{model.name} run {run.directory.name}"
    paths = [plot_snapshots(grid, times, density, momentum, run.directory / "density.png", wanted,
                            title=f"{name}: density"),
             plot_pressure(grid, times, pressure, time["tau"], stride, run.directory / "pressure.png",
                           pressure_window),
             plot_diagnostics(run.diagnostics, run.directory / "diagnostics.png", title=f"{name}: diagnostics")]
    if model.picture:
        paths.append(model.draw(grid, times, density, run.outputs, run.config, run.directory / model.picture,
                                wanted, title=name, **style))
    if gif:
        paths.append(animate_density(grid, times, density, run.directory / "density.gif"))
    if mp4:
        paths.append(animate_density(grid, times, density, run.directory / "density.mp4"))
    return paths
