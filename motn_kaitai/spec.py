"""Access to the parser that the Kaitai Struct compiler generated from motn.ksy.

The generated module lives in ``generated/python`` in the source tree and is
installed as ``motn_kaitai._generated``; ``motn.ksy`` itself is installed as
``motn_kaitai._spec/motn.ksy`` so errors can name fields.
"""
from __future__ import annotations

import ast
import functools
import importlib.util
import re
import sys
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

import kaitaistruct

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

__all__ = ["Motn", "parse", "parse_record", "ksy", "field_for_src_path", "wrap_kaitai_error",
           "CHECK_MESSAGES"]

#: What each never-valid ``check_*`` field of motn.ksy catches: the reason of the MotnError
#: its validation error becomes (tests/test_spec.py keeps this in step with the spec).
CHECK_MESSAGES: dict[str, str] = {
    "file_header.check_num_entries": "the low 12 bits of `attributes` are 0",
    "channel_list.check_block1_end": "words follow the terminator before `ofs_block2`",
    "channel_set.check_reserved_bits": "bits 0-2 are set",
    "keyframed_body.check_block2_end": "block 2 does not end exactly at `ofs_block3`",
    "keyframed_body.check_block3_end": "block 3 does not end exactly at `ofs_block4`",
    "keyframed_body.check_block4_end":
        "block 4 (and its alignment byte) does not end exactly at `ofs_block5`",
    "track_codes.check_unused_bits": "a bit pair after the last key is set",
    "prop_node_arrays.check_position_array": "a position array offset is non-zero",
    "prop_node_arrays.check_scales_start": "the scale array does not start at `ofs_scales`",
    "prop_angle_array.check_start": "the angle array does not start at its node's `ofs_angles`",
    "sampled_body.check_len_frame": "`len_frame` is not twice the number of words the bone mask selects",
    "data_section.check_data_end": "the last record does not end exactly at the build stamp",
    "name_strings.check_names_end": "the names run past the data section offset",
    "extra_region.check_region_end": "the last block does not end exactly at the name table",
    "extra_block.check_tail_start": "an unknown opcode or event type lies past the next block",
}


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
    import yaml  # only for error messages: not imported by every command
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


def _check_message(src_path: str | None) -> str | None:
    """For a ``check_*`` field (see motn.ksy), the condition it catches."""
    field = field_for_src_path(src_path)
    return CHECK_MESSAGES.get(field) if field else None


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


@functools.lru_cache(maxsize=1)
def _fields_read_at() -> dict[tuple[str, int], str]:
    """For every line of a generated ``_read`` method: (class qualname, line) -> the seq
    field that line's statement reads. Taken from the generated module's syntax tree:
    each top-level statement of ``_read`` fills one field (``self.x = ...``, the
    ``self.x.append(...)`` of a repeat, ``self._raw_x`` of a substream)."""
    generated = Path(str(sys.modules[Motn.__module__].__file__))
    tree = ast.parse(generated.read_text(encoding="utf-8"))
    out: dict[tuple[str, int], str] = {}

    def visit(node: ast.ClassDef, prefix: str) -> None:
        qualname = f"{prefix}{node.name}"
        for item in node.body:
            if isinstance(item, ast.ClassDef):
                visit(item, qualname + ".")
            elif isinstance(item, ast.FunctionDef) and item.name == "_read":
                for stmt in item.body:
                    attr = _field_of(stmt)
                    if attr is not None:
                        for line in range(stmt.lineno, (stmt.end_lineno or stmt.lineno) + 1):
                            out[(qualname, line)] = attr

    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            visit(node, "")
    return out


def _field_of(stmt: ast.stmt) -> str | None:
    """The first ``self.<field>`` a statement stores into (or appends to)."""
    for node in ast.walk(stmt):
        target = None
        if isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
            target = node
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) \
                and node.func.attr == "append" and isinstance(node.func.value, ast.Attribute):
            target = node.func.value
        if target is not None and isinstance(target.value, ast.Name) and target.value.id == "self":
            name = re.sub(r"^_(raw|m)_", "", target.attr)
            if not name.startswith("_"):
                return name
    return None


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
    attr: str | None = found.tb_frame.f_code.co_name  # an instance: its getter's name
    if attr in ("_read", "__init__"):
        attr = _fields_read_at().get((type(obj).__qualname__, found.tb_lineno))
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
    check = _check_message(getattr(exc, "src_path", None))
    if check is not None:
        reason = check
    elif isinstance(exc, kaitaistruct.ValidationFailedError):
        reason = "validation failed: " + str(exc).split("validation failed: ", 1)[-1]
    elif isinstance(exc, (EOFError, kaitaistruct.EndOfStreamError)):
        reason = f"data ends early ({exc})"
    elif isinstance(exc, RecursionError):
        reason = "structure nests too deeply"
    else:
        reason = f"{type(exc).__name__}: {exc}"
    return MotnError(reason, offset=offset, field=field, sequence=sequence)
