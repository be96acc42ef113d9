"""What every ``motn`` command shares: exit codes, the user-error type, reading and loading
the input, finding sequences, warnings, output arguments and the argparse helpers."""
from __future__ import annotations

import argparse
import os
import re
import select
import shlex
import sys
from dataclasses import dataclass
from pathlib import Path
from collections.abc import Callable

from ..errors import MotnError
from ..model import MotnFile
from ..output import check_writable


PROG = "motn"
EXIT_OK, EXIT_DAMAGED, EXIT_ERROR = 0, 1, 2


class CliError(Exception):
    """A user error the command reports as one line and exit status 2."""


@dataclass
class Input:
    """A loaded input file: its label for messages, its bytes, its model and the
    FILE argument as given (None for the bundled sample), to build commands to suggest."""
    label: str
    data: bytes
    motn: MotnFile
    file: str | None = None

    def command(self, *words: str) -> str:
        """A ``motn`` command line on this input that works as printed."""
        file = [self.file] if self.file is not None else []
        return " ".join(shlex.quote(w) for w in [PROG, words[0], *file, *words[1:]])


def _sample_path() -> Path:
    try:
        from .. import sample_path
    except ImportError:
        raise CliError("no FILE given and this install has no bundled sample") from None
    path = Path(sample_path())
    if not path.is_file():
        raise CliError(f"no FILE given and the bundled sample is missing at {path}")
    return path


def looks_like_file(arg: str) -> bool:
    """Whether a positional argument names a file rather than a sequence:
    ``-`` (stdin), an existing path, or anything with a path separator or a
    .bin/.motn suffix (which, if missing, is reported as a missing file)."""
    return (arg == "-" or os.path.exists(arg) or os.sep in arg or "/" in arg
            or arg.lower().endswith((".bin", ".motn")))


def _check_stdin_unused() -> None:
    """Refuse to read the bundled sample while data is piped in: ``cat f | motn info``
    must not summarise another file. Only readable data counts (a terminal, an
    empty or idle pipe and /dev/null do not); the byte read is not needed."""
    try:
        fd = sys.stdin.fileno()
        if os.isatty(fd) or not select.select([fd], [], [], 0)[0] or not os.read(fd, 1):
            return
    except (OSError, ValueError, AttributeError):
        return
    raise CliError("data is piped to stdin but no FILE was given: give FILE - to read stdin "
                   "(with no FILE, motn reads its bundled sample)")


#: Largest input read, so a wrong path (a device, a huge file) cannot exhaust memory;
#: the retail motion.bin is 1.8 MB.
MAX_INPUT = 512 << 20


def read_bytes(file: str | None) -> tuple[str, bytes]:
    """(label, bytes) of FILE (``-`` is stdin), or of the bundled sample when FILE is None."""
    if file == "-":
        data = sys.stdin.buffer.read(MAX_INPUT + 1)
        if len(data) > MAX_INPUT:
            raise CliError(f"stdin: more than {MAX_INPUT >> 20} MiB; not a MOTN file")
        return "stdin", data
    if file is None:
        _check_stdin_unused()
    path = Path(file) if file is not None else _sample_path()
    label = str(path) if file is not None else f"{path.name} [bundled sample]"
    try:
        if path.is_dir():
            raise CliError(f"cannot read {path}: it is a directory")
        if path.exists() and not path.is_file():
            raise CliError(f"cannot read {path}: not a regular file")
        if path.exists() and path.stat().st_size > MAX_INPUT:
            raise CliError(f"cannot read {path}: {path.stat().st_size:,} bytes is more than "
                           f"the {MAX_INPUT >> 20} MiB limit; not a MOTN file")
        return label, path.read_bytes()
    except OSError as exc:
        raise CliError(f"cannot read {path}: {exc.strerror or exc}") from None


def source_name(file: str | None) -> str:
    """The file name a dump records as its source: FILE's base name, ``stdin`` for ``-``,
    or the bundled sample's name."""
    if file == "-":
        return "stdin"
    return Path(file).name if file is not None else _sample_path().name


