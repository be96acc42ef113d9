"""Access to the parser that the Kaitai Struct compiler generated from motn.ksy.

The generated module lives in ``generated/python`` in the source tree and is
installed as ``motn_kaitai._generated``; ``motn.ksy`` itself is installed as
``motn_kaitai._spec/motn.ksy`` so errors can name fields.
"""
from __future__ import annotations

import functools
import importlib.util
import linecache
import re
import sys
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

import kaitaistruct
import yaml

from .errors import MotnError

_SOURCE_ROOT = Path(__file__).resolve().parent.parent


def _load_generated():
    """The installed generated module, or generated/python/motn.py when run from a checkout."""
    try:
        from ._generated import motn
        return motn
    except ImportError:
        path = _SOURCE_ROOT / "generated" / "python" / "motn.py"
        if not path.is_file():
            raise ImportError("the generated parser is missing; run tools/regen and reinstall") from None
        module_spec = importlib.util.spec_from_file_location("motn_kaitai._generated.motn", path)
        assert module_spec is not None and module_spec.loader is not None
        module = importlib.util.module_from_spec(module_spec)
        sys.modules[module_spec.name] = module
        module_spec.loader.exec_module(module)
        return module


if TYPE_CHECKING:  # the generated parser has no type hints: its objects are Any to mypy
    Motn = Any
else:
    Motn = _load_generated().Motn

__all__ = ["Motn", "parse", "parse_record", "ksy", "field_for_src_path", "wrap_kaitai_error"]


def parse(data: bytes) -> Motn:
    """Parse ``data`` with the generated parser (header only; the rest is lazy).

    Raises MotnError for anything the parser rejects.
    """
    try:
        return Motn.from_bytes(bytes(data))
    except Exception as exc:
        raise wrap_kaitai_error(exc, io_size=len(data)) from exc


def parse_record(root: Motn, ofs_record: int) -> tuple[Any, int]:
    """Parse the record at absolute ``ofs_record`` eagerly; return it and its end offset."""
    io = root._io
    saved = io.pos()
    try:
        io.seek(ofs_record)
        record = Motn.Record(ofs_record, io, None, root)
        return record, io.pos()
    finally:
        io.seek(saved)


@functools.lru_cache(maxsize=1)
def ksy() -> dict[str, Any]:
    """The parsed motn.ksy that the generated parser came from."""
    try:
        text = resources.files("motn_kaitai._spec").joinpath("motn.ksy").read_text(encoding="utf-8")
    except (ModuleNotFoundError, FileNotFoundError):
        text = (_SOURCE_ROOT / "motn.ksy").read_text(encoding="utf-8")
    return yaml.safe_load(text)


def field_for_src_path(src_path: str | None) -> str | None:
    """Turn a Kaitai source path such as ``/types/keyframed_body/seq/6`` into
    ``keyframed_body.check_block2_end``."""
    if not src_path:
        return None
    parts = [p for p in src_path.split("/") if p]
    try:
        node: Any = ksy()
        names = []
        i = 0
        while i < len(parts):
            key = parts[i]
            if key == "types":
                names.append(parts[i + 1])
                node = node["types"][parts[i + 1]]
                i += 2
            elif key == "seq":
                node = node["seq"][int(parts[i + 1])]
                names.append(node["id"])
                i += 2
            elif key == "instances":
                names.append(parts[i + 1])
                node = node["instances"][parts[i + 1]]
                i += 2
            else:
                i += 1
        return ".".join(names) if names else src_path
    except (KeyError, IndexError, ValueError, TypeError):
        return src_path


_WIDTHS = {"u1": 1, "s1": 1, "u2": 2, "s2": 2, "u4": 4, "s4": 4, "u8": 8, "s8": 8}


def _scalar_width(src_path: str | None) -> int:
    """Byte width of the integer field at ``src_path`` (0 for anything else)."""
    field = field_for_src_path(src_path)
    if not field or "." not in field:
        return 0
    type_name, _, attr = field.rpartition(".")
    try:
        node = next(a for a in ksy()["types"][type_name]["seq"] if a["id"] == attr)
    except (KeyError, StopIteration, TypeError):
        return 0
    if "repeat" in node:
        return 0
    return _WIDTHS.get(str(node.get("type")), 0)


