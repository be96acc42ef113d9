"""A conformance suite for MOTN readers in other languages (``motn corpus DIR``).

    from motn_kaitai.synth.conformance import write_suite
    manifest = write_suite("motn-conformance")

The suite holds MOTN files of both generator profiles and damaged files, and for each file
the JSON that ``motn dump`` prints for it (made by this library when the suite is written),
for some files the per-frame samples of a few sequences, a ``manifest.json`` (sha256, size,
profile, seed, what each file exercises, which sequences must fail and at which spec field)
and a ``README.md`` that says how to check a reader against it.
"""
from __future__ import annotations

import hashlib
import json
import os
import struct
from dataclasses import dataclass, field
from pathlib import Path
from collections.abc import Callable
from typing import Any

import numpy as np

from .._version import __version__
from ..layout import MAX_U1_FRAME_COUNT, Axis, Channel, wide_key_counts
from ..model import MotnFile
from ..output import OutputError

__all__ = ["write_suite", "suite_files", "exercises", "SUITE_VERSION", "SuiteFile"]

#: Version of the suite's layout (manifest fields, file naming).
SUITE_VERSION = 2
#: Sequences whose per-frame samples a file's ``.samples.json`` holds, at most.
SAMPLED_SEQUENCES = 3
#: Longest sequence sampled (frames), so that samples files stay small.
MAX_SAMPLED_FRAMES = 300


@dataclass
class SuiteFile:
    """One file of the suite before it is written."""
    name: str
    data: bytes
    profile: str
    seed: int | None
    arguments: dict[str, Any]
    description: str
    damaged: dict[str, str] = field(default_factory=dict)  # sequence name -> spec field
    samples: bool = False


# --------------------------------------------------------------------------- damaged files

def _small_model(seed: int) -> MotnFile:
    """A small valid file whose last record has 3 tracks of 3 keys (room for every patch)."""
    from ..authoring import keyframed_record, track_from_values
    from .generator import generate
    from ..model import Sequence
    base = generate(seed, sequences=27)
    axes: tuple[Axis, ...] = ("x", "y", "z")
    tracks = [track_from_values(0, "pos", a, [0, 4, 9], [0.1 * i, 0.2, 0.3], codes=[1, 1, 1])
              for i, a in enumerate(axes)]
    rec = keyframed_record(10, tracks)
    base.records.append(rec)
    base.sequences.append(Sequence("DAMAGED", rec, index=len(base.sequences)))
    return base


def _patch(data: bytes, name: str, fn: Callable[[bytearray, int, dict[str, int]], None]) -> bytes:
    from ..loader import load
    motn = load(data)
    header_ofs_data = struct.unpack_from("<I", data, 8)[0]
    ofs = header_ofs_data + motn[name].data_ofs
    out = bytearray(data)
    blocks = dict(zip(("ofs2", "ofs3", "ofs4", "ofs5"), struct.unpack_from("<4H", data, ofs + 4)))
    fn(out, ofs, blocks)
    return bytes(out)


def _u2(buf: bytearray, at: int, value: int) -> None:
    struct.pack_into("<H", buf, at, value)


#: Damaged shapes: (file stem, spec field the reader must name, patch of the DAMAGED record).
DAMAGES: tuple[tuple[str, str, Callable[[bytearray, int, dict[str, int]], None]], ...] = (
    ("block3-end", "keyframed_body.check_block3_end",
     lambda b, o, k: _u2(b, o + 8, k["ofs4"] - 1)),
    ("block1-end", "channel_list.check_block1_end",
     lambda b, o, k: _u2(b, o + 4, k["ofs2"] + 2)),
    ("block2-offset", "keyframed_body.ofs_block2", lambda b, o, k: _u2(b, o + 4, 12)),
    ("reserved-bits", "channel_set.check_reserved_bits",
     lambda b, o, k: b.__setitem__(o + 12, b[o + 12] | 1)),
    ("unused-code-bits", "track_codes.check_unused_bits",
     lambda b, o, k: b.__setitem__(o + k["ofs4"], b[o + k["ofs4"]] | 1)),
    ("frame-past-end", "track_frames.inner",
     lambda b, o, k: b.__setitem__(o + k["ofs3"], 12)),
)


