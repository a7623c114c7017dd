"""Back-end ``proxqp``: ProxQP (proxsuite), an augmented-Lagrangian method; fails LPs (P = 0): see the contract tests."""

from schemelab import hookimpl
from schemelab.backend import Backend

from ._qpsolvers import solver

BACKEND = Backend(
    name="proxqp",
    distribution="proxsuite",
    modules=("qpsolvers", "proxsuite"),
    solves=("qp",),
    tolerances={"eps_abs": 1e-11, "eps_rel": 0.0},
    summary="ProxQP (proxsuite), an augmented-Lagrangian method; fails LPs (P = 0): see the contract tests",
    solve=solver("proxqp"),
)


@hookimpl
def schemelab_register_backends(register):
    register(BACKEND)
