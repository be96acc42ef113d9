"""The spec-level dump (docs/CONFORMANCE.md): what motn.ksy itself reads, entry by entry.

    from motn_kaitai.spec_dump import spec_dump_lines
    for line in spec_dump_lines(data):
        print(line)

Every parser generated from motn.ksy can print this dump with a few dozen lines of walking
code (``tools/parse LANG FILE``; the drivers live in tools/parsers/), so any two parsers
are compared field for field by comparing their dumps. It is JSON Lines: a first line with
the header, then one line per entry with its record and its extra-data block as the spec's
types read them. Only the generated parser is used here, never the library's decoders:
this module is the reference the other languages' drivers are held to.
"""
from __future__ import annotations

import json
import struct
from collections.abc import Iterator
from typing import Any

import kaitaistruct

from . import spec

__all__ = ["FORMAT", "VERSION", "EOF_ERROR", "spec_dump_lines", "error_name", "spec_dump_text"]

#: The first line's ``format`` value.
FORMAT = "motn-spec-dump"
#: Version of the dump's layout (docs/CONFORMANCE.md).
VERSION = 1
#: What ``error`` says for a read past the end of the data: runtimes do not name the field.
EOF_ERROR = "(end of stream)"

_KINDS = ("keyframed", "sampled", "prop")
_CHANNELS = ("pos", "rot")
_AXES = ("x", "y", "z")


def _json(obj: Any) -> str:
    return json.dumps(obj, separators=(",", ":"), ensure_ascii=True, allow_nan=False)


def error_name(exc: BaseException) -> str:
    """The spec field a validation error names (``keyframed_body.check_block3_end``), the
    end-of-stream marker for a short read, or ``(TypeName)`` for anything else."""
    src_path = getattr(exc, "src_path", None)
    if src_path:
        return spec.field_for_src_path(src_path) or src_path
    if isinstance(exc, (EOFError, kaitaistruct.EndOfStreamError)):
        return EOF_ERROR
    return f"({type(exc).__name__})"


def _kind_of_rig_word(rig_info: int) -> str:
    """record.kind as the spec computes it from the rig word."""
    return _KINDS[2 if rig_info == 0xFFFF else 1 if rig_info & 0x8000 else 0]


def _record_head(frame_info: int, rig_info: int) -> dict[str, Any]:
    return {"kind": _kind_of_rig_word(rig_info), "frame_info": frame_info, "rig_info": rig_info,
            "frame_count": frame_info & 0x7FFF, "rig": rig_info & 0x7FFF}


def _keyframed(body: Any) -> dict[str, Any]:
    tracks = []
    for channel_set in body.block1.channel_sets:
        if channel_set.is_terminator:
            continue
        for ch in channel_set.channels:
            tracks.append({
                "bone_id": ch.bone_id, "channel": _CHANNELS[int(ch.channel)],
                "axis": _AXES[int(ch.axis)],
                "keyframes": [{"frame": k.frame, "flags": k.code, "words": list(k.words)}
                              for k in ch.keys]})
    return {"ofs_blocks": [body.ofs_block2, body.ofs_block3, body.ofs_block4, body.ofs_block5],
            "tracks": tracks}


def _sampled(body: Any) -> dict[str, Any]:
    frames = []
    for frame in body.frames:
        bones = [{"bone_id": slot.bone_id, "angles": list(slot.angles)}
                 for slot in frame.bones if slot.mask.is_present]
        frames.append({"root_position": list(frame.root_position),
                       "root_rotation": list(frame.root_rotation), "bones": bones})
    return {"len_frame": body.len_frame, "mask_bones_0_31": body.mask_bones_0_31,
            "mask_bones_32_47": body.mask_bones_32_47, "unknown_0c": body.unknown_0c,
            "frames": frames}


