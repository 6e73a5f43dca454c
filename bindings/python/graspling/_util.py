"""Small pieces the commands share: argument types that refuse empty or senseless values, the
exclusive lock a run (or a study) holds on its folder, and atomic file writes."""

from __future__ import annotations

import argparse
import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Callable

try:
    import fcntl
except ImportError:  # not POSIX: runs are not locked there
    fcntl = None  # type: ignore[assignment]  # (mypy types the name as the module only)

# The lock file a run or a study keeps in its folder (left there: removing it would let a
# third run lock a new file while a second still holds the old one).
LOCK_FILE = ".graspling.lock"


def atomic_write(path: Path | str, data: str | bytes) -> None:
    """Writes ``path`` by a temporary file beside it and a rename, so a kill leaves the old
    file or the new one, never half of one. Text keeps its own line ends (a CSV's too)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        if isinstance(data, bytes):
            with os.fdopen(fd, "wb") as fb:
                fb.write(data)
        else:
            with os.fdopen(fd, "w", newline="") as ft:
                ft.write(data)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def nonempty(what: str, kind: Callable[[str], object] = str) -> Callable[[str], object]:
    """An argparse type: the text as ``kind`` unless it is empty (``--out ''`` names nothing;
    falling back to a default would write somewhere the user did not ask for)."""

    def parse(text: str) -> object:
        if not text.strip():
            raise argparse.ArgumentTypeError(f"must name {what}, got an empty string")
        return kind(text)

    parse.__name__ = what
    return parse


def int_in(lo: int, hi: int) -> Callable[[str], int]:
    """An argparse type: a whole number in [lo, hi]."""

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a whole number, got {text!r}") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"must be in [{lo}, {hi}], got {v}")
        return v

    parse.__name__ = f"a whole number in [{lo}, {hi}]"
    return parse


class LockedError(RuntimeError):
    """The folder is locked by another run or study."""


@contextlib.contextmanager
def folder_lock(folder: Path, what: str = "run") -> Iterator[None]:
    """Holds an exclusive lock on ``folder`` (creating it) until the block ends; LockedError at
    once when another process holds it. The lock is an flock on ``folder/.graspling.lock``,
    released by the kernel when the process ends, however it ends."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    if fcntl is None:
        yield  # type: ignore[unreachable]  # (reachable where there is no fcntl: mypy checks POSIX)
        return
    fd = os.open(folder / LOCK_FILE, os.O_RDWR | os.O_CREAT | getattr(os, "O_CLOEXEC", 0), 0o644)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise LockedError(
                f"{folder} is in use by another {what} (it holds {folder / LOCK_FILE}); "
                f"wait for it to end, or choose another folder"
            ) from None
        yield
    finally:
        os.close(fd)  # releases the lock
