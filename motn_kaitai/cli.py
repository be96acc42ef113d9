"""The ``motn`` command line: list, inspect, export, plot, generate, rebuild
and audit MOTN files. Run ``motn --help`` or ``motn COMMAND --help``.

Every command that reads a file uses the sample bundled with the package when
no FILE is given. Malformed input gives one line ``motn: error: ...`` and exit
status 2; a file that loads but has damaged sequences gives a warning per
sequence and exit status 1. See docs/CLI.md.
"""
from __future__ import annotations

import argparse
import hashlib
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence as Seq

from .errors import MotnError
from .output import OutputError, check_writable, emit, write_atomic
from .progress import progress

PROG = "motn"
EXIT_OK, EXIT_DAMAGED, EXIT_ERROR = 0, 1, 2
#: Widest name column in `motn list`; longer names push their line's columns right.
NAME_WIDTH = 32


class CliError(Exception):
    """A user error the command reports as one line and exit status 2."""


# --------------------------------------------------------------------------- input

@dataclass
class Input:
    """A loaded input file: its label for messages, its bytes and its model."""
    label: str
    data: bytes
    motn: object  # MotnFile


def _sample_path() -> Path:
    try:
        from . import sample_path
    except ImportError:
        raise CliError("no FILE given and this install has no bundled sample") from None
    path = Path(sample_path())
    if not path.is_file():
        raise CliError(f"no FILE given and the bundled sample is missing at {path}")
    return path


def looks_like_file(arg: str) -> bool:
    """Whether a positional argument names a file rather than a sequence:
    an existing path, or anything with a path separator or a .bin/.motn suffix."""
    return (arg == "-" or os.path.exists(arg) or os.sep in arg or "/" in arg
            or arg.lower().endswith((".bin", ".motn")))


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
    from . import load
    label, data = read_bytes(file)
    try:
        motn = load(data)
    except MotnError as exc:
        raise MotnError(f"{label}: {exc}") from None
    return Input(label, data, motn)


def _find(inp: Input, key: str):
    from .export import lookup
    try:
        return lookup(inp.motn, key)
    except KeyError as exc:
        raise CliError(f"{inp.label}: {exc.args[0]}") from None


def _split_file(items: list[str]) -> tuple[str | None, list[str]]:
    """Split ``[FILE] [SEQ...]``: the first item is FILE when it looks like one."""
    if items and looks_like_file(items[0]):
        return items[0], items[1:]
    return None, items


def _file_and_seq(items: list[str], command: str) -> tuple[str | None, str]:
    """Split ``[FILE] SEQ``."""
    if len(items) == 2:
        return items[0], items[1]
    if len(items) == 1 and not looks_like_file(items[0]):
        return None, items[0]
    raise CliError(f"{command}: give a sequence name or index (usage: motn {command} [FILE] SEQ)")


def _warn(message: str) -> None:
    print(f"{PROG}: warning: {message}", file=sys.stderr)


def _out_arg(args: argparse.Namespace) -> str | None:
    out = getattr(args, "output", None)
    if out is not None and out != "-":
        check_writable(out)  # fail before doing the work
    return out


# --------------------------------------------------------------------------- commands

def _track_summary(seq) -> tuple[int, int]:
    tracks = seq.tracks
    return len(tracks), sum(t.num_keys for t in tracks)


