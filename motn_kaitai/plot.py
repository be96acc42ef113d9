"""Plot a sequence's curves with matplotlib (the optional extra ``plot``).

One panel per bone and channel (position or rotation), one line per axis,
evaluated at every frame, with the stored keys marked: a filled dot for a
key with data, a cross for a key without data (code 0, value 0).
Positions are drawn in metres, rotations in degrees.
"""
from __future__ import annotations

import io
import math

import numpy as np

from .errors import MotnError

AXIS_COLOURS = {"x": "tab:red", "y": "tab:green", "z": "tab:blue"}
CHANNEL_NAMES = {"pos": ("position", "metres"), "rot": ("rotation", "degrees"),
                 "scale": ("scale", "factor")}


def _require_matplotlib():
    try:
        import matplotlib
    except ImportError as exc:
        raise ImportError("plot needs matplotlib: pip install 'motn-kaitai[plot]'",
                          name="matplotlib") from exc
    matplotlib.use("Agg")  # files only; never needs a display
    import matplotlib.pyplot as plt
    return plt


def panels(seq, bone: int | None = None) -> list[tuple[int, str, list[int]]]:
    """(bone_id, channel, [track indexes]) per panel, in track order; for a prop
    record the node index takes the bone id's place."""
    out: dict[tuple[int, str], list[int]] = {}
    for i, t in enumerate(seq.tracks):
        who = t.bone_id if getattr(t, "node_index", None) is None else t.node_index
        if bone is None or who == bone:
            out.setdefault((who, t.channel), []).append(i)
    return [(b, c, idx) for (b, c), idx in out.items()]


def render_png(seq, bone: int | None = None, dpi: int = 100, columns: int = 3) -> bytes:
    """The PNG bytes of the plot of ``seq`` (only ``bone`` if given)."""
    plt = _require_matplotlib()
    keyed = seq.kind == "keyframed"  # sampled and prop records store every frame: no key marks
    tracks = seq.tracks
    groups = panels(seq, bone)
    if not tracks:
        raise MotnError("this sequence has no tracks to plot", sequence=seq.name)
    if not groups:
        bones = sorted({t.bone_id for t in tracks})
        raise MotnError(f"no tracks for bone {bone}; this sequence animates bones "
                        + ", ".join(map(str, bones)), sequence=seq.name)
    # sample() is (n_tracks, frame_count)
    curves = np.asarray(seq.sample(), dtype=float).reshape(len(tracks), seq.frame_count).T
    frames = np.arange(curves.shape[0])
    cols = min(columns, len(groups))
    rows = math.ceil(len(groups) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(max(5.2 * cols, 7.5), 3.0 * rows + 0.9),
                             squeeze=False, constrained_layout=True)
    for ax, (bone_id, channel, idx) in zip(axes.flat, groups):
        label, unit = CHANNEL_NAMES[channel]
        scale = math.degrees(1.0) if channel == "rot" else 1.0
        no_data = False
        for i in idx:
            t = tracks[i]
            colour = AXIS_COLOURS[t.axis]
            label_axis = t.axis + (" (hinge: axis undecided)" if getattr(t, "hinge", False) else "")
            ax.plot(frames, curves[:, i] * scale, color=colour, lw=1.4, label=label_axis)
            if not keyed:
                continue
            vals = np.asarray(t.values, dtype=float) * scale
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
        ax.set_ylabel(unit, fontsize=8)
        ax.tick_params(labelsize=8)
        ax.set_xlim(0, max(seq.frame_count - 1, 1))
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
    for ax in list(axes.flat)[len(groups):]:
        ax.set_visible(False)
    which = f", bone {bone}" if bone is not None else ""
    fig.suptitle(f"{seq.name}: {seq.frame_count} frames ({seq.frame_count / 30:.2f} s), "
                 f"rig {seq.rig}{which}\n"
                 + ("curves: Hermite evaluation per frame; dots: stored keys; "
                    "crosses: keys without data (value 0)" if keyed else
                    f"curves: the {seq.kind} record's stored value at every frame"),
                 fontsize=11)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    return buf.getvalue()
