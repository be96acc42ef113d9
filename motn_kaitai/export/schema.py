"""The JSON Schema (draft 2020-12) of the ``motn dump`` document, version 2.

``motn schema`` prints it; docs/DUMP-JSON.md explains each field. Objects
allow fields the schema does not name (readers ignore unknown fields), so a
later tool version can add some without breaking validation.

    from motn_kaitai.export.schema import dump_schema
    jsonschema.validate(doc, dump_schema())
"""
from __future__ import annotations

import json
from typing import Any

from .document import DUMP_FORMAT, DUMP_FORMAT_VERSION, FRAME_RATE
from ..model import AXES, CHANNELS, KINDS, ROTATION_UNITS

__all__ = ["dump_schema", "schema_json", "SCHEMA_ID"]

SCHEMA_ID = f"urn:motn-kaitai:dump-schema:{DUMP_FORMAT_VERSION}"

_HEX = {"type": "string", "pattern": "^([0-9a-f]{2})*$",
        "description": "bytes as lowercase hex, two digits per byte"}
_U16 = {"type": "integer", "minimum": 0, "maximum": 0xFFFF}
_NUMBER_OR_NULL = {"type": ["number", "null"]}


def _keyframe() -> dict[str, Any]:
    return {
        "type": "object",
        "description": "one key; words are what the file stores, value and slopes decode them "
                       "(pack: an edited value/slope wins over words and is re-encoded)",
        "required": ["frame", "flags", "words"],
        "properties": {
            "frame": {"type": "integer", "minimum": 0, "maximum": 0x7FFE},
            "flags": {"type": "integer", "minimum": 0, "maximum": 3,
                      "description": "the 2-bit code: how many words the key stores"},
            "words": {"type": "array", "items": _U16, "maxItems": 3,
                      "description": "raw block-5 words: [], [value], [slope, value] or "
                                     "[slope_in, slope_out, value], binary16 bit patterns"},
            "value": {**_NUMBER_OR_NULL, "description": "metres or the dump's rotation unit"},
            "slope_in": {**_NUMBER_OR_NULL, "description": "per second"},
            "slope_out": {**_NUMBER_OR_NULL, "description": "per second"},
        },
    }


def _track() -> dict[str, Any]:
    return {
        "type": "object",
        "required": ["bone_id", "channel", "axis", "keyframes"],
        "properties": {
            "bone_id": {"type": ["integer", "null"], "minimum": 0, "maximum": 127,
                        "description": "null for a prop track (see node_index)"},
            "bone_name": {"type": ["string", "null"], "description": "informative; pack ignores it"},
            "channel": {"enum": list(CHANNELS) + ["scale"],
                        "description": "scale only in prop tracks"},
            "axis": {"enum": list(AXES)},
            "node_index": {"type": "integer", "minimum": 0,
                           "description": "prop tracks: the node (not a bone)"},
            "encoding": {"enum": ["angle16", "binary16"],
                         "description": "sampled and prop tracks: what each key's one word is"},
            "hinge": {"type": "boolean",
                      "description": "sampled hinge bone: one angle, a rotation about z"},
            "keyframes": {"type": "array", "minItems": 2, "items": {"$ref": "#/$defs/keyframe"}},
        },
    }


def _record() -> dict[str, Any]:
    return {
        "type": "object",
        "description": "a record of the data section, in file order; entries refer to it by id",
        "required": ["id", "kind", "frame_count", "rig_info"],
        "properties": {
            "id": {"type": "integer", "minimum": 0},
            "kind": {"enum": list(KINDS)},
            "frame_count": {"type": "integer", "minimum": 0, "maximum": 0x7FFF},
            "rig_info": _U16,
            "data_ofs": {"type": ["integer", "null"], "minimum": 0,
                         "description": "informative: offset in the source's data section"},
            "orphan": {"type": "boolean",
                       "description": "kept though no entry refers to it (as in the source)"},
            "wide_key_counts": {"type": "boolean"},
            "tracks": {"type": "array", "items": {"$ref": "#/$defs/track"}},
            "raw": {**_HEX, "description": "the record's bytes, written as they are: "
                                            "sampled and prop records, damaged records, and "
                                            "keyframed records whose tracks are unedited but "
                                            "whose bytes the writer would lay out otherwise"},
            "error": {"type": "string", "description": "why the record is damaged"},
            "sampled": {"type": "object", "description": "provisional decoded view; read-only"},
            "prop": {"type": "object", "description": "provisional decoded view; read-only"},
        },
        "allOf": [
            {"if": {"required": ["error"]}, "then": {"required": ["raw"]}},
            {"if": {"properties": {"kind": {"const": "keyframed"}},
                    "not": {"required": ["error"]}},
             "then": {"required": ["tracks"]}},
            {"if": {"properties": {"kind": {"enum": ["sampled", "prop"]}}},
             "then": {"required": ["raw"]}},
        ],
    }


