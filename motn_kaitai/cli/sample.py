"""``motn sample`` and ``motn plot``: per-frame values of a sequence, as a table or curves."""
from __future__ import annotations

import argparse
import re
import shutil

from ..errors import MotnError
from ..layout import HALF_RULES
from ..model import UNIT_NAMES
from ..plot import DPI_RANGE
from ..output import check_writable, emit
from .args import (
    CliError, EXIT_OK, FILE_HELP, add_command, add_output, add_unit, bone_arg, file_and_seq,
    file_first, find_sequence, int_in, load_input, not_the_input, out_arg, shown, warn, wrote,
)


#: Width of `motn sample`'s table when stdout is not a terminal (on one, the terminal's).
DEFAULT_WIDTH = 100


#: The bones keyframed records do not animate but move through an IK target: knee -> foot
#: target, elbow -> hand target (the hinge bones only sampled records store; docs/SEMANTICS.md).
IK_TARGET_OF = {7: 8, 14: 15, 28: 29, 34: 35}


def _select_tracks(seq, args: argparse.Namespace) -> list[int]:
    """Indexes of the tracks that --bone/--channel/--axis select (``motn sample`` and
    ``motn plot`` alike: the same selection, the same words when nothing matches)."""
    from ..model import resolve_bone
    bone = None
    if args.bone is not None:
        try:
            bone = resolve_bone(args.bone, seq.rig)
        except KeyError as exc:
            raise CliError(str(exc.args[0])) from None
    channel, axis = getattr(args, "channel", None), getattr(args, "axis", None)
    tracks = seq.tracks
    chosen = [i for i, t in enumerate(tracks)
              if (bone is None or _who(t) == bone)
              and (channel is None or t.channel == channel)
              and (axis is None or t.axis == axis)]
    if not chosen:
        raise CliError(_nothing_selected(seq, bone))
    return chosen


def _who(track) -> int:
    """The bone of a track, or a prop track's node (what --bone names there)."""
    node = getattr(track, "node_index", None)
    return track.bone_id if node is None else node


def _nothing_selected(seq, bone: int | None) -> str:
    """Why no track matches: the bones the sequence animates, and for a knee or elbow of a
    keyframed record the IK target that moves it."""
    from ..bones import bone_name
    have = ", ".join(f"{b}:{bone_name(b, seq.rig) or ('node' if seq.kind == 'prop' else 'bone')}"
                     for b in sorted({_who(t) for t in seq.tracks}))
    message = f"{shown(seq.name)}: no track matches the selection; its tracks animate " + (have or "nothing")
    target = IK_TARGET_OF.get(bone) if bone is not None else None
    if bone is not None and target is not None and seq.kind == "keyframed" and seq.rig in range(0x0E):
        name, target_name = bone_name(bone, seq.rig), bone_name(target, seq.rig)
        message += (f"; keyframed records do not animate {name} (bone {bone}): they move it "
                    f"through an IK target, {target_name} (bone {target}): try --bone {target_name}")
    return message


def _with_file(inp, exc: MotnError) -> MotnError:
    """A damaged sequence's error, naming the file it is in."""
    return MotnError(f"{inp.label}: {exc}")


def _table_blocks(labels: list[str], columns: list[list[str]], frames, width: int) -> list[str]:
    """An aligned table split into blocks of columns that fit ``width`` characters,
    each block with the frame column."""
    widths = [max([len(lab)] + [len(v) for v in col]) for lab, col in zip(labels, columns)]
    lines: list[str] = []
    i = 0
    while i < len(labels):
        j, used = i, 5
        while j < len(labels) and (j == i or used + 2 + widths[j] <= width):
            used += 2 + widths[j]
            j += 1
        if lines:
            lines.append("")
        lines.append(f"{'frame':>5}" + "".join(f"  {labels[k]:>{widths[k]}}" for k in range(i, j)))
        for r, f in enumerate(frames):
            lines.append(f"{int(f):>5}"
                         + "".join(f"  {columns[k][r]:>{widths[k]}}" for k in range(i, j)))
        i = j
    return lines


def cmd_sample(args: argparse.Namespace) -> int:
    from .. import limits
    from ..model import value_unit
    file_first(list(args.items), "sample")
    file, key = file_and_seq(list(args.items), "sample")
    out = out_arg(args, file)
    inp = load_input(file)
    seq = find_sequence(inp, key)
    try:
        chosen = _select_tracks(seq, args)
    except MotnError as exc:
        raise _with_file(inp, exc) from None
    limits.check(f"{len(chosen)} tracks x {seq.frame_count} frames: values to print",
                 len(chosen) * seq.frame_count, limits.MAX_PRINTED_VALUES, "MAX_PRINTED_VALUES",
                 "select tracks with --bone/--channel/--axis, or use Sequence.sample() in Python",
                 sequence=seq.name)
    table = seq.sample_table(unit=args.unit, half=args.half)
    labels = [f"{table.labels[i]} ({value_unit(table.tracks[i].channel, args.unit)})"
              for i in chosen]
    values = table.values[chosen]
    _warn_non_finite(seq, values)
    if args.csv:
        import csv
        import io
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["frame"] + labels)
        for f in table.frames:
            w.writerow([int(f)] + [repr(float(v)) for v in values[:, f]])
        text = buf.getvalue()
    else:
        width = args.width or shutil.get_terminal_size((DEFAULT_WIDTH, 24)).columns
        lines = [f"# {shown(seq.name)}: {len(table.frames)} frames x {len(chosen)} channels; "
                 f"positions in metres, rotations in {UNIT_NAMES[args.unit]}"]
        columns = [[f"{v:.5f}" for v in row] for row in values.tolist()]
        lines += _table_blocks(labels, columns, table.frames, width)
        text = "\n".join(lines) + "\n"
    emit(text, out)
    return EXIT_OK


