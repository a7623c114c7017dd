"""Job ``run`` (the default): a schemelab run of the case's configuration."""

import warnings

from schemelab import hookimpl
from schemelab.errors import SchemelabError
from schemelab.job import Job


class RunJob(Job):
    name = "run"
    default = True  # the job of a study that names none
    summary = "a schemelab run of the case's configuration (the default)"
    writes_config = True

    @classmethod
    def resolve(cls, config, base_dir):
        from schemelab.config import load_config

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return load_config(config).resolved

    @classmethod
    def execute(cls, config, directory):
        from schemelab.runner import run

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            result = run(config, directory, progress=False, overwrite=True)
        if result.summary["status"] != "completed":
            raise SchemelabError(result.summary["error"])


@hookimpl
def schemelab_register_jobs(register):
    register(RunJob)
