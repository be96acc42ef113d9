"""The ``motn`` command line: list, inspect, export, plot, generate, rebuild
and audit MOTN files. Run ``motn --help`` or ``motn COMMAND --help``.

Every command that reads a file uses the sample bundled with the package when
no FILE is given (``-`` reads stdin). Malformed input and bad usage give one
line ``motn: error: ...`` and exit status 2; a file that loads but has damaged
sequences, or a sequence an output cannot hold, gives a warning per sequence
and exit status 1. See docs/CLI.md.
"""
from __future__ import annotations

import argparse
import hashlib
import os
import re
import select
import shlex
import shutil
import signal
import sys
from dataclasses import dataclass
from pathlib import Path
from collections.abc import Callable, Sequence as Seq

from .errors import MotnError
from .layout import MAX_ENTRIES, RotationUnit
from .model import UNIT_NAMES, MotnFile
from .output import OutputError, check_writable, emit, emit_chunks
from .progress import progress

PROG = "motn"
EXIT_OK, EXIT_DAMAGED, EXIT_ERROR = 0, 1, 2
#: Widest name column in `motn list`; longer names push their line's columns right.
NAME_WIDTH = 32
#: Width of `motn sample`'s table when stdout is not a terminal (on one, the terminal's).
DEFAULT_WIDTH = 100


class CliError(Exception):
    """A user error the command reports as one line and exit status 2."""


# --------------------------------------------------------------------------- input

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
        from . import sample_path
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
    from . import load
    label, data = read_bytes(file)
    try:
        motn = load(data)
    except MotnError as exc:
        raise MotnError(f"{label}: {exc}") from None
    return Input(label, data, motn, file)


def _find(inp: Input, key: str):
    from .export import lookup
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
    if len(items) > 2:
        raise CliError(f"{command}: too many arguments (usage: motn {command} [FILE] SEQ)")
    raise CliError(f"{command}: give a sequence name or index (usage: motn {command} [FILE] SEQ)")


def shown(name: str) -> str:
    """A name from a file as printed: control characters (ANSI escapes...) escaped."""
    return name if name.isprintable() else name.encode("unicode_escape").decode("ascii")


def _warn(message: str) -> None:
    print(f"{PROG}: warning: {message}", file=sys.stderr)


def _out_arg(args: argparse.Namespace, file: str | None = None) -> str | None:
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


def _wrote(out: str | None, what: str) -> None:
    """The stderr line after writing a file (to stdout: the data says it all)."""
    if out is not None and out != "-":
        print(f"wrote {out} ({what})" if what else f"wrote {out}", file=sys.stderr)


# --------------------------------------------------------------------------- commands

def _track_summary(seq) -> tuple[int, int]:
    tracks = seq.tracks
    return len(tracks), sum(t.num_keys for t in tracks)


def _json_text(obj) -> str:
    import json
    from .export import finite
    return json.dumps(finite(obj), indent=2, allow_nan=False) + "\n"


def _grep(pattern: str | None, seqs: list, inp: Input) -> list:
    """The sequences whose name matches ``pattern`` (a case-insensitive regex), all when None."""
    if pattern is None:
        return seqs
    regex = re.compile(pattern, re.IGNORECASE)
    chosen = [s for s in seqs if regex.search(s.name)]
    if not chosen:
        raise CliError(f"{inp.label}: no sequence name matches {pattern!r}")
    return chosen


