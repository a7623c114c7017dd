"""A run's outputs as one xarray Dataset, with named dimensions and coordinates.

    density(t, x[, y[, z]]), momentum(t, x[, y[, z]], component), pressure(t, x[, y[, z]])

and a model's own outputs with the dimensions it declares (a granular run's positions(t, particle,
component)). ``t`` holds the output times, ``x``, ``y``, ``z`` the cell centres and ``component`` the
axis names. The variables hold the very arrays of :class:`schemelab.runner.Result` and
:class:`schemelab.metrics.CaseOutputs` (no copy): those arrays are views of the dataset.
"""

from __future__ import annotations

import numpy as np

from .grid import Grid

AXES = ("x", "y", "z")


def run_dataset(grid: Grid, times, density, momentum, pressure, outputs: dict | None = None,
                output_dims: dict[str, tuple[str, ...]] | None = None, attrs: dict | None = None):
    """The Dataset of a run's outputs.

    Parameters
    ----------
    grid
        The run's grid (its cell centres are the coordinates).
    times, density, momentum, pressure
        Output times (n,), density and pressure (n, *grid.shape), momentum (n, *grid.shape, d).
    outputs, output_dims
        The model's own outputs, name -> (n, ...), and their dimensions after ``t`` (name -> names).
    attrs
        Attributes of the dataset (the grid's h is always one).
    """
    import xarray as xr

    axes = AXES[: grid.dim]
    space = ("t", *axes)
    variables = {
        "density": (space, density, {"long_name": "density rho, in units of the maximal density"}),
        "momentum": ((*space, "component"), momentum, {"long_name": "momentum rho u"}),
        "pressure": (space, pressure, {"long_name": "impulse pressure pi of the last congestion projection"}),
    }
    for name, values in (outputs or {}).items():
        dims = (output_dims or {}).get(name) or tuple(f"{name}_{k}" for k in range(1, np.ndim(values)))
        variables[name] = (("t", *dims), values, {"long_name": f"{name} (the model's own output)"})
    coords = {"t": ("t", np.asarray(times, dtype=float), {"long_name": "time (nondimensional)"}),
              "component": ("component", list(axes))}
    coords.update({axis: (axis, centres, {"long_name": f"cell centre {axis}"})
                   for axis, centres in zip(axes, grid.axes)})
    return xr.Dataset(variables, coords=coords, attrs={"h": grid.h, **(attrs or {})})
