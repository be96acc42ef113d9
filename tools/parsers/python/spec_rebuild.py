#!/usr/bin/env python3
"""Read a MOTN file with the read-write Python code generated from motn.ksy (JVM compiler,
--read-write) and write it back with the generated serializer alone.
Usage: spec_rebuild.py MODULE FILE OUT   (tools/spec-rebuild python FILE OUT runs this;
MODULE is the generated motn.py)

The output buffer is the file length the header states (`file_header.len_file`), filled
with 0xff first, so a byte that no field writes shows as a difference. Exit 0 when OUT was
written, 1 when the generated code rejected FILE (message on stderr), 2 on a usage error."""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

from kaitaistruct import BytesIO, KaitaiStream


def main(argv: list[str]) -> int:
    if len(argv) != 3:
        print("usage: spec_rebuild.py MODULE FILE OUT", file=sys.stderr)
        return 2
    module_path, file, out_path = argv
    spec = importlib.util.spec_from_file_location("motn_rw", module_path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    data = Path(file).read_bytes()
    try:
        root = module.Motn(KaitaiStream(BytesIO(data)))
        root._read()
        root._fetch_instances()
        io = KaitaiStream(BytesIO(bytearray(b"\xff" * root.header.len_file)))
        root._check()
        root._write(io)
        out = io.to_byte_array()
    except Exception as exc:  # noqa: BLE001 - whatever the generated code raises is the answer
        print(f"spec_rebuild.py: error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    Path(out_path).write_bytes(out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
