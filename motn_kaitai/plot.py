"""Plot a sequence's curves with matplotlib (the optional extra ``plot``).

One panel per bone and channel (position or rotation), one line per axis,
evaluated at every frame, with the stored keys marked: a filled dot for a
key with data, a cross for a key without data (code 0, value 0).
Positions are drawn in metres, rotations in the unit asked for (radians by
default). The image is PNG, SVG or PDF (:data:`FORMATS`).
"""
from __future__ import annotations

import io
import math

import numpy as np

from . import limits
from .model import UNIT_NAMES, resolve_bone, rotation_scale

AXIS_COLOURS = {"x": "tab:red", "y": "tab:green", "z": "tab:blue"}
CHANNEL_NAMES = {"pos": "position", "rot": "rotation", "scale": "scale"}
#: Image formats by file extension.
FORMATS = ("png", "svg", "pdf")
#: Resolution bounds: below the lower one text is unreadable; above the upper one an image
#: of a few panels runs to hundreds of megabytes.
DPI_RANGE = (10, 1000)
#: Largest image drawn (about 200 MB of RGBA while rendering).
MAX_PIXELS = 50_000_000


#: The least span of a panel's value axis, per unit: a channel that barely moves (a few
#: hundredths of a degree) is drawn flat instead of stretched to look like motion.
MIN_SPAN = {"deg": 1.0, "rad": math.radians(1.0), "rev": 1.0 / 360.0, "m": 0.01, "factor": 0.01}


def frame_limits(frame_count: int) -> tuple[float, float]:
    """The x range of a panel: every frame with half a frame to spare at each end, so the
    marks of the first and last keys are drawn whole."""
    return -0.5, max(frame_count - 1, 1) + 0.5


def value_limits(lo: float, hi: float, unit: str, channel: str = "rot") -> tuple[float, float]:
    """The y range of a panel whose curves and keys span ``lo`` .. ``hi`` (in ``unit`` for
    rotations, metres or factors otherwise): a 5 % margin, and at least :data:`MIN_SPAN`
    of the unit, centred on the values."""
    key = unit if channel == "rot" else ("factor" if channel == "scale" else "m")
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return -MIN_SPAN[key], MIN_SPAN[key]
    margin = 0.05 * (hi - lo)
    lo, hi = lo - margin, hi + margin
    if hi - lo < MIN_SPAN[key]:
        mid = (lo + hi) / 2
        lo, hi = mid - MIN_SPAN[key] / 2, mid + MIN_SPAN[key] / 2
    return lo, hi


def format_for(path: str) -> str:
    """The image format of an output path from its extension; ValueError if it is not one of FORMATS."""
    ext = path.rsplit(".", 1)[-1].lower() if "." in path.rsplit("/", 1)[-1] else ""
    if ext not in FORMATS:
        raise ValueError(f"cannot tell the image format of {path!r}: give a name ending in "
                         + ", ".join(f".{f}" for f in FORMATS))
    return ext


def _require_matplotlib():
    try:
        import matplotlib
    except ImportError as exc:
        raise ImportError("plot needs matplotlib: pip install 'motn-kaitai[plot]'",
                          name="matplotlib") from exc
    matplotlib.use("Agg")  # files only; never needs a display
    import matplotlib.pyplot as plt
    return plt


def panels(seq, bone: int | str | None = None) -> list[tuple[int, str, list[int]]]:
    """(bone_id, channel, [track indexes]) per panel, in track order; ``bone`` is an id or a name."""
    if bone is not None:
        bone = resolve_bone(bone, seq.rig)
    out: dict[tuple[int, str], list[int]] = {}
    for i, t in enumerate(seq.tracks):
        who = t.bone_id if getattr(t, "node_index", None) is None else t.node_index  # prop: node
        if bone is None or who == bone:
            out.setdefault((who, t.channel), []).append(i)
    return [(b, c, idx) for (b, c), idx in out.items()]


def render_png(seq, bone: int | str | None = None, dpi: int = 100, columns: int = 3,
               unit: str = "rad") -> bytes:
    """The PNG bytes of the plot of ``seq`` (see :func:`render`)."""
    return render(seq, "png", bone=bone, dpi=dpi, columns=columns, unit=unit)


