"""Metric ``macro-micro``: the macroscopic density against the coarse-grained grains, over time.

The paper's validation (Figures 3–6): a macroscopic case of the study is compared with its
reference, a ``granular`` case on the same grid, at every output time the two have in common. The
densities are first averaged over blocks of ``block``^d cells (both alike): a cell of the paper's
grid holds about one disc, so the coarse-grained density of the grains is noise at the cell scale.

- ``l1``: ∫|ρ_macro − ρ_micro| (:func:`schemelab.distances.l1_between`, exact);
- ``w2``: the W2 distance of the two densities normalised to unit mass (exact in 1D, POT's emd in
  2D, on blocks of cells beyond ``max_cells`` occupied cells: ``w2_bound`` is the error bound);
- ``saturated_area_*``: the measure of {ρ ≥ ``saturated``} (cells times h^d); the coarse-grained
  fraction of grains fluctuates from cell to cell, so the threshold is below 1;
- ``kinetic_energy_*``: the macroscopic ½∫ρ|u|² and the grains' Σ ½ m|u_i|² (each case's own
  diagnostics, the exact value for the grains rather than that of their coarse-grained fields);
- ``com_u*_left_*``, ``com_u*_right_*``: the centre-of-mass velocity Σ ρu / Σ ρ of each cloud,
  the cells with centres left and right of x = ``split`` (the clouds merge: this is the velocity
  of what lies on each side, the same rule for both models).

The curves go to ``macro-micro.csv`` and ``macro-micro.png`` in the case's directory, and the
densities beside the grains at ``times`` to ``macro-micro-snapshots.png``; results.csv gets the
largest and the last L1 and W2, the last kinetic energies and saturated areas, and the largest
gap between the centre-of-mass velocities.

**The noise floor.** The grains are one sampling of the initial data: a ``reference`` that names
several granular cases (the same groups with other seeds, e.g. ``reference: {model: [micro,
micro-seed2, micro-seed3]}``) gives, besides the scores against the first one (the columns above):

- ``l1_floor_max``, ``w2_floor_max``: the largest, over the outputs, of the distance between two
  seeds' coarse-grained densities (every pair): how far two samplings of the same grains are, below
  which a difference between two macroscopic scores means nothing;
- ``l1_mean_max``, ``w2_mean_max`` (and ``@t`` of the last output): the distances to the seeds' mean
  coarse-grained density, which averages the sampling noise out (by convexity, at most the mean of
  the distances to the seeds: L1 exactly, W2 through W2², jointly convex);
- ``w2_seeds_min``/``_max``, ``l1_seeds_min``/``_max``: the range of the scores (``w2_max``, ``l1_max``)
  against each seed: a difference between two combinations smaller than these ranges is within the
  sampling noise.
"""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from schemelab import hookimpl
from schemelab.distances import block_means, l1_between, w2_between
from schemelab.grid import Grid
from schemelab.metrics import Metric, MetricError, time_label
from schemelab.output import write_atomic
from schemelab.options import in_closed_interval, option, positive
from schemelab_plugins.metrics.cloud_velocities import cloud_velocities

CURVES = "macro-micro.csv"
CURVES_PLOT = "macro-micro.png"
SNAPSHOTS = "macro-micro-snapshots.png"


def common_outputs(times_a, times_b) -> tuple[np.ndarray, np.ndarray]:
    """Indices (into a and into b) of the output times the two cases share (to 1e-9)."""
    times_a, times_b = np.asarray(times_a), np.asarray(times_b)
    k = np.clip(np.searchsorted(times_b, times_a), 0, times_b.size - 1)
    best = np.where(np.abs(times_b[np.maximum(k - 1, 0)] - times_a) < np.abs(times_b[k] - times_a),
                    np.maximum(k - 1, 0), k)
    same = np.abs(times_b[best] - times_a) <= 1e-9 * np.maximum(1.0, np.abs(times_a))
    return np.flatnonzero(same), best[same]


