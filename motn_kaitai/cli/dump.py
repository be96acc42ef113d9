"""``motn dump``, ``motn pack`` and ``motn schema``: the JSON/CSV dump, packing it back, its schema."""
from __future__ import annotations

import argparse
import hashlib
import sys
from pathlib import Path

from ..output import emit, emit_chunks
from ..progress import progress
from .args import (
    CliError, EXIT_DAMAGED, EXIT_OK, add_command, add_output, add_selection, add_unit, find_sequence,
    file_first, grep_sequences, int_in, load_input, out_arg, read_bytes, report_left_out, source_name,
    split_file, warn,
)


def cmd_dump(args: argparse.Namespace) -> int:
    from .. import export
    if args.format == "csv" and args.dashgl:
        raise CliError("dump: --dashgl is a JSON layout; it cannot be combined with --format csv")
    file_first(list(args.items), "dump")
    file, keys = split_file(list(args.items))
    out = out_arg(args, file)
    inp = load_input(file)
    seqs = [find_sequence(inp, k) for k in keys] if keys else list(inp.motn.sequences)
    seqs = grep_sequences(args.grep, seqs, inp)
    from ..limits import check_export
    check_export(seqs, json=args.format != "csv" and not args.dashgl)
    errors: list[str] = []
    layout = "csv" if args.format == "csv" else "dashgl" if args.dashgl else "json"
    if layout == "csv":
        # written as it is made: the whole-file CSV is never held in memory at once
        chunks = export.csv_chunks(seqs, errors, unit=args.unit)  # the header, then per sequence
        emit_chunks(progress(chunks, "dump", total=len(seqs) + 1) if len(seqs) > 1 else chunks,
                    out)
    else:
        bar = progress(seqs, "dump", total=len(seqs)) if len(seqs) > 1 else seqs
        source = export.Source(source_name(file), inp.data)
        doc = export.dump_dict(inp.motn, dashgl=args.dashgl, sequences=bar, unit=args.unit,
                               source=source, encoded=args.indent is None)
        errors = export.damaged(doc)
        if args.indent is None:  # compact: written record by record, never as one text
            emit_chunks(export.json_chunks(doc), out)
        else:
            text = export.encode_json(doc, indent=args.indent)
            del doc  # (its objects are freed before the output is written)
            emit(text, out)
    for msg in errors:
        warn(msg)
    if errors:
        warn(f"{len(errors)} damaged sequence(s) "
              + ("left out of the CSV" if layout == "csv" else "written with an \"error\""))
    return max(EXIT_DAMAGED if errors else EXIT_OK, report_left_out(seqs, layout))


#: Largest dump `motn pack` reads (the real file's whole dump is about 50 MB).
MAX_DUMP = 2 << 30


def cmd_pack(args: argparse.Namespace) -> int:
    from ..export.pack import DumpError, pack_dump
    out = out_arg(args, args.input)  # never over the JSON it reads (nor through a link to it)
    if (args.add or args.unalias) and args.into is None:
        raise CliError("pack: --add and --unalias patch a file: give --into ORIGINAL")
    label, text = _read_dump(args.input)
    held = [text]  # handed over, not kept: pack frees the text once it is parsed
    del text
    try:
        if args.into is not None:
            return _pack_into(args, label, held.pop(), out)
        result = pack_dump(held.pop(), strict=args.strict, lenient=args.lenient)
    except DumpError as exc:
        raise CliError(f"{label}: {exc}") from None
    _say_found(label, result.warnings, result.notes, args.verbose)
    emit(result.data, out)
    if out not in (None, "-"):
        how = ""
        source = result.source
        if source is not None and "sha256" in source:
            same = hashlib.sha256(result.data).hexdigest() == source["sha256"]
            how = (", identical to " if same else ", edited from ") + f"the dumped {source.get('file')}"
        print(f"wrote {out} ({len(result.data):,} bytes{how})", file=sys.stderr)
    return EXIT_DAMAGED if result.warnings else EXIT_OK


def _read_dump(name: str) -> tuple[str, bytes]:
    """(label, text) of the dump IN (a path, or - for stdin), bounded."""
    if name == "-":
        label, text = "stdin", sys.stdin.buffer.read(MAX_DUMP + 1)
    else:
        label, path = name, Path(name)
        try:
            if not path.is_file():
                raise CliError(f"cannot read {path}: " + ("it is a directory" if path.is_dir()
                               else "no such file" if not path.exists() else "not a regular file"))
            text = path.read_bytes()
        except OSError as exc:
            raise CliError(f"cannot read {path}: {exc.strerror or exc}") from None
    if len(text) > MAX_DUMP:
        raise CliError(f"{label}: more than {MAX_DUMP >> 30} GiB; not a motn dump")
    return label, text


#: Rounding notes shown without --verbose.
NOTES_SHOWN = 20


def _say_found(label: str, warnings: list[str], notes: list[str], verbose: bool) -> None:
    """The warnings (--lenient) and rounding notes of a pack, on stderr."""
    for message in warnings:
        warn(f"{label}: {message}")
    shown = notes if verbose else notes[:NOTES_SHOWN]
    for note in shown:
        print(f"motn: note: {label}: {note}", file=sys.stderr)
    if len(notes) > len(shown):
        print(f"motn: note: {len(notes) - len(shown)} more tracks were rounded (--verbose lists "
              f"them)", file=sys.stderr)


