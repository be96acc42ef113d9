"""The ``motn`` command line: list, inspect, export, plot, generate, rebuild
and audit MOTN files. Run ``motn --help`` or ``motn COMMAND --help``.

Every command that reads a file uses the sample bundled with the package when
no FILE is given (``-`` reads stdin). Malformed input and bad usage give one
line ``motn: error: ...`` and exit status 2; a file that loads but has damaged
sequences, or a sequence an output cannot hold, gives a warning per sequence
and exit status 1. See docs/CLI.md.

Each command group is a module of this folder with its own ``add_parser(sub)``;
``build_parser`` calls them in the order of ``COMMAND_MODULES``.
"""
from __future__ import annotations

import argparse
import os
import re
import signal
import sys
from collections.abc import Sequence as Seq

from .._version import __version__
from ..errors import MotnError
from ..output import OutputError
from . import dump, gltf, inspect, make, sample, view
from .args import EXIT_ERROR, EXIT_OK, PROG, CliError, Formatter


#: The command groups, in the order ``motn --help`` lists their commands.
COMMAND_MODULES = (inspect, dump, gltf, sample, make, view)


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser of ``motn``."""
    parser = argparse.ArgumentParser(
        prog=PROG, formatter_class=Formatter,
        description="Read, export, plot and write Shenmue MOTN motion files (motion.bin).\n"
                    "With no FILE, commands use the small sample bundled with the package;\n"
                    "FILE - reads stdin.",
        epilog="examples:\n  motn info\n  motn list ../shared/corpus/motion.bin --grep walk\n"
               "  motn dump motion.bin A_WALK_L_02 -o walk.json\n\n"
               "exit status: 0 ok, 1 some sequences damaged or left out (the rest still\n"
               "written), 2 bad usage or malformed input. See docs/CLI.md.")
    parser.add_argument("--version", action="version", version=f"motn-kaitai {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    for command_module in COMMAND_MODULES:
        command_module.add_parser(sub)
    return parser


def main(argv: Seq[str] | None = None) -> int:
    """Run ``motn`` with ``argv`` (default: sys.argv[1:]); return the exit status.
    Usage errors (argparse's) exit through SystemExit with status 2."""
    try:
        return _run(argv)
    except BrokenPipeError:
        _stdout_gone()
        return EXIT_OK


def _stdout_gone() -> None:
    """The reader went away (``motn list | head``): not an error. Point stdout at
    /dev/null so the interpreter's final flush does not complain either."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass


def _run(argv: Seq[str] | None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    _terminate_cleanly()
    try:
        import numpy as np
        # A damaged binary16 word gives NaN or infinity: the commands say so once
        # (_warn_non_finite) rather than letting numpy print a warning per operation.
        with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
            return args.func(args)
    except (MotnError, CliError, OutputError) as exc:
        _error(str(exc))
    except re.error as exc:
        _error(f"--grep: bad regular expression: {exc}")
    except ImportError as exc:
        if getattr(exc, "name", None) == "matplotlib" or "matplotlib" in str(exc):
            _error("plot needs matplotlib: pip install 'motn-kaitai[plot]'")
        else:
            _error(f"this install is incomplete: {exc}")
    except BrokenPipeError:
        raise
    except KeyboardInterrupt:
        print(file=sys.stderr)
        return 130
    except Terminated:
        return 128 + signal.SIGTERM
    except OSError as exc:  # e.g. no space left on the device behind stdout
        _error(f"cannot write the output: {exc.strerror or exc}")
    except Exception as exc:
        if os.environ.get("MOTN_DEBUG"):
            raise
        _error(f"internal error ({type(exc).__name__}: {exc}); "
               "rerun with MOTN_DEBUG=1 for the traceback and please report it")
    return EXIT_ERROR


class Terminated(BaseException):
    """SIGTERM arrived (e.g. from ``timeout``): unwind so temporary files are removed."""


def _on_sigterm(signum, frame) -> None:
    raise Terminated()


def _terminate_cleanly() -> None:
    """Turn SIGTERM into an exception, as Ctrl-C is, so output.write_atomic's cleanup runs
    (SIGKILL cannot be caught: it can leave a ``.NAME.motn-*.tmp`` file next to the output)."""
    try:
        signal.signal(signal.SIGTERM, _on_sigterm)
    except ValueError:
        pass  # not the main thread: keep the default


def _error(message: str) -> None:
    print(f"{PROG}: error: " + " ".join(message.split()), file=sys.stderr)
