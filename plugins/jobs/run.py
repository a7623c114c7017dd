"""Job ``run`` (the default): a schemelab run of the case's configuration.

A case whose last attempt the same code started and did not finish (interrupted by Ctrl-C or SIGTERM,
or its worker killed outright, which leaves the record ``started``) continues from its last checkpoint,
which gives bit for bit what an uninterrupted run gives (tests/test_resume.py), so that an interrupted
study of hours loses at most the steps since a case's last checkpoint; a case started by other code,
or failed, starts over.
"""

import json
import shutil
import warnings
from pathlib import Path

from schemelab import hookimpl
from schemelab.errors import ConfigError, SchemelabError
from schemelab.output import DamagedOutput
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
            result = None
            # a checkpoint is left only by an attempt that continues() accepted: the study empties the
            # directory of any other (the record there is already this attempt's "started")
            if (Path(directory) / "checkpoint.npz").is_file():
                try:
                    result = run(config, directory, progress=False, resume=True)
                except (ConfigError, DamagedOutput):  # refused before any step: start over
                    shutil.rmtree(directory)
                    Path(directory).mkdir()
            if result is None:
                result = run(config, directory, progress=False, overwrite=True)
        if result.summary["status"] != "completed":
            raise SchemelabError(result.summary["error"])

    @classmethod
    def continues(cls, directory):
        """Whether the case in ``directory`` was started and left unfinished by this code (its version and
        commit) after a checkpoint was written."""
        from schemelab.provenance import code_identity
        from schemelab.study.jobs import CASE_FILE, identity_of

        try:
            outcome = json.loads((Path(directory) / CASE_FILE).read_text())
        except (OSError, ValueError):
            return False
        return (outcome.get("status") in ("interrupted", "started") and (Path(directory) / "checkpoint.npz").is_file()
                and identity_of(outcome) == identity_of(code_identity()))


@hookimpl
def schemelab_register_jobs(register):
    register(RunJob)