def dump_schema() -> dict[str, Any]:
    """The schema as a dict (a fresh copy each call)."""
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "motn dump document",
        "description": "A whole MOTN file (or a selection of its entries) as written by "
                       "`motn dump`; `motn pack` turns it back into the file. See docs/DUMP-JSON.md.",
        "type": "object",
        "required": ["format", "dump_format_version", "tool", "source", "frame_rate", "units",
                     "complete", "retail_conventions", "file", "sequences", "extra_blocks",
                     "records"],
        "properties": {
            "format": {"const": DUMP_FORMAT},
            "dump_format_version": {"const": DUMP_FORMAT_VERSION},
            "tool": {"type": "object", "required": ["name", "version"],
                     "properties": {"name": {"type": "string"}, "version": {"type": "string"}}},
            "source": {"oneOf": [
                {"type": "null"},
                {"type": "object", "required": ["file", "size", "sha256"],
                 "properties": {"file": {"type": "string"},
                                "size": {"type": "integer", "minimum": 0},
                                "sha256": {"type": "string", "pattern": "^[0-9a-f]{64}$"}}}]},
            "frame_rate": {"const": FRAME_RATE},
            "units": {"type": "object", "required": ["position", "rotation", "slope"],
                      "properties": {"position": {"const": "m"},
                                     "rotation": {"enum": list(ROTATION_UNITS)},
                                     "slope": {"const": "per second"},
                                     "frame": {"const": "frame"}}},
            "complete": {"type": "boolean",
                         "description": "false for a selection of entries"},
            "retail_conventions": {"type": "boolean",
                                   "description": "pack enforces the retail conventions"},
            "file": {"type": "object",
                     "required": ["attributes_high", "header_padding", "name_padding", "trailer"],
                     "properties": {
                         "attributes_high": {"type": "integer", "minimum": 0,
                                             "maximum": (1 << 20) - 1},
                         "header_padding": {**_HEX, "minLength": 24, "maxLength": 24},
                         "name_padding": {"oneOf": [{"type": "null"}, _HEX]},
                         "trailer": _HEX,
                         "original": {**_HEX, "description": "the source's bytes, only where "
                                      "no model field says how its tables are laid out"},
                         "layout_sha256": {"type": "string", "pattern": "^[0-9a-f]{64}$",
                                           "description": "what pack lays out from this "
                                           "dump unedited; when it matches, pack writes "
                                           "original"}},
                     "dependentRequired": {"original": ["layout_sha256"]}},
            "sequences": {"type": "array", "maxItems": 0xFFE, "items": {
                "type": "object", "required": ["name", "record", "extra"],
                "properties": {
                    "index": {"type": "integer", "minimum": 0,
                              "description": "informative: position in the source's table"},
                    "name": {"type": "string", "pattern": "^[\\u0001-\\u007f]*$"},
                    "record": {"type": "integer", "minimum": 0, "description": "a record id"},
                    "extra": {"type": "integer", "minimum": 0,
                              "description": "an extra block id"},
                    "error": {"type": "string", "description": "why the entry is damaged"}}}},
            "extra_blocks": {"type": "array", "items": {
                "type": "object", "required": ["id", "bytes"],
                "properties": {"id": {"type": "integer", "minimum": 0}, "bytes": _HEX,
                               "events": {"type": ["array", "null"], "items": {
                                   "type": "object", "required": ["frame", "type", "param", "args"],
                                   "properties": {
                                       "frame": {"type": "integer", "minimum": 0},
                                       "type": {"type": "integer", "minimum": 0, "maximum": 255},
                                       "param": {"type": "integer", "minimum": 0, "maximum": 255},
                                       "args": {"type": "array",
                                                "items": {"type": "integer", "minimum": 0}}}}}}}},
            "records": {"type": "array", "items": {"$ref": "#/$defs/record"}},
        },
        "$defs": {"record": _record(), "track": _track(), "keyframe": _keyframe()},
    }


def schema_json(indent: int = 2) -> str:
    """The schema as JSON text (what ``motn schema`` prints)."""
    return json.dumps(dump_schema(), indent=indent) + "\n"
