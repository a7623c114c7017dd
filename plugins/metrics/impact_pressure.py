"""Metric ``impact-pressure``: the impulse pressure of a collision against the Poisson problem (Figure 1).

Two saturated boxes meet with closing speed w = v₁ - v₂ (along x). At impact the pressure p of
the collision law u⁺ = u⁻ - ∇p solves, on the union D of the two boxes at contact,

    -Δp = w δ_Γ  in D,   p = 0 on ∂D           (scheme-notes §5; Γ: the contact interface)

solved here independently on the cells of D (5-point finite volumes, Dirichlet on the cell faces
of ∂D, the line source split between the two cell layers along Γ) with scipy.sparse. In 1D it is
the hat of peak w L₁L₂/(L₁ + L₂). The scheme's discrete impulse π (r = Id + ∇π, a length²) is τ
times a pressure: P = Σₙ πₙ/τ over every step (the run must output every step).
"""

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from schemelab import hookimpl
from schemelab.metrics import Metric, MetricError


def poisson_on_boxes(grid, boxes, interface_x, interface_y, w):
    """Cell values of p with -Δp = w δ_Γ on the union of ``boxes`` [(lo, hi)], p = 0 on its boundary."""
    centres = grid.flat_centres
    inside = np.zeros(grid.size, bool)
    for lo, hi in boxes:
        inside |= np.all((centres > lo) & (centres < hi), axis=1)
    cells = np.flatnonzero(inside)
    index = np.full(grid.size, -1)
    index[cells] = np.arange(cells.size)
    rows, cols, vals = [], [], []
    diagonal = np.zeros(cells.size)
    for k in range(grid.dim):
        for sign in (-1, 1):
            offset = np.zeros((1, grid.dim), int)
            offset[0, k] = sign
            src, tgt, _ = grid.neighbours(cells, offset)
            interior = inside[tgt]
            rows.append(index[src[interior]])
            cols.append(index[tgt[interior]])
            vals.append(np.full(interior.sum(), -1.0))
            diagonal[index[src]] += np.where(interior, 1.0, 2.0)  # boundary face: ghost value -p
            missing = np.setdiff1d(np.arange(cells.size), index[src])  # faces on the grid's edge
            diagonal[missing] += 2.0
    A = sp.csr_matrix((np.concatenate(vals + [diagonal]),
                       (np.concatenate(rows + [np.arange(cells.size)]), np.concatenate(cols + [np.arange(cells.size)]))),
                      shape=(cells.size, cells.size)) / grid.h**2
    x = centres[cells]
    layer = np.abs(np.abs(x[:, 0] - interface_x) - grid.h / 2) < 1e-9 * grid.h
    if grid.dim > 1:
        layer &= (x[:, 1] > interface_y[0]) & (x[:, 1] < interface_y[1])
    rhs = np.where(layer, w / (2 * grid.h), 0.0)
    p = np.zeros(grid.size)
    p[cells] = spla.spsolve(A.tocsc(), rhs)
    return p, cells


def jet_speed(grid, p, cells):
    """Largest |∂p/∂y| on the cell faces: the fastest sideways velocity u⁺ − u⁻ = −∇p that the exact
    impulse gives (on a face of ∂D, 2p/h: the Dirichlet ghost value is −p). Near the ends of the
    contact line p grows like r ln r, so this grows like (2/π) ln(1/h) under refinement: the model's
    jet has no finite top speed."""
    inside = np.zeros(grid.size, bool)
    inside[cells] = True
    field = np.pad(p.reshape(grid.shape), 1)
    faces = np.pad(inside.reshape(grid.shape), 1)
    jump = np.abs(np.diff(field, axis=1)) * np.where(np.diff(faces.astype(int), axis=1) != 0, 2.0, 1.0)
    return float(jump.max() / grid.h)


class ImpactPressure(Metric):
    name = "impact-pressure"
    summary = "Σπ/τ of the collision vs the Poisson problem -Δp = w δ_Γ on the blocks at contact: peak, L2, total"

    def compute(self, case, reference):
        grid, patches = case.grid, case.config["initial"]
        if len(patches) != 2 or any(p["shape"] != "box" or p["density"] != 1.0 for p in patches):
            raise MetricError("impact-pressure needs exactly two saturated boxes (density 1)")
        if grid.dim > 2:
            raise MetricError("impact-pressure is implemented in 1D and 2D")
        left, right = sorted(patches, key=lambda p: p["lower"][0])
        w = left["velocity"][0] - right["velocity"][0]
        if w <= 0 or any(abs(v) > 0 for p in patches for v in p["velocity"][1:]):
            raise MetricError("impact-pressure needs boxes closing along x (velocities (v, 0), v₁ > v₂)")
        times = case.fields[0]
        tau = case.config["time"]["tau"]
        if not np.allclose(np.diff(times), tau):
            raise MetricError("impact-pressure needs an output at every step (time.output_every = time.tau)")
        t_contact = (right["lower"][0] - left["upper"][0]) / w
        shift = [np.array(p["velocity"]) * t_contact for p in (left, right)]
        boxes = [(np.array(p["lower"]) + s, np.array(p["upper"]) + s) for p, s in zip((left, right), shift)]
        interface_x = left["upper"][0] + shift[0][0]
        if abs((interface_x - grid.lower[0]) / grid.h - round((interface_x - grid.lower[0]) / grid.h)) > 1e-9:
            raise MetricError(f"the contact at x = {interface_x:g} is not on a cell face; shift the blocks")
        interface_y = (max(left["lower"][1], right["lower"][1]), min(left["upper"][1], right["upper"][1])) \
            if grid.dim > 1 else None
        exact, cells = poisson_on_boxes(grid, boxes, interface_x, interface_y, w)
        discrete = case.pressure[1:].sum(axis=0) / tau
        return {
            "peak_ratio": float(discrete.max() / exact.max()),
            "total_ratio": float(discrete.sum() / exact.sum()),
            "l2_relative": float(np.linalg.norm(discrete[cells] - exact[cells]) / np.linalg.norm(exact[cells])),
            "outside_fraction": float(np.delete(discrete, cells).sum() / discrete.sum()),
            "peak_exact": float(exact.max()),
            "collision_steps": int((case.pressure[1:].max(axis=1) > 0).sum()),
            **({"jet_exact": jet_speed(grid, exact, cells)} if grid.dim == 2 else {}),
        }


@hookimpl
def schemelab_register_metrics(register):
    register(ImpactPressure)
