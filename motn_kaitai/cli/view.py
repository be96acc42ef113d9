"""``motn view``: the browser viewer, one self-contained HTML page (motn_kaitai.viewer)."""
from __future__ import annotations

import argparse
import sys

from ..errors import MotnError
from ..output import emit
from .args import (
    EXIT_OK, FILE_HELP, CliError, add_command, out_arg, read_bytes, source_name, wrote,
)


def _temporary_page(name: str) -> str:
    """A new file in the temporary directory for a page with no -o (kept for the browser)."""
    import os
    import re
    import tempfile
    stem = re.sub(r"[^A-Za-z0-9._-]+", "_", name)[:60] or "motn"
    fd, path = tempfile.mkstemp(prefix=f"motn-view-{stem}-", suffix=".html")
    os.close(fd)
    return path


def cmd_view(args: argparse.Namespace) -> int:
    from .. import load
    from ..viewer import build_page
    out = out_arg(args, args.file)
    data = None
    name = None
    if args.file is not None:
        label, data = read_bytes(args.file)
        try:
            load(data)  # the header and tables: a file that is not MOTN at all is an error here
        except MotnError as exc:
            raise CliError(f"{label}: {exc}") from None
        name = source_name(args.file)
    page = build_page(data, name)
    if out == "-":
        emit(page, None)
        return EXIT_OK
    target = out if out is not None else _temporary_page(name or "viewer")
    from ..output import write_atomic
    write_atomic(target, page)
    wrote(target, f"{len(page.encode()):,} bytes; open it in a web browser" if out else "")
    if out is None or args.open:
        import webbrowser
        from pathlib import Path
        if not webbrowser.open(Path(target).resolve().as_uri()):
            print(f"could not start a web browser; open {target} in one", file=sys.stderr)
    return EXIT_OK


def add_parser(sub) -> None:
    """Add ``view`` to the ``motn`` subcommands."""
    p = add_command(sub, "view", cmd_view, "see a file's motions in a web browser (one HTML page)",
             "Write one self-contained HTML page that shows FILE in a web browser: the\n"
             "sequence list (search, kind and rig filters, damaged entries with their error),\n"
             "a sequence's curves per bone with its keys, its extra-data events and a 3-D\n"
             "point preview of the root and IK targets played at 30 fps. Every script is\n"
             "inline (the JavaScript parser generated from motn.ksy among them); the page\n"
             "makes no network request and works from file://. With FILE its bytes are\n"
             "embedded and opened when the page loads; without FILE the page offers a file\n"
             "picker, drag-and-drop and the bundled sample. Without -o the page goes to a\n"
             "temporary file that is opened in the web browser. See docs/VIEWER.md.",
             "  motn view motion.bin\n  motn view motion.bin -o motion.html\n  motn view -o viewer.html\n",
             usage="motn view [-h] [FILE] [-o PAGE] [--open]")
    p.add_argument("file", nargs="?", metavar="FILE",
                   help=FILE_HELP.replace("(default: the sample bundled with the package)",
                                          "(default: none; the page offers a file picker)"))
    p.add_argument("-o", "--output", metavar="PAGE",
                   help="write the page here (atomically); - is stdout; default: a temporary "
                        "file, opened in the web browser")
    p.add_argument("--open", action="store_true", help="open the page in the web browser after "
                                                       "writing it with -o as well")
