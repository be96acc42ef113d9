"""The JSON layout of DashGL's Tool-ShenmueMotn (boneId, type, axis, frames) for keyframed
sequences: ``motn dump --dashgl``."""
from __future__ import annotations

from typing import Any

from ..errors import MotnError
from ..layout import RotationUnit
from ..model import Sequence, Track
from .document import halves, json_number

def _dashgl_track(track: Track, unit: RotationUnit = "rad") -> dict[str, Any]:
    # DashGL's layout: "easing" holds the stored slope halfwords as plain half
    # floats (one for code 2, in and out for code 3, none otherwise) and a
    # key without data has value 0. Values are in the library's units.
    frames = []
    values = track.values_in(unit)
    for j in range(track.num_keys):
        stored = halves(track.key_words(j))
        frames.append({"frame": int(track.frames[j]),
                       "easing": [json_number(x) for x in stored[:-1]],
                       "value": json_number(values[j]) if len(stored) else 0.0})
    return {"boneId": int(track.bone_id), "type": track.channel, "axis": track.axis,
            "frames": frames}


def dashgl_sequence(seq: Sequence, unit: RotationUnit = "rad") -> list[dict[str, Any]] | dict[str, str]:
    """One sequence in DashGL's layout: a list of ``{boneId, type, axis, frames}``,
    or ``{"error": ...}`` when it is damaged."""
    try:
        return [_dashgl_track(t, unit) for t in seq.tracks]
    except MotnError as exc:
        return {"error": str(exc.with_context(sequence=seq.name))}