def cmd_list(args: argparse.Namespace) -> int:
    inp = load_input(args.file)
    seqs = _grep(args.grep, list(inp.motn.sequences), inp)
    rows = []
    bad = 0
    for seq in progress(seqs, "list", total=len(seqs)):
        row = {"index": seq.index, "name": seq.name, "kind": seq.kind, "rig": seq.rig,
               "frame_count": seq.frame_count, "tracks": None, "keys": None,
               "data_ofs": seq.data_ofs}
        try:
            row["tracks"], row["keys"] = _track_summary(seq)
        except MotnError as exc:
            row["error"] = str(exc.with_context(sequence=seq.name))
            _warn(row["error"])
            bad += 1
        rows.append(row)
    if args.json:
        emit(_json_text(rows), None)
        return EXIT_DAMAGED if bad else EXIT_OK
    # long names (up to 255 characters are legal) stick out rather than widen every line
    width = min(max([len(shown(s.name)) for s in seqs] + [4]), NAME_WIDTH)
    lines = []
    if not args.no_header:
        lines.append(f"{'#':>5}  {'name':<{width}}  {'kind':<9}  {'rig':>3}  {'frames':>6}  "
                     f"{'tracks':>6}  {'keys':>6}  record")
    for row in rows:
        n_tracks, n_keys = ("error", "-") if "error" in row else (row["tracks"], row["keys"])
        ofs = f"data+0x{row['data_ofs']:06x}" if row["data_ofs"] is not None else "-"
        lines.append(f"{row['index']:>5}  {shown(row['name']):<{width}}  {row['kind']:<9}  "
                     f"{row['rig']:>3}  {row['frame_count']:>6}  {n_tracks:>6}  {n_keys:>6}  {ofs}")
    emit("\n".join(lines) + ("\n" if lines else ""), None)
    return EXIT_DAMAGED if bad else EXIT_OK


def _regions(data: bytes, motn) -> list[tuple[str, int, int]]:
    """(region, absolute offset, size) for each region of the file."""
    from . import spec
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


def _info_file(inp: Input, as_json: bool) -> int:
    f = inp.motn
    referenced = {id(s.record): s.record for s in f.sequences}
    kinds: dict[str, int] = {}
    for rec in referenced.values():
        kinds[rec.kind] = kinds.get(rec.kind, 0) + 1
    n_tracks = n_keys = n_frame_tracks = n_samples = 0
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
            if seq.kind == "keyframed":
                n_tracks += len(tracks)
                n_keys += sum(t.num_keys for t in tracks)
            else:
                n_frame_tracks += len(tracks)
                n_samples += sum(t.num_keys for t in tracks)
    regions = _regions(inp.data, f)
    if as_json:
        emit(_json_text({
            "file": inp.label, "size": len(inp.data), "entries": len(f.sequences),
            "records": len(referenced), "unreferenced_records": len(f.orphans),
            "kinds": dict(sorted(kinds.items())), "extra_blocks": len(f.extra_blocks),
            "tracks": n_tracks, "keys": n_keys, "frame_tracks": n_frame_tracks,
            "frame_samples": n_samples, "damaged": bad,
            "regions": [{"name": n, "offset": o, "size": z} for n, o, z in regions]}), None)
        for msg in bad:
            _warn(msg)
        return EXIT_DAMAGED if bad else EXIT_OK
    lines = [f"file            {inp.label} ({len(inp.data):,} bytes)",
             f"entries         {len(f.sequences):,}",
             f"records         {len(referenced):,} distinct referenced"
             + (f", {len(f.orphans):,} unreferenced" if f.orphans else ""),
             "kinds           " + ", ".join(f"{k} {v:,}" for k, v in sorted(kinds.items())),
             f"extra blocks    {len(f.extra_blocks):,}",
             f"tracks          {n_tracks:,} ({n_keys:,} keys)"
             + (" in the readable records" if bad else "")]
    if n_frame_tracks:
        lines.append(f"per-frame       {n_frame_tracks:,} tracks ({n_samples:,} samples) in the "
                     "sampled and prop records")
    if bad:
        plural = "s" if len(bad) != 1 else ""
        lines.append(f"damaged         {len(bad):,} sequence{plural} (warnings below)")
    lines += [
             "regions           offset         size"]
    for name, ofs, size in regions:
        lines.append(f"  {name:<16}0x{ofs:06x}  {size:>9,} bytes")
    emit("\n".join(lines) + "\n", None)
    for msg in bad:
        _warn(msg)
    return EXIT_DAMAGED if bad else EXIT_OK


def _value_range(track, unit: RotationUnit) -> tuple[float, float, str]:
    """(lowest, highest, unit) of a track's key values."""
    from .export import value_unit
    vals = track.values_in(unit)
    return float(vals.min()), float(vals.max()), value_unit(track.channel, unit)