def cmd_list(args: argparse.Namespace) -> int:
    inp = load_input(args.file)
    pattern = re.compile(args.grep, re.IGNORECASE) if args.grep else None
    seqs = [s for s in inp.motn.sequences if pattern is None or pattern.search(s.name)]
    # long names (up to 255 characters are legal) stick out rather than widen every line
    width = min(max([len(s.name) for s in seqs] + [4]), NAME_WIDTH)
    lines = []
    if not args.no_header:
        lines.append(f"{'#':>5}  {'name':<{width}}  {'kind':<9}  {'rig':>3}  {'frames':>6}  "
                     f"{'tracks':>6}  {'keys':>6}  record")
    if pattern is not None and not seqs:
        raise CliError(f"{inp.label}: no sequence name matches {args.grep!r}")
    bad = 0
    for seq in progress(seqs, "list", total=len(seqs)):
        try:
            n_tracks, n_keys = map(str, _track_summary(seq))
        except MotnError as exc:
            _warn(str(exc.with_context(sequence=seq.name)))
            n_tracks, n_keys, bad = "error", "-", bad + 1
        ofs = f"data+0x{seq.data_ofs:06x}" if seq.data_ofs is not None else "-"
        lines.append(f"{seq.index:>5}  {seq.name:<{width}}  {seq.kind:<9}  {seq.rig:>3}  "
                     f"{seq.frame_count:>6}  {n_tracks:>6}  {n_keys:>6}  {ofs}")
    emit("\n".join(lines) + ("\n" if lines else ""), None)
    return EXIT_DAMAGED if bad else EXIT_OK


def _regions(inp: Input) -> list[tuple[str, int, int]]:
    """(region, absolute offset, size) for each region of the file."""
    from . import spec
    h = spec.parse(inp.data).header
    n = len(inp.motn.sequences)
    trailer = len(inp.motn.trailer)
    table_end = h.ofs_sequence_table + 8 * n
    return [("header", 0, h.ofs_sequence_table),
            ("sequence table", h.ofs_sequence_table, 8 * n),
            ("extra data", table_end, h.ofs_name_table - table_end),
            ("name table", h.ofs_name_table, h.ofs_data - h.ofs_name_table),
            ("data", h.ofs_data, len(inp.data) - trailer - h.ofs_data),
            ("trailer", len(inp.data) - trailer, trailer)]


def _info_file(inp: Input) -> int:
    f = inp.motn
    referenced = {id(s.record): s.record for s in f.sequences}
    kinds: dict[str, int] = {}
    for rec in referenced.values():
        kinds[rec.kind] = kinds.get(rec.kind, 0) + 1
    n_tracks = n_keys = 0
    bad = []
    seen: set[int] = set()
    for seq in progress(f.sequences, "info"):
        try:
            tracks = seq.tracks  # cached per record; an entry can also be damaged alone
        except MotnError as exc:
            bad.append(str(exc.with_context(sequence=seq.name)))
            continue
        if id(seq.record) not in seen:
            seen.add(id(seq.record))
            n_tracks += len(tracks)
            n_keys += sum(t.num_keys for t in tracks)
    lines = [f"file            {inp.label} ({len(inp.data):,} bytes)",
             f"entries         {len(f.sequences):,}",
             f"records         {len(referenced):,} distinct referenced"
             + (f", {len(f.orphans):,} unreferenced" if f.orphans else ""),
             "kinds           " + ", ".join(f"{k} {v:,}" for k, v in sorted(kinds.items())),
             f"extra blocks    {len(f.extra_blocks):,}",
             f"tracks          {n_tracks:,} ({n_keys:,} keys)"
             + (" in the readable records" if bad else "")]
    if bad:
        plural = "s" if len(bad) != 1 else ""
        lines.append(f"damaged         {len(bad):,} sequence{plural} (warnings below)")
    lines += [
             "regions           offset         size"]
    for name, ofs, size in _regions(inp):
        lines.append(f"  {name:<16}0x{ofs:06x}  {size:>9,} bytes")
    emit("\n".join(lines) + "\n", None)
    for msg in bad:
        _warn(msg)
    return EXIT_DAMAGED if bad else EXIT_OK


def _fmt_range(track) -> str:
    import numpy as np
    vals = np.asarray(track.values, dtype=float)
    if track.channel == "rot":
        lo, hi, unit = np.degrees(vals.min()), np.degrees(vals.max()), "deg"
    else:
        lo, hi, unit = vals.min(), vals.max(), "m"
    return f"{lo:9.3f} .. {hi:9.3f} {unit}"


