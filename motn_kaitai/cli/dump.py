"""``motn dump``, ``motn pack`` and ``motn schema``: the JSON/CSV dump, packing it back, its schema."""
from __future__ import annotations

import argparse
import hashlib
import sys
from pathlib import Path

from ..output import emit, emit_chunks
from ..progress import progress
from .args import (
    CliError, EXIT_DAMAGED, EXIT_OK, FILE_HELP, add_command, add_output, add_unit, find_sequence,
    grep_sequences, int_in, load_input, out_arg, report_left_out, source_name, split_file, warn,
)


def cmd_dump(args: argparse.Namespace) -> int:
    from .. import export
    if args.format == "csv" and args.dashgl:
        raise CliError("dump: --dashgl is a JSON layout; it cannot be combined with --format csv")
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
    from ..export.pack import DumpError, pack_text_with_source
    out = out_arg(args)
    if args.input == "-":
        label, text = "stdin", sys.stdin.buffer.read(MAX_DUMP + 1)
    else:
        label, path = args.input, Path(args.input)
        try:
            if not path.is_file():
                raise CliError(f"cannot read {path}: " + ("it is a directory" if path.is_dir()
                               else "no such file" if not path.exists() else "not a regular file"))
            text = path.read_bytes()
        except OSError as exc:
            raise CliError(f"cannot read {path}: {exc.strerror or exc}") from None
    if len(text) > MAX_DUMP:
        raise CliError(f"{label}: more than {MAX_DUMP >> 30} GiB; not a motn dump")
    try:
        data, source = pack_text_with_source(text, strict=args.strict)
    except DumpError as exc:
        raise CliError(f"{label}: {exc}") from None
    emit(data, out)
    if out not in (None, "-"):
        how = ""
        if source is not None and "sha256" in source:
            same = hashlib.sha256(data).hexdigest() == source["sha256"]
            how = (", identical to " if same else ", edited from ") + f"the dumped {source.get('file')}"
        print(f"wrote {out} ({len(data):,} bytes{how})", file=sys.stderr)
    return EXIT_OK


def cmd_schema(args: argparse.Namespace) -> int:
    from ..export.schema import schema_json
    out = out_arg(args)
    emit(schema_json(), out)
    return EXIT_OK


def add_parser(sub) -> None:
    """Add ``dump``, ``pack``, ``schema`` to the ``motn`` subcommands."""
    p = add_command(sub, "dump", cmd_dump, "export keys as JSON or CSV",
             "Export sequences (all, or the SEQs given) as JSON (layout in docs/DUMP-JSON.md)\n"
             "or CSV (one row per key). A damaged sequence gets an \"error\" in JSON (left out\n"
             "of CSV), the others are still written; exit status 1 then, and also when a\n"
             "sequence has no form in the chosen layout (sampled and prop records in CSV).",
             "  motn dump -o sample.json\n  motn dump motion.bin A_WALK_L_02 --format csv\n"
             "  motn dump motion.bin --grep '^A_WALK' --unit deg -o walks.json\n"
             "  motn dump motion.bin A_WALK_L_02 --dashgl -o walk-dashgl.json\n",
             usage="motn dump [-h] [FILE] [SEQ...] [--grep PATTERN] [--format {json,csv}] "
                   "[-o OUT] [--dashgl] [--indent N] [--unit {rad,deg,rev}]")
    p.add_argument("items", nargs="*", metavar="FILE|SEQ",
                   help=FILE_HELP + "; sequence names or table indexes (default: all)")
    p.add_argument("--grep", metavar="PATTERN",
                   help="only names matching this regular expression (case-insensitive)")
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
             "  motn pack edited.json --strict -o out.bin\n",
             usage="motn pack [-h] IN -o OUT [--strict]")
    p.add_argument("input", metavar="IN", help="the JSON dump (- for stdin)")
    p.add_argument("-o", "--output", required=True, metavar="OUT",
                   help="MOTN file to write (atomically), - for stdout")
    p.add_argument("--strict", action="store_true",
                   help="refuse keys whose value/slopes disagree with their words")

    p = add_command(sub, "schema", cmd_schema, "print the JSON Schema of the dump",
             "Print the JSON Schema (draft 2020-12) of the document `motn dump` writes\n"
             "and `motn pack` reads (docs/DUMP-JSON.md).",
             "  motn schema -o motn-dump.schema.json\n")
    add_output(p)