def _prop(body: Any) -> dict[str, Any]:
    nodes = []
    for node, arrays in zip(body.nodes, body.arrays):
        nodes.append({
            "ofs_scales": node.ofs_scales, "scale": list(node.scale),
            "rotation": [{"ofs_angles": r.ofs_angles, "angle": r.angle} for r in node.rotation],
            "position": [{"ofs_positions": p.ofs_positions, "position": p.position}
                         for p in node.position],
            "scales": list(arrays.scales) if node.ofs_scales != 0 else None,
            "angles": [list(a.samples) if a.ofs_angles != 0 else None for a in arrays.angles]})
    return {"unknown_04": body.unknown_04, "unknown_06": body.unknown_06,
            "num_nodes": body.num_nodes, "unknown_0a": body.unknown_0a, "nodes": nodes}


_BODIES = {"keyframed": _keyframed, "sampled": _sampled, "prop": _prop}


def _record(entry: Any, data: bytes) -> dict[str, Any]:
    try:
        record = entry.record
        out = _record_head(record.frame_info, record.rig_info)
        out.update(_BODIES[out["kind"]](record.body))
        return out
    except Exception as exc:  # noqa: BLE001 - a damaged record is part of the dump
        ofs = entry.ofs_record
        # The record's two leading words, where the file has them, as record.frame_info/rig_info.
        out = (_record_head(*struct.unpack_from("<2H", data, ofs)) if 0 <= ofs <= len(data) - 4
               else {"kind": None, "frame_info": None, "rig_info": None, "frame_count": None,
                     "rig": None})
        out["error"] = error_name(exc)
        return out


def _hex(raw: bytes | None) -> str | None:
    return None if raw is None else bytes(raw).hex()


def _extra(entry: Any) -> dict[str, Any]:
    try:
        block = entry.extra
        commands = [{"opcode": c.opcode, "operands": _hex(c.operands) if c.is_known else None}
                    for c in block.commands]
        events = None
        if block.commands[-1].is_event_list:
            events = [{"frame": e.frame, "event_type": e.event_type, "param": e.param,
                       "arg": _hex(e.arg) if not e.is_terminator and e.is_known_type else None}
                      for e in block.events]
        return {"flags": block.flags, "unknown_04": block.unknown_04,
                "unknown_08": block.unknown_08, "commands": commands, "events": events,
                "tail": _hex(block.tail) if block.has_tail else None}
    except Exception as exc:  # noqa: BLE001 - a damaged block is part of the dump
        return {"error": error_name(exc)}


def _entry(entry: Any, data: bytes) -> dict[str, Any]:
    out: dict[str, Any] = {"index": entry.index}
    try:
        out["name"] = entry.name
    except Exception as exc:  # noqa: BLE001 - an unreadable name is part of the dump
        out["name"] = None
        out["name_error"] = error_name(exc)
    out["ofs_record_rel"] = entry.ofs_record_rel
    out["ofs_extra"] = entry.ofs_extra
    out["record"] = _record(entry, data)
    out["extra"] = _extra(entry)
    return out


def spec_dump_lines(data: bytes) -> Iterator[str]:
    """The dump of ``data``, line by line (no newlines). A file whose header or sequence
    table the spec rejects gives the first line alone, with ``error``."""
    data = bytes(data)
    head: dict[str, Any] = {"format": FORMAT, "version": VERSION, "size": len(data)}
    try:
        root = spec.Motn.from_bytes(data)
        h = root.header
        head["header"] = {"ofs_sequence_table": h.ofs_sequence_table,
                          "ofs_name_table": h.ofs_name_table, "ofs_data": h.ofs_data,
                          "attributes": h.attributes, "len_file": h.len_file}
        head["num_entries"] = h.num_entries
        entries = root.entries
    except Exception as exc:  # noqa: BLE001 - reported in the dump, as the drivers do
        head.pop("header", None)
        head.pop("num_entries", None)
        head["error"] = error_name(exc)
        yield _json(head)
        return
    yield _json(head)
    for entry in entries:
        yield _json(_entry(entry, data))


def spec_dump_text(data: bytes) -> str:
    """The whole dump as text, one line per JSON object, each ended by a newline."""
    return "".join(line + "\n" for line in spec_dump_lines(data))