def _info_sequence(inp: Input, key: str, unit: RotationUnit, as_json: bool) -> int:
    seq = _find(inp, key)
    shared = [s.name for s in inp.motn.sequences if s.record is seq.record and s is not seq]
    ofs = f"data+0x{seq.data_ofs:x}" if seq.data_ofs is not None else "-"
    doc = {"index": seq.index, "name": seq.name, "kind": seq.kind, "rig": seq.rig,
           "frame_count": seq.frame_count, "seconds": seq.frame_count / 30,
           "data_ofs": seq.data_ofs, "shares_record_with": shared}
    lines = [f"sequence #{seq.index} {shown(seq.name)}: {seq.kind}, rig {seq.rig}, "
             f"{seq.frame_count} frames ({seq.frame_count / 30:.2f} s at 30 fps), record at {ofs}"]
    if shared:
        lines.append("shares its record with " + ", ".join(shared))
    try:
        tracks = seq.tracks
        if seq.kind == "sampled":
            _ = seq.sampled  # decoded for its error
        elif seq.kind == "prop":
            _ = seq.prop
    except MotnError as exc:
        doc["error"] = str(exc.with_context(sequence=seq.name))
        emit(_json_text(doc) if as_json else "\n".join(lines) + "\n", None)
        _warn(doc["error"])
        return EXIT_DAMAGED
    if seq.kind == "sampled":
        view = seq.sampled
        doc["sampled"] = {"frame_count": view.frame_count, "len_frame": view.len_frame,
                          "bone_ids": view.bone_ids}
        lines.append(f"a sampled record: one {view.len_frame}-byte frame per frame, bones "
                     f"{', '.join(map(str, view.bone_ids))} (hinge bones: one angle, axis "
                     f"undecided, shown as x; see docs/SEMANTICS.md); "
                     f"`{inp.command('sample', seq.name)}` prints every frame")
    elif seq.kind == "prop":
        view = seq.prop
        doc["prop"] = {"nodes": len(view.nodes), "num_samples": view.num_samples}
        lines.append(f"a prop record: {len(view.nodes)} nodes, {view.num_samples} samples per "
                     "channel (tracks by node index, not bone; see docs/SEMANTICS.md); "
                     f"`{inp.command('sample', seq.name)}` prints every frame")
    doc["tracks"] = []
    what = "key" if seq.kind == "keyframed" else "sample"
    scales = ", scales as factors" if seq.kind == "prop" else ""
    lines.append(f"{len(tracks)} tracks, {sum(t.num_keys for t in tracks)} {what}s; "
                 f"{what} value ranges (positions in metres, rotations in {UNIT_NAMES[unit]}"
                 f"{scales}):")
    head = "node" if seq.kind == "prop" else "bone"
    lines.append(f"  {head:>4}  {'name':<20}  {'chan':<5} {'axis':<4}  {'keys':>4}  range")
    last_bone = None
    for t in tracks:
        lo, hi, value_unit = _value_range(t, unit)
        node = getattr(t, "node_index", None)
        item = {"bone_id": t.bone_id if node is None else None, "bone_name": t.bone_name,
                "channel": t.channel, "axis": t.axis, "keys": t.num_keys,
                "min": lo, "max": hi, "unit": value_unit}
        if node is not None:
            item["node_index"] = node
        doc["tracks"].append(item)
        who = t.bone_id if node is None else node
        name = "-" if node is not None else (t.bone_name or "?")
        name += " (hinge)" if getattr(t, "hinge", False) else ""
        bone = f"{who:>4}  {name:<20}" if who != last_bone else f"{'':>4}  {'':<20}"
        last_bone = who
        lines.append(f"  {bone}  {t.channel:<5} {t.axis:<4}  {t.num_keys:>4}  "
                     f"{lo:9.3f} .. {hi:9.3f} {value_unit}")
    try:
        block = seq.extra_data
    except MotnError as exc:
        doc["extra_error"] = str(exc)
        emit(_json_text(doc) if as_json else "\n".join(lines) + "\n", None)
        _warn(str(exc))
        return EXIT_DAMAGED
    events = block.events or []
    doc["events"] = [e.to_dict() for e in events]
    tail = "" if block.tail is None else f"; {len(block.tail)} bytes after it not decoded"
    lines.append(f"extra data: {len(block.commands)} commands, {len(events)} events{tail}"
                 + (" (frame, type, param, args as u16; meanings in docs/SEMANTICS.md):"
                    if events else ""))
    for e in events:
        lines.append(f"  frame {e.frame:>4}  type 0x{e.event_type:02x}  param {e.param:>3}  "
                     f"args {' '.join(f'0x{a:04x}' for a in e.args) or '-'}")
    emit(_json_text(doc) if as_json else "\n".join(lines) + "\n", None)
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
    if key is None:
        return _info_file(inp, args.json)
    return _info_sequence(inp, key, args.unit, args.json)