class MacroMicro(Metric):
    name = "macro-micro"
    revision = 1  # the clouds' velocities leave out the cells centred on the split line
    summary = ("L1 and W2 distances to a granular reference case over time, saturated areas, kinetic energies and "
               "centre-of-mass velocities of each cloud (curves in macro-micro.csv / .png)")
    needs_reference = True
    multiple_references = True

    @dataclass
    class Options:
        reference: str | dict = option("", "the granular case: its name, or parameter values (dotted keys); several "
                                           "cases (seeds) give the noise floor and the score against their mean")
        split: float = option(0.0, "x of the line between the two clouds (centre-of-mass velocities)")
        saturated: float = option(0.9, "density from which a cell counts in the saturated area",
                                  in_closed_interval(0.0, 1.0))
        times: list[float] = option([], "output times of macro-micro-snapshots.png (default: 6 evenly spread)")
        max_cells: int = option(3000, "2D W2: most occupied cells for the dense emd (beyond: blocks)", positive)
        block: int = option(1, "average both densities over blocks of block^d cells before comparing", positive)

    def reference(self):
        return self.options.reference

    def compute(self, case, references):
        references = references if isinstance(references, list) else [references]
        values = self._against(case, references[0])
        if len(references) > 1:
            values.update(self._floor(case, references, (values["l1_max"], values["w2_max"])))
        return values

    def _densities(self, case, reference):
        """Block means of the two cases' densities at their common outputs: ``(times, coarse grid,
        macro (n, cells), micro (n, cells), ia, ib)``."""
        (times_a, rho_a, _), (times_b, rho_b, _) = case.fields, reference.fields
        ia, ib = common_outputs(times_a, times_b)
        if ia.size == 0:
            raise MetricError("the two cases have no output time in common: give them the same time.output_every")
        grid, k = case.grid, self.options.block
        if reference.grid.shape != grid.shape or not np.allclose(reference.grid.lower, grid.lower):
            raise MetricError("the granular case has another grid: give both cases the same domain")
        coarse = Grid(grid.lower, grid.lower + k * grid.h * -(-np.array(grid.shape) // k), k * grid.h)
        macro = np.stack([block_means(grid, rho_a[i], k) for i in ia])
        micro = np.stack([block_means(grid, rho_b[j], k) for j in ib])
        return times_a[ia], coarse, macro, micro, ia, ib

    def _floor(self, case, references, first: tuple[float, float]) -> dict:
        """The grain-to-grain distances between the seeds and the scores against their mean density;
        ``first``: the largest L1 and W2 against the first seed, already computed by :meth:`_against`."""
        for reference in references:
            self._check(case, reference)
        sampled = [self._densities(case, reference) for reference in references]
        times = sampled[0][0]
        if any(s[0].size != times.size or np.any(s[0] != times) for s in sampled):
            raise MetricError("the granular cases have different output times: give them the same time.output_every")
        coarse, macro = sampled[0][1], sampled[0][2]
        micro = [s[3] for s in sampled]
        cap = self.options.max_cells

        def distances(a, b):
            return np.array([(l1_between(coarse, x, coarse, y), w2_between(coarse, x, coarse, y, cap)[0])
                             for x, y in zip(a, b)])

        floor = np.max([distances(micro[i], micro[j]) for i in range(len(micro)) for j in range(i)], axis=0)
        mean = distances(macro, np.mean(micro, axis=0))
        each = np.array([first, *(distances(macro, m).max(axis=0) for m in micro[1:])])  # (seeds, 2): each's largest
        last = time_label(float(times[-1]))
        return {"l1_floor_max": float(floor[:, 0].max()), "w2_floor_max": float(floor[:, 1].max()),
                "l1_mean_max": float(mean[:, 0].max()), "w2_mean_max": float(mean[:, 1].max()),
                f"l1_mean@{last}": float(mean[-1, 0]), f"w2_mean@{last}": float(mean[-1, 1]),
                "l1_seeds_min": float(each[:, 0].min()), "l1_seeds_max": float(each[:, 0].max()),
                "w2_seeds_min": float(each[:, 1].min()), "w2_seeds_max": float(each[:, 1].max()), "seeds": len(references)}

    @staticmethod
    def _check(case, reference):
        if reference.directory == case.directory:
            raise MetricError("this case is the reference itself")
        if reference.config.get("model") != "granular" or "positions" not in reference.outputs:
            raise MetricError(f"the reference case {reference.directory.name} is not a granular run")
        if case.config.get("model") == "granular":
            raise MetricError("this case is a granular run: macro-micro compares a macroscopic case with one")

    def _against(self, case, reference) -> dict:
        self._check(case, reference)
        opts = self.options
        (_, rho_a, m_a), (_, rho_b, m_b) = case.fields, reference.fields
        times, coarse, macro, micro, ia, ib = self._densities(case, reference)
        grid = case.grid
        curves = {"t": times}
        distances = [(l1_between(coarse, a, coarse, b), *w2_between(coarse, a, coarse, b, opts.max_cells))
                     for a, b in zip(macro, micro)]
        curves["l1"], curves["w2"], curves["w2_bound"] = (np.array(column) for column in zip(*distances))
        curves["saturated_area_macro"] = (macro >= opts.saturated).sum(axis=1) * coarse.cell_volume
        curves["saturated_area_micro"] = (micro >= opts.saturated).sum(axis=1) * coarse.cell_volume
        curves["kinetic_energy_macro"] = case.diagnostic_at("kinetic_energy", times)
        curves["kinetic_energy_micro"] = reference.diagnostic_at("granular_kinetic_energy", times)
        clouds = {"macro": cloud_velocities(grid, rho_a[ia], m_a[ia], opts.split),
                  "micro": cloud_velocities(grid, rho_b[ib], m_b[ib], opts.split)}
        axes = "xyz"[: grid.dim]
        for side in ("left", "right"):
            for n, axis in enumerate(axes):
                for model in ("macro", "micro"):
                    curves[f"com_u{axis}_{side}_{model}"] = clouds[model][side][:, n]
        self._write(case, reference, curves, ia, ib)
        gap = max(float(np.nanmax(np.abs(clouds["macro"][s] - clouds["micro"][s]), initial=0.0))
                  for s in ("left", "right"))
        last = time_label(float(times[-1]))
        return {"l1_max": float(curves["l1"].max()), "w2_max": float(curves["w2"].max()),
                f"l1@{last}": float(curves["l1"][-1]), f"w2@{last}": float(curves["w2"][-1]),
                f"kinetic_energy_macro@{last}": float(curves["kinetic_energy_macro"][-1]),
                f"kinetic_energy_micro@{last}": float(curves["kinetic_energy_micro"][-1]),
                f"saturated_area_macro@{last}": float(curves["saturated_area_macro"][-1]),
                f"saturated_area_micro@{last}": float(curves["saturated_area_micro"][-1]),
                "com_velocity_gap_max": gap, "outputs": int(times.size)}

    def _write(self, case, reference, curves: dict, ia, ib) -> None:
        from schemelab_plugins.models.granular.pictures import plot_grains

        text = io.StringIO()
        writer = csv.writer(text)
        writer.writerow(list(curves))
        writer.writerows(zip(*(np.asarray(c).tolist() for c in curves.values())))
        write_atomic(case.directory / CURVES, text.getvalue())
        plot_macro_micro_curves(curves, case.directory / CURVES_PLOT,
                                title=f"{case.directory.name} against {reference.directory.name}")
        grid = case.grid
        times, density = curves["t"], case.fields[1][ia]
        positions, velocities = reference.outputs["positions"][ib], reference.outputs["velocities"][ib]
        plot_grains(grid, times, density.reshape((len(times), *grid.shape)), positions, velocities,
                    reference.config["granular"]["radius"], case.directory / SNAPSHOTS,
                    self.options.times or None, title="macroscopic density (left) and grains (right)",
                    density_label="macroscopic density")


@hookimpl
def schemelab_register_metrics(register):
    register(MacroMicro)


def plot_macro_micro_curves(curves: dict[str, np.ndarray], path, title: str = "") -> Path:
    """The macro–micro comparison over time (see the ``macro-micro`` metric): distances, saturated areas,
    kinetic energies and the x-velocity of the centre of mass of each cloud."""
    import matplotlib.pyplot as plt

    from schemelab import rundir

    path = Path(path)
    t = curves["t"]
    fig, axes = plt.subplots(4, 1, figsize=(8, 11), sharex=True, layout="constrained")
    axes[0].plot(t, curves["l1"], label="L1")
    axes[0].plot(t, curves["w2"], label="W2")
    axes[0].set_ylabel("distance, macro to micro")
    panels = ((axes[1], "saturated_area", "saturated area"), (axes[2], "kinetic_energy", "kinetic energy"))
    for ax, key, label in panels:
        for model, style in (("macro", "-"), ("micro", "--")):
            ax.plot(t, curves[f"{key}_{model}"], style, label=model)
        ax.set_ylabel(label)
    for side, colour in (("left", "C0"), ("right", "C1")):
        for model, style in (("macro", "-"), ("micro", "--")):
            axes[3].plot(t, curves[f"com_ux_{side}_{model}"], style, color=colour, label=f"{side} cloud, {model}")
    axes[3].set_ylabel("centre-of-mass velocity (x)")
    axes[3].set_xlabel("t")
    for ax in axes:
        ax.legend(fontsize="small")
        ax.grid(True, alpha=0.3)
    fig.suptitle(title or "macroscopic scheme against the granular model")
    fig.savefig(rundir.target(path), dpi=100)
    plt.close(fig)
    return path
