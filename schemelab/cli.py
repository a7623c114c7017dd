"""Command line: ``schemelab run``, ``schemelab study``, ``schemelab plot``, ``schemelab plugins`` and
a subcommand for every job that declares one (``schemelab bench``, ``schemelab gallery``)."""

from __future__ import annotations

import argparse
import functools
import logging
import math
import sys
import warnings
from pathlib import Path

from .errors import SchemelabError

MAX_JOBS = 1024  # local processes of a study (a larger number overflows multiprocessing's queue)


def _run(args) -> int:
    from .runner import run

    result = run(args.config, args.output, overrides=args.set, progress=None if not args.quiet else False,
                 checkpoint_every=args.checkpoint_every, resume=args.resume, overwrite=args.overwrite,
                 command_line=["schemelab", *sys.argv[1:]] if args.argv is None else ["schemelab", *args.argv])
    s = result.summary
    pictures = []
    if not args.no_plot:
        from .plot import plot_density
        from .registry import get_registry

        pictures.append(plot_density(result, result.output_dir / "density.png"))
        model = get_registry().model_of(result.config)
        if model.picture:
            pictures.append(model.draw(result.grid, result.times, result.density, result.outputs, result.config,
                                       result.output_dir / model.picture))
    print(f"{s['steps']} steps in {s['wall_time']:.2f} s; mass drift {s['largest_mass_drift']:.2e}, "
          f"momentum drift {s['largest_momentum_drift']:.2e}, max density {s['largest_max_density']:.12g}")
    print(f"outputs in {result.output_dir}/: config.yaml diagnostics.csv fields.nc summary.json"
          + "".join(f" {picture.name}" for picture in pictures))
    return 0


def _study(args) -> int:
    from .study import run_study

    if not 1 <= args.jobs <= MAX_JOBS:
        from .errors import ConfigError

        shown = args.jobs if abs(args.jobs) < 10**12 else f"a number of {len(str(abs(args.jobs)))} digits"
        raise ConfigError(("--jobs", f"got {shown}; expected a number of processes from 1 to {MAX_JOBS}"))
    result = run_study(args.study, args.output, jobs=args.jobs, dask_scheduler=args.dask_scheduler,
                       progress=None if not args.quiet else False, rerun_stale=args.rerun_stale)
    print(f"{result.ran} cases run, {result.skipped} skipped (already finished), {result.failed} failed; "
          f"{result.output}/results.csv and {result.output}/report.md")
    return 0 if result.ok else 3


def _plot(args) -> int:
    from .errors import ConfigError

    directory = Path(args.directory)
    if (directory / "results.csv").is_file():
        from .study.execute import STUDY_COPY
        from .study.report import plot_all
        from .study.results import read_results
        from .study.spec import check_report
        from .yamlio import read_yaml_file

        study = read_yaml_file(directory / STUDY_COPY, "the study's copy")
        rows = read_results(directory)
        report = check_report(study.get("report") if isinstance(study, dict) else None,
                              list(dict.fromkeys(k for row in rows for k in row)))
        paths = [path for _, path in plot_all(rows, report, directory)]
    elif (directory / "fields.nc").is_file():
        from .plot import plot_run

        paths = plot_run(directory, wanted=args.times, gif=not args.no_gif, mp4=args.mp4,
                         pressure_window=args.pressure_window,
                         **({} if args.grains_colour is None else {"colour": args.grains_colour}))
    else:
        raise ConfigError(("directory", f"{directory} holds neither a run (fields.nc) nor a study (results.csv)"))
    print("wrote " + (", ".join(str(p) for p in paths) if paths else "nothing (the study's report has no plots)"))
    return 0


def _plugins(args) -> int:
    from . import backends
    from .plugin_listing import listing, markdown

    entries = listing()
    if args.format == "markdown":
        print(markdown(entries), end="")
        return 0
    for kind, plugins in entries.items():
        print(f"{kind}:")
        for plugin in plugins:
            default = " (default)" if plugin["default"] else ""
            dims = f" [{', '.join(f'{d}D' for d in plugin['dimensions'])}]" if plugin["dimensions"] else ""
            print(f"  {plugin['name']}{default}{dims}: {plugin['summary']}  <- {plugin['provider']}")
            for option, type_name, value, doc in plugin["options"]:
                print(f"      {option} = {value!r} ({type_name}): {doc}")
    print("QP back-ends installed: " + ", ".join(backends.available_backends("qp")))
    print("LP back-ends installed: " + ", ".join(backends.available_backends("lp")))
    for name, backend in backends.registered().items():
        reason = backend.unavailable()
        print(f"  {name} [{', '.join(k.upper() for k in backend.solves)}]: {backend.summary}"
              + (f" (unavailable: {reason})" if reason else ""))
    return 0