def _info_sequence(inp: Input, key: str) -> int:
    seq = _find(inp, key)
    shared = [s.name for s in inp.motn.sequences if s.record is seq.record and s is not seq]
    ofs = f"data+0x{seq.data_ofs:x}" if seq.data_ofs is not None else "-"
    lines = [f"sequence #{seq.index} {seq.name}: {seq.kind}, rig {seq.rig}, "
             f"{seq.frame_count} frames ({seq.frame_count / 30:.2f} s at 30 fps), record at {ofs}"]
    if shared:
        lines.append("shares its record with " + ", ".join(shared))
    try:
        tracks = seq.tracks
        if seq.kind == "sampled":
            seq.sampled
        elif seq.kind == "prop":
            seq.prop
    except MotnError as exc:
        emit("\n".join(lines) + "\n", None)
        _warn(str(exc.with_context(sequence=seq.name)))
        return EXIT_DAMAGED
    if seq.kind == "sampled":
        view = seq.sampled
        lines.append(f"a sampled record: {view.frame_count} frames of {view.len_frame} bytes "
                     f"(`motn dump` writes them; the layout is partly unknown, see docs/FORMAT.md)")
    elif seq.kind == "prop":
        view = seq.prop
        lines.append(f"a prop record: {len(view.nodes)} nodes (`motn dump` writes their "
                     "positions, rotations and scales; see docs/FORMAT.md)")
    else:
        lines.append(f"{len(tracks)} tracks, {sum(t.num_keys for t in tracks)} keys; "
                     "key value ranges (positions in metres, rotations in degrees):")
        lines.append(f"  {'bone':>4}  {'name':<20}  {'chan':<4} {'axis':<4}  {'keys':>4}  range")
        last_bone = None
        for t in tracks:
            bone = f"{t.bone_id:>4}  {(t.bone_name or '?'):<20}" if t.bone_id != last_bone \
                else f"{'':>4}  {'':<20}"
            last_bone = t.bone_id
            lines.append(f"  {bone}  {t.channel:<4} {t.axis:<4}  {t.num_keys:>4}  {_fmt_range(t)}")
    emit("\n".join(lines) + "\n", None)
    return EXIT_OK


def cmd_info(args: argparse.Namespace) -> int:
    items = list(args.items)
    if len(items) > 2:
        raise CliError("info: too many arguments (usage: motn info [FILE] [SEQ])")
    if len(items) == 2:
        file, key = items
    elif len(items) == 1 and looks_like_file(items[0]):
        file, key = items[0], None
    elif len(items) == 1:
        file, key = None, items[0]
    else:
        file, key = None, None
    inp = load_input(file)
    return _info_file(inp) if key is None else _info_sequence(inp, key)


def cmd_dump(args: argparse.Namespace) -> int:
    from . import export
    out = _out_arg(args)
    file, keys = _split_file(list(args.items))
    inp = load_input(file)
    seqs = [_find(inp, k) for k in keys] if keys else list(inp.motn.sequences)
    bar = progress(seqs, "dump", total=len(seqs)) if not keys else seqs
    errors: list[str] = []
    if args.format == "csv":
        if args.dashgl:
            raise CliError("dump: --dashgl is a JSON layout; it cannot be combined with --format csv")
        text = export.to_csv(bar, errors)
    else:
        source = export.Source(source_name(file), inp.data)
        doc = export.dump_dict(inp.motn, dashgl=args.dashgl, sequences=bar, source=source)
        errors = export.damaged(doc)
        text = export.to_json(doc, indent=args.indent)
    emit(text, out)
    for msg in errors:
        _warn(msg)
    if errors:
        _warn(f"{len(errors)} damaged sequence(s) "
              + ("left out of the CSV" if args.format == "csv" else "written with an \"error\""))
    return EXIT_DAMAGED if errors else EXIT_OK


def _sampled(seq):
    """(frame numbers, tracks, values[n_frames, n_tracks]) from Sequence.sample()."""
    import numpy as np
    tracks = seq.tracks
    values = np.asarray(seq.sample(), dtype=float).reshape(len(tracks), seq.frame_count).T
    return np.arange(seq.frame_count), tracks, values