def cmd_plot(args: argparse.Namespace) -> int:
    from .. import plot
    out = args.output
    if out is not None and out != "-":
        _plot_format(out)
        check_writable(out, probe=True)
    file_first(list(args.items), "plot")
    file, key = file_and_seq(list(args.items), "plot")
    inp = load_input(file)
    seq = find_sequence(inp, key)
    target = out or default_plot_name(seq)
    fmt = "png" if target == "-" else _plot_format(target)
    if target != "-":
        check_writable(target, probe=True)
        not_the_input(target, file)
    try:
        if seq.tracks:
            _select_tracks(seq, args)  # the same selection and words as `motn sample`
        image = plot.render(seq, fmt, bone=args.bone, dpi=args.dpi, unit=args.unit)
    except (KeyError, ValueError) as exc:
        if isinstance(exc, MotnError):
            raise _with_file(inp, exc) from None
        raise CliError(str(exc.args[0])) from None
    _warn_non_finite(seq, seq.sample(unit=args.unit))  # render's limits held: affordable
    emit(image, target)
    wrote(target, "")
    return EXIT_OK


def default_plot_name(seq) -> str:
    """``NAME.png`` in the current folder for ``motn plot`` without ``-o``. The name comes
    from the file, so anything but letters, digits, ``_``, ``-`` and inner dots becomes
    ``_`` (``../x`` gives ``_x.png``, ``/abs/path`` gives ``_abs_path.png``): never a path."""
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", seq.name).lstrip(".")[:200]
    return f"{safe or f'sequence-{seq.index}'}.png"


def _warn_non_finite(seq, values) -> None:
    """One warning when evaluated values hold NaN or infinity (damaged key words)."""
    import numpy as np
    bad = int(np.count_nonzero(~np.isfinite(values)))
    if bad:
        warn(f"sequence {shown(seq.name)!r}: {bad:,} of {np.size(values):,} values are not "
              "finite (NaN or infinity from damaged key words)")


def _plot_format(path: str) -> str:
    from ..plot import format_for
    try:
        return format_for(path)
    except ValueError as exc:
        raise CliError(f"plot: {exc}") from None


def add_parser(sub) -> None:
    """Add ``sample``, ``plot`` to the ``motn`` subcommands."""
    p = add_command(sub, "sample", cmd_sample, "per-frame values of the channels of a sequence",
             "Evaluate the channels of SEQ at every frame (positions in metres, rotations\n"
             "in --unit), all of them or those --bone/--channel/--axis select. The table is\n"
             "split into blocks of columns that fit --width; --csv gives one row per frame\n"
             "with the unit in each column's header.",
             "  motn sample 0\n  motn sample motion.bin A_WALK_L_02 --bone RightFoot --channel rot\n"
             "  motn sample motion.bin A_WALK_L_02 --csv --unit deg -o walk.csv\n",
             usage="motn sample [-h] [FILE] SEQ [--bone B] [--channel {pos,rot}] [--axis {x,y,z}] "
                   "[--unit {rad,deg,rev}] [--half {ieee,game}] [--csv] [--width N] [-o OUT]")
    p.add_argument("items", nargs="+", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")
    p.add_argument("--bone", type=bone_arg, metavar="B", help="only bone B (an id or a name)")
    p.add_argument("--channel", choices=("pos", "rot"), help="only this channel")
    p.add_argument("--axis", choices=("x", "y", "z"), help="only this axis")
    add_unit(p)
    p.add_argument("--half", choices=HALF_RULES, default="ieee",
                   help="binary16 decoding: IEEE 754 (default) or the game's bit shift, which "
                        "differs on subnormal words only (docs/SEMANTICS.md)")
    p.add_argument("--csv", action="store_true", help="CSV instead of an aligned table")
    p.add_argument("--width", type=int_in(40, 100000), metavar="N",
                   help=f"table width in characters (default: the terminal's, else {DEFAULT_WIDTH})")
    add_output(p)

    p = add_command(sub, "plot", cmd_plot, "plot the curves of a sequence to PNG, SVG or PDF",
             "Draw each channel's curve over the frames with its keys marked, one panel per\n"
             "bone and channel; the format follows OUT's extension (.png, .svg, .pdf; -o -\n"
             "writes PNG to stdout). Needs matplotlib: pip install 'motn-kaitai[plot]'.",
             "  motn plot 0 -o sample.png\n"
             "  motn plot motion.bin A_WALK_L_02 --bone RightFoot --unit deg -o foot.svg\n",
             usage="motn plot [-h] [FILE] SEQ [-o OUT] [--bone B] [--dpi DPI] "
                   "[--unit {rad,deg,rev}]")
    p.add_argument("items", nargs="+", metavar="FILE|SEQ", help=FILE_HELP + "; sequence")
    p.add_argument("-o", "--output", metavar="OUT",
                   help="OUT.png, OUT.svg or OUT.pdf; - is PNG on stdout (default: SEQNAME.png)")
    p.add_argument("--bone", type=bone_arg, metavar="B", help="only bone B (an id or a name)")
    p.add_argument("--dpi", type=int_in(*DPI_RANGE), default=100,
                   help=f"resolution, {DPI_RANGE[0]}-{DPI_RANGE[1]} (default: 100)")
    add_unit(p)
