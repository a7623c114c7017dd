"""Output directories: refusing to mix runs, a lock against two writers, room on the disk.

A run writes into ``-o DIR``. :func:`claim` checks, before anything is computed, that DIR is a
directory that can be written, takes its lock (``DIR/.schemelab.lock``, holding the owner's pid
and host; a lock whose process has ended is stale and taken over), and then, by ``mode``:

- ``new``: DIR must not hold a run already (one-line error suggesting ``--overwrite`` or
  ``--resume``);
- ``overwrite``: the files of the run already there are removed, pictures included;
- ``resume``: the run there is kept (the runner verifies it).

Studies take the same lock on their directory (``mode="study"``: the finished cases are kept).
"""

from __future__ import annotations

import os
import shutil
import socket
from pathlib import Path

from .errors import ConfigError

LOCK = ".schemelab.lock"
RUN_FILES = ("config.yaml", "diagnostics.csv", "fields.nc", "summary.json", "checkpoint.npz")
PICTURES = ("density.png", "diagnostics.png", "pressure.png", "density.gif", "density.mp4")
TEMPORARY = ("config.yaml.tmp", "summary.json.tmp", "diagnostics.csv.tmp", "fields.nc.tmp", "checkpoint.tmp.npz")
MODES = ("new", "overwrite", "resume", "study")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # a process of another user
        return True
    return True


class DirectoryLock:
    """The lock file of an output directory, held from :func:`claim` until :meth:`release`."""

    def __init__(self, directory: Path):
        self.path = directory / LOCK
        self.held = False

    def acquire(self) -> None:
        me = f"{os.getpid()} {socket.gethostname()}\n"
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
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


def claim(directory, mode: str) -> DirectoryLock:
    """Check ``directory`` for a run in ``mode`` (see the module), create it, and lock it."""
    directory = Path(directory)
    if directory.exists() and not directory.is_dir():
        raise ConfigError(("-o", f"{directory} is a file, not a directory; give a directory for the outputs"))
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(("-o", f"cannot create {directory}: {exc.strerror}")) from None
    if not os.access(directory, os.W_OK | os.X_OK):
        raise ConfigError(("-o", f"{directory} is not writable; choose another directory"))
    lock = DirectoryLock(directory)
    lock.acquire()
    try:
        held = [name for name in RUN_FILES if (directory / name).exists()]
        if mode == "new" and held:
            raise ConfigError(("-o", f"{directory} already holds a run ({', '.join(held)}); pass --overwrite to "
                                     "replace it or --resume to continue it"))
        if mode == "overwrite":
            for name in RUN_FILES + PICTURES + TEMPORARY:
                (directory / name).unlink(missing_ok=True)
    except BaseException:
        lock.release()
        raise
    return lock


def check_room(directory, needed_bytes: float, what: str) -> None:
    """Refuse to start when the outputs cannot fit on the disk of ``directory``."""
    free = shutil.disk_usage(directory).free
    if needed_bytes > free:
        raise ConfigError(("-o", f"{what} would need {needed_bytes / 1e9:.3g} GB and {directory} has "
                                 f"{free / 1e9:.3g} GB free; raise time.output_every or domain.h"))