# --------------------------------------------------------------------------- the files

def suite_files() -> list[SuiteFile]:
    """The suite's files, built in memory (the same every time)."""
    from .generator import generate
    from ..writer import to_bytes
    files = []
    for seed in (0, 1, 2):
        num_random = 24 if seed < 2 else 4
        args = {"profile": "coverage", "num_random": num_random}
        files.append(SuiteFile(f"coverage-{seed}.motn",
                               to_bytes(generate(seed, num_random=num_random)),
                               "coverage", seed, args,
                               "every branch of the format (motn_kaitai.synth.generator)",
                               samples=seed == 0))
    for seed, n in ((1, 60), (2, 60), (3, 150)):
        args = {"profile": "realistic", "sequences": n}
        files.append(SuiteFile(f"realistic-{seed}.motn",
                               to_bytes(generate(seed, profile="realistic", sequences=n)),
                               "realistic", seed, args,
                               "drawn from the statistics of the game's file "
                               "(motn_kaitai.synth.realistic)", samples=seed == 1))
    base = to_bytes(_small_model(5))
    for stem, spec_field, fn in DAMAGES:
        files.append(SuiteFile(f"damaged-{stem}.motn", _patch(base, "DAMAGED", fn), "damaged", 5,
                               {"profile": "coverage", "sequences": 27,
                                "plus": "one 3-track record named DAMAGED, then patched"},
                               f"record DAMAGED breaks the rule behind {spec_field}; "
                               "every other sequence reads normally",
                               damaged={"DAMAGED": spec_field}))
    return files


def exercises(motn: MotnFile) -> list[str]:
    """What a file exercises, computed from its model (for the manifest)."""
    recs = list({id(s.record): s.record for s in motn.sequences}.values())
    good = [r for r in recs if r.error is None]
    out = ["record kinds: " + ", ".join(sorted({r.kind for r in good}))]
    out += _keyframed_features([r for r in good if r.kind == "keyframed"])
    out += _table_features(motn, recs)
    bad = [s.name for s in motn.sequences if s.record.error is not None]
    if bad:
        out.append(f"{len(bad)} damaged sequence(s): " + ", ".join(bad))
    return out


def _keyframed_features(kf: list) -> list[str]:
    out = []
    fcs = sorted({r.frame_count for r in kf})
    if fcs:
        out.append(f"frame counts {fcs[0]}..{fcs[-1]} ({len(fcs)} distinct)")
    if any(r.frame_count > MAX_U1_FRAME_COUNT for r in kf):
        out.append("u2 frame numbers (frame count > 255)")
    tracks = [t for r in kf for t in r.tracks]
    if any(wide_key_counts(r.wide_key_counts, [t.num_keys - 2 for t in r.tracks]) for r in kf):
        out.append("u2 key counts (bit 15 of the frame word)")
    masks = set()
    for r in kf:
        per_bone: dict[int, int] = {}
        for t in r.tracks:
            per_bone[t.bone_id] = per_bone.get(t.bone_id, 0) | _bit(t.channel, t.axis)
        masks |= set(per_bone.values())
    if masks:
        out.append(f"{len(masks)} distinct channel masks")
    if tracks:
        bones = sorted({t.bone_id for t in tracks})
        out.append(f"bone ids {bones[0]}..{bones[-1]} ({len(bones)} distinct)")
        codes = np.bincount(np.concatenate([np.asarray(t.flags) for t in tracks]), minlength=4)
        out.append("key codes 0/1/2/3: " + "/".join(str(int(c)) for c in codes))
        steps = sum(int(np.sum(np.diff(np.asarray(t.frames)) == 0)) for t in tracks)
        if steps:
            out.append(f"{steps} repeated frames (steps)")
    if any(len(r.tracks) == 0 for r in kf):
        out.append("a record with no tracks")
    return out


