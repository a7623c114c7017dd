"""Back-end ``clarabel``: Clarabel, an interior-point method (homogeneous embedding)."""

from schemelab import hookimpl
from schemelab.backend import Backend

from ._qpsolvers import solver

BACKEND = Backend(
    name="clarabel",
    distribution="clarabel",
    modules=("qpsolvers", "clarabel"),
    solves=("qp", "lp"),
    tolerances={"tol_gap_abs": 1e-11, "tol_gap_rel": 1e-11, "tol_feas": 1e-11},
    summary="Clarabel, an interior-point method (homogeneous embedding)",
    solve=solver("clarabel"),
)


@hookimpl
def schemelab_register_backends(register):
    register(BACKEND)
