"""Metric ``block-velocities``: each 1D block's velocity after its collisions, against the rigid law.

The blocks are the run's saturated blocks (:func:`schemelab.exact.saturated_blocks`), ordered
along x; in 1D mass does not cross, so block k is the k-th slice of the mass coordinate, and its
velocity at time t is the mean velocity of that slice of the density (cells split where a slice
ends). The exact velocities are those of the blocks colliding as rigid bodies, pair by pair, with
Newton's law v' = V − e (v − V) (:func:`schemelab.exact.binary_collisions`; for two blocks, one
collision), e the run's own restitution (the top-level key ``restitution``) or the ``e`` option.

Columns: ``e``, ``v<k>@t`` (k = 1, 2, ...), ``exact<k>`` and ``error<k>@t`` (the last output's exact
velocities), the kinetic energy before and at t (``kinetic_energy_0``, ``kinetic_energy@t``; a granular run's exact one),
and ``collision_steps``: the outputs whose first block's velocity changed by more than ``change``
from the previous output (with ``time.output_every`` = τ, the steps the collision takes).
"""

from dataclasses import dataclass

import numpy as np

from schemelab import hookimpl
from schemelab.exact import binary_collisions, saturated_blocks
from schemelab.metrics import Metric, MetricError, time_label
from schemelab.options import option, positive


def restitution_of(config: dict) -> float:
    """The restitution coefficient a run was configured with (the top-level key; 0 when absent)."""
    return float(config.get("restitution", 0.0))


def slice_velocities(h: float, density: np.ndarray, momentum: np.ndarray, masses) -> np.ndarray:
    """Mean velocity of consecutive slices of the mass coordinate (the last takes what is left)."""
    cumulative = np.concatenate([[0.0], np.cumsum(density) * h])
    velocity = np.divide(momentum, density, out=np.zeros_like(momentum), where=density > 0)
    bounds = np.concatenate([[0.0], np.cumsum(masses)])
    bounds[-1] = cumulative[-1]
    out = []
    for lo, hi in zip(bounds[:-1], bounds[1:]):
        share = np.clip(np.minimum(cumulative[1:], hi) - np.maximum(cumulative[:-1], lo), 0.0, None)
        out.append(float(np.sum(share * velocity) / max(share.sum(), 1e-300)))
    return np.array(out)


class BlockVelocities(Metric):
    name = "block-velocities"
    summary = "1D blocks: velocity of each after its collisions against the rigid law V − e (v − V), energy, steps"

    @dataclass
    class Options:
        times: list[float] = option([-1.0], "output times to report at (-1: the last output)")
        e: float = option(-1.0, "restitution of the law (-1: the run's own)")
        change: float = option(1e-6, "a velocity change above this marks a collision output", positive)

    def compute(self, case, reference):
        blocks = saturated_blocks(case.config)
        if case.grid.dim != 1 or blocks is None:
            raise MetricError("block-velocities needs a 1D run of saturated blocks (boxes of density 1, or rods "
                              "filling their boxes)")
        blocks = sorted(blocks)
        masses = [hi - lo for lo, hi, _ in blocks]
        times, density, momentum = case.fields
        h = case.grid.h
        series = np.array([slice_velocities(h, d, m[:, 0], masses) for d, m in zip(density, momentum)])
        values = {}
        e = restitution_of(case.config) if self.options.e < 0 else self.options.e
        try:
            exact = [b.velocity for b in binary_collisions(blocks, e, float(times[-1]))[0]]
        except RuntimeError:  # inelastic collapse of three or more blocks: no exact answer reported
            exact = None
        energy = "granular_kinetic_energy" if "granular_kinetic_energy" in case.diagnostics else "kinetic_energy"
        values["e"], values["kinetic_energy_0"] = e, float(case.diagnostics[energy][0])
        for t in self.options.times:
            t = float(times[-1]) if t < 0 else t
            k = int(np.argmin(np.abs(times - t)))
            if abs(times[k] - t) > 1e-9 * max(1.0, abs(t)):
                raise MetricError(f"t = {t:g} is not an output time")
            values[f"kinetic_energy@{time_label(t)}"] = float(case.diagnostic_at(energy, t)[0])
            for n, v in enumerate(series[k], start=1):
                values[f"v{n}@{time_label(t)}"] = float(v)
                if exact is not None:
                    values[f"error{n}@{time_label(t)}"] = float(v - exact[n - 1])
        for n, v in enumerate(exact or [], start=1):
            values[f"exact{n}"] = float(v)
        values["collision_steps"] = int(np.sum(np.abs(np.diff(series[:, 0])) > self.options.change))
        return values


@hookimpl
def schemelab_register_metrics(register):
    register(BlockVelocities)
