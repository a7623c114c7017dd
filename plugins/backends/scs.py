"""Back-end ``scs``: SCS, ADMM on the homogeneous self-dual embedding."""

from schemelab import hookimpl
from schemelab.backend import Backend

from ._qpsolvers import solver

BACKEND = Backend(
    name="scs",
    distribution="scs",
    modules=("qpsolvers", "scs"),
    solves=("qp", "lp"),
    tolerances={"eps_abs": 1e-10, "eps_rel": 1e-10, "max_iters": 100000},
    summary="SCS, ADMM on the homogeneous self-dual embedding",
    solve=solver("scs"),
)


@hookimpl
def schemelab_register_backends(register):
    register(BACKEND)
