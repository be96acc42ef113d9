#!/usr/bin/env python3
"""The spec-level dump (docs/CONFORMANCE.md) with the Python parser generated from motn.ksy.
Usage: spec_dump.py FILE   (tools/parse python FILE runs this)

The walk is motn_kaitai.spec_dump, which the conformance suite's expected dumps come from;
it uses the generated parser (generated/python) and nothing else of the library."""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[3]))
from motn_kaitai.spec_dump import spec_dump_lines  # noqa: E402


def main(argv: list[str]) -> int:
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
