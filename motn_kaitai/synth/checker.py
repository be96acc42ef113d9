#!/usr/bin/env python3
"""Check a MOTN parser against the conformance suite's spec-level dumps.

    python3 check.py [--suite DIR] [--only WORD] [--show N] [--timeout S] CMD [ARG...]

For every file of the suite's manifest.json, runs `CMD ARG... FILE`, reads what it prints
as the spec-level dump (JSON Lines: a header line, then one line per entry; the layout is
in the suite's README.md) and compares it with the expected `*.spec.jsonl` beside the
file, entry by entry and field by field. It prints one line per file (ok, or how many
entries differ) and, for each differing entry, its index and name and the first fields that
differ (`record.tracks[3].keyframes[2].words: [1, 2] != [1, 3]`). A damaged sequence must
fail at the field the manifest names (`damaged_sequences`), and it is reported as such.

Exit status: 0 when every file matches, 1 when some differ or the command failed, 2 on a
usage error. Needs only Python 3.8+; `motn corpus DIR` writes this script as DIR/check.py
(it is motn_kaitai/synth/checker.py of motn-kaitai).

Example, with the drivers of motn-kaitai:  python3 check.py tools/parse java
"""
from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
from pathlib import Path
from typing import Any

__all__ = ["main", "differences", "compare_dumps", "parse_dump"]


def differences(got: Any, want: Any, where: str = "", limit: int = 5) -> list[str]:
    """Up to ``limit`` paths where two JSON values differ, each with both values."""
    out: list[str] = []

    def walk(a: Any, b: Any, path: str) -> None:
        if len(out) >= limit:
            return
        if isinstance(a, dict) and isinstance(b, dict):
            for key in b:
                if key not in a:
                    out.append(f"{path}.{key}: missing (expected {_short(b[key])})")
                else:
                    walk(a[key], b[key], f"{path}.{key}")
            out.extend(f"{path}.{key}: unexpected field ({_short(a[key])})" for key in a if key not in b)
            return
        if isinstance(a, list) and isinstance(b, list):
            for i, (x, y) in enumerate(zip(a, b)):
                walk(x, y, f"{path}[{i}]")
            if len(a) != len(b):
                out.append(f"{path}: {len(a)} items != {len(b)} expected")
            return
        if type(a) is not type(b) or a != b:
            out.append(f"{path}: {_short(a)} != {_short(b)} expected")

    walk(got, want, where)
    return out[:limit]


def _short(value: Any, width: int = 60) -> str:
    text = json.dumps(value)
    return text if len(text) <= width else text[: width - 3] + "..."


def parse_dump(text: str) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """The header and the entries of a spec-level dump; ValueError if it is not one."""
    lines = [line for line in text.splitlines() if line.strip()]
    if not lines:
        raise ValueError("printed nothing")
    try:
        items = [json.loads(line) for line in lines]
    except json.JSONDecodeError as exc:
        raise ValueError(f"not JSON Lines: {exc}") from None
    head, entries = items[0], items[1:]
    if not isinstance(head, dict) or head.get("format") != "motn-spec-dump":
        raise ValueError('the first line is not a header with "format": "motn-spec-dump"')
    if not all(isinstance(e, dict) for e in entries):
        raise ValueError("an entry line is not a JSON object")
    return head, entries


def compare_dumps(got_text: str, want_text: str, damaged: dict[str, str],
                  show: int = 5) -> tuple[int, list[str]]:
    """(number of differing entries, report lines) for one file; the header counts as one."""
    want_head, want = parse_dump(want_text)
    try:
        got_head, got = parse_dump(got_text)
    except ValueError as exc:
        return len(want) + 1, [f"  output: {exc}"]
    report: list[str] = []
    bad = 0
    head_diffs = differences(got_head, want_head, "header")
    if head_diffs:
        bad += 1
        report += [f"  header: {d}" for d in head_diffs]
    for i, expected in enumerate(want):
        actual = got[i] if i < len(got) else None
        diffs = ["entry missing"] if actual is None else differences(actual, expected, "", show)
        name = expected.get("name")
        field = damaged.get(name) if isinstance(name, str) else None
        if field is not None and actual is not None and not diffs:
            report.append(f"  entry {i} {name}: damaged, fails at {field} as it must")
        if diffs:
            bad += 1
            if bad <= show + 1:
                what = f" (must fail at {field})" if field else ""
                report.append(f"  entry {i} {name}{what}:")
                report += [f"    {d.lstrip('.')}" for d in diffs]
    if len(got) > len(want):
        bad += len(got) - len(want)
        report.append(f"  {len(got) - len(want)} entries more than expected")
    if bad > show + 1:
        report.append(f"  ... {bad - show - 1} more differing entries not shown")
    return bad, report


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="check.py", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--suite", default=str(Path(__file__).resolve().parent),
                        help="the suite's folder (default: the folder of this script)")
    parser.add_argument("--only", default="", help="check only files whose name contains this")
    parser.add_argument("--show", type=int, default=5,
                        help="differing entries and fields shown per file (default 5)")
    parser.add_argument("--timeout", type=float, default=600, help="seconds per file (default 600)")
    parser.add_argument("command", nargs=argparse.REMAINDER,
                        help="the parser's command; each file's path is appended")
    args = parser.parse_args(argv)
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    if len(command) == 1:
        command = shlex.split(command[0])  # "CMD ARG" given as one word
    if not command:
        parser.error("give the parser's command (each suite file's path is appended)")
    suite = Path(args.suite)
    try:
        manifest = json.loads((suite / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        print(f"check.py: error: cannot read {suite / 'manifest.json'}: {exc}", file=sys.stderr)
        return 2
    files = [f for f in manifest["files"] if args.only in f["file"]]
    failed = 0
    for f in files:
        path = suite / f["file"]
        want_text = (suite / f["spec_dump"]).read_text(encoding="utf-8")
        try:
            proc = subprocess.run([*command, str(path)], capture_output=True, text=True,
                                  timeout=args.timeout)
        except (OSError, subprocess.TimeoutExpired) as exc:
            failed += 1
            print(f"FAIL {f['file']}: the command did not run: {exc}")
            continue
        bad, report = compare_dumps(proc.stdout, want_text, f.get("damaged_sequences", {}),
                                    args.show)
        if proc.returncode != 0:
            bad = max(bad, 1)
            report.insert(0, f"  exit status {proc.returncode}: {proc.stderr.strip()[:300]}")
        entries = f["sequences"]
        if bad:
            failed += 1
            print(f"FAIL {f['file']}: {bad} of {entries} entries (or the header) differ")
        else:
            print(f"ok   {f['file']}: {entries} entries")
        for line in report:
            print(line)
    print(f"{len(files) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
