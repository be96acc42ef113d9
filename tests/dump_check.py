"""Validate `motn dump` documents against the JSON Schema `motn schema` prints.

Every dump the tests make goes through :func:`validate` (tests/conftest.py wraps
``export.dump_dict``; tests/test_cli.py's ``motn()`` helper checks what ``motn dump``
prints). jsonschema takes about 70 microseconds per keyframe, so in a dump with more
than :data:`FULL_LIMIT` keyframes (only the real file's) every object is validated
except the tracks of most records: every n-th keyframed record is validated whole,
tracks and keyframes included, so that about :data:`FULL_LIMIT` keyframes are.
"""
from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

import jsonschema

from motn_kaitai.export.schema import dump_schema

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

    def n_keys(r: Any) -> int:
        if not isinstance(r, dict) or not isinstance(r.get("tracks"), list):
            return 0
        return sum(len(t.get("keyframes", ())) for t in r["tracks"] if isinstance(t, dict))

    total = sum(map(n_keys, records))
    if total <= FULL_LIMIT:
        return doc
    step = -(-total // FULL_LIMIT)
    # every step-th keyframed record in full; the others with their own fields only
    return {**doc, "records": [r if k % step == 0 or not n_keys(r) else {**r, "tracks": []}
                               for k, r in enumerate(records)]}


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
