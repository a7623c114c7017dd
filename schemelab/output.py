"""Run outputs in a directory: config.yaml, diagnostics.csv, fields.nc, summary.json, checkpoint.npz.

Nothing already written is lost when a run is interrupted:

- diagnostics.csv gets one row per step, each appended with a single write() call, so a killed
  process leaves whole rows only;
- fields.nc (netCDF classic, 64-bit offsets) is appended one output time at a time along its
  unlimited ``t`` dimension and synced. Each record's ``t`` is written last, so a record cut short
  by a crash has ``t`` = NaN (its fill value), and :meth:`RunWriter.reopen` drops it; the records
  before it are intact, since appending never rewrites them. Each record also carries the CRC-32
  of all its variables, time included (``record_crc32``; its ``covers`` attribute lists them), so
  that a file truncated or altered afterwards is detected (netCDF reads the missing bytes of a
  truncated file as zeros, without an error), when a run is resumed and when it is plotted;
- config.yaml, summary.json and the checkpoint are written to a temporary name and renamed.

Resuming verifies what it continues from (:func:`verified_rows`, :func:`read_fields` with
``verify``): a torn, missing or edited diagnostics row (the checkpoint holds the CRC-32 of the rows
up to it, :attr:`RunWriter.rows_crc`), a damaged or missing field record, or a file of another run
(fields.nc carries the run's identity, ``schemelab_run_id``) is a :class:`DamagedOutput` naming the
file, never a silently wrong record.

fields.nc follows the CF conventions (CF-1.8): every variable has ``long_name`` and ``units``
(the scheme's quantities are nondimensional: ``units = "1"``); the global attributes give the
schemelab version and the resolved configuration.
"""

from __future__ import annotations

import csv
import io
import json
import os
import zlib
from pathlib import Path

import numpy as np
import yaml

from . import rundir
from .errors import SchemelabError
from .grid import Grid, State

AXIS_NAMES = ("x", "y", "z")
FIELDS = "fields.nc"
DIAGNOSTICS = "diagnostics.csv"


class DamagedOutput(SchemelabError, ValueError):
    """A run's output file is truncated, torn or altered: it cannot be continued from."""


def _record_crc(*arrays: np.ndarray) -> float:
    crc = 0
    for array in arrays:
        crc = zlib.crc32(np.ascontiguousarray(array, dtype="f8").tobytes(), crc)
    return float(crc)


def write_atomic(path: Path, text: str | bytes) -> None:
    """Write ``text`` (or bytes) to a temporary name, then rename it to ``path`` (neither may be a link)."""
    path = rundir.target(path)
    tmp = path.with_name(rundir.temporary_name(path.name))
    with (rundir.open_new(tmp, "wb") if isinstance(text, bytes) else rundir.open_new(tmp, encoding="utf-8")) as f:
        f.write(text)
    os.replace(tmp, path)


def read_table(path: Path) -> list[dict[str, str]]:
    """The rows of a CSV table the lab wrote (results.csv, a benchmark job's problems.csv), as text;
    diagnostics.csv, whose rows are verified, has :func:`read_diagnostics`."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _describe(variable, long_name: str, units: str = "1", **more) -> None:
    variable.long_name = long_name
    variable.units = units
    for key, value in more.items():
        setattr(variable, key, value)


def _create_fields(path: Path, grid: Grid, attributes: dict | None = None, extra: dict | None = None):
    """A new fields.nc; ``extra``: a model's own variables, name -> ((dimension, size), ...) after t."""
    import netCDF4

    ds = netCDF4.Dataset(path, "w", format="NETCDF3_64BIT_OFFSET")
    ds.createDimension("t", None)
    _describe(ds.createVariable("t", "f8", ("t",), fill_value=np.nan), "time (nondimensional)", axis="T")
    axes = AXIS_NAMES[: grid.dim]
    for name, coords in zip(axes, grid.axes):
        ds.createDimension(name, coords.size)
        coordinate = ds.createVariable(name, "f8", (name,))
        coordinate[:] = coords
        _describe(coordinate, f"cell centre {name}", axis=name.upper())
    ds.createDimension("component", grid.dim)
    ds.createDimension("name_length", 1)
    component = ds.createVariable("component", "S1", ("component", "name_length"))
    component[:] = netCDF4.stringtochar(np.array(axes, dtype="S1"))
    component._Encoding = "utf-8"
    component.long_name = "momentum component"
    spatial = ("t",) + axes[::-1]  # density(t, y, x)
    _describe(ds.createVariable("density", "f8", spatial), "density rho, in units of the maximal density")
    _describe(ds.createVariable("momentum", "f8", spatial + ("component",)), "momentum rho u")
    _describe(ds.createVariable("pressure", "f8", spatial),
              "impulse pressure pi of the last congestion projection (r = Id + grad pi), length^2")
    _describe(ds.createVariable("record_crc32", "f8", ("t",)), "CRC-32 of the record's variables, to detect a "
              "damaged file")
    for name, dims in (extra or {}).items():
        for dim, size in dims:
            if dim not in ds.dimensions:
                ds.createDimension(dim, size)
            elif ds.dimensions[dim].size != size:
                raise ValueError(f"output variable {name}: dimension {dim} has size {ds.dimensions[dim].size}, "
                                 f"not {size}")
        _describe(ds.createVariable(name, "f8", ("t",) + tuple(dim for dim, _ in dims)),
                  f"{name} (the model's own output)")
    ds["record_crc32"].covers = " ".join(["t", "density", "momentum", "pressure", *(extra or {})])
    ds.Conventions = "CF-1.8"
    ds.title = "schemelab run: fields at the output times"
    ds.h = grid.h
    for key, value in (attributes or {}).items():
        setattr(ds, key, value)
    return ds