def channel_label(track) -> str:
    """A column label for a track, e.g. ``9:RightFoot.rot.x``."""
    name = track.bone_name or "bone"
    return f"{track.bone_id}:{name}.{track.channel}.{track.axis}"


def cmd_sample(args: argparse.Namespace) -> int:
    out = _out_arg(args)
    file, key = _file_and_seq(list(args.items), "sample")
    inp = load_input(file)
    seq = _find(inp, key)
    if seq.kind != "keyframed":
        raise CliError(f"{seq.name} is a {seq.kind} record; `motn sample` evaluates keyframed "
                       f"tracks (`motn dump {seq.name}` writes its per-frame data)")
    frames, tracks, values = _sampled(seq)
    labels = [channel_label(t) for t in tracks]
    if args.csv:
        import csv
        import io
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["frame"] + labels)
        for i, f in enumerate(frames):
            w.writerow([int(f)] + [repr(float(v)) for v in values[i]])
        text = buf.getvalue()
    else:
        lines = [f"# {seq.name}: {len(frames)} frames x {len(tracks)} channels; "
                 "positions in metres, rotations in radians"]
        width = max([len(s) for s in labels] + [10])
        lines.append(f"{'frame':>5}  " + "  ".join(f"{s:>{width}}" for s in labels))
        for i, f in enumerate(frames):
            lines.append(f"{int(f):>5}  " + "  ".join(f"{v:>{width}.5f}" for v in values[i]))
        text = "\n".join(lines) + "\n"
    emit(text, out)
    return EXIT_OK


def cmd_plot(args: argparse.Namespace) -> int:
    from . import plot
    out = args.output or None
    if out is not None:
        check_writable(out)
    file, key = _file_and_seq(list(args.items), "plot")
    inp = load_input(file)
    seq = _find(inp, key)
    target = out or f"{seq.name}.png"
    check_writable(target)
    png = plot.render_png(seq, bone=args.bone, dpi=args.dpi)
    write_atomic(target, png)
    print(f"wrote {target}", file=sys.stderr)
    return EXIT_OK


def cmd_generate(args: argparse.Namespace) -> int:
    from .generator import generate
    from .writer import to_bytes
    check_writable(args.output)
    model = generate(args.seed)
    write_atomic(args.output, to_bytes(model))
    print(f"wrote {args.output} ({len(model.sequences)} sequences, seed {args.seed})",
          file=sys.stderr)
    return EXIT_OK


def cmd_rebuild(args: argparse.Namespace) -> int:
    from . import load
    from .writer import to_bytes
    check_writable(args.output)
    label, data = read_bytes(args.input)
    try:
        # what writer.rebuild does, on bytes already read, so the result can be compared
        out = to_bytes(load(data), strict=False)
    except MotnError as exc:
        raise MotnError(f"{label}: {exc}") from None
    write_atomic(args.output, out)
    if out != data:  # never claim success for a copy that is not exact
        from .writer import difference
        _warn(f"wrote {args.output}, which differs from the input: {difference(data, out)}")
        return EXIT_DAMAGED
    print(f"wrote {args.output} ({len(out):,} bytes, identical to the input)", file=sys.stderr)
    return EXIT_OK


def cmd_audit(args: argparse.Namespace) -> int:
    from . import audit as audit_mod
    import json
    out = _out_arg(args)
    label, data = read_bytes(args.file)
    report = audit_mod.audit(data)
    text = (json.dumps(report.to_dict(), indent=2) + "\n") if args.json else report.format()
    if not text.endswith("\n"):
        text += "\n"
    emit(text, out)
    return EXIT_OK if report.ok else EXIT_DAMAGED


#: Largest dump `motn pack` reads (the real file's whole dump is about 50 MB).
MAX_DUMP = 2 << 30


