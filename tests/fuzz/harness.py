"""Run one fuzz case through the public API and classify what happened.

A case loads the bytes, lists the names, then for the sequences the damage
can reach (and for every sequence of a small file) decodes the tracks, reads
the values and samples the sequence. Only :class:`MotnError` may come out;
anything else is an *escape*, reported with a signature (exception type and
the innermost project frame) so a campaign can count distinct bugs. A wall
clock watchdog turns a hang into an escape; tracemalloc can measure the
case's peak memory.
"""
from __future__ import annotations

import signal
import time
import tracemalloc
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from collections.abc import Iterable

import numpy as np

import motn_kaitai
from motn_kaitai import MotnError, spec

ROOT = Path(__file__).resolve().parents[2]
#: Decode every sequence when a file has at most this many.
SMALL_FILE_ENTRIES = 8
#: Sequences decoded besides the damaged ones, in a big file (first, last, a middle one).
WITNESSES = 3


class Hang(BaseException):
    """The watchdog fired: a case ran past its wall-clock limit.

    A BaseException so that no ``except Exception`` in the library can swallow it.
    """


@dataclass
class Outcome:
    """What one case did."""

    loaded: bool = False
    load_error: MotnError | None = None
    names: list[str] = field(default_factory=list)
    damaged: dict[int, MotnError] = field(default_factory=dict)   # entry index -> error on touch
    digests: dict[int, tuple] = field(default_factory=dict)       # entry index -> decoded content
    escape: BaseException | None = None
    signature: str | None = None
    seconds: float = 0.0
    peak_bytes: int | None = None
    rebuild_difference: str | None = None   # how to_bytes(load(data), strict=False) differs

    @property
    def ok(self) -> bool:
        return self.escape is None


def signature(exc: BaseException) -> str:
    """``Type at file:function:line`` of the innermost frame in this project."""
    frames = traceback.extract_tb(exc.__traceback__)
    ours = [f for f in frames if str(ROOT) in f.filename and "/tests/fuzz/" not in f.filename]
    where = ours[-1] if ours else (frames[-1] if frames else None)
    loc = f"{Path(where.filename).name}:{where.name}:{where.lineno}" if where else "?"
    return f"{type(exc).__name__} at {loc}"


def _track_digest(track) -> tuple:
    parts = [track.bone_id, getattr(track, "bone_name", None), track.channel, track.axis,
             np.asarray(track.frames).tobytes(),
             np.asarray(track.flags).tobytes(), np.asarray(track.words).tobytes()]
    for name in ("values", "slope_in", "slope_out"):
        if hasattr(type(track), name) or hasattr(track, name):
            parts.append(np.asarray(getattr(track, name), dtype=np.float64).tobytes())
    return tuple(parts)


def _sample(seq) -> None:
    """Sample a keyframed sequence at every frame, both code-0 rules (sample() is
    documented to refuse the other kinds with a plain ValueError: a usage error)."""
    if seq.kind != "keyframed":
        return
    for code0 in ("zero", "skip"):
        seq.sample(code0=code0)


def _touch_loaded(mf, index: int) -> tuple:
    seq = mf.sequences[index]
    _ = seq.name, seq.kind, seq.rig, seq.frame_count, seq.data_ofs
    tracks = seq.tracks
    digest = (seq.name, seq.kind, seq.frame_count, tuple(_track_digest(t) for t in tracks))
    _sample(seq)
    return digest


def _focus(n: int, wanted: Iterable[int] | None) -> list[int]:
    if wanted is None or n <= SMALL_FILE_ENTRIES:
        return list(range(n))
    picks = {0, n - 1, n // 2} | {i for i in wanted if 0 <= i < n}
    return sorted(picks)


def _run_load(data: bytes, wanted: Iterable[int] | None, out: Outcome,
              parser: str = "numpy") -> None:
    try:
        mf = motn_kaitai.load(data, parser=parser)
    except MotnError as exc:
        out.load_error = exc
        return
    out.loaded = True
    out.names = list(mf.names)
    for i in _focus(len(mf.sequences), wanted):
        try:
            out.digests[i] = _touch_loaded(mf, i)
        except MotnError as exc:
            out.damaged[i] = exc
    # Writing back what was loaded (and touched) must give the input, byte for byte.
    to_bytes = getattr(motn_kaitai, "to_bytes", None)
    if to_bytes is not None:
        try:
            rebuilt = to_bytes(mf, strict=False)
        except MotnError as exc:
            out.rebuild_difference = f"refused: {exc}"
        else:
            if rebuilt != data:
                from motn_kaitai.writer import difference
                out.rebuild_difference = difference(data, rebuilt)


def _walk_record(record) -> tuple:
    if record.kind != spec.Motn.RecordKind.keyframed:
        return (record.kind.name, record.num_frames)
    tracks = []
    for channel_set in record.body.block1.channel_sets[:-1]:
        for ch in channel_set.channels:
            keys = ch.keys
            tracks.append((ch.bone_id, ch.channel.name, ch.axis.name,
                           tuple((k.frame, k.code, tuple(k.words), k.value_word, k.slope_in_word,
                                  k.slope_out_word) for k in keys)))
    return ("keyframed", record.num_frames, tuple(tracks))


def _run_spec(data: bytes, wanted: Iterable[int] | None, out: Outcome, parser: str = "") -> None:
    """The generated-parser layer alone: parse, then per entry name and record,
    with every raw exception translated by spec.wrap_kaitai_error."""
    try:
        root = spec.parse(data)
        entries = root.entries
        _ = root.ofs_names
    except MotnError as exc:
        out.load_error = exc
        return
    except Exception as exc:  # noqa: BLE001 - raw parser errors are translated, as a loader would
        out.load_error = spec.wrap_kaitai_error(exc)
        return
    out.loaded = True
    for i in _focus(len(entries), wanted):
        try:
            try:
                name = entries[i].name
                out.names.append(name)
                out.digests[i] = (name,) + _walk_record(entries[i].record)
            except MotnError:
                raise
            except Exception as exc:
                raise spec.wrap_kaitai_error(exc, sequence=i) from exc
        except MotnError as exc:
            out.damaged[i] = exc


def exercise(data: bytes, wanted: Iterable[int] | None = None, *, timeout: float = 30.0,
             measure_memory: bool = False, layer: str | None = None,
             parser: str = "numpy") -> Outcome:
    """Run one case. ``wanted``: entry indices the damage can reach (None: all).
    ``layer``: "load" (motn_kaitai.load, with its ``parser``) or "spec" (the
    generated parser alone); default load when the library has it."""
    layer = layer or ("load" if hasattr(motn_kaitai, "load") else "spec")
    out = Outcome()
    run = _run_load if layer == "load" else _run_spec

    def _alarm(signum, frame):
        raise Hang(f"case ran past {timeout} s")

    old = signal.signal(signal.SIGALRM, _alarm)
    if measure_memory:
        tracemalloc.start()
    start = time.perf_counter()
    signal.setitimer(signal.ITIMER_REAL, timeout)
    try:
        run(data, wanted, out, parser)
    except (Exception, Hang, RecursionError, MemoryError) as exc:  # noqa: BLE001 - escapes are the point
        out.escape = exc
        out.signature = signature(exc)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
        out.seconds = time.perf_counter() - start
        if measure_memory:
            out.peak_bytes = tracemalloc.get_traced_memory()[1]
            tracemalloc.stop()
    return out
