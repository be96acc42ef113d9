"""A progress bar on stderr for whole-file commands, shown only on a terminal.

When stderr is piped or redirected nothing is written, so logs and captured
output stay clean. ``MOTN_PROGRESS=0`` turns the bar off, ``MOTN_PROGRESS=1``
forces it on (useful to try it out).
"""
from __future__ import annotations

import os
import sys
from typing import IO, TypeVar
from collections.abc import Iterable, Iterator

T = TypeVar("T")

#: Width of the bar itself, in characters.
BAR_WIDTH = 30


def enabled(stream: IO[str] | None = None) -> bool:
    """Whether a bar would be drawn on ``stream`` (default stderr)."""
    forced = os.environ.get("MOTN_PROGRESS")
    if forced in ("0", "1"):
        return forced == "1"
    stream = sys.stderr if stream is None else stream
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


def progress(items: Iterable[T], label: str, total: int | None = None,
             stream: IO[str] | None = None) -> Iterator[T]:
    """Yield ``items`` while drawing ``label [####....]  n/total`` on stderr.

    The bar is redrawn at most about a hundred times and erased at the end,
    so the terminal is left as it was.
    """
    stream = sys.stderr if stream is None else stream
    if not enabled(stream):
        yield from items
        return
    if total is None:
        items = list(items)
        total = len(items)
    step = max(1, total // 100)
    last_width = 0

    def draw(done: int) -> None:
        nonlocal last_width
        filled = BAR_WIDTH * done // total if total else BAR_WIDTH
        line = f"{label} [{'#' * filled}{'.' * (BAR_WIDTH - filled)}] {done}/{total}"
        last_width = max(last_width, len(line))
        stream.write("\r" + line)
        stream.flush()

    done = 0
    draw(0)
    try:
        for item in items:
            yield item
            done += 1
            if done % step == 0 or done == total:
                draw(done)
    finally:
        stream.write("\r" + " " * last_width + "\r")
        stream.flush()