def _to_file_layout(grid: Grid, values: np.ndarray) -> np.ndarray:
    """Flat (size, ...) field as (nz, ny, nx, ...)."""
    shaped = grid.unflatten(values)
    return np.transpose(shaped, tuple(range(grid.dim))[::-1] + tuple(range(grid.dim, shaped.ndim)))


def _from_file_layout(grid: Grid, values: np.ndarray) -> np.ndarray:
    """(nz, ny, nx, ...) as a flat (size, ...) field."""
    shaped = np.transpose(values, tuple(range(grid.dim))[::-1] + tuple(range(grid.dim, values.ndim)))
    return shaped.reshape((grid.size,) + values.shape[grid.dim:])


GRID_VARIABLES = ("t", "x", "y", "z", "component", "density", "momentum", "pressure", "record_crc32")


def _extra_names(ds) -> list[str]:
    """A model's own record variables in fields.nc, in the order they were defined."""
    return [name for name, variable in ds.variables.items()
            if name not in GRID_VARIABLES and variable.dimensions[:1] == ("t",)]


def output_dimensions(directory) -> dict[str, tuple[str, ...]]:
    """A model's own variables in fields.nc and their dimensions after ``t``."""
    import netCDF4

    with netCDF4.Dataset(Path(directory) / FIELDS) as ds:
        return {name: tuple(ds[name].dimensions[1:]) for name in _extra_names(ds)}


def _damaged(name: str, what: str) -> DamagedOutput:
    return DamagedOutput(f"{name} {what}; it cannot be continued from: start the run afresh with --overwrite "
                         "(or restore the file)")


def fields_run_id(directory) -> str | None:
    """The identity of the run that wrote ``directory``'s fields.nc (None for a file without one)."""
    import netCDF4

    path = Path(directory) / FIELDS
    try:
        with netCDF4.Dataset(path) as ds:
            return getattr(ds, "schemelab_run_id", None)
    except OSError as exc:
        raise _damaged(str(path), f"cannot be read ({exc})") from None


def read_fields(directory, grid: Grid, verify: int | None = None) -> list[State]:
    """The complete output records of fields.nc, as states (a record cut short by a crash, which has
    no time, is skipped). Every record read is checked against its CRC-32: a damaged one raises
    :class:`DamagedOutput`.

    ``verify``: the number of records that must be there and intact, as a checkpoint expects; only
    those are read.
    """
    import netCDF4

    path = Path(directory) / FIELDS
    try:
        ds = netCDF4.Dataset(path)
    except OSError as exc:
        raise _damaged(str(path), f"cannot be read ({exc})") from None
    with ds:
        try:
            times = np.ma.filled(ds["t"][:], np.nan)
            checked = "record_crc32" in ds.variables
            crcs = np.ma.filled(ds["record_crc32"][:], np.nan) if checked else None
            with_time = checked and "t" in getattr(ds["record_crc32"], "covers", "").split()
            extra = _extra_names(ds)
            if verify is not None and not np.all(np.isfinite(times[:verify])) or (verify or 0) > times.size:
                raise _damaged(str(path), f"holds {int(np.isfinite(times).sum())} complete records where the "
                                          f"checkpoint expects {verify}")
            states = []
            for k in np.flatnonzero(np.isfinite(times))[:verify]:
                layers = [np.asarray(ds[name][k]) for name in ("density", "momentum", "pressure")]
                own = {name: np.asarray(ds[name][k]) for name in extra}
                covered = ([np.float64(times[k])] if with_time else []) + [*layers, *own.values()]
                if checked and _record_crc(*covered) != crcs[k]:
                    raise _damaged(str(path), f"record {k} (t = {times[k]:g}) does not match its checksum: the file "
                                              "was truncated or altered")
                states.append(State(float(times[k]), *(_from_file_layout(grid, layer) for layer in layers), own))
        except DamagedOutput:
            raise
        except (IndexError, KeyError, ValueError, RuntimeError) as exc:
            raise _damaged(str(path), f"is not a schemelab fields file of this grid ({type(exc).__name__}: "
                                      f"{' '.join(str(exc).split())[:120]})") from None
    return states