def _table_features(motn: MotnFile, recs: list) -> list[str]:
    from .stats import parse_extra
    out = []
    if motn.orphans:
        out.append(f"{len(motn.orphans)} unreferenced (orphan) record(s)")
    shared = [r for r in recs if sum(s.record is r for s in motn.sequences) > 1]
    if shared:
        out.append(f"{len(shared)} records shared by several entries")
    names = set(motn.names)
    pairs = sum(1 for n in names if n.endswith("_L") and n[:-1] + "R" in names
                and motn[n].record is motn[n[:-1] + "R"].record)
    if pairs:
        out.append(f"{pairs} mirrored _L/_R pairs sharing a record")
    loops = sum(n.endswith("_LP") for n in names)
    if loops:
        out.append(f"{loops} looped (_LP) sequences")
    parsed = [parse_extra(b) for b in motn.extra_blocks]
    lists = [p for p in parsed if p is not None and p["events"] is not None]
    out.append(f"{len(motn.extra_blocks)} extra-data blocks, {len(lists)} with event lists, "
               f"{sum(len(p['events']) for p in lists)} events")
    if any(p is not None and p["commands"] for p in parsed):
        out.append("pre-commands before the end word or event list")
    if max((len(n) for n in names), default=0) > 200:
        out.append("a name longer than 200 characters")
    return out


def _bit(channel: Channel, axis: Axis) -> int:
    from ..model import CHANNEL_BITS
    return CHANNEL_BITS[(channel, axis)] >> 3


def _samples_doc(motn: MotnFile) -> dict[str, Any]:
    """Per-frame samples (code0 "zero", radians) of a few keyframed sequences."""
    chosen = []
    keyframed = [s for s in motn.sequences if s.kind == "keyframed" and s.record.error is None
                 and s.tracks and s.frame_count <= MAX_SAMPLED_FRAMES]
    by_len = sorted(keyframed, key=lambda s: (-s.frame_count, s.index))
    for s in [keyframed[0] if keyframed else None,
              next((s for s in keyframed if s.name.endswith("_LP")), None),
              by_len[0] if by_len else None] + keyframed:
        if s is not None and s not in chosen:
            chosen.append(s)
        if len(chosen) == SAMPLED_SEQUENCES:
            break
    out = []
    for s in chosen:
        values = s.sample()
        out.append({"index": s.index, "name": s.name, "frame_count": s.frame_count,
                    "tracks": [{"bone_id": t.bone_id, "channel": t.channel, "axis": t.axis,
                                "values": row.tolist()}
                               for t, row in zip(s.tracks, values)]})
    return {"code0": "zero", "unit": "rad", "interpolation": "hermite", "sequences": out}


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _write_inside(root: Path, target: Path, data: bytes) -> None:
    """``write_atomic`` of a suite file, refusing a symbolic link that leads out of the
    suite's folder (``write_atomic`` follows links, as ``-o`` does; ``--force`` must not
    let a link in the folder overwrite a file elsewhere)."""
    from ..output import write_atomic
    _check_inside(root, target)
    write_atomic(target, data)


def _check_inside(root: Path, target: Path) -> None:
    if target.is_symlink():
        real = Path(os.path.realpath(target))
        if not real.is_relative_to(Path(os.path.realpath(root))):
            raise OutputError(f"refusing to write {target}: it is a link to {real}, outside "
                              f"{root}; remove the link")


