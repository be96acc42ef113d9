#!/usr/bin/env python3
"""The spec-level dump (docs/CONFORMANCE.md) with the Python parser generated from motn.ksy.
Usage: spec_dump.py FILE   (tools/parse python FILE runs this)
       spec_dump.py --walk N FILE   parse FILE and walk every entry's keys N times (tools/bench);
                                    prints {"keys": K, "seconds": least CPU seconds of a walk}

The walk is motn_kaitai.spec_dump, which the conformance suite's expected dumps come from;
it uses the generated parser (generated/python) and nothing else of the library."""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))
from motn_kaitai.spec import Motn
from motn_kaitai.spec_dump import spec_dump_lines


def walk(data: bytes) -> int:
    """Parse ``data`` and touch every entry's keys (frame, code, words) or, for sampled and
    prop records, their per-frame words; return the number of keyframed keys."""
    n = 0
    for entry in Motn.from_bytes(data).entries:
        record = entry.record
        body = record.body
        if record.kind == Motn.RecordKind.keyframed:
            for channel_set in body.block1.channel_sets:
                for ch in channel_set.channels:
                    for k in ch.keys:
                        _ = (k.frame, k.code, k.words)
                        n += 1
        elif record.kind == Motn.RecordKind.sampled:
            for f in body.frames:
                _ = (f.root_position, f.root_rotation, [b.angles for b in f.bones if b.mask.is_present])
        else:
            for a in body.arrays:
                _ = [x.samples for x in a.angles if x.ofs_angles]
    return n


def timed_walks(data: bytes, repeat: int) -> dict[str, float]:
    best, keys = float("inf"), 0
    for _ in range(repeat):
        t = time.process_time()
        keys = walk(data)
        best = min(best, time.process_time() - t)
    return {"keys": keys, "seconds": best}


def main(argv: list[str]) -> int:
    if len(argv) == 3 and argv[0] == "--walk":
        print(json.dumps(timed_walks(Path(argv[2]).read_bytes(), int(argv[1]))))
        return 0
    if len(argv) != 1:
        print("usage: spec_dump.py FILE", file=sys.stderr)
        return 2
    try:
        data = Path(argv[0]).read_bytes()
    except OSError as exc:
        print(f"spec_dump.py: error: cannot read {argv[0]}: {exc.strerror or exc}", file=sys.stderr)
        return 2
    out = sys.stdout
    for line in spec_dump_lines(data):
        out.write(line + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