def _check_doc(src_path: str | None) -> str | None:
    """For a ``check_*`` field (see motn.ksy), the condition its doc says it catches."""
    field = field_for_src_path(src_path)
    if not field or not field.rsplit(".", 1)[-1].startswith("check_"):
        return None
    type_name, _, attr = field.rpartition(".")
    try:
        node = ksy()["types"][type_name] if type_name else ksy()
        doc = next(a for a in node["seq"] if a["id"] == attr)["doc"]
    except (KeyError, StopIteration, TypeError):
        return None
    doc = " ".join(doc.split())
    marker = "present only when "
    return doc.split(marker, 1)[1].split(", which")[0].split("; ")[0].split(". ")[0].rstrip(".") \
        if marker in doc else doc


def _snake(name: str) -> str:
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


def _io_base(obj: Any) -> int:
    """Absolute file offset of byte 0 of ``obj._io``: 0 for the file's stream;
    block 1 is parsed from a substream that starts at record offset 0x0C."""
    seen = 0
    while obj is not None and seen < 16:
        if obj._io is obj._root._io:
            return 0
        parent = obj._parent
        if isinstance(parent, Motn.KeyframedBody) and parent._io is parent._root._io:
            return parent._parent.ofs_record + 12
        obj, seen = parent, seen + 1
    return 0


def _generated_frame(exc: BaseException) -> tuple[str | None, int | None]:
    """The ksy field and absolute offset of the innermost generated-parser frame
    in ``exc``'s traceback (for errors that carry no ``src_path``: EOF, bad ASCII)."""
    generated = Path(str(sys.modules[Motn.__module__].__file__)).resolve()
    found = None
    tb = exc.__traceback__
    while tb is not None:
        if Path(tb.tb_frame.f_code.co_filename).resolve() == generated:
            found = tb
        tb = tb.tb_next
    if found is None:
        return None, None
    obj = found.tb_frame.f_locals.get("self")
    if not isinstance(obj, kaitaistruct.KaitaiStruct):
        return None, None
    type_name = "motn" if type(obj) is Motn else _snake(type(obj).__name__)
    attr: str | None = found.tb_frame.f_code.co_name
    if attr in ("_read", "__init__"):
        line = linecache.getline(str(generated), found.tb_lineno)
        match = re.search(r"self\.(?:_raw_|_m_)?([a-z]\w*)\s*(?:=|\.append)", line)
        attr = match.group(1) if match else None
    field = f"{type_name}.{attr}" if attr else type_name
    offset = None
    try:
        io = found.tb_frame.f_locals.get("io", obj._io)  # instances with `io:` use a local
        offset = io.pos() + (0 if io is obj._root._io else _io_base(obj))
    except Exception:  # noqa: BLE001 - context is best effort
        offset = None
    return field, offset


def wrap_kaitai_error(exc: BaseException, *, sequence: str | int | None = None,
                      io_size: int | None = None) -> MotnError:
    """Translate an exception raised inside the generated parser into MotnError.

    The field comes from the Kaitai ``src_path`` of validation errors, else from
    the innermost generated-parser frame of the traceback; offsets are absolute
    (block 1's substream is rebased onto the file).
    """
    if isinstance(exc, MotnError):
        return exc.with_context(sequence=sequence)
    frame_field, frame_offset = _generated_frame(exc)
    field = field_for_src_path(getattr(exc, "src_path", None)) or frame_field
    offset = frame_offset
    io = getattr(exc, "io", None)
    if offset is None and io is not None:
        try:
            offset = io.pos()
        except Exception:  # noqa: BLE001
            offset = None
    if offset is not None and isinstance(exc, kaitaistruct.EndOfStreamError) \
            and not isinstance(exc, kaitaistruct.NoTerminatorFoundError):
        offset -= exc.bytes_available  # where the short read started
    elif offset is not None and isinstance(exc, kaitaistruct.ValidationFailedError):
        offset -= _scalar_width(getattr(exc, "src_path", None))  # point at the field, not past it
    check_doc = _check_doc(getattr(exc, "src_path", None))
    if check_doc is not None:
        reason = check_doc
    elif isinstance(exc, kaitaistruct.ValidationFailedError):
        reason = "validation failed: " + str(exc).split("validation failed: ", 1)[-1]
    elif isinstance(exc, (EOFError, kaitaistruct.EndOfStreamError)):
        reason = f"data ends early ({exc})"
    elif isinstance(exc, RecursionError):
        reason = "structure nests too deeply"
    else:
        reason = f"{type(exc).__name__}: {exc}"
    return MotnError(reason, offset=offset, field=field, sequence=sequence)