def render(seq, fmt: str = "png", *, bone: int | str | None = None, dpi: int = 100,
           columns: int = 3, unit: str = "rad") -> bytes:
    """The image of the plot of ``seq`` in ``fmt`` ("png", "svg" or "pdf"), only ``bone``
    (an id or a name) if given, rotations in ``unit``. ValueError for a sequence
    with nothing to plot or a bad option; MotnError if the sequence is damaged."""
    if fmt not in FORMATS:
        raise ValueError(f"format must be one of {', '.join(FORMATS)}, not {fmt!r}")
    if isinstance(dpi, bool) or not isinstance(dpi, int) or not DPI_RANGE[0] <= dpi <= DPI_RANGE[1]:
        raise ValueError(f"dpi must be an integer from {DPI_RANGE[0]} to {DPI_RANGE[1]}, not {dpi!r}")
    rotation_scale(unit)  # a bad unit fails before any work
    keyed = seq.kind == "keyframed"  # sampled and prop records store every frame: no key marks
    tracks = seq.tracks
    groups = panels(seq, bone)
    if not tracks:
        raise ValueError(f"{seq.name}: this sequence has no tracks to plot")
    if not groups:
        bones = sorted({t.bone_id for t in tracks})
        raise ValueError(f"{seq.name}: no tracks for bone {bone}; this sequence animates bones "
                         + ", ".join(map(str, bones)))
    limits.check("panels to plot (bone x channel)", len(groups), limits.MAX_PLOT_PANELS,
                 "MAX_PLOT_PANELS", "plot one bone with --bone", sequence=seq.name)
    plt = _require_matplotlib()
    # sample() is (n_tracks, frame_count); a long curve is drawn at every step-th frame
    step = max(1, math.ceil(seq.frame_count / limits.MAX_PLOT_POINTS))
    curves = np.asarray(seq.sample(unit=unit), dtype=float).reshape(len(tracks), seq.frame_count).T
    curves = curves[::step]
    frames = np.arange(0, seq.frame_count, step)
    cols = min(columns, len(groups))
    rows = math.ceil(len(groups) / cols)
    size = (max(5.2 * cols, 7.5), 3.0 * rows + 0.9)
    if size[0] * size[1] * dpi * dpi > MAX_PIXELS:
        raise ValueError(f"at {dpi} dpi the plot would be {int(size[0] * dpi):,} x "
                         f"{int(size[1] * dpi):,} pixels, more than {MAX_PIXELS:,}: lower the dpi "
                         "or plot one bone")
    # a fixed layout: matplotlib's constrained layout measured every tick label once more
    # (a third of the time of a 40-panel plot)
    fig, axes = plt.subplots(rows, cols, figsize=size, squeeze=False)
    fig.subplots_adjust(left=0.85 / size[0], right=1 - 0.15 / size[0], bottom=0.5 / size[1],
                        top=1 - 1.2 / size[1], wspace=0.3, hspace=0.6)
    for ax, panel in zip(axes.flat, groups):
        _draw_panel(plt, ax, seq, tracks, curves, frames, panel, unit, keyed)
    for ax in list(axes.flat)[len(groups):]:
        ax.set_visible(False)
    which = f", bone {bone}" if bone is not None else ""
    fig.suptitle(f"{limits.short_name(seq.name)}: {seq.frame_count} frames ({seq.frame_count / 30:.2f} s), "
                 f"rig {seq.rig}{which}\n"
                 + ("curves: Hermite evaluation per frame; dots: stored keys; "
                    "crosses: keys without data (value 0)" if keyed else
                    f"curves: the {seq.kind} record's stored value at every frame"),
                 fontsize=11)
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=dpi, metadata=_METADATA[fmt])
    plt.close(fig)
    return buf.getvalue()



def _draw_panel(plt, ax, seq, tracks, curves, frames, panel, unit: str, keyed: bool) -> None:
    """One panel: the curves of one bone's channel, its keys marked, axes labelled and scaled."""
    bone_id, channel, idx = panel
    label = CHANNEL_NAMES[channel]
    no_data = False
    for i in idx:
        t = tracks[i]
        colour = AXIS_COLOURS[t.axis]
        axis_label = t.axis + (" (hinge)" if getattr(t, "hinge", False) else "")
        ax.plot(frames, curves[:, i], color=colour, lw=1.4, label=axis_label)
        if not keyed:
            continue
        vals = t.values_in(unit)
        has_data = np.asarray(t.flags) != 0
        ax.plot(t.frames[has_data], vals[has_data], "o", color=colour, ms=4)
        if (~has_data).any():
            ax.plot(t.frames[~has_data], vals[~has_data], "x", color=colour, ms=5)
            no_data = True
    if seq.kind == "prop":
        ax.set_title(f"node {bone_id}: {label}", fontsize=10)
    else:
        ax.set_title(f"bone {bone_id} {tracks[idx[0]].bone_name or '?'}: {label}", fontsize=10)
    ax.set_xlabel("frame (30 per second)", fontsize=8)
    ax.set_ylabel("factor" if channel == "scale" else UNIT_NAMES[unit if channel == "rot" else "m"],
                  fontsize=8)
    ax.tick_params(labelsize=8)
    ax.set_xlim(*frame_limits(seq.frame_count))
    drawn = [curves[:, i] for i in idx] + ([tracks[i].values_in(unit) for i in idx] if keyed else [])
    finite = np.concatenate(drawn) if drawn else np.zeros(1)
    finite = finite[np.isfinite(finite)]
    if finite.size:
        ax.set_ylim(*value_limits(float(finite.min()), float(finite.max()), unit, channel))
    ax.grid(True, alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    if keyed:
        handles.append(plt.Line2D([], [], ls="", marker="o", color="0.3", ms=4))
        labels.append("keys")
    if no_data:
        handles.append(plt.Line2D([], [], ls="", marker="x", color="0.3", ms=5))
        labels.append("no data")
    ax.legend(handles, labels, fontsize=7, loc="best", ncol=len(handles), handlelength=1.2,
              columnspacing=0.8)


#: No dates or tool versions in the files, so the same plot gives the same bytes.
_METADATA = {"png": {"Software": None}, "svg": {"Date": None}, "pdf": {"CreationDate": None}}
