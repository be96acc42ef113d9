"""``motn list`` and ``motn info``: a line per entry, and the summary of a file or of one sequence."""
from __future__ import annotations

import argparse

from ..errors import MotnError
from ..layout import RotationUnit
from ..model import UNIT_NAMES
from ..output import emit
from ..progress import progress
from .args import (
    CliError, EXIT_DAMAGED, EXIT_OK, FILE_HELP, Input, add_command, add_unit, find_sequence,
    file_first, grep_sequences, int_in, json_text, load_input, looks_like_file, regions, shown, warn,
)


#: Widest name column in `motn list`; longer names push their line's columns right.
NAME_WIDTH = 32


def _track_summary(seq) -> tuple[int, int]:
    tracks = seq.tracks
    return len(tracks), sum(t.num_keys for t in tracks)


def cmd_list(args: argparse.Namespace) -> int:
    inp = load_input(args.file)
    seqs = grep_sequences(args.grep, list(inp.motn.sequences), inp, none_ok=True)
    if not seqs:  # as grep: nothing printed, status 1
        emit("[]\n" if args.json else "", None)
        return EXIT_DAMAGED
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
            warn(row["error"])
            bad += 1
        rows.append(row)
    if args.json:
        emit(json_text(rows), None)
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
    file_regions = regions(inp.data, f)
    if as_json:
        emit(json_text({
            "file": inp.label, "size": len(inp.data), "entries": len(f.sequences),
            "records": len(referenced), "unreferenced_records": len(f.orphans),
            "kinds": dict(sorted(kinds.items())), "extra_blocks": len(f.extra_blocks),
            "tracks": n_tracks, "keys": n_keys, "frame_tracks": n_frame_tracks,
            "frame_samples": n_samples, "damaged": bad,
            "regions": [{"name": n, "offset": o, "size": z} for n, o, z in file_regions]}), None)
        for msg in bad:
            warn(msg)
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
    for name, ofs, size in file_regions:
        lines.append(f"  {name:<16}0x{ofs:06x}  {size:>9,} bytes")
    emit("\n".join(lines) + "\n", None)
    for msg in bad:
        warn(msg)
    return EXIT_DAMAGED if bad else EXIT_OK


def _value_range(track, unit: RotationUnit) -> tuple[float, float, str]:
    """(lowest, highest, unit) of a track's key values."""
    from ..model import value_unit
    vals = track.values_in(unit)
    return float(vals.min()), float(vals.max()), value_unit(track.channel, unit)


def _track_rows(seq, tracks: list, unit: RotationUnit, doc: dict, lines: list[str], top: int | None
                ) -> None:
    """The per-track lines of ``info SEQ``: key and curve ranges; then the tracks that never
    change and (``top``) the bones that move most."""
    import numpy as np
    curves = np.asarray(seq.sample(unit=unit), dtype=float).reshape(len(tracks), -1)
    head = "node" if seq.kind == "prop" else "bone"
    lines.append(f"  {head:>4}  {'name':<20}  {'chan':<5} {'axis':<4}  {'keys':>4}  "
                 f"{'keys range':^22}  {'curve range':^22}".rstrip())
    last_bone = None
    still = []
    for t, curve in zip(tracks, curves):
        lo, hi, value_unit = _value_range(t, unit)
        c_lo, c_hi = (float(np.nanmin(curve)), float(np.nanmax(curve))) if curve.size else (lo, hi)
        node = getattr(t, "node_index", None)
        item = {"bone_id": t.bone_id if node is None else None, "bone_name": t.bone_name,
                "channel": t.channel, "axis": t.axis, "keys": t.num_keys,
                "min": lo, "max": hi, "curve_min": c_lo, "curve_max": c_hi, "unit": value_unit}
        if node is not None:
            item["node_index"] = node
        doc["tracks"].append(item)
        who = t.bone_id if node is None else node
        name = "-" if node is not None else (t.bone_name or "?")
        name += " (hinge)" if getattr(t, "hinge", False) else ""
        if c_lo == c_hi:
            still.append(f"{name if node is None else f'node {node}'} {t.channel} {t.axis}")
        bone = f"{who:>4}  {name:<20}" if who != last_bone else f"{'':>4}  {'':<20}"
        last_bone = who
        lines.append(f"  {bone}  {t.channel:<5} {t.axis:<4}  {t.num_keys:>4}  "
                     f"{lo:9.3f} .. {hi:9.3f}  {c_lo:9.3f} .. {c_hi:9.3f} {value_unit}")
    if still:
        shown_still = ", ".join(still[:12]) + (f" and {len(still) - 12} more" if len(still) > 12 else "")
        lines.append(f"{len(still)} tracks never change (the same value at every frame): {shown_still}")
    doc["constant_tracks"] = len(still)
    if top:
        _movers(doc, lines, top, unit)