def cmd_dump(args: argparse.Namespace) -> int:
    from . import export
    if args.format == "csv" and args.dashgl:
        raise CliError("dump: --dashgl is a JSON layout; it cannot be combined with --format csv")
    file, keys = _split_file(list(args.items))
    out = _out_arg(args, file)
    inp = load_input(file)
    seqs = [_find(inp, k) for k in keys] if keys else list(inp.motn.sequences)
    seqs = _grep(args.grep, seqs, inp)
    from .limits import check_export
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
        _warn(msg)
    if errors:
        _warn(f"{len(errors)} damaged sequence(s) "
              + ("left out of the CSV" if layout == "csv" else "written with an \"error\""))
    return max(EXIT_DAMAGED if errors else EXIT_OK, _report_left_out(seqs, layout))


def _report_left_out(seqs: list, layout: str) -> int:
    """Warn about each sequence ``layout`` cannot hold; EXIT_DAMAGED if there is one."""
    from .export import unrepresentable
    left_out = unrepresentable(seqs, layout)
    for msg in left_out:
        _warn(msg)
    if left_out:
        _warn(f"{len(left_out)} sequence(s) left out of the {layout} output")
    return EXIT_DAMAGED if left_out else EXIT_OK


def _select_tracks(seq, args: argparse.Namespace) -> list[int]:
    """Indexes of the tracks that --bone/--channel/--axis select."""
    from .model import resolve_bone
    bone = None
    if args.bone is not None:
        try:
            bone = resolve_bone(args.bone, seq.rig)
        except KeyError as exc:
            raise CliError(str(exc.args[0])) from None
    chosen = [i for i, t in enumerate(seq.tracks)
              if (bone is None or t.bone_id == bone)
              and (args.channel is None or t.channel == args.channel)
              and (args.axis is None or t.axis == args.axis)]
    if not chosen:
        have = ", ".join(sorted({f"{t.bone_id}:{t.bone_name or 'bone'}" for t in seq.tracks},
                                key=lambda s: int(s.split(":")[0])))
        raise CliError(f"{seq.name}: no track matches the selection; its tracks animate "
                       + (have or "nothing"))
    return chosen


def _table_blocks(labels: list[str], columns: list[list[str]], frames, width: int) -> list[str]:
    """An aligned table split into blocks of columns that fit ``width`` characters,
    each block with the frame column."""
    widths = [max([len(lab)] + [len(v) for v in col]) for lab, col in zip(labels, columns)]
    lines: list[str] = []
    i = 0
    while i < len(labels):
        j, used = i, 5
        while j < len(labels) and (j == i or used + 2 + widths[j] <= width):
            used += 2 + widths[j]
            j += 1
        if lines:
            lines.append("")
        lines.append(f"{'frame':>5}" + "".join(f"  {labels[k]:>{widths[k]}}" for k in range(i, j)))
        for r, f in enumerate(frames):
            lines.append(f"{int(f):>5}"
                         + "".join(f"  {columns[k][r]:>{widths[k]}}" for k in range(i, j)))
        i = j
    return lines


def cmd_sample(args: argparse.Namespace) -> int:
    from . import limits
    from .export import value_unit
    file, key = _file_and_seq(list(args.items), "sample")
    out = _out_arg(args, file)
    inp = load_input(file)
    seq = _find(inp, key)
    chosen = _select_tracks(seq, args)
    limits.check(f"{len(chosen)} tracks x {seq.frame_count} frames: values to print",
                 len(chosen) * seq.frame_count, limits.MAX_PRINTED_VALUES, "MAX_PRINTED_VALUES",
                 "select tracks with --bone/--channel/--axis, or use Sequence.sample() in Python",
                 sequence=seq.name)
    table = seq.sample_table(unit=args.unit)
    labels = [f"{table.labels[i]} ({value_unit(table.tracks[i].channel, args.unit)})"
              for i in chosen]
    values = table.values[chosen]
    _warn_non_finite(seq, values)
    if args.csv:
        import csv
        import io
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["frame"] + labels)
        for f in table.frames:
            w.writerow([int(f)] + [repr(float(v)) for v in values[:, f]])
        text = buf.getvalue()
    else:
        width = args.width or shutil.get_terminal_size((DEFAULT_WIDTH, 24)).columns
        lines = [f"# {shown(seq.name)}: {len(table.frames)} frames x {len(chosen)} channels; "
                 f"positions in metres, rotations in {UNIT_NAMES[args.unit]}"]
        columns = [[f"{v:.5f}" for v in row] for row in values.tolist()]
        lines += _table_blocks(labels, columns, table.frames, width)
        text = "\n".join(lines) + "\n"
    emit(text, out)
    return EXIT_OK


