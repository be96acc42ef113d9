"""Validate `motn dump` documents against the JSON Schema `motn schema` prints.

Every dump the tests make goes through :func:`validate` (tests/conftest.py wraps
``export.dump_dict``; tests/test_cli.py's ``motn()`` helper checks what ``motn dump``
prints). jsonschema takes about 70 microseconds per keyframe, so a dump with more
than :data:`FULL_LIMIT` keyframes (only the real file's) has every object but the
keyframes validated in full and the keyframes on an evenly spaced sample of
:data:`FULL_LIMIT`, the first and last key of every track included.
"""
from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

import jsonschema

from motn_kaitai.schema import dump_schema

FULL_LIMIT = 20_000


@functools.lru_cache(maxsize=1)
def validator() -> jsonschema.Draft202012Validator:
    schema = dump_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def _thinned(doc: dict[str, Any]) -> dict[str, Any]:
    records = doc.get("records")
    if not isinstance(records, list):
        return doc
    n_keys = sum(len(t.get("keyframes", ())) for r in records if isinstance(r, dict)
                 for t in r.get("tracks", ()) if isinstance(t, dict))
    if n_keys <= FULL_LIMIT:
        return doc
    step = -(-n_keys // FULL_LIMIT)
    thin_records = []
    for r in records:
        if isinstance(r, dict) and isinstance(r.get("tracks"), list):
            tracks = [{**t, "keyframes": [*t["keyframes"][:-1:step], t["keyframes"][-1]]}
                      if isinstance(t, dict) and isinstance(t.get("keyframes"), list)
                      and len(t["keyframes"]) > 2 else t for t in r["tracks"]]
            r = {**r, "tracks": tracks}
        thin_records.append(r)
    return {**doc, "records": thin_records}


def validate(doc: Any) -> None:
    """Raise jsonschema.ValidationError (with the failing path) unless ``doc`` fits the schema.
    Only the whole-file layout is checked: DashGL documents (a name -> tracks map) are not dumps
    of this layout."""
    if isinstance(doc, dict) and "format" not in doc and "sequences" not in doc:
        return  # the --dashgl layout
    validator().validate(_thinned(doc))


def validate_text(text: str) -> None:
    validate(json.loads(text))


def validate_file(path: str | Path) -> None:
    validate_text(Path(path).read_text())
