"""Back-end ``highs``: HiGHS through qpsolvers (highspy), for QPs and LPs; the LP solver scipy calls is scipy-highs."""

from schemelab import hookimpl
from schemelab.backend import Backend

from ._qpsolvers import solver

BACKEND = Backend(
    name="highs",
    distribution="highspy",
    modules=("qpsolvers", "highspy"),
    solves=("qp", "lp"),
    tolerances={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10, "output_flag": False},
    summary="HiGHS through qpsolvers (highspy), for QPs and LPs; the LP solver scipy calls is scipy-highs",
    solve=solver("highs"),
)


@hookimpl
def schemelab_register_backends(register):
    register(BACKEND)
