"""The JSON and editing surfaces as the issue-26 tests and fuzzers reach them: through the
public API (``motn_kaitai.export.dump_dict``, the pack module wherever the package keeps
it) and the command line (``cli.main``), so they do not depend on module paths, and the
small files the regression tests start from, built by code."""
from __future__ import annotations

import copy
import importlib
import struct
from functools import cache
from types import ModuleType
from typing import Any

import motn_kaitai
from motn_kaitai import MotnError, export

from motn_struct import keyframed_record, motn_file, motn_file_blocks
import seeds


@cache
def pack_module() -> ModuleType:
    """The module with ``pack_dict`` and ``DumpError`` (motn_kaitai.export.pack after the
    architecture change, motn_kaitai.pack before it)."""
    for name in ("motn_kaitai.export.pack", "motn_kaitai.pack"):
        try:
            module = importlib.import_module(name)
        except ImportError:
            continue
        if hasattr(module, "pack_dict"):
            return module
    raise ImportError("no pack module with pack_dict")


def pack_dict(doc: Any, *, strict: bool = False) -> bytes:
    """``motn pack`` of a document, as bytes."""
    return pack_module().pack_dict(doc, strict=strict)


def dump_schema() -> dict:
    """The JSON Schema ``motn schema`` prints (wherever the package keeps it)."""
    for name in ("motn_kaitai.export.schema", "motn_kaitai.schema"):
        try:
            return importlib.import_module(name).dump_schema()
        except ImportError:
            continue
    raise ImportError("no schema module")


def dump_error() -> type:
    return pack_module().DumpError


def dump(model: motn_kaitai.MotnFile, data: bytes | None = None, label: str = "t.motn") -> dict:
    """The complete version-2 dump of ``model`` (with the file's bytes as its source)."""
    source = export.Source(label, data) if data is not None else None
    return export.dump_dict(model, source=source)


def fresh(doc: dict) -> dict:
    return copy.deepcopy(doc)


def _rec(frames: int, base: int = 1) -> bytes:
    return keyframed_record(frames, [(0, 0x1C0)],
                            [([1], [1, 2, 1], [[base], [base + 1, base + 2], [base + 3]])] * 3)


def swapped_names_file() -> bytes:
    """Two entries whose name pointers are swapped (names out of pointer order): a table
    layout no model field says, so its dump carries ``file.original``."""
    data = bytearray(motn_file([("AA", 0), ("BB", 1)], [_rec(4), _rec(5, 9)]))
    ofs_names = struct.unpack_from("<I", data, 4)[0]
    a, b = struct.unpack_from("<2I", data, ofs_names)
    struct.pack_into("<2I", data, ofs_names, b, a)
    return bytes(data)


def other_swapped_names_file() -> bytes:
    """Another file of the same kind (three entries), for a foreign ``file.original``."""
    data = bytearray(motn_file([("XX", 0), ("YY", 1), ("ZZ", 0)], [_rec(6, 20), _rec(7, 30)]))
    ofs_names = struct.unpack_from("<I", data, 4)[0]
    a, b = struct.unpack_from("<2I", data, ofs_names)
    struct.pack_into("<2I", data, ofs_names, b, a)
    return bytes(data)


def orphan_record_file() -> bytes:
    """Entries A and B on records 0 and 2, between them an orphan record 1 that no entry
    uses (the loader finds it walking from record 0 to record 2)."""
    return motn_file([("A", 0), ("B", 2)], [_rec(4), _rec(5, 9), _rec(6, 17)], extra=b"\0" * 16)


def own_blocks_file() -> bytes:
    """Three entries, each with its own extra block (distinct header flags)."""
    blocks = [struct.pack("<3I", k, 0, 0) + b"\0" * 4 for k in range(3)]
    return motn_file_blocks([("A", 0, 0), ("B", 1, 1), ("C", 0, 2)], [_rec(4), _rec(5, 9)],
                            blocks)


def struct_built() -> bytes:
    """The fuzz base with keyframed, sampled and prop records and aliases."""
    return seeds.struct_built()


def loads_back(data: bytes) -> motn_kaitai.MotnFile:
    """The file loaded by the numpy path, every record decoded; AssertionError naming the
    damaged sequences if any is damaged."""
    f = motn_kaitai.load(data)
    bad = f.damaged()
    assert not bad, [str(e) for _, e in bad]
    return f


def record_index(doc: dict, kind: str) -> int:
    return next(k for k, r in enumerate(doc["records"]) if r["kind"] == kind)


def is_refusal(exc: BaseException, path: str) -> bool:
    """Whether ``exc`` is pack's refusal naming ``path`` (itself or a field inside it)."""
    return isinstance(exc, MotnError) and getattr(exc, "path", None) is not None \
        and (exc.path == path or exc.path.startswith(path + ".") or exc.path.startswith(path + "["))