def cmd_plot(args: argparse.Namespace) -> int:
    from . import plot
    out = args.output
    if out is not None and out != "-":
        _plot_format(out)
        check_writable(out, probe=True)
    file, key = _file_and_seq(list(args.items), "plot")
    inp = load_input(file)
    seq = _find(inp, key)
    target = out or default_plot_name(seq)
    fmt = "png" if target == "-" else _plot_format(target)
    if target != "-":
        check_writable(target, probe=True)
        not_the_input(target, file)
    try:
        image = plot.render(seq, fmt, bone=args.bone, dpi=args.dpi, unit=args.unit)
    except (KeyError, ValueError) as exc:
        if isinstance(exc, MotnError):
            raise
        raise CliError(str(exc.args[0])) from None
    _warn_non_finite(seq, seq.sample(unit=args.unit))  # render's limits held: affordable
    emit(image, target)
    _wrote(target, "")
    return EXIT_OK


def default_plot_name(seq) -> str:
    """``NAME.png`` in the current folder for ``motn plot`` without ``-o``. The name comes
    from the file, so anything but letters, digits, ``_``, ``-`` and inner dots becomes
    ``_`` (``../x`` gives ``_x.png``, ``/abs/path`` gives ``_abs_path.png``): never a path."""
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", seq.name).lstrip(".")[:200]
    return f"{safe or f'sequence-{seq.index}'}.png"


def _warn_non_finite(seq, values) -> None:
    """One warning when evaluated values hold NaN or infinity (damaged key words)."""
    import numpy as np
    bad = int(np.count_nonzero(~np.isfinite(values)))
    if bad:
        _warn(f"sequence {shown(seq.name)!r}: {bad:,} of {np.size(values):,} values are not "
              "finite (NaN or infinity from damaged key words)")


def _plot_format(path: str) -> str:
    from .plot import format_for
    try:
        return format_for(path)
    except ValueError as exc:
        raise CliError(f"plot: {exc}") from None


