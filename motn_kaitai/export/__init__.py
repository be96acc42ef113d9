"""Export a loaded MOTN file as JSON (the stable ``motn dump`` layout), CSV, or
the JSON layout of the original DashGL tool, and read a dump back (``export.pack``;
its JSON Schema in ``export.schema``). See docs/DUMP-JSON.md.

This face keeps every ``motn_kaitai.export.*`` name; the work is done in
:mod:`~motn_kaitai.export.document` (the layout), :mod:`~motn_kaitai.export.json_text`,
:mod:`~motn_kaitai.export.csv_text` and :mod:`~motn_kaitai.export.dashgl`.

>>> from motn_kaitai import load, export, sample_path
>>> d = export.dump_dict(load(sample_path()), names=["GEN_CODES"])
>>> d["records"][d["sequences"][0]["record"]]["tracks"][0]["keyframes"][0]
{'frame': 0, 'flags': 0, 'words': [], 'value': 0.0, 'slope_in': 0.0, 'slope_out': 0.0}
"""
from ..model import lookup, select, value_unit
from .csv_text import CSV_COLUMNS, csv_chunks, float_texts, to_csv
from .dashgl import dashgl_sequence
from .document import (DUMP_FORMAT_VERSION, LAYOUT_KINDS, Source, bulk_objects, unit_values,
                       unrepresentable)
from .json_text import damaged, dump_dict, encode_json, finite, json_chunks, to_json, track_dicts

__all__ = ["select", "lookup", "dump_dict", "to_json", "to_csv", "damaged", "unrepresentable",
           "csv_chunks", "json_chunks", "CSV_COLUMNS", "DUMP_FORMAT_VERSION", "Source",
           "encode_json", "finite", "float_texts", "value_unit", "dashgl_sequence", "LAYOUT_KINDS",
           "bulk_objects", "unit_values", "track_dicts"]
