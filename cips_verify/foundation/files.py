"""The files the tool reads and writes: regular files in, whole files out, inputs never overwritten.

Reading: a FIFO, a device or a socket is refused before a byte is read (opening a FIFO for
reading blocks until someone writes, so `check`, `simulate` and `export` would wait forever); the
file is opened non-blocking and checked with `fstat` on the open descriptor, so a path swapped
for a FIFO between a check and the open cannot hang us either. A size limit is checked before
and while reading.

Writing: a report, certificate or export goes to a temporary file in the target's directory and
is renamed over the target (`os.replace`, atomic on POSIX), so a concurrent reader sees the old
file or the new one, never a half-written or empty one, and an interrupted run leaves the old
file in place. An output that is one of the run's inputs is refused before anything is written
(`check v.yaml -o v.yaml` used to truncate the spec before reading it). A missing parent
directory is an error, never created: a typo in a path must not scatter directories. An
existing target that is not a regular file (`/dev/null`, `/dev/stdout`) is written in place.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import IO

from .errors import UsageError

_KINDS = (
    (stat.S_ISDIR, "a directory"),
    (stat.S_ISFIFO, "a named pipe (FIFO)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)


def _kind(mode: int) -> str:
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


@contextlib.contextmanager
def _open_regular(path: str | os.PathLike[str], limit: int, what: str) -> Iterator[IO[bytes]]:
    name = os.fsdecode(os.fspath(path))
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except FileNotFoundError:
        raise UsageError(f"{name}: no such file") from None
    except OSError as exc:
        raise UsageError(f"{name}: cannot open the {what} ({exc.strerror or exc})") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise UsageError(f"{name}: is {_kind(info.st_mode)}, not a regular file: give the path of a {what}")
        if info.st_size > limit:
            raise UsageError(f"{name}: the {what} is {info.st_size} bytes, larger than the {limit} bytes allowed")
        os.set_blocking(fd, True)
    except BaseException:
        os.close(fd)
        raise
    with os.fdopen(fd, "rb") as handle:
        yield handle


def require_regular(path: str | os.PathLike[str], limit: int, what: str = "file") -> None:
    """Refuse, in one line naming the file, a path that is missing, not a regular file or
    larger than `limit` bytes, for a reader that opens the file itself afterwards."""
    with _open_regular(path, limit, what):
        pass


def read_bytes(path: str | os.PathLike[str], limit: int, what: str = "file") -> bytes:
    """The bytes of the regular file at `path`, at most `limit` of them, or a one-line UsageError
    that names the file."""
    with _open_regular(path, limit, what) as handle:
        try:
            data = handle.read(limit + 1)
        except OSError as exc:  # /proc/self/mem is "regular" but gives EIO
            raise UsageError(f"{os.fsdecode(os.fspath(path))}: cannot read the {what} ({exc.strerror or exc})") from None
    if len(data) > limit:
        raise UsageError(f"{os.fsdecode(os.fspath(path))}: the {what} is larger than the {limit} bytes allowed")
    return data


def _same(a: Path, b: Path) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:  # one of them does not exist (yet): only a path can then be shared
        return a.resolve() == b.resolve()


def refuse_inputs(outputs: Iterable[tuple[str, Path]], inputs: Iterable[Path]) -> None:
    """Refuse an output that is an input, or two outputs that are one file; `outputs` pairs an
    option's name with its path, for the message."""
    inputs = list(inputs)
    seen: list[tuple[str, Path]] = []
    for option, out in outputs:
        for source in inputs:
            if _same(out, source):
                raise UsageError(
                    f"{option} {out}: that is the input {source}; writing it would destroy it: choose another output path"
                )
        for other, earlier in seen:
            if _same(out, earlier):
                raise UsageError(f"{option} {out} and {other} {earlier} are the same file: choose two paths")
        seen.append((option, out))


def require_parent(path: Path, option: str) -> None:
    """A file output's directory must exist: a typo is an error, not a new directory."""
    parent = path.absolute().parent
    if not parent.is_dir():
        raise UsageError(f"{option} {path}: the directory {parent} does not exist: create it first")


def ensure_directory(path: Path, option: str) -> None:
    """An output directory (`--certificates DIR`, `export -o DIR`) is created if missing, one
    level only: its own parent must exist."""
    if path.is_dir():
        return
    if path.exists():
        raise UsageError(f"{option} {path}: exists and is not a directory")
    require_parent(path, option)
    try:
        path.mkdir()
    except OSError as exc:
        raise UsageError(f"{option} {path}: cannot create the directory ({exc.strerror})") from None


def _mode(target: Path) -> int:
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


@contextlib.contextmanager
def atomic(path: Path, option: str = "output") -> Iterator[IO[str]]:
    """A text handle whose content replaces `path` in one rename when the block ends normally;
    on an exception (an error, Ctrl-C) the target is left as it was and the temporary removed."""
    target = path.resolve() if path.exists() else path.absolute()
    if target.exists() and not target.is_file():  # /dev/null, /dev/stdout, a FIFO: no rename
        with open(target, "w", encoding="utf-8") as handle:
            yield handle
        return
    require_parent(path, option)
    try:
        fd, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    except OSError as exc:
        raise UsageError(f"{option} {path}: cannot write in {target.parent} ({exc.strerror})") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(temporary, _mode(target))
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temporary)
        raise


def write_text(path: Path, text: str, option: str = "output") -> None:
    """Write `text` to `path` atomically (see `atomic`); OS errors become one line."""
    try:
        with atomic(path, option) as handle:
            handle.write(text)
    except OSError as exc:
        raise UsageError(f"{option} {path}: cannot write the file ({exc.strerror or exc})") from None
