"""Preset ``recommended``: the lab's recommended 2D combination, one block away from the paper's.

The limited-downwind transport (mass that would leave the domain is removed), the neighbour projection
that keeps each congested cluster's centre of mass (off the walls), and the averaged reconstruction. It conserves momentum off the walls, leaves no dust, resolves Proposition 3's
collision exactly and is the closest to the grains in both of the paper's examples among the
combinations with the right impulse (see the findings page of the documentation).
"""

from schemelab import hookimpl
from schemelab.preset import Preset


class Recommended(Preset):
    name = "recommended"
    summary = ("the lab's recommended 2D combination: pairwise-qp, limited-downwind (outflow: remove), "
               "neighbour-qp-com, averaged")
    steps = {
        "velocity_projection": "pairwise-qp",
        "transport": {"plugin": "limited-downwind", "outflow": "remove"},
        "congestion_projection": "neighbour-qp-com",
        "reconstruction": "averaged",
    }


@hookimpl
def schemelab_register_presets(register):
    register(Recommended)