def _diagnostics_lines(path: Path) -> tuple[list[str], list[bytes]]:
    """The header's columns and the raw row lines (with their line ends) of diagnostics.csv; a file
    that is not a schemelab diagnostics table is a :class:`DamagedOutput`."""
    if not path.is_file():
        raise _damaged(str(path), "is missing")
    data = path.read_bytes()
    lines = data.splitlines(keepends=True)
    try:
        header = next(csv.reader([lines[0].decode("utf-8")])) if lines else []
    except (UnicodeDecodeError, csv.Error):
        header = []
    if header[:2] != ["step", "t"]:
        raise _damaged(str(path), "has no diagnostics header (step,t,...): it is not a schemelab diagnostics table")
    return header, lines[1:]


def _whole_rows(path: Path) -> tuple[list[dict], list[bytes]]:
    """diagnostics.csv's rows (as strings) and their raw lines, without a torn last line (a row cut
    short by a kill); a torn row before the last line, or a row that is not UTF-8 CSV, is damage."""
    header, lines = _diagnostics_lines(path)
    try:
        rows = list(csv.DictReader([line.decode("utf-8") for line in lines], fieldnames=header))
    except (UnicodeDecodeError, csv.Error) as exc:
        raise _damaged(str(path), f"has a row that is not UTF-8 CSV ({type(exc).__name__})") from None
    whole = [None not in row.values() and None not in row for row in rows]
    if not all(whole[:-1]):
        raise _damaged(str(path), f"has a torn row (line {whole.index(False) + 2}) before its last line")
    kept = len(rows) - (not whole[-1] if rows else 0)
    return rows[:kept], lines[:kept]


def read_diagnostics(directory) -> list[dict]:
    """diagnostics.csv rows with numbers parsed (floats round-trip exactly through the CSV)."""
    def parse(value):
        try:
            return float(value)
        except (TypeError, ValueError):
            return value

    rows, _ = _whole_rows(Path(directory) / DIAGNOSTICS)
    return [{key: parse(value) for key, value in row.items()} for row in rows]


def rows_digest(lines, crc: int = 0) -> int:
    """The running CRC-32 of diagnostics rows as written (their bytes, without the line ends, which an
    editor may change)."""
    for line in lines:
        crc = zlib.crc32(line.rstrip(b"\r\n") + b"\n", crc)
    return crc


def verified_rows(directory, last_step: int, digest: int | None = None) -> list[bytes]:
    """The raw lines of the diagnostics rows of steps 0 to ``last_step``, checked to be all there, whole
    and, when the checkpoint gives their ``digest`` (:func:`rows_digest`), unchanged since written.

    Only the file's last line may be torn (a row cut short by a kill, after the checkpoint).
    """
    path = Path(directory) / DIAGNOSTICS
    rows, lines = _whole_rows(path)
    kept, steps = [], []
    for row, line in zip(rows, lines):
        try:
            step = int(row["step"])
        except (TypeError, ValueError):
            raise _damaged(str(path), f"has a row whose step is {row.get('step')!r}") from None
        if step <= last_step:
            kept.append(line)
            steps.append(step)
    if steps != list(range(last_step + 1)):
        missing = sorted(set(range(last_step + 1)) - set(steps))
        raise _damaged(str(path), f"holds steps {steps[0] if steps else '-'}..{steps[-1] if steps else '-'} with "
                                  f"{len(missing)} missing or repeated where the checkpoint is at step {last_step}"
                                  + (f" (first missing: {missing[0]})" if missing else ""))
    if digest is not None and rows_digest(kept) != digest:
        raise _damaged(str(path), f"rows 0..{last_step} differ from those the run wrote (their checksum, kept in the "
                                  "checkpoint, does not match): the file was edited or comes from another run")
    return kept


