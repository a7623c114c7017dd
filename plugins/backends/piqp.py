"""Back-end ``piqp``: PIQP, a proximal interior-point method (sparse)."""

from schemelab import hookimpl
from schemelab.backend import Backend

from ._qpsolvers import solver

BACKEND = Backend(
    name="piqp",
    distribution="piqp",
    modules=("qpsolvers", "piqp"),
    solves=("qp", "lp"),
    tolerances={"eps_abs": 1e-10, "eps_rel": 1e-10, "eps_duality_gap_abs": 1e-10, "eps_duality_gap_rel": 1e-10, "max_iter": 500},
    summary="PIQP, a proximal interior-point method (sparse)",
    solve=solver("piqp"),
)


@hookimpl
def schemelab_register_backends(register):
    register(BACKEND)
