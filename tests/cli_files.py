"""Small files and the subprocess runner the command-line tests share (tests/test_cli.py,
tests/test_conventions.py); the ``small`` and ``damaged`` fixtures in conftest.py use them."""
from __future__ import annotations

import os
import struct
import subprocess
import sys
from pathlib import Path

from motn_struct import keyframed_record, motn_file

ROOT = Path(__file__).resolve().parent.parent

# Half-float words used below: 1.0, 0.5, 2.0, -1.0, 0.25, 0.125.
H1, H05, H2, HM1, H025, H0125 = 0x3C00, 0x3800, 0x4000, 0xBC00, 0x3400, 0x3000


def walk_record() -> bytes:
    """10 frames; bone 0: pos x keys at 0/4/9 with codes 1/2/3, rot z keys 0 and 0.25 turn."""
    return keyframed_record(10, [(0, 0x100 | 0x08)],
                            [([4], [1, 2, 3], [[H1], [H05, H2], [0, 0, HM1]]),
                             ([], [1, 1], [[0], [H025]])])


def idle_record() -> bytes:
    """5 frames; bone 5 rot x: a key without data, then 1/8 turn."""
    return keyframed_record(5, [(5, 0x20)], [([], [0, 1], [[], [H0125]])])


def broken_record() -> bytes:
    """A record whose block 3 overruns the block-4 offset (check_block3_end)."""
    rec = bytearray(keyframed_record(10, [(0, 0x1C0)], [([4], [1, 1, 1], [[1], [2], [3]])] * 3))
    struct.pack_into("<H", rec, 8, struct.unpack_from("<H", rec, 8)[0] - 1)
    return bytes(rec)


def small_file() -> bytes:
    """WALK and its alias WALK_ALIAS share a record; IDLE has its own."""
    return motn_file([("WALK", 0), ("WALK_ALIAS", 0), ("IDLE", 1)], [walk_record(), idle_record()])


def damaged_file() -> bytes:
    """WALK is good; BAD's record fails check_block3_end."""
    return motn_file([("WALK", 0), ("BAD", 1)], [walk_record(), broken_record()])


def motn(*args: str, env: dict | None = None, stdin: str | None = None,
         stderr=subprocess.PIPE) -> subprocess.CompletedProcess:
    """Run the command line from this checkout, stdout and stderr piped."""
    full_env = {**os.environ, "PYTHONPATH": str(ROOT), **(env or {})}
    full_env.pop("MOTN_PROGRESS", None)
    r = subprocess.run([sys.executable, "-m", "motn_kaitai", *map(str, args)], cwd=ROOT,
                       env=full_env, input=stdin, stdout=subprocess.PIPE, stderr=stderr,
                       stdin=subprocess.DEVNULL if stdin is None else None,
                       text=True, timeout=120)
    _validate_dump_output(list(map(str, args)), r)
    return r


def _validate_dump_output(args: list[str], r: subprocess.CompletedProcess) -> None:
    """Every JSON dump `motn dump` makes in these tests fits `motn schema` (tests/dump_check.py)."""
    from dump_check import validate_text
    if not args or args[0] != "dump" or r.returncode not in (0, 1) or "--dashgl" in args \
            or "csv" in args or "-h" in args or "--help" in args:
        return
    out = next((args[i + 1] for i, a in enumerate(args[:-1]) if a in ("-o", "--output")), "-")
    if out == "-":
        validate_text(r.stdout)
    elif Path(out).is_file():
        validate_text(Path(out).read_text())


def assert_one_line_error(r: subprocess.CompletedProcess, *needles: str) -> None:
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("motn: error: "), r.stderr
    assert "Traceback" not in r.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]
