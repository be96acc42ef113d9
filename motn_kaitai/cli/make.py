"""``motn generate``, ``motn corpus``, ``motn rebuild`` and ``motn audit``: files made, rebuilt
and checked."""
from __future__ import annotations

import argparse
import re
import sys

from ..errors import MotnError
from ..layout import MAX_ENTRIES
from ..output import emit
from .args import (
    EXIT_DAMAGED, EXIT_OK, FILE_HELP, add_command, add_output, int_in, json_text, out_arg,
    read_bytes, regions, warn, wrote,
)


def cmd_generate(args: argparse.Namespace) -> int:
    from ..synth.generator import generate
    from ..writer import to_bytes
    out = out_arg(args)
    model = generate(args.seed, profile=args.profile, sequences=args.sequences,
                     target_size=args.target_size)
    data = to_bytes(model)
    emit(data, out)
    wrote(out, f"{len(data):,} bytes, {len(model.sequences)} sequences, {args.profile} profile, "
                f"seed {args.seed}")
    return EXIT_OK


#: Largest --target-size: the header's entry count (at most 4,094 entries) keeps a
#: generated file under about 4.7 MB (realistic profile), so more is never reached.
MAX_TARGET_SIZE = 4 << 20


def size_arg(text: str) -> int:
    """A byte count for --target-size: digits with an optional k or M suffix (1024-based)."""
    m = re.fullmatch(r"\s*(\d+)\s*([kKmM]?)\s*", text)
    if not m or int(m.group(1)) == 0:
        raise argparse.ArgumentTypeError(f"{text!r} is not a size (e.g. 200000, 500k, 2M)")
    size = int(m.group(1)) << {"": 0, "k": 10, "m": 20}[m.group(2).lower()]
    if size > MAX_TARGET_SIZE:
        raise argparse.ArgumentTypeError(
            f"{text} is more than {MAX_TARGET_SIZE >> 20}M; a MOTN file holds at most "
            f"{MAX_ENTRIES:,} entries, so a generated file stays below about 5 MB")
    return size


def cmd_corpus(args: argparse.Namespace) -> int:
    from ..synth.conformance import write_suite
    manifest = write_suite(args.directory, force=args.force)
    print(f"wrote {args.directory}: {len(manifest['files'])} files, manifest.json and README.md",
          file=sys.stderr)
    return EXIT_OK


def _where(data: bytes, motn, ofs: int) -> str:
    """The region of the file that byte ``ofs`` falls in."""
    for name, start, size in regions(data, motn):
        if start <= ofs < start + size:
            return name
    return "past the end of the input"


def cmd_rebuild(args: argparse.Namespace) -> int:
    from .. import load
    from ..writer import to_bytes
    out_path = out_arg(args)
    label, data = read_bytes(args.input)
    try:
        # what writer.rebuild does, on bytes already read, so the result can be compared
        model = load(data)
        out = to_bytes(model, strict=False)
    except MotnError as exc:
        raise MotnError(f"{label}: {exc}") from None
    emit(out, out_path)
    if out == data:
        wrote(out_path, f"{len(out):,} bytes, identical to the input")
        return EXIT_OK
    # never claim success for a copy that is not exact: say what differs and what is damaged
    from ..writer import difference
    first = next((i for i, (a, b) in enumerate(zip(data, out)) if a != b), min(len(data), len(out)))
    wrote(out_path, f"{len(out):,} bytes")
    for _, error in model.damaged():
        warn(f"damaged in the input: {error}")
    warn(f"the output differs from the input: {difference(data, out)} "
          f"(in the input's {_where(data, model, first)})")
    return EXIT_DAMAGED


def cmd_audit(args: argparse.Namespace) -> int:
    from .. import audit as audit_mod
    out = out_arg(args, args.file)
    label, data = read_bytes(args.file)
    report = audit_mod.audit(data)
    text = json_text(report.to_dict()) if args.json else f"{label}: {report.format()}"
    if not text.endswith("\n"):
        text += "\n"
    emit(text, out)
    return EXIT_OK if report.ok else EXIT_DAMAGED


def add_parser(sub) -> None:
    """Add ``generate``, ``corpus``, ``rebuild``, ``audit`` to the ``motn`` subcommands."""
    p = add_command(sub, "generate", cmd_generate, "write a random valid MOTN file",
             "Write a synthetic MOTN file made from a seed (the same arguments give the same\n"
             "file). Profile coverage reaches every branch of the format; realistic draws from\n"
             "the statistics of the game's file (docs/WRITING.md).",
             "  motn generate --seed 1 -o random.motn\n  motn generate --seed 1 -o - | motn info -\n"
             "  motn generate --profile realistic --seed 7 --sequences 300 -o real-like.motn\n"
             "  motn generate --profile realistic --seed 7 --target-size 2M -o big.motn\n")
    p.add_argument("--seed", type=int_in(0), required=True, help="random seed (0 or more)")
    p.add_argument("-o", "--output", required=True, metavar="FILE",
                   help="file to write; - is stdout")
    p.add_argument("--profile", choices=("coverage", "realistic"), default="coverage",
                   help="coverage (default): every branch; realistic: looks like the game's data")
    p.add_argument("--sequences", type=int_in(1, MAX_ENTRIES), metavar="N",
                   help="number of table entries (coverage: at least its 27 fixed ones; "
                        "realistic default: 120)")
    p.add_argument("--target-size", type=size_arg, metavar="SIZE",
                   help="add sequences until the file has at least SIZE bytes (k, M suffixes; "
                        f"at most {MAX_TARGET_SIZE >> 20}M)")

    p = add_command(sub, "corpus", cmd_corpus, "write a conformance suite for MOTN readers",
             "Write files of both profiles into DIR with, for each, the expected JSON dump\n"
             "(and per-frame samples for some), a manifest.json (sha256, what each file\n"
             "exercises, profile, seed) and a README.md on checking a reader against them.",
             "  motn corpus motn-conformance/\n")
    p.add_argument("directory", metavar="DIR", help="directory to write (created if missing)")
    p.add_argument("--force", action="store_true",
                   help="write into a DIR that is not empty (its suite files are replaced)")

    p = add_command(sub, "rebuild", cmd_rebuild, "load a file and write it back",
             "Load IN into the model and write it to OUT. Says whether the bytes are\n"
             "identical; if not (a damaged input), says what differs and exits with 1.",
             "  motn rebuild motion.bin -o rebuilt.bin && cmp motion.bin rebuilt.bin\n")
    p.add_argument("input", metavar="IN", help="MOTN file to read; - reads stdin")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="file to write; - is stdout")

    p = add_command(sub, "audit", cmd_audit, "check that every byte is accounted for",
             "Check every region and record of FILE; exit status 1 if the audit is not ok.\n"
             "(python -m motn_kaitai audit runs this same command.)",
             "  motn audit\n  motn audit motion.bin --json -o audit.json\n")
    p.add_argument("file", nargs="?", metavar="FILE", help=FILE_HELP)
    p.add_argument("--json", action="store_true", help="the report as JSON")
    add_output(p)