def _pack_into(args: argparse.Namespace, label: str, text: bytes, out: str | None) -> int:
    from ..errors import MotnError
    from ..export.merge import pack_into
    original_label, original = read_bytes(args.into)
    try:
        result = pack_into(text, original, add=args.add, unalias=args.unalias,
                           strict=args.strict, lenient=args.lenient)
    except ValueError as exc:
        if isinstance(exc, MotnError) and not hasattr(exc, "path"):
            raise MotnError(f"{original_label}: {exc}") from None
        if isinstance(exc, MotnError):
            raise
        raise CliError(f"{label}: {exc}".replace("is not in the file", f"is not in {original_label}")
                       .replace("add=True (motn pack --add)", "--add")) from None
    _say_found(label, result.warnings, result.notes, args.verbose)
    emit(result.data, out)
    for line in result.lines():
        print(line, file=sys.stderr)
    if out not in (None, "-"):
        print(f"wrote {out} ({len(result.data):,} bytes; {result.summary(original_label)})",
              file=sys.stderr)
    return EXIT_DAMAGED if result.warnings else EXIT_OK


def cmd_schema(args: argparse.Namespace) -> int:
    out = out_arg(args)
    if args.rig:
        from ..export.rig import rig_schema_json
        emit(rig_schema_json(), out)
        return EXIT_OK
    from ..export.schema import schema_json
    emit(schema_json(), out)
    return EXIT_OK


def add_parser(sub) -> None:
    """Add ``dump``, ``pack``, ``schema`` to the ``motn`` subcommands."""
    p = add_command(sub, "dump", cmd_dump, "export keys as JSON or CSV",
             "Export sequences (all, or the SEQs given) as JSON (layout in docs/DUMP-JSON.md)\n"
             "or CSV (one row per key, every kind of record). A damaged sequence gets an\n"
             "\"error\" in JSON (left out of CSV), the others are still written; exit status 1\n"
             "then, and also when a sequence has no form in the chosen layout (sampled and\n"
             "prop records in --dashgl).",
             "  motn dump -o sample.json\n  motn dump motion.bin A_WALK_L_02 --format csv\n"
             "  motn dump motion.bin --grep '^A_WALK' --unit deg -o walks.json\n"
             "  motn dump motion.bin A_WALK_L_02 --dashgl -o walk-dashgl.json\n",
             usage="motn dump [-h] [FILE] [SEQ...] [--grep PATTERN] [--format {json,csv}] "
                   "[-o OUT] [--dashgl] [--indent N] [--unit {rad,deg,rev}]")
    add_selection(p)
    p.add_argument("--format", choices=("json", "csv"), default="json", help="default: json")
    add_output(p)
    p.add_argument("--dashgl", action="store_true",
                   help="the JSON layout of DashGL's Tool-ShenmueMotn (boneId, type, axis, frames)")
    p.add_argument("--indent", type=int_in(0, 16), metavar="N",
                   help="pretty-print JSON with N spaces (0-16)")
    add_unit(p)

    p = add_command(sub, "pack", cmd_pack, "write the MOTN file a JSON dump describes",
             "Read a `motn dump` document (docs/DUMP-JSON.md) and write the MOTN file: an\n"
             "unedited whole-file dump gives back the dumped file byte for byte. An edited\n"
             "value or slope wins over the key's words and is re-encoded to binary16\n"
             "(--strict refuses instead). Errors name the JSON path; nothing is written then.",
             "  motn dump motion.bin -o d.json && motn pack d.json -o motion2.bin\n"
             "  motn dump motion.bin A_WALK_L_02 -o walk.json   # edit it, then:\n"
             "  motn pack walk.json --into motion.bin -o patched.bin\n"
             "  motn pack edited.json --strict -o out.bin\n",
             usage="motn pack [-h] IN -o OUT [--into ORIGINAL [--add] [--unalias]] [--strict] "
                   "[--lenient] [--verbose]")
    p.add_argument("input", metavar="IN", help="the JSON dump (- for stdin)")
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="MOTN file to write (atomically), - for stdout")
    p.add_argument("--strict", action="store_true",
                   help="refuse keys whose value/slopes disagree with their words")
    p.add_argument("--into", metavar="ORIGINAL",
                   help="patch the dump's sequences into this MOTN file (by name) instead of "
                        "writing a file of them alone")
    p.add_argument("--add", action="store_true",
                   help="with --into: append sequences ORIGINAL does not have (else an error)")
    p.add_argument("--unalias", action="store_true",
                   help="with --into: give each replaced sequence its own copy of a record it "
                        "shares, so its aliases keep theirs")
    p.add_argument("--lenient", action="store_true",
                   help="warn about unknown or duplicate fields instead of refusing them "
                        "(exit status 1)")
    p.add_argument("--verbose", action="store_true",
                   help="list the rounding of every edited track, not only the first 20")

    p = add_command(sub, "schema", cmd_schema, "print the JSON Schema of the dump",
             "Print the JSON Schema (draft 2020-12) of the document `motn dump` writes\n"
             "and `motn pack` reads (docs/DUMP-JSON.md); with --rig, of the rig file\n"
             "`motn export --rig` reads (docs/EXPORT.md).",
             "  motn schema -o motn-dump.schema.json\n  motn schema --rig -o motn-rig.schema.json\n")
    add_output(p)
    p.add_argument("--rig", action="store_true", help="the schema of a rig file instead")