def write_suite(directory: str | os.PathLike, *, force: bool = False) -> dict[str, Any]:
    """Write the conformance suite into ``directory`` (created if missing) and return its
    manifest. A directory that is not empty is refused unless ``force``; every file is
    written atomically, so an interrupted run leaves no half-written file. A directory
    that cannot be written raises :class:`motn_kaitai.output.OutputError` (an OSError)."""
    from ..export import DUMP_FORMAT_VERSION, dump_dict, to_json
    from ..spec_dump import VERSION as SPEC_DUMP_VERSION
    from ..spec_dump import spec_dump_text
    from . import checker
    root = Path(directory)
    if root.exists() and not root.is_dir():
        raise OutputError(f"cannot write the suite into {root}: it exists and is not a directory")
    if root.is_dir() and any(root.iterdir()) and not force:
        raise OutputError(f"{root} is not empty; give --force to write the suite into it")
    if not root.parent.is_dir():  # as for -o files: a typo in a path makes no directories
        raise OutputError(f"cannot write {root}: directory {root.parent} does not exist")
    try:
        root.mkdir(exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot write {root}: {exc.strerror or exc}") from None
    entries = []
    from ..loader import load
    files = list(suite_files())
    for name in [n for f in files for n in (f.name, f.name.rsplit(".", 1)[0] + ".dump.json",
                                              f.name.rsplit(".", 1)[0] + ".spec.jsonl",
                                              f.name.rsplit(".", 1)[0] + ".samples.json")] \
            + ["manifest.json", "README.md", "check.py"]:
        _check_inside(root, root / name)  # all of them before the first byte is written
    for f in files:
        motn = load(f.data)
        with np.errstate(invalid="ignore", over="ignore"):
            dump_text = to_json(dump_dict(motn))
        stem = f.name.rsplit(".", 1)[0]
        spec_text = spec_dump_text(f.data).encode("ascii")
        _write_inside(root, root / f.name, f.data)
        _write_inside(root, root / f"{stem}.dump.json", dump_text.encode("utf-8"))
        _write_inside(root, root / f"{stem}.spec.jsonl", spec_text)
        entry: dict[str, Any] = {
            "file": f.name, "bytes": len(f.data), "sha256": _sha256(f.data),
            "profile": f.profile, "seed": f.seed, "arguments": f.arguments,
            "description": f.description, "exercises": exercises(motn),
            "sequences": len(motn.sequences),
            "dump": f"{stem}.dump.json", "dump_sha256": _sha256(dump_text.encode("utf-8")),
            "spec_dump": f"{stem}.spec.jsonl", "spec_dump_sha256": _sha256(spec_text),
            "damaged_sequences": f.damaged,
        }
        if f.samples:
            text = json.dumps(_samples_doc(motn), separators=(",", ":"), allow_nan=False) + "\n"
            _write_inside(root, root / f"{stem}.samples.json", text.encode("utf-8"))
            entry["samples"] = f"{stem}.samples.json"
        entries.append(entry)
    manifest = {"suite": "motn-kaitai conformance suite", "version": SUITE_VERSION,
                "made_by": f"motn-kaitai {__version__} (motn corpus)",
                "dump_format_version": DUMP_FORMAT_VERSION,
                "spec_dump_version": SPEC_DUMP_VERSION, "files": entries}
    _write_inside(root, root / "manifest.json", (json.dumps(manifest, indent=1) + "\n").encode("utf-8"))
    _write_inside(root, root / "README.md", README.encode("utf-8"))
    _write_inside(root, root / "check.py", Path(checker.__file__).read_bytes())
    os.chmod(root / "check.py", 0o755)  # a script: `./check.py CMD` works too
    return manifest


README = """\
# MOTN conformance suite

Written by `motn corpus DIR` (motn-kaitai). It checks a reader of Shenmue's MOTN motion
format (`motion.bin`), in any language, against the reference reader.

## What is here

- `*.motn`: MOTN files. `coverage-*` reach every branch of the format (frame counts 1 to
  32,767, u1/u2 frames and key counts, all 63 channel masks, every key code in every
  position, orphans, sampled and prop records, extra-data blocks); `realistic-*` look like
  the game's data (rigs, bone sets, smooth curves, loops, mirrored and aliased entries);
  `damaged-*` each break one rule of the spec in one record named `DAMAGED`.
- `*.dump.json`: for each file, what `motn dump FILE` prints (dump format version 2): the
  entries (index, name, and the ids of their record and extra block), then each record once
  (kind, frame count, rig word, data offset) with, for keyframed records, per track the bone
  id, channel, axis and keyframes (`frame`, `flags` = the 2-bit code, `words` = the raw
  block-5 words, and the decoded `value`, `slope_in`, `slope_out` in metres, radians and per
  second). A damaged record has `"error"` (and its `"raw"` bytes) instead of `"tracks"`.
  The layout is described in the project's docs/DUMP-JSON.md; `motn schema` prints its
  JSON Schema.
- `*.spec.jsonl`: for each file, the spec-level dump: what `motn.ksy` itself reads, the
  dump every parser generated from the spec (or written by hand after it) can print. JSON
  Lines: a header line (`format`, `version`, `size`, `header`, `num_entries`), then one line
  per entry: `index`, `name`, `ofs_record_rel`, `ofs_extra`, its `record` (`kind`,
  `frame_info`, `rig_info`, `frame_count`, `rig`, then per kind the spec's fields:
  keyframed `ofs_blocks` and `tracks` with `bone_id`, `channel`, `axis` and `keyframes`
  {`frame`, `flags`, `words`}; sampled `len_frame`, the masks, `unknown_0c` and `frames`;
  prop the header words and `nodes` with their arrays) and its `extra` block (`flags`,
  `unknown_04`, `unknown_08`, `commands`, `events`, `tail`; bytes as hex). A record or
  block the spec rejects has `"error"`: the spec field whose check failed
  (`keyframed_body.check_block3_end`), or `(end of stream)`. Every number is an integer;
  the exact layout is in the project's docs/CONFORMANCE.md.
- `check.py`: the checker (Python 3.8+, standard library only), see below.
- `*.samples.json` (some files): every track of a few sequences evaluated at every frame
  (cubic Hermite with the stored slopes, code-0 keys read as 0, radians).
- `manifest.json`: per file its size, sha256, profile, seed and generator arguments, what it
  exercises, and `damaged_sequences` (sequence name -> the spec field a reader must
  reject it at, named as in `motn.ksy`).

## Checking a parser with check.py

Make your parser print the spec-level dump of the file it is given (one JSON line for the
header, one per entry, as `*.spec.jsonl`), then run

    python3 check.py CMD [ARG...]

which runs `CMD ARG... FILE` for every file of the manifest and compares what it prints
with the expected `*.spec.jsonl`, entry by entry and field by field. It prints `ok` or
`FAIL` per file, and for each differing entry its index, its name and the first fields
that differ (`record.tracks[3].keyframes[2].words: [15360] != [15361] expected`); a damaged
entry passes when it fails at the field `damaged_sequences` names. `--only WORD` checks the
files whose name contains WORD, `--show N` shows more. Exit status 0 when every file
matches. With motn-kaitai's own drivers: `python3 check.py tools/parse java` (or `go`,
`javascript`, `python`).

## Checking a reader by hand

1. Check each file's sha256 against the manifest (the suite is reproducible: the same
   motn-kaitai version writes the same bytes).
2. Parse each file with your reader. For every sequence of the dump, compare the table
   entry (index, name) and its record (kind, frame count), and for keyframed records every track's bone id,
   channel, axis and keyframes field by field. `frame`, `flags` and `words` must be equal;
   `value` and the slopes are binary16 decoded exactly, so they must be equal too (rotations:
   revolutions times 2 pi).
3. A sequence listed in `damaged_sequences` must fail, ideally naming that field; every
   other sequence of the file must still read.
4. If your reader evaluates curves, compare with `*.samples.json` (within 1e-9; the
   reference evaluates in float64).
5. If your reader writes MOTN, writing a parsed valid file back must give the same bytes.

The project's own test suite runs these checks for the Python, JavaScript, Java and Go
parsers generated from `motn.ksy` (tests/test_parsers.py with tools/parse, and
tests/test_conformance.py with tools/dump.js).
"""
