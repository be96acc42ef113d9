"""Resource limits for hostile input: work and output bounded by what a file holds.

A MOTN file of 2 MB can claim far more than it holds: 4,094 entries sharing
one heavy record, 254 tracks of 32,767 frames in 4 KB, a prop record whose
constant nodes expand to (frame_count + 1) x 3 values each, a megabyte-long
name. Every command checks the work it is asked for against these limits
before doing it and refuses with a :class:`~motn_kaitai.errors.MotnError`
naming the limit (docs/FUZZING.md has the worst cases and their figures).
Each limit is far above what the retail ``motion.bin`` needs (quoted below).
"""
from __future__ import annotations

from .errors import MotnError

#: Keys one ``motn dump`` exports, summed over the sequences it writes (an entry that
#: shares its record counts again in CSV and --dashgl). The retail file: 484,989.
MAX_EXPORT_KEYS = 2_000_000
#: Numbers one ``motn dump`` writes for sampled frames and prop node arrays (JSON).
MAX_EXPORT_VALUES = 8_000_000
#: Values ``motn sample`` prints (tracks x frames). The retail file's largest: 25,830.
MAX_PRINTED_VALUES = 1 << 19
#: Panels (bone x channel) in one ``motn plot``; more needs ``--bone``. Retail: 27.
MAX_PLOT_PANELS = 64
#: Points drawn per curve; longer curves are drawn at every n-th frame (keys are all marked).
MAX_PLOT_POINTS = 4000
#: Characters of a sequence name shown in a plot title (names may be 1 MB long).
MAX_TITLE_NAME = 80
#: Sequences and target size (bytes) one ``generate`` builds at most, per profile: what
#: runs in under 10 s on the 2-core project machine (CPU time measured at 2,048 coverage
#: sequences: 4.5 s; a realistic file of the game file's size, 1,536 sequences: 7.5 s,
#: 10.5 s with both cores busy; docs/WRITING.md). The realistic bound admits a file the size of
#: the game's (1,826,800 bytes), which the realism test (tools/realism) compares against.
#: The file format's own bound, 4,094 entries, took 9-10 s (coverage).
MAX_GENERATE_SEQUENCES = {"coverage": 2048, "realistic": 1600}
MAX_GENERATE_SIZE = {"coverage": 448 << 10, "realistic": 1792 << 10}


def check(what: str, amount: int, limit: int, name: str, hint: str = "",
          sequence: str | int | None = None) -> None:
    """Raise MotnError if ``amount`` exceeds ``limit`` (``name`` is the constant's name)."""
    if amount > limit:
        raise MotnError(f"{what}: {amount:,} is more than the limit of {limit:,} "
                        f"(motn_kaitai.limits.{name})" + (f"; {hint}" if hint else ""),
                        sequence=sequence)


def check_generate(profile: str, sequences: int | None, target_size: int | None) -> None:
    """Refuse up front a ``generate`` beyond :data:`MAX_GENERATE_SEQUENCES` or
    :data:`MAX_GENERATE_SIZE` for its profile (before any sequence is built)."""
    if profile not in MAX_GENERATE_SEQUENCES:
        return  # the generator names the unknown profile
    if sequences is not None:
        check(f"{profile} sequences to generate", sequences, MAX_GENERATE_SEQUENCES[profile],
              f"MAX_GENERATE_SEQUENCES[{profile!r}]")
    if target_size is not None:
        check(f"{profile} target size in bytes", target_size, MAX_GENERATE_SIZE[profile],
              f"MAX_GENERATE_SIZE[{profile!r}]")


def short_name(name: str, limit: int = MAX_TITLE_NAME) -> str:
    """``name`` with control characters escaped, cut to ``limit`` characters."""
    text = name.encode("unicode_escape").decode("ascii") if not name.isprintable() else name
    return text if len(text) <= limit else text[:limit - 3] + "..."


def check_export(sequences, *, json: bool = True) -> None:
    """Refuse up front a ``motn dump`` of ``sequences`` that would export more than
    :data:`MAX_EXPORT_KEYS` keys, or (JSON) more than :data:`MAX_EXPORT_VALUES` numbers
    of sampled frames and prop node arrays. Damaged sequences count nothing (they are
    written as an error). Decoding the keys first is bounded by the file's size.

    ``json`` is the whole-file layout (version 2), which writes a record shared by
    several entries once, so each record counts once; the CSV and ``--dashgl`` write
    it again for every entry, so there an alias counts again."""
    import struct

    keys = values = 0
    counted: set[int] = set()
    for seq in sequences:
        if seq.error is not None or (json and id(seq.record) in counted):
            continue
        counted.add(id(seq.record))
        try:
            if seq.kind == "keyframed":  # the key table, not the tracks: no object per track
                keys += len(seq.record.key_table.frames)
            else:
                keys += sum(t.num_keys for t in seq.tracks)
        except MotnError:
            continue
        raw = seq.record.raw
        if json and raw is not None and len(raw) >= 12 and seq.kind in ("sampled", "prop"):
            frames = seq.frame_count
            if seq.kind == "sampled":  # root position and the frame's words, per frame
                values += frames * (3 + struct.unpack_from("<H", raw, 4)[0] // 2)
            else:  # per node: rotations and scales, each (frame_count + 1) x 3
                values += struct.unpack_from("<H", raw, 8)[0] * (frames + 1) * 6
    hint = "name the sequences to export (motn dump FILE SEQ...)"
    check("keys to export", keys, MAX_EXPORT_KEYS, "MAX_EXPORT_KEYS", hint)
    check("sampled and prop values to export", values, MAX_EXPORT_VALUES, "MAX_EXPORT_VALUES", hint)
