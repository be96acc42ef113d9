"""Writing command output: stdout, or a file replaced atomically.

A file is written to a temporary file in the same directory and renamed over
the target, so a reader never sees half a file and a failed run leaves the old
file intact. The target's directory must exist: a missing directory is an
error rather than being created, so a typo in a path does not silently make
new directories.
"""
from __future__ import annotations

import os
import sys
import tempfile
from collections.abc import Iterable
from pathlib import Path


class OutputError(OSError):
    """The output cannot be written (missing directory, permissions...)."""


#: mkstemp's random part and the ".tmp" suffix, plus the "." and ".motn-" around the name.
_TEMP_EXTRA = 8 + 4 + 1 + 6


def temp_prefix(target: Path) -> str:
    """``.NAME.motn-`` for the temporary file next to ``target``, NAME cut so the whole
    temporary name fits the file system's name limit (a 255-character target stays
    writable). A leftover one (after SIGKILL) is recognisable by ``.motn-*.tmp``."""
    parent = target.parent if str(target.parent) else Path(".")
    try:
        name_max = os.pathconf(parent, "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):
        name_max = 255
    return f".{target.name[:max(1, name_max - _TEMP_EXTRA)]}.motn-"


def check_writable(path: str | os.PathLike, *, probe: bool = False) -> Path:
    """The target as a Path; raises OutputError if its directory is missing.

    With ``probe``, also make sure it can really be written, before any work:
    a device or FIFO must be writable, and for a file a temporary file is
    created (and removed) in its directory, which is what writing will do.
    """
    target = Path(path)
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise OutputError(f"cannot write {target}: directory {parent} does not exist")
    if target.is_dir():
        raise OutputError(f"cannot write {target}: it is a directory")
    if probe:
        if _is_special(target):
            if not os.access(target, os.W_OK):
                raise OutputError(f"cannot write {target}: permission denied")
        else:
            real = Path(os.path.realpath(target)) if target.is_symlink() else target
            try:
                fd, tmp = tempfile.mkstemp(prefix=temp_prefix(real), suffix=".tmp",
                                           dir=real.parent if str(real.parent) else ".")
                os.close(fd)
                os.unlink(tmp)
            except OSError as exc:
                raise OutputError(f"cannot write {target}: {exc.strerror or exc}") from None
    return target


def _is_special(target: Path) -> bool:
    """A device, FIFO or socket (``/dev/null``, ``/dev/stdout``, a named pipe)."""
    try:
        return target.exists() and not target.is_file()
    except OSError:
        return False


def write_atomic(path: str | os.PathLike, data: bytes | str) -> Path:
    """Write ``data`` (text is UTF-8) to ``path`` through a temp file and rename.

    A symlink is followed (its target is replaced, not the link). A device or
    FIFO such as ``/dev/null`` is written to directly: renaming over it would
    replace the device node itself.
    """
    return write_chunks_atomic(path, [data])


def write_chunks_atomic(path: str | os.PathLike, chunks: Iterable[bytes | str]) -> Path:
    """:func:`write_atomic` of the concatenated ``chunks``, each written to the temporary
    file as soon as it is made (a large output is never held whole). If making a chunk
    raises, the temporary file is removed and the target is left as it was. A device or
    FIFO gets the chunks only once all are made, as stdout does (see :func:`emit_chunks`)."""
    target = check_writable(path)
    if _is_special(target):
        payload = [_encoded(chunk) for chunk in chunks]
        try:
            with open(target, "wb") as fh:
                for data in payload:
                    fh.write(data)
        except OSError as exc:
            raise OutputError(f"cannot write {target}: {exc.strerror or exc}") from None
        return target
    if target.is_symlink():
        target = Path(os.path.realpath(target))
        check_writable(target)
    try:
        fd, tmp = tempfile.mkstemp(prefix=temp_prefix(target), suffix=".tmp", dir=target.parent)
    except OSError as exc:
        raise OutputError(f"cannot write {target}: {exc.strerror or exc}") from None
    try:
        with os.fdopen(fd, "wb") as fh:
            for chunk in chunks:
                fh.write(_encoded(chunk))
            fh.flush()
            os.fsync(fh.fileno())
        try:
            mode = os.stat(target).st_mode & 0o7777  # replacing a file keeps its mode
        except FileNotFoundError:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask  # mkstemp makes 0600; give the usual mode
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(exc, OSError):
            raise OutputError(f"cannot write {target}: {exc.strerror or exc}") from None
        raise
    return target


def _encoded(chunk: bytes | str) -> bytes:
    return chunk.encode("utf-8") if isinstance(chunk, str) else chunk


def emit(data: bytes | str, out: str | os.PathLike | None) -> None:
    """Write ``data`` to ``out``, or to stdout when ``out`` is None or ``-``."""
    if out is None or str(out) == "-":
        if isinstance(data, bytes):
            sys.stdout.flush()
            sys.stdout.buffer.write(data)
            sys.stdout.buffer.flush()
        else:
            sys.stdout.write(data)
            sys.stdout.flush()
    else:
        write_atomic(out, data)


def emit_chunks(chunks: Iterable[bytes | str], out: str | os.PathLike | None) -> None:
    """:func:`emit` of the concatenated ``chunks``: a file gets each as it is made (through
    the temporary file); stdout gets them once all are made, so a run that fails midway
    writes nothing there, as with :func:`emit`."""
    if out is None or str(out) == "-":
        for chunk in list(chunks):
            emit(chunk, None)
    else:
        write_chunks_atomic(out, chunks)
