"""motn.ksy follows the Kaitai format library's KSY style guide, and spec.py's error mapping
stays in step with it (messages keyed by check, fields read from the generated code)."""
from __future__ import annotations

import re
from pathlib import Path

import yaml

from motn_kaitai import spec

KSY_TEXT = (Path(__file__).resolve().parent.parent / "motn.ksy").read_text()
KSY = yaml.safe_load(KSY_TEXT)

# The style guide's key orders (ksy_style_guide.adoc: meta, type sections, sequence and
# instance attributes). `valid` sits with the other checks after `if`; the Web IDE's
# representation after the type's doc and doc-ref.
META = ["id", "title", "application", "file-extension", "xref", "tags", "license", "ks-version",
        "imports", "bit-endian", "encoding", "endian"]
TYPE = ["meta", "doc", "doc-ref", "-webide-representation", "params", "seq", "instances", "types",
        "enums"]
SEQ = ["id", "-orig-id", "size", "size-eos", "type", "enum", "contents", "pad-right", "terminator",
       "include", "consume", "eos-error", "encoding", "process", "repeat", "repeat-eos",
       "repeat-expr", "repeat-until", "if", "valid", "doc", "doc-ref"]
INSTANCE_HEAD = ["-orig-id", "io", "pos", "value"]


def _order_errors(keys: list[str], reference: list[str], where: str) -> list[str]:
    unknown = [k for k in keys if k not in reference]
    positions = [reference.index(k) for k in keys if k in reference]
    return ([f"{where}: keys not in the style guide: {unknown}"] if unknown else []) + \
        ([f"{where}: key order {keys}"] if positions != sorted(positions) else [])


def _types(node: dict, name: str):
    yield name, node
    for sub_name, sub in node.get("types", {}).items():
        yield from _types(sub, sub_name)


def test_meta_and_every_type_and_attribute_keep_the_style_guides_key_order():
    problems = _order_errors(list(KSY["meta"]), META, "meta")
    for name, t in _types(KSY, "motn"):
        problems += _order_errors([k for k in t if k != "meta" or name == "motn"], TYPE, f"type {name}")
        for attr in t.get("seq", []):
            problems += _order_errors(list(attr), SEQ, f"{name}.{attr.get('id')}")
        for inst_name, inst in t.get("instances", {}).items():
            keys = list(inst)
            head = [k for k in keys if k in INSTANCE_HEAD]
            if keys[:len(head)] != head:
                problems.append(f"{name}.{inst_name}: -orig-id, io, pos/value must come first: {keys}")
            problems += _order_errors(head, INSTANCE_HEAD, f"{name}.{inst_name}")
            problems += _order_errors([k for k in keys if k not in INSTANCE_HEAD], SEQ,
                                      f"{name}.{inst_name}")
    assert not problems, "\n".join(problems)


def test_meta_has_tags_and_no_unused_bit_endian():
    assert KSY["meta"]["tags"]
    uses_bits = re.search(r"type: b\d+\b", KSY_TEXT) is not None
    assert ("bit-endian" in KSY["meta"]) == uses_bits


def test_doc_refs_to_repositories_are_pinned_to_commits():
    refs = []
    for _, t in _types(KSY, "motn"):
        ref = t.get("doc-ref", [])
        refs += [ref] if isinstance(ref, str) else ref
    github = [r for r in refs if "github.com/" in r]
    assert len(github) >= 4
    for ref in github:
        assert re.search(r"github\.com/[^/]+/[^/]+/blob/[0-9a-f]{40}/\S+", ref), ref


def test_the_types_a_web_ide_user_clicks_through_show_what_they_are():
    types = KSY["types"]
    assert "{name}" in types["entry"]["-webide-representation"]
    track = types["channel"]["-webide-representation"]
    assert all(f"{{{f}" in track for f in ("bone_id", "channel", "axis"))
    key = types["key"]["-webide-representation"]
    assert "{frame" in key and "{code" in key


def _check_fields() -> set[str]:
    found = set()
    for name, t in _types(KSY, "motn"):
        for attr in t.get("seq", []):
            if attr.get("id", "").startswith("check_"):
                found.add(f"{name}.{attr['id']}")
    return found


def test_every_check_of_the_spec_has_its_message():
    fields = _check_fields()
    assert set(spec.CHECK_MESSAGES) == fields, (
        f"give each check_* field of motn.ksy its message in spec.CHECK_MESSAGES: missing "
        f"{sorted(fields - set(spec.CHECK_MESSAGES))}, stale {sorted(set(spec.CHECK_MESSAGES) - fields)}")
    assert all(spec.CHECK_MESSAGES.values())


def test_a_failing_check_reads_its_message_and_field():
    import kaitaistruct
    src = next(f"/types/keyframed_body/seq/{i}" for i, a in enumerate(KSY["types"]["keyframed_body"]["seq"])
               if a["id"] == "check_block3_end")
    exc = kaitaistruct.ValidationNotEqualError(b"\0", b"", None, src)
    err = spec.wrap_kaitai_error(exc)
    assert err.field == "keyframed_body.check_block3_end"
    assert err.reason == spec.CHECK_MESSAGES["keyframed_body.check_block3_end"]


def test_every_seq_field_is_found_in_the_generated_read_methods():
    # errors without a src_path (short reads) are named from the generated code's syntax tree
    by_class: dict[str, set[str]] = {}
    for (cls, _line), attr in spec._fields_read_at().items():
        by_class.setdefault(cls, set()).add(attr)

    def camel(name: str) -> str:
        return "".join(p.capitalize() for p in name.split("_"))
    for name, t in _types(KSY, "motn"):
        cls = "Motn" if name == "motn" else f"Motn.{camel(name)}"
        ids = {a["id"] for a in t.get("seq", [])}
        assert ids <= by_class.get(cls, set()), (name, ids - by_class.get(cls, set()))