def _numbers(option: str, least: int, most: int | None = None):
    """An argparse type: comma-separated numbers (``0,1,2.5``), between ``least`` and ``most`` of them."""
    def parse(text: str) -> list[float]:
        try:
            values = [float(item) for item in text.split(",") if item.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of numbers") from None
        if not all(math.isfinite(v) for v in values):
            raise argparse.ArgumentTypeError(f"{text!r}: expected finite numbers (no nan or inf)")
        if len(values) < least or (most is not None and len(values) > most):
            count = f"{least}" if most == least else f"at least {least}"
            raise argparse.ArgumentTypeError(f"{text!r}: expected {count} numbers")
        return values

    return parse


def _job_command(job, args) -> int:
    """A job's own subcommand (:attr:`schemelab.job.Job.command`): its configuration from the
    arguments, resolved as a study would, executed into the output directory."""
    from .rundir import prepare

    config = job.resolve(job.config_from_arguments(args), Path.cwd())
    job.execute(config, prepare(args.output))
    return 0


def _version() -> str:
    from importlib import metadata

    return metadata.version("schemelab")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="schemelab", description=__doc__)
    parser.add_argument("--version", action="version", version=f"schemelab {_version()}")
    parser.add_argument("-v", "--verbose", action="count", default=0,
                        help="log what schemelab does (-v: progress of runs and studies, -vv: debugging)")
    sub = parser.add_subparsers(dest="command", required=True)
    run_p = sub.add_parser("run", help="run a configuration (YAML)")
    run_p.add_argument("config", help="YAML run configuration")
    run_p.add_argument("-o", "--output", required=True, help="output directory")
    run_p.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE",
                       help="override a configuration key (repeatable); the value is parsed as YAML")
    run_p.add_argument("--checkpoint-every", type=int, metavar="N",
                       help="steps between checkpoints (default: every output, at least every 200 steps)")
    run_p.add_argument("--resume", action="store_true",
                       help="continue the run in the output directory from its last checkpoint")
    run_p.add_argument("--overwrite", action="store_true",
                       help="replace the run already in the output directory (its files and pictures)")
    run_p.add_argument("--no-plot", action="store_true", help="do not write density.png")
    run_p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    run_p.set_defaults(func=_run)
    study_p = sub.add_parser("study", help="run a study (YAML sweep/ablation): results.csv and report.md")
    study_p.add_argument("study", help="YAML study file")
    study_p.add_argument("-o", "--output", required=True, help="study directory (re-running skips finished cases)")
    study_p.add_argument("--jobs", type=int, default=1, help="cases run in parallel local processes (default 1)")
    study_p.add_argument("--dask-scheduler", metavar="ADDRESS",
                         help="run the cases on this Dask distributed scheduler (e.g. tcp://host:8786)")
    study_p.add_argument("--rerun-stale", action="store_true",
                         help="compute again the finished cases that another schemelab version or commit computed")
    study_p.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    study_p.set_defaults(func=_study)
    plot_p = sub.add_parser("plot", help="pictures of a run (snapshots, pressure, diagnostics, GIF) or a study's plots")
    plot_p.add_argument("directory", help="a run's or a study's output directory")
    plot_p.add_argument("--times", type=_numbers("--times", 1), metavar="T0,T1,...",
                        help="snapshot times (the nearest outputs), e.g. the paper's 0,1,2,5,10,12 "
                             "(default: at most 12 outputs evenly spread)")
    plot_p.add_argument("--pressure-window", type=_numbers("--pressure-window", 2, 2), metavar="T0,T1",
                        help="sum the impulse pressure over the outputs in [T0, T1] (default: the whole run)")
    plot_p.add_argument("--no-gif", action="store_true", help="do not write density.gif")
    plot_p.add_argument("--mp4", action="store_true", help="also write density.mp4 (ffmpeg from imageio-ffmpeg)")
    plot_p.add_argument("--grains-colour", default=None, metavar="BY",
                        help="what the model's own picture colours its particles by (granular: speed, the "
                             "default, or group)")
    plot_p.set_defaults(func=_plot)
    plugins_p = sub.add_parser("plugins", help="list registered variants, their options and the back-ends")
    plugins_p.add_argument("--format", choices=("text", "markdown"), default="text",
                           help="markdown: the reference page of the documentation (docs/reference/plugins.md)")
    plugins_p.set_defaults(func=_plugins)
    from .registry import JOB_KIND, get_registry

    registry = get_registry()
    for name in registry.names(JOB_KIND):  # the jobs that have a subcommand of their own
        job = registry.get(JOB_KIND, name)
        if job.command:
            job_p = sub.add_parser(job.command, help=job.command_help or job.summary)
            job_p.add_argument("-o", "--output", default=job.command,
                               help=f"output directory (default: {job.command})")
            job.add_arguments(job_p)
            job_p.set_defaults(func=functools.partial(_job_command, job))
    return parser


def main(argv=None) -> int:
    try:
        parser = build_parser()
    except SchemelabError as exc:  # a broken plugin (a name registered twice): one line, before any command
        print(f"error: {exc}", file=sys.stderr)
        return 2
    args = parser.parse_args(argv)
    args.argv = argv
    logging.basicConfig(format="%(levelname)s %(name)s: %(message)s",
                        level=(logging.WARNING, logging.INFO, logging.DEBUG)[min(args.verbose, 2)])
    from .runner import Terminated

    with warnings.catch_warnings():
        warnings.simplefilter("always")
        warnings.showwarning = lambda message, *rest, **kw: print(f"warning: {message}", file=sys.stderr)
        try:
            return args.func(args)
        except SchemelabError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2 if isinstance(exc, ValueError) else 1
        except (OSError, MemoryError) as exc:  # the disk, the file system or the memory, not a bug: one line
            where = ""
            if args.command == "run" and args.output and (Path(args.output) / "summary.json").is_file():
                where = f" ({Path(args.output) / 'summary.json'} says where the run stopped)"
            detail = " ".join(str(exc).split()) or "out of memory"
            print(f"error: {type(exc).__name__}: {detail}{where}", file=sys.stderr)
            return 1
        except Terminated:
            print("terminated: outputs written so far are kept", file=sys.stderr)
            return 143
        except KeyboardInterrupt:
            print("interrupted: outputs written so far are kept", file=sys.stderr)
            return 130


if __name__ == "__main__":
    sys.exit(main())
