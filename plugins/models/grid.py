"""The grid model: the four-step scheme of schemelab.scheme, registered like any model."""

from schemelab import hookimpl
from schemelab.scheme import SplitScheme


@hookimpl
def schemelab_register_models(register):
    register(SplitScheme)