def load_input(file: str | None) -> Input:
    """Read and load FILE (or the bundled sample); MotnError propagates."""
    from .. import load
    label, data = read_bytes(file)
    try:
        motn = load(data)
    except MotnError as exc:
        raise MotnError(f"{label}: {exc}") from None
    return Input(label, data, motn, file)


def find_sequence(inp: Input, key: str):
    from ..model import lookup
    try:
        return lookup(inp.motn, key)
    except KeyError as exc:
        message = f"{inp.label}: {exc.args[0]}"
        if inp.file is None:
            message += _file_hint(key)
        raise CliError(message) from None


def _file_hint(key: str) -> str:
    """For a SEQ looked up in the bundled sample: a hint when it may have meant a file."""
    near = [p for p in (key + ".bin", key + ".motn") if os.path.isfile(p)]
    if near:
        return f" (no file {key!r} either; did you mean the file {near[0]}?)"
    return f" (and there is no file named {key!r})"


def split_file(items: list[str]) -> tuple[str | None, list[str]]:
    """Split ``[FILE] [SEQ...]``: the first item is FILE when it looks like one."""
    if items and looks_like_file(items[0]):
        return items[0], items[1:]
    return None, items


def file_and_seq(items: list[str], command: str) -> tuple[str | None, str]:
    """Split ``[FILE] SEQ``."""
    if len(items) == 2:
        return items[0], items[1]
    if len(items) == 1 and not looks_like_file(items[0]):
        return None, items[0]
    if len(items) > 2:
        raise CliError(f"{command}: too many arguments (usage: motn {command} [FILE] SEQ)")
    raise CliError(f"{command}: give a sequence name or index (usage: motn {command} [FILE] SEQ)")


def shown(name: str) -> str:
    """A name from a file as printed: control characters (ANSI escapes...) escaped."""
    return name if name.isprintable() else name.encode("unicode_escape").decode("ascii")


def warn(message: str) -> None:
    print(f"{PROG}: warning: {message}", file=sys.stderr)


def out_arg(args: argparse.Namespace, file: str | None = None) -> str | None:
    """The -o argument (None or ``-`` for stdout), checked writable before any work and
    never the input ``file``."""
    out = getattr(args, "output", None)
    if out is not None and out != "-":
        check_writable(out, probe=True)
        not_the_input(out, file)
    return out


def not_the_input(out: str, file: str | None) -> None:
    """Refuse an output that is the input file: only ``rebuild`` writes MOTN back."""
    if file is None or file == "-":
        return
    try:
        same = os.path.samefile(out, file)
    except OSError:
        same = False  # the output does not exist yet
    if same:
        raise CliError(f"refusing to overwrite the input {file} with this command's output; "
                       "give another -o")


def wrote(out: str | None, what: str) -> None:
    """The stderr line after writing a file (to stdout: the data says it all)."""
    if out is not None and out != "-":
        print(f"wrote {out} ({what})" if what else f"wrote {out}", file=sys.stderr)


def json_text(obj) -> str:
    import json
    from ..export import finite
    return json.dumps(finite(obj), indent=2, allow_nan=False) + "\n"


def grep_sequences(pattern: str | None, seqs: list, inp: Input, *, none_ok: bool = False) -> list:
    """The sequences whose name matches ``pattern`` (a case-insensitive regex), all when None;
    no match is an error unless ``none_ok`` (``motn list``, which follows grep)."""
    if pattern is None:
        return seqs
    regex = re.compile(pattern, re.IGNORECASE)
    chosen = [s for s in seqs if regex.search(s.name)]
    if not chosen and not none_ok:
        raise CliError(f"{inp.label}: no sequence name matches {pattern!r}")
    return chosen