def cmd_pack(args: argparse.Namespace) -> int:
    from .pack import DumpError, pack_dict, parse_json
    out = _out_arg(args)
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
        doc = parse_json(text)
        data = pack_dict(doc, strict=args.strict)
    except DumpError as exc:
        raise CliError(f"{label}: {exc}") from None
    emit(data, out)
    if out not in (None, "-"):
        source = doc.get("source") if isinstance(doc, dict) else None
        how = ""
        if isinstance(source, dict) and doc.get("complete") and "sha256" in source:
            same = hashlib.sha256(data).hexdigest() == source["sha256"]
            how = (", identical to " if same else ", edited from ") + f"the dumped {source.get('file')}"
        print(f"wrote {out} ({len(data):,} bytes{how})", file=sys.stderr)
    return EXIT_OK


def cmd_schema(args: argparse.Namespace) -> int:
    from .schema import schema_json
    out = _out_arg(args)
    emit(schema_json(), out)
    return EXIT_OK


# --------------------------------------------------------------------------- parser

class _Formatter(argparse.RawDescriptionHelpFormatter):
    pass


def _add(sub, name: str, func: Callable, help_: str, description: str, examples: str,
         usage: str | None = None):
    p = sub.add_parser(name, help=help_, description=description, usage=usage,
                       epilog="examples:\n" + examples, formatter_class=_Formatter)
    p.set_defaults(func=func)
    return p