class RunWriter:
    """Writes one run's outputs into ``directory`` as the run goes; ``run_id`` (the run's identity,
    see :mod:`schemelab.rundir`) goes into fields.nc, and :attr:`rows_crc` is the running CRC-32 of
    the diagnostics rows written, which each checkpoint keeps."""

    def __init__(self, directory, grid: Grid, columns: list[str], attributes: dict | None = None,
                 extra: dict | None = None, run_id: str | None = None, _fields=None, _rows_crc: int | None = None):
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.grid = grid
        self.columns = columns
        self.rows_crc = _rows_crc or 0
        path = rundir.target(self.directory / DIAGNOSTICS)
        flags = os.O_WRONLY | os.O_APPEND | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0)
        self._csv_fd = os.open(path, flags | (0 if _rows_crc is not None else os.O_TRUNC), 0o644)
        if _rows_crc is None:
            os.write(self._csv_fd, self._line(dict(zip(columns, columns))))
        if _fields is None:
            attributes = {**(attributes or {}), **({"schemelab_run_id": run_id} if run_id else {})}
            _fields = _create_fields(rundir.target(self.directory / FIELDS), grid, attributes, extra)
        self._fields = _fields

    def _line(self, row: dict) -> bytes:
        line = io.StringIO()
        csv.DictWriter(line, fieldnames=self.columns, extrasaction="ignore").writerow(row)
        return line.getvalue().encode()

    @classmethod
    def reopen(cls, directory, grid: Grid, columns: list[str], last_step: int, n_outputs: int,
               attributes: dict | None = None, extra: dict | None = None, run_id: str | None = None,
               rows_crc: int | None = None) -> RunWriter:
        """Continue the outputs of an interrupted run from a checkpoint taken after ``last_step``.

        Rows after ``last_step`` and output records beyond the first ``n_outputs`` were written after
        the checkpoint: they are dropped (both files are rewritten under a temporary name first). The
        rows and records the checkpoint needs are verified first (:class:`DamagedOutput`): complete,
        unchanged (``rows_crc``, the checkpoint's digest of the rows) and of this run (``run_id``).
        """
        import netCDF4

        directory = Path(directory)
        found = fields_run_id(directory)
        if run_id is not None and found != run_id:
            raise _damaged(str(directory / FIELDS), f"was written by another run ({found or 'no run identity'}, "
                                                    f"this run is {run_id})")
        lines = verified_rows(directory, last_step, rows_crc)
        states = read_fields(directory, grid, verify=n_outputs)
        tmp = directory / rundir.temporary_name(DIAGNOSTICS)  # open_new refuses a link, replaces a stale file
        with rundir.open_new(tmp, "wb") as f:
            header = io.StringIO()
            csv.writer(header).writerow(columns)
            f.write(header.getvalue().encode())
            f.writelines(line if line.endswith(b"\n") else line + b"\r\n" for line in lines)
        os.replace(tmp, directory / DIAGNOSTICS)
        tmp = rundir.refuse_link(directory / rundir.temporary_name(FIELDS))
        tmp.unlink(missing_ok=True)
        attributes = {**(attributes or {}), **({"schemelab_run_id": run_id} if run_id else {})}
        ds = _create_fields(tmp, grid, attributes, extra)
        for state in states:
            _append(ds, grid, state)
        ds.close()
        os.replace(tmp, directory / FIELDS)
        return cls(directory, grid, columns, _fields=netCDF4.Dataset(directory / FIELDS, "a"),
                   _rows_crc=rows_digest(lines))

    def write_fields(self, state: State) -> None:
        _append(self._fields, self.grid, state)
        self._fields.sync()

    def write_row(self, row: dict) -> None:
        line = self._line(row)
        os.write(self._csv_fd, line)
        self.rows_crc = rows_digest([line], self.rows_crc)

    def write_config(self, config: dict) -> None:
        write_atomic(self.directory / "config.yaml", yaml.safe_dump(config, sort_keys=False))

    def write_summary(self, summary: dict) -> None:
        write_atomic(self.directory / "summary.json", json.dumps(summary, indent=2, default=float))

    def close(self) -> None:
        os.close(self._csv_fd)
        if self._fields.isopen():
            self._fields.close()


def _append(ds, grid: Grid, state: State) -> None:
    """Append ``state`` as the next record of the open fields.nc ``ds``."""
    k = ds.dimensions["t"].size
    pressure = state.pressure if state.pressure is not None else np.zeros(grid.size)
    layers = [_to_file_layout(grid, values) for values in (state.density, state.momentum, pressure)]
    for name, layer in zip(("density", "momentum", "pressure"), layers):
        ds[name][k] = layer
    own = {name: np.asarray(state.extra[name], dtype="f8") for name in _extra_names(ds)}
    for name, values in own.items():
        ds[name][k] = values
    ds["record_crc32"][k] = _record_crc(np.float64(state.t), *layers, *own.values())
    ds["t"][k] = state.t  # last: a record without its time was cut short