def file_first(items: list[str], command: str) -> None:
    """Refuse SEQ FILE (the arguments swapped): a first item that is no file, then one that
    is, gets the command the right way round."""
    if len(items) >= 2 and not os.path.exists(items[0]) and os.path.isfile(items[1]) \
            and items[0] != "-":
        import shlex
        right = " ".join(shlex.quote(a) for a in [items[1], items[0], *items[2:]])
        raise CliError(f"FILE comes first: {items[1]} is a file and {items[0]} is not; "
                       f"`motn {command} {right}`")


def regions(data: bytes, motn) -> list[tuple[str, int, int]]:
    """(region, absolute offset, size) for each region of the file."""
    from .. import spec
    h = spec.parse(data).header
    n = len(motn.sequences)
    trailer = len(motn.trailer)
    table_end = h.ofs_sequence_table + 8 * n
    return [("header", 0, h.ofs_sequence_table),
            ("sequence table", h.ofs_sequence_table, 8 * n),
            ("extra data", table_end, h.ofs_name_table - table_end),
            ("name table", h.ofs_name_table, h.ofs_data - h.ofs_name_table),
            ("data", h.ofs_data, len(data) - trailer - h.ofs_data),
            ("trailer", len(data) - trailer, trailer)]


def report_left_out(seqs: list, layout: str) -> int:
    """Warn about each sequence ``layout`` cannot hold; EXIT_DAMAGED if there is one."""
    from ..export import unrepresentable
    left_out = unrepresentable(seqs, layout)
    for msg in left_out:
        warn(msg)
    if left_out:
        warn(f"{len(left_out)} sequence(s) left out of the {layout} output")
    return EXIT_DAMAGED if left_out else EXIT_OK


class Formatter(argparse.RawDescriptionHelpFormatter):
    pass


def add_command(sub, name: str, func: Callable, help_: str, description: str, examples: str,
         usage: str | None = None):
    p = sub.add_parser(name, help=help_, description=description, usage=usage,
                       epilog="examples:\n" + examples, formatter_class=Formatter)
    p.set_defaults(func=func)
    return p


FILE_HELP = "MOTN file; - reads stdin (default: the sample bundled with the package)"
UNITS = ("rad", "deg", "rev")
#: The one default rotation unit of every command, as in the Python API.
DEFAULT_UNIT = "rad"


def int_in(lo: int, hi: int | None = None) -> Callable[[str], int]:
    """An argparse type: an integer from ``lo`` to ``hi`` (no upper bound when None)."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < lo or (hi is not None and value > hi):
            bound = f"from {lo} to {hi}" if hi is not None else f"of at least {lo}"
            raise argparse.ArgumentTypeError(f"{value} is out of range: give an integer {bound}")
        return value
    parse.__name__ = "integer"
    return parse


def bone_arg(text: str) -> str:
    """An argparse type: a bone id 0-127 or a bone name of the human rig (any case)."""
    from ..bones import HUMAN_BONES
    if text.isdigit():
        if int(text) > 127:
            raise argparse.ArgumentTypeError(f"bone id {text} is out of range: ids are 0-127")
        return text
    if text.lower() not in {n.lower() for n in HUMAN_BONES.values()}:
        raise argparse.ArgumentTypeError(
            f"{text!r} is neither a bone id (0-127) nor a bone name ("
            + ", ".join(HUMAN_BONES.values()) + ")")
    return text


def add_unit(p) -> None:
    p.add_argument("--unit", choices=UNITS, default=DEFAULT_UNIT,
                   help=f"rotation unit: radians, degrees or revolutions (default: {DEFAULT_UNIT});"
                        " positions are always metres")


def add_selection(p) -> None:
    """FILE and SEQ... as one positional list (``args.items``, split by :func:`split_file`)
    and ``--grep PATTERN``: how dump and export choose sequences."""
    p.add_argument("items", nargs="*", metavar="FILE|SEQ",
                   help=FILE_HELP + "; sequence names or table indexes (default: all)")
    p.add_argument("--grep", metavar="PATTERN",
                   help="only names matching this regular expression (case-insensitive)")


def add_output(p, what: str = "OUT") -> None:
    p.add_argument("-o", "--output", metavar=what,
                   help="write here (atomically) instead of stdout; - is stdout")
