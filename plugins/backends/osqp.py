"""Back-end ``osqp``: OSQP, ADMM with solution polishing."""

from schemelab import hookimpl
from schemelab.backend import Backend

from ._qpsolvers import solver

BACKEND = Backend(
    name="osqp",
    distribution="osqp",
    modules=("qpsolvers", "osqp"),
    solves=("qp", "lp"),
    tolerances={"eps_abs": 1e-11, "eps_rel": 1e-11, "polishing": True, "max_iter": 100000},
    summary="OSQP, ADMM with solution polishing",
    solve=solver("osqp"),
)


@hookimpl
def schemelab_register_backends(register):
    register(BACKEND)
