"""Preset ``paper`` (the default): the scheme of the paper, Section 3.1.

Step 1 the pairwise QP (12), Step 2 the Lagrangian transport of Remark 3, Step 3 the W2 projection
posed on neighbouring cells (13), Step 4 the momentum reconstruction. It reproduces the paper's
figures.
"""

from schemelab import hookimpl
from schemelab.preset import Preset


class Paper(Preset):
    name = "paper"
    summary = "the paper's scheme (Section 3.1): pairwise-qp, lagrangian, neighbour-qp, momentum"
    default = True
    steps = {
        "velocity_projection": "pairwise-qp",
        "transport": "lagrangian",
        "congestion_projection": "neighbour-qp",
        "reconstruction": "momentum",
    }


@hookimpl
def schemelab_register_presets(register):
    register(Paper)