def cmd_generate(args: argparse.Namespace) -> int:
    from .generator import generate
    from .writer import to_bytes
    out = _out_arg(args)
    model = generate(args.seed, profile=args.profile, sequences=args.sequences,
                     target_size=args.target_size)
    data = to_bytes(model)
    emit(data, out)
    _wrote(out, f"{len(data):,} bytes, {len(model.sequences)} sequences, {args.profile} profile, "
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
    from .conformance import write_suite
    manifest = write_suite(args.directory, force=args.force)
    print(f"wrote {args.directory}: {len(manifest['files'])} files, manifest.json and README.md",
          file=sys.stderr)
    return EXIT_OK


def _where(data: bytes, motn, ofs: int) -> str:
    """The region of the file that byte ``ofs`` falls in."""
    for name, start, size in _regions(data, motn):
        if start <= ofs < start + size:
            return name
    return "past the end of the input"


def cmd_rebuild(args: argparse.Namespace) -> int:
    from . import load
    from .writer import to_bytes
    out_path = _out_arg(args)
    label, data = read_bytes(args.input)
    try:
        # what writer.rebuild does, on bytes already read, so the result can be compared
        model = load(data)
        out = to_bytes(model, strict=False)
    except MotnError as exc:
        raise MotnError(f"{label}: {exc}") from None
    emit(out, out_path)
    if out == data:
        _wrote(out_path, f"{len(out):,} bytes, identical to the input")
        return EXIT_OK
    # never claim success for a copy that is not exact: say what differs and what is damaged
    from .writer import difference
    first = next((i for i, (a, b) in enumerate(zip(data, out)) if a != b), min(len(data), len(out)))
    _wrote(out_path, f"{len(out):,} bytes")
    for _, error in model.damaged():
        _warn(f"damaged in the input: {error}")
    _warn(f"the output differs from the input: {difference(data, out)} "
          f"(in the input's {_where(data, model, first)})")
    return EXIT_DAMAGED


def cmd_audit(args: argparse.Namespace) -> int:
    from . import audit as audit_mod
    out = _out_arg(args, args.file)
    label, data = read_bytes(args.file)
    report = audit_mod.audit(data)
    text = _json_text(report.to_dict()) if args.json else f"{label}: {report.format()}"
    if not text.endswith("\n"):
        text += "\n"
    emit(text, out)
    return EXIT_OK if report.ok else EXIT_DAMAGED


#: Largest dump `motn pack` reads (the real file's whole dump is about 50 MB).
MAX_DUMP = 2 << 30


def cmd_pack(args: argparse.Namespace) -> int:
    from .pack import DumpError, pack_text_with_source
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
    from .bones import HUMAN_BONES
    if text.isdigit():
        if int(text) > 127:
            raise argparse.ArgumentTypeError(f"bone id {text} is out of range: ids are 0-127")
        return text
    if text.lower() not in {n.lower() for n in HUMAN_BONES.values()}:
        raise argparse.ArgumentTypeError(
            f"{text!r} is neither a bone id (0-127) nor a bone name ("
            + ", ".join(HUMAN_BONES.values()) + ")")
    return text


def _add_unit(p) -> None:
    p.add_argument("--unit", choices=UNITS, default=DEFAULT_UNIT,
                   help=f"rotation unit: radians, degrees or revolutions (default: {DEFAULT_UNIT});"
                        " positions are always metres")


def _add_output(p, what: str = "OUT") -> None:
    p.add_argument("-o", "--output", metavar=what,
                   help="write here (atomically) instead of stdout; - is stdout")


def build_parser() -> argparse.ArgumentParser:
    """The argparse parser of ``motn``."""
    from . import __version__
    from .plot import DPI_RANGE
    parser = argparse.ArgumentParser(
        prog=PROG, formatter_class=_Formatter,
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

    p = _add(sub, "list", cmd_list, "a line per sequence table entry",
             "One line per table entry: index, name, kind, rig, frames, tracks, keys and\n"
             "the record's offset in the data section.",
             "  motn list\n  motn list motion.bin --grep '^A_WALK'\n  motn list - --json < motion.bin\n")
    p.add_argument("file", nargs="?", metavar="FILE", help=FILE_HELP)
    p.add_argument("--grep", metavar="PATTERN",
                   help="only names matching this regular expression (case-insensitive)")
    p.add_argument("--no-header", action="store_true", help="leave out the column header line")
    p.add_argument("--json", action="store_true", help="a JSON array of entries instead")

    p = _add(sub, "info", cmd_info, "summary of a file or of one sequence",
             "Without SEQ: entries, records, kinds and the size of each region.\n"
             "With SEQ (a name or a table index, negative from the end): its tracks per bone\n"
             "with bone names, channels, key counts and key value ranges.",
             "  motn info\n  motn info motion.bin\n  motn info motion.bin A_WALK_L_02 --unit deg\n",
             usage="motn info [-h] [FILE] [SEQ] [--unit {rad,deg,rev}] [--json]")
    p.add_argument("items", nargs="*", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")
    _add_unit(p)
    p.add_argument("--json", action="store_true", help="the summary as JSON")

    p = _add(sub, "dump", cmd_dump, "export keys as JSON or CSV",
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
    _add_output(p)
    p.add_argument("--dashgl", action="store_true",
                   help="the JSON layout of DashGL's Tool-ShenmueMotn (boneId, type, axis, frames)")
    p.add_argument("--indent", type=int_in(0, 16), metavar="N",
                   help="pretty-print JSON with N spaces (0-16)")
    _add_unit(p)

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
    _add_output(p)

    p = _add(sub, "sample", cmd_sample, "per-frame values of the channels of a sequence",
             "Evaluate the channels of SEQ at every frame (positions in metres, rotations\n"
             "in --unit), all of them or those --bone/--channel/--axis select. The table is\n"
             "split into blocks of columns that fit --width; --csv gives one row per frame\n"
             "with the unit in each column's header.",
             "  motn sample 0\n  motn sample motion.bin A_WALK_L_02 --bone RightFoot --channel rot\n"
             "  motn sample motion.bin A_WALK_L_02 --csv --unit deg -o walk.csv\n",
             usage="motn sample [-h] [FILE] SEQ [--bone B] [--channel {pos,rot}] [--axis {x,y,z}] "
                   "[--unit {rad,deg,rev}] [--csv] [--width N] [-o OUT]")
    p.add_argument("items", nargs="+", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")
    p.add_argument("--bone", type=bone_arg, metavar="B", help="only bone B (an id or a name)")
    p.add_argument("--channel", choices=("pos", "rot"), help="only this channel")
    p.add_argument("--axis", choices=("x", "y", "z"), help="only this axis")
    _add_unit(p)
    p.add_argument("--csv", action="store_true", help="CSV instead of an aligned table")
    p.add_argument("--width", type=int_in(40, 100000), metavar="N",
                   help=f"table width in characters (default: the terminal's, else {DEFAULT_WIDTH})")
    _add_output(p)

    p = _add(sub, "plot", cmd_plot, "plot the curves of a sequence to PNG, SVG or PDF",
             "Draw each channel's curve over the frames with its keys marked, one panel per\n"
             "bone and channel; the format follows OUT's extension (.png, .svg, .pdf; -o -\n"
             "writes PNG to stdout). Needs matplotlib: pip install 'motn-kaitai[plot]'.",
             "  motn plot 0 -o sample.png\n"
             "  motn plot motion.bin A_WALK_L_02 --bone RightFoot --unit deg -o foot.svg\n",
             usage="motn plot [-h] [FILE] SEQ [-o OUT] [--bone B] [--dpi DPI] "
                   "[--unit {rad,deg,rev}]")
    p.add_argument("items", nargs="+", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")
    p.add_argument("-o", "--output", metavar="OUT",
                   help="OUT.png, OUT.svg or OUT.pdf; - is PNG on stdout (default: SEQNAME.png)")
    p.add_argument("--bone", type=bone_arg, metavar="B", help="only bone B (an id or a name)")
    p.add_argument("--dpi", type=int_in(*DPI_RANGE), default=100,
                   help=f"resolution, {DPI_RANGE[0]}-{DPI_RANGE[1]} (default: 100)")
    _add_unit(p)

    p = _add(sub, "generate", cmd_generate, "write a random valid MOTN file",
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

    p = _add(sub, "corpus", cmd_corpus, "write a conformance suite for MOTN readers",
             "Write files of both profiles into DIR with, for each, the expected JSON dump\n"
             "(and per-frame samples for some), a manifest.json (sha256, what each file\n"
             "exercises, profile, seed) and a README.md on checking a reader against them.",
             "  motn corpus motn-conformance/\n")
    p.add_argument("directory", metavar="DIR", help="directory to write (created if missing)")
    p.add_argument("--force", action="store_true",
                   help="write into a DIR that is not empty (its suite files are replaced)")

    p = _add(sub, "rebuild", cmd_rebuild, "load a file and write it back",
             "Load IN into the model and write it to OUT. Says whether the bytes are\n"
             "identical; if not (a damaged input), says what differs and exits with 1.",
             "  motn rebuild motion.bin -o rebuilt.bin && cmp motion.bin rebuilt.bin\n")
    p.add_argument("input", metavar="IN", help="MOTN file to read; - reads stdin")
    p.add_argument("-o", "--output", required=True, metavar="OUT", help="file to write; - is stdout")

    p = _add(sub, "audit", cmd_audit, "check that every byte is accounted for",
             "Check every region and record of FILE; exit status 1 if the audit is not ok.\n"
             "(python -m motn_kaitai.audit runs this same command.)",
             "  motn audit\n  motn audit motion.bin --json -o audit.json\n")
    p.add_argument("file", nargs="?", metavar="FILE", help=FILE_HELP)
    p.add_argument("--json", action="store_true", help="the report as JSON")
    _add_output(p)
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


if __name__ == "__main__":
    sys.exit(main())