FILE_HELP = "MOTN file, - for stdin (default: the sample bundled with the package)"


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser of ``motn``."""
    from . import __version__
    parser = argparse.ArgumentParser(
        prog=PROG, formatter_class=_Formatter,
        description="Read, export, plot and write Shenmue MOTN motion files (motion.bin).\n"
                    "With no FILE, commands use the small sample bundled with the package.",
        epilog="examples:\n  motn info\n  motn list ../shared/corpus/motion.bin --grep walk\n"
               "  motn dump motion.bin A_WALK_L_02 -o walk.json\n\n"
               "exit status: 0 ok, 1 some sequences damaged (the rest still written),\n"
               "2 bad usage or malformed input. See docs/CLI.md.")
    parser.add_argument("--version", action="version", version=f"motn-kaitai {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = _add(sub, "list", cmd_list, "a line per sequence table entry",
             "One line per table entry: index, name, kind, rig, frames, tracks, keys and\n"
             "the record's offset in the data section.",
             "  motn list\n  motn list motion.bin --grep '^A_WALK'\n")
    p.add_argument("file", nargs="?", metavar="FILE", help=FILE_HELP)
    p.add_argument("--grep", metavar="PATTERN",
                   help="only names matching this regular expression (case-insensitive)")
    p.add_argument("--no-header", action="store_true", help="leave out the column header line")

    p = _add(sub, "info", cmd_info, "summary of a file or of one sequence",
             "Without SEQ: entries, records, kinds and the size of each region.\n"
             "With SEQ (a name or a table index): its tracks per bone with bone names,\n"
             "channels, key counts and key value ranges (metres, degrees).",
             "  motn info\n  motn info motion.bin\n  motn info motion.bin A_WALK_L_02\n",
             usage="motn info [-h] [FILE] [SEQ]")
    p.add_argument("items", nargs="*", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")

    p = _add(sub, "dump", cmd_dump, "export keys as JSON or CSV",
             "Export sequences (all, or the SEQs given) as JSON (layout in docs/DUMP-JSON.md)\n"
             "or CSV (one row per key). A damaged sequence gets an \"error\" in JSON (left out\n"
             "of CSV), the others are still written; exit status 1 then.",
             "  motn dump -o sample.json\n  motn dump motion.bin A_WALK_L_02 --format csv\n"
             "  motn dump motion.bin A_WALK_L_02 --dashgl -o walk-dashgl.json\n",
             usage="motn dump [-h] [FILE] [SEQ...] [--format {json,csv}] [-o OUT] [--dashgl] "
                   "[--indent N]")
    p.add_argument("items", nargs="*", metavar="FILE|SEQ",
                   help=FILE_HELP + "; sequence names or table indexes (default: all)")
    p.add_argument("--format", choices=("json", "csv"), default="json", help="default: json")
    p.add_argument("-o", "--output", metavar="OUT", help="write here instead of stdout (atomically)")
    p.add_argument("--dashgl", action="store_true",
                   help="the JSON layout of DashGL's Tool-ShenmueMotn (boneId, type, axis, frames)")
    p.add_argument("--indent", type=int, metavar="N", help="pretty-print JSON with N spaces")

    p = _add(sub, "pack", cmd_pack, "write the MOTN file a JSON dump describes",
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

    p = _add(sub, "schema", cmd_schema, "print the JSON Schema of the dump",
             "Print the JSON Schema (draft 2020-12) of the document `motn dump` writes\n"
             "and `motn pack` reads (docs/DUMP-JSON.md).",
             "  motn schema -o motn-dump.schema.json\n")
    p.add_argument("-o", "--output", metavar="OUT", help="write here instead of stdout (atomically)")

    p = _add(sub, "sample", cmd_sample, "per-frame values of every channel",
             "Evaluate every channel of SEQ at every frame (positions in metres, rotations\n"
             "in radians).",
             "  motn sample 0\n  motn sample motion.bin A_WALK_L_02 --csv -o walk.csv\n",
             usage="motn sample [-h] [FILE] SEQ [--csv] [-o OUT]")
    p.add_argument("items", nargs="+", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")
    p.add_argument("--csv", action="store_true", help="CSV instead of an aligned table")
    p.add_argument("-o", "--output", metavar="OUT", help="write here instead of stdout (atomically)")

    p = _add(sub, "plot", cmd_plot, "plot the curves of a sequence to PNG",
             "Draw each channel's curve over the frames with its keys marked, one panel per\n"
             "bone and channel (needs matplotlib: pip install 'motn-kaitai[plot]').",
             "  motn plot 0 -o sample.png\n  motn plot motion.bin A_WALK_L_02 --bone 9 -o foot.png\n",
             usage="motn plot [-h] [FILE] SEQ [-o OUT.png] [--bone N] [--dpi DPI]")
    p.add_argument("items", nargs="+", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")
    p.add_argument("-o", "--output", metavar="OUT.png", help="default: SEQNAME.png")
    p.add_argument("--bone", type=int, metavar="N", help="only bone N")
    p.add_argument("--dpi", type=int, default=100, help="resolution (default: 100)")

    p = _add(sub, "generate", cmd_generate, "write a random valid MOTN file",
             "Write a synthetic MOTN file made from a seed (the same seed gives the same file).",
             "  motn generate --seed 1 -o random.motn\n")
    p.add_argument("--seed", type=int, required=True, help="random seed")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="file to write")

    p = _add(sub, "rebuild", cmd_rebuild, "load a file and write it back",
             "Load IN into the model and write it to OUT; says whether the bytes are identical.",
             "  motn rebuild motion.bin -o rebuilt.bin && cmp motion.bin rebuilt.bin\n")
    p.add_argument("input", metavar="IN", help="MOTN file to read (- for stdin)")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="file to write")

    p = _add(sub, "audit", cmd_audit, "check that every byte is accounted for",
             "Check every region and record of FILE; exit status 1 if the audit is not ok.",
             "  motn audit\n  motn audit motion.bin --json -o audit.json\n")
    p.add_argument("file", nargs="?", metavar="FILE", help=FILE_HELP)
    p.add_argument("--json", action="store_true", help="the report as JSON")
    p.add_argument("-o", "--output", metavar="OUT", help="write here instead of stdout (atomically)")
    return parser


def main(argv: Seq[str] | None = None) -> int:
    """Run ``motn`` with ``argv`` (default: sys.argv[1:]); return the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_OK
    try:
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
        # the reader went away (e.g. `motn list | head`); not an error
        try:
            sys.stdout = open(os.devnull, "w")
        except OSError:
            pass
        return EXIT_OK
    except KeyboardInterrupt:
        print(file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - a user never gets a traceback
        if os.environ.get("MOTN_DEBUG"):
            raise
        _error(f"internal error ({type(exc).__name__}: {exc}); "
               "rerun with MOTN_DEBUG=1 for the traceback and please report it")
    return EXIT_ERROR


def _error(message: str) -> None:
    print(f"{PROG}: error: " + " ".join(message.split()), file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