def _movers(doc: dict, lines: list[str], top: int, unit: RotationUnit) -> None:
    """The ``top`` bones that move most: the largest curve span of their rotation tracks
    (in ``unit``), then of their position tracks (metres)."""
    spans: dict[tuple, dict] = {}
    for t in doc["tracks"]:
        key = (t["bone_id"], t.get("node_index"))
        m = spans.setdefault(key, {"bone_id": t["bone_id"], "bone_name": t["bone_name"],
                                   "rotation_span": 0.0, "position_span": 0.0})
        if t.get("node_index") is not None:
            m["node_index"] = t["node_index"]
        span = t["curve_max"] - t["curve_min"]
        field = {"rot": "rotation_span", "pos": "position_span"}.get(t["channel"])
        if field is not None:
            m[field] = max(m[field], span)
    movers = sorted(spans.values(), key=lambda m: (-m["rotation_span"], -m["position_span"]))[:top]
    shifters = sorted((m for m in spans.values() if m["position_span"] > 0),
                      key=lambda m: -m["position_span"])[:top]
    doc["movers"], doc["position_movers"] = movers, shifters
    for title, chosen in ((f"rotate most (largest curve span of a rotation track, {unit})", movers),
                          ("move most (largest curve span of a position track, m; IK targets "
                           "move the limbs)", shifters)):
        lines.append(f"the {len(chosen)} bones that {title}:")
        for m in chosen:
            who = m["bone_name"] or (f"node {m['node_index']}" if "node_index" in m
                                     else f"bone {m['bone_id']}")
            lines.append(f"  {who:<22}  rotation {m['rotation_span']:9.3f}  "
                         f"position {m['position_span']:7.3f}")


def _info_sequence(inp: Input, key: str, unit: RotationUnit, as_json: bool,
                   top: int | None = None) -> int:
    seq = find_sequence(inp, key)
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
        emit(json_text(doc) if as_json else "\n".join(lines) + "\n", None)
        warn(doc["error"])
        return EXIT_DAMAGED
    if seq.kind == "sampled":
        view = seq.sampled
        doc["sampled"] = {"frame_count": view.frame_count, "len_frame": view.len_frame,
                          "bone_ids": view.bone_ids}
        lines.append(f"a sampled record: one {view.len_frame}-byte frame per frame, bones "
                     f"{', '.join(map(str, view.bone_ids))} (hinge bones: one angle "
                     f"about z; see docs/SEMANTICS.md); "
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
                 f"ranges of the {what} values and of the curve at every frame (positions in "
                 f"metres, rotations in {UNIT_NAMES[unit]}{scales}):")
    _track_rows(seq, tracks, unit, doc, lines, top)
    try:
        block = seq.extra_data
    except MotnError as exc:
        doc["extra_error"] = str(exc)
        emit(json_text(doc) if as_json else "\n".join(lines) + "\n", None)
        warn(str(exc))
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
    emit(json_text(doc) if as_json else "\n".join(lines) + "\n", None)
    return EXIT_OK


def cmd_info(args: argparse.Namespace) -> int:
    items = list(args.items)
    file_first(items, "info")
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
    return _info_sequence(inp, key, args.unit, args.json, args.top)


def add_parser(sub) -> None:
    """Add ``list``, ``info`` to the ``motn`` subcommands."""
    p = add_command(sub, "list", cmd_list, "a line per sequence table entry",
             "One line per table entry: index, name, kind, rig, frames, tracks, keys and\n"
             "the record's offset in the data section.",
             "  motn list\n  motn list motion.bin --grep '^A_WALK'\n  motn list - --json < motion.bin\n")
    p.add_argument("file", nargs="?", metavar="FILE", help=FILE_HELP)
    p.add_argument("--grep", metavar="PATTERN",
                   help="only names matching this regular expression (case-insensitive)")
    p.add_argument("--no-header", action="store_true", help="leave out the column header line")
    p.add_argument("--json", action="store_true", help="a JSON array of entries instead")

    p = add_command(sub, "info", cmd_info, "summary of a file or of one sequence",
             "Without SEQ: entries, records, kinds and the size of each region.\n"
             "With SEQ (a name or a table index, negative from the end): its tracks per bone\n"
             "with bone names, channels, key counts and key value ranges.",
             "  motn info\n  motn info motion.bin\n  motn info motion.bin A_WALK_L_02 --unit deg\n",
             usage="motn info [-h] [FILE] [SEQ] [--unit {rad,deg,rev}] [--json] [--top N]")
    p.add_argument("items", nargs="*", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")
    add_unit(p)
    p.add_argument("--json", action="store_true", help="the summary as JSON")
    p.add_argument("--top", type=int_in(1, 128), metavar="N",
                   help="with SEQ: also the N bones that move most")
