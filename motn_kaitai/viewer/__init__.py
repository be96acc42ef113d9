"""The browser viewer behind ``motn view``: one self-contained HTML page.

    from motn_kaitai.viewer import write_page
    write_page("walk.html", open("motion.bin", "rb").read(), "motion.bin")

The page inlines every script and style it needs (package data of this package): the parser
the Kaitai Struct compiler generated from motn.ksy (``generated/javascript/Motn.js``), the
kaitai-struct runtime and uPlot, bundled into ``bundle/vendor.js`` by ``tools/regen``
(``tools/viewer-bundle.js``), and the page's own modules in ``js/``: ``curves.js`` (curve
evaluation written from docs/SEMANTICS.md), ``reader.js`` (the file through the generated
parser), ``preview.js`` (the 3-D point preview) and ``app.js`` (the page and ``window.motn``).
The file's bytes, if given, are embedded as base64 and opened when the page loads; the
bundled sample is always embedded (8 KB), for the page's "bundled sample" button. The page
makes no network request (its Content-Security-Policy forbids them) and works from file://.
docs/VIEWER.md documents the page, its JavaScript API and its limits.
"""
from __future__ import annotations

import base64
import html
import json
import os
import re
from importlib import resources
from pathlib import Path

from .._version import __version__
from ..bones import bone_name, named_rig
from ..layout import HINGE_AXIS
from ..output import write_atomic
from ..spec import CHECK_MESSAGES

__all__ = ["build_page", "write_page", "PAGE_SCRIPTS"]

#: The page's scripts in load order: the bundle first (runtime, uPlot, Motn.js), then ours.
PAGE_SCRIPTS = ("bundle/vendor.js", "js/curves.js", "js/reader.js", "js/preview.js", "js/app.js")
_STYLES = ("bundle/vendor.css", "page.css")


def _text(name: str) -> str:
    """One file of this package's data."""
    return resources.files(__package__).joinpath(name).read_text(encoding="utf-8")


def _embedded(data: bytes, name: str) -> dict[str, str]:
    return {"name": name, "base64": base64.b64encode(data).decode("ascii")}


def _bone_names() -> dict[str, dict[str, str]]:
    """Rig -> bone id -> name, for every rig whose layout motn_kaitai.bones knows (the page
    names bones as the library does; ids are 0-127, rigs 0-0x7fff)."""
    names: dict[str, dict[str, str]] = {}
    for rig in range(0x8000):
        if named_rig(rig):
            names[str(rig)] = {str(i): n for i in range(128) if (n := bone_name(i, rig)) is not None}
    return names


def _json_in_script(obj: object) -> str:
    """JSON safe inside a <script> element (no "</" can end it early)."""
    return json.dumps(obj, separators=(",", ":")).replace("</", "<\\/")


def build_page(data: bytes | None = None, name: str | None = None) -> str:
    """The viewer page as HTML text; with ``data``, that file (called ``name``) is
    embedded and opened when the page loads, else the page offers a file picker,
    drag-and-drop and the bundled sample. The page checks the file itself: bytes that
    are not a MOTN file give a message in the page, not an error here."""
    from ..synth.generator import sample_path  # imported when a page is built

    sample = Path(sample_path())
    payload = {
        "file": None if data is None else _embedded(bytes(data), name or "file.motn"),
        "sample": _embedded(sample.read_bytes(), sample.name),
    }
    context = {"checkMessages": CHECK_MESSAGES, "boneNames": _bone_names(),
               "hingeAxis": HINGE_AXIS}
    scripts = [f"var MOTN_CONTEXT = {_json_in_script(context)};"]
    scripts += [_text(name_) for name_ in PAGE_SCRIPTS]
    # ';' between files: each is a whole script, and a file without a final ';' must not
    # run into the next one.
    script_text = "\n;\n".join(scripts).replace("</script", "<\\/script")
    fills = {"TITLE": html.escape(f"{name} - motn view" if name else "motn view"),
             "VERSION": __version__,
             "STYLE": "\n".join(_text(s) for s in _STYLES),
             "DATA": _json_in_script(payload),
             "SCRIPTS": script_text}
    # One pass, so text filled in (a file name, a script) is never searched for placeholders.
    return re.sub(r"\{\{([A-Z]+)\}\}", lambda m: fills[m.group(1)], _text("page.html"))


def write_page(path: str | os.PathLike, data: bytes | None = None, name: str | None = None) -> Path:
    """Write :func:`build_page` to ``path`` (atomically: never half a page); returns it."""
    return write_atomic(path, build_page(data, name))
