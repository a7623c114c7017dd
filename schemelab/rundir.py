"""Output directories: what the lab wrote there, a lock against two writers, room on the disk.

A run writes into ``-o DIR``. :func:`claim` checks, before anything is computed, that DIR is a
directory that can be written, takes its lock (``DIR/.schemelab.lock``, holding the owner's pid
and host; a lock whose process has ended is stale and taken over), and then, by ``mode``:

- ``new``: DIR must not hold a run already (one-line error suggesting ``--overwrite`` or
  ``--resume``);
- ``overwrite``: the files of the run already there are removed, pictures included;
- ``resume``: the run there is kept (the runner verifies it).

A directory holds a run only when its manifest (``DIR/.schemelab-run.json``) says so: the run's
identity (``run_id``, also written into its checkpoint and fields.nc, so that resume continues
only the files of one run) and every file the lab wrote there, recorded before the file is
written (:func:`target`). ``--overwrite`` removes exactly those files. A file at a name a run
writes that the manifest does not list is the user's: the run is refused, never written over.

No file the lab writes follows a symbolic link: :func:`target` refuses a link at the name (and at
its temporary name), and :func:`open_new` opens with ``O_NOFOLLOW | O_EXCL``.

Studies take the same lock on their directory (``mode="study"``: the finished cases are kept) and
mark it with ``DIR/.schemelab-study.json``; a run directory and a study directory are never mixed.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import uuid
from pathlib import Path

from .errors import ConfigError

LOCK = ".schemelab.lock"
MANIFEST = ".schemelab-run.json"
STUDY_MARKER = ".schemelab-study.json"
RUN_FILES = ("config.yaml", "diagnostics.csv", "fields.nc", "summary.json", "checkpoint.npz")
PICTURES = ("density.png", "diagnostics.png", "pressure.png", "grains.png", "density.gif", "density.mp4")
STUDY_FILES = ("study.yaml", "results.csv", "report.md")
MODES = ("new", "overwrite", "resume", "study")


def temporary_name(name: str) -> str:
    """The name a file is written under before it is renamed into place."""
    stem, dot, suffix = name.rpartition(".")
    return f"{stem}.tmp.{suffix}" if dot and suffix == "npz" else f"{name}.tmp"


def refuse_link(path: Path) -> Path:
    """``path``, unless it is a symbolic link (writing there would follow it out of the directory)."""
    if path.is_symlink():
        raise ConfigError(("-o", f"{path} is a symbolic link (to {os.readlink(path)}); schemelab writes no file "
                                 "through a link: remove it or choose another directory"))
    return path


def open_new(path: Path, mode: str = "w", **kwargs):
    """Open ``path`` for writing as a new file that is not a link: a regular file already there (a
    temporary left by a killed run) is removed first, a link is refused."""
    refuse_link(path)
    path.unlink(missing_ok=True)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o644)
    return os.fdopen(fd, mode, **kwargs)


def _read_json(path: Path) -> dict | None:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError, UnicodeDecodeError):
        return None
    return data if isinstance(data, dict) else None


def _write_json(path: Path, data: dict) -> None:
    tmp = path.with_name(temporary_name(path.name))
    with open_new(tmp) as f:
        f.write(json.dumps(data, indent=1))
    os.replace(tmp, refuse_link(path))


def manifest(directory) -> dict | None:
    """The run manifest of ``directory`` (``run_id``, ``files``), or None when it holds no run."""
    path = Path(directory) / MANIFEST
    if not path.is_file() or path.is_symlink():
        return None
    data = _read_json(path)
    files = data.get("files") if data is not None else None
    plain = isinstance(files, list) and all(isinstance(name, str) and name not in ("", ".", "..")
                                            and Path(name).name == name for name in files)
    if data is None or not isinstance(data.get("run_id"), str) or not plain:  # names only: never a path out
        raise ConfigError(("-o", f"{path} is damaged; remove the run's files by hand (and {MANIFEST}) to reuse "
                                 f"{directory}"))
    return data


def target(path) -> Path:
    """The path of a file about to be written: refused when it (or its temporary name) is a link; in a
    run directory, recorded in the manifest first, so that ``--overwrite`` knows it."""
    path = Path(path)
    refuse_link(path)
    refuse_link(path.with_name(temporary_name(path.name)))
    found = manifest(path.parent)
    if found is not None and path.name not in found["files"]:
        if path.exists():
            raise ConfigError(("-o", _foreign(path.parent, [path.name])))
        found["files"].append(path.name)
        _write_json(path.parent / MANIFEST, found)
    return path


def _foreign(directory: Path, names) -> str:
    return (f"{directory} holds {', '.join(names)}, which no schemelab run recorded there ({MANIFEST} does not "
            "list them): they are not replaced; choose another directory or move them away")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # a process of another user
        return True
    try:  # a zombie (killed, not yet reaped: in a container whose init does not reap) holds nothing
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except (OSError, IndexError):  # no /proc (macOS): alive, as os.kill says
        return True


class DirectoryLock:
    """The lock file of an output directory, held from :func:`claim` until :meth:`release`;
    ``run_id`` is the identity of the run it was claimed for (None for a study)."""

    def __init__(self, directory: Path):
        self.path = directory / LOCK
        self.held = False
        self.run_id: str | None = None

    def acquire(self) -> None:
        me = f"{os.getpid()} {socket.gethostname()}\n"
        refuse_link(self.path)
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0), 0o644)
            except FileExistsError:
                owner = self._owner()
                if owner is None:  # stale: its process is gone
                    self.path.unlink(missing_ok=True)
                    continue
                raise ConfigError(("-o", f"{self.path.parent} is in use by another schemelab process ({owner}); "
                                         f"wait for it to end or choose another directory (if no such process "
                                         f"runs, remove {self.path})")) from None
            with os.fdopen(fd, "w") as f:
                f.write(me)
            self.held = True
            return
        raise ConfigError(("-o", f"could not take the lock {self.path}"))

    def _owner(self) -> str | None:
        """'pid N on HOST' of a live owner, or None for a stale lock."""
        try:
            pid_text, host = self.path.read_text().split()[:2]
            pid = int(pid_text)
        except (OSError, ValueError):
            return None  # unreadable or half-written: its writer died while writing it
        if host == socket.gethostname() and not _alive(pid):
            return None
        return f"pid {pid} on {host}"

    def release(self) -> None:
        if self.held:
            self.path.unlink(missing_ok=True)
            self.held = False

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()


def output_directory(directory, option: str = "-o") -> Path:
    """``directory`` as a Path, refusing an empty name (it would mean the current directory)."""
    if directory is None or not str(directory).strip():
        raise ConfigError((option, "is empty; give the output directory (-o . for the current one)"))
    return Path(directory)


def prepare(directory, option: str = "-o") -> Path:
    """Create ``directory`` (a one-line error when it is a file or cannot be created or written)."""
    directory = output_directory(directory, option)
    if directory.exists() and not directory.is_dir():
        raise ConfigError((option, f"{directory} is a file, not a directory; give a directory for the outputs"))
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError((option, f"cannot create {directory}: {exc.strerror or exc}")) from None
    if not os.access(directory, os.W_OK | os.X_OK):
        raise ConfigError((option, f"{directory} is not writable; choose another directory"))
    return directory


def _names_in(directory: Path, names) -> list[str]:
    return [name for name in names if (directory / name).exists() or (directory / name).is_symlink()]


def _is_study(directory: Path) -> bool:
    return (directory / STUDY_MARKER).is_file() or ((directory / "cases").is_dir()
                                                    and (directory / "results.csv").is_file())


def _check_run_directory(directory: Path, mode: str, found: dict | None) -> None:
    for name in RUN_FILES + PICTURES:
        refuse_link(directory / name)
        refuse_link(directory / temporary_name(name))
    if _is_study(directory):
        raise ConfigError(("-o", f"{directory} holds a study (results.csv, cases/); give a run its own directory"))
    if mode == "new" and found is not None and _names_in(directory, found["files"]):
        raise ConfigError(("-o", f"{directory} already holds a run ({', '.join(_names_in(directory, found['files']))});"
                                 " pass --overwrite to replace it or --resume to continue it"))
    foreign = [name for name in _names_in(directory, RUN_FILES + PICTURES)
               if found is None or name not in found["files"]]
    if foreign:
        raise ConfigError(("-o", _foreign(directory, foreign)))
    if mode == "resume" and found is None:
        raise ConfigError(("--resume", f"no run to resume in {directory}; run without --resume to start one there"))


def claim(directory, mode: str) -> DirectoryLock:
    """Check ``directory`` for a run in ``mode`` (see the module), create it, and lock it."""
    directory = output_directory(directory)
    if mode == "resume" and not directory.is_dir():
        raise ConfigError(("--resume", f"no run to resume in {directory} (no such directory); run without "
                                       "--resume to start one there"))
    directory = prepare(directory)
    lock = DirectoryLock(directory)
    lock.acquire()
    try:
        if mode == "study":
            _claim_study(directory)
            return lock
        refuse_link(directory / MANIFEST)
        refuse_link(directory / temporary_name(MANIFEST))
        found = manifest(directory)
        _check_run_directory(directory, mode, found)
        if mode == "overwrite" and found is not None:
            for name in found["files"]:
                for path in (directory / name, directory / temporary_name(name)):
                    if path.is_file() and not path.is_symlink():
                        path.unlink()
            found = None
        if found is None:
            found = {"run_id": uuid.uuid4().hex, "files": []}
            _write_json(directory / MANIFEST, found)
        lock.run_id = found["run_id"]
    except BaseException:
        lock.release()
        raise
    return lock


def _claim_study(directory: Path) -> None:
    if manifest(directory) is not None:
        raise ConfigError(("-o", f"{directory} holds a run ({MANIFEST}); give the study its own directory"))
    for name in ("cases", "plots", "snapshots"):
        refuse_link(directory / name)
    if not _is_study(directory):
        foreign = _names_in(directory, STUDY_FILES)
        if foreign:
            raise ConfigError(("-o", f"{directory} holds {', '.join(foreign)}, which no schemelab study wrote there "
                                     "(no study marker): they are not replaced; choose another directory"))
    if not (directory / STUDY_MARKER).is_file():
        _write_json(directory / STUDY_MARKER, {"study": True})


def check_room(directory, needed_bytes: float, what: str) -> None:
    """Refuse to start when the outputs cannot fit on the disk of ``directory``."""
    free = shutil.disk_usage(directory).free
    if needed_bytes > free:
        raise ConfigError(("-o", f"{what} would need {needed_bytes / 1e9:.3g} GB and {directory} has "
                                 f"{free / 1e9:.3g} GB free; raise time.output_every or domain.h"))
