"""The fast paths give exactly what the plain ones give: the whole-file decode against
decode_keyframed record by record, and the dump encoders against the standard library."""
from __future__ import annotations

import csv
import io
import struct

import numpy as np
import pytest

import motn_kaitai
from motn_kaitai import MotnError, checks, decode, export, filekeys, writer
from motn_kaitai.synth import generator
from motn_struct import keyframed_record, motn_file


def _keyframed_offsets(data: bytes) -> list[int]:
    f = motn_kaitai.load(data)
    ofs_data = struct.unpack_from("<I", data, 8)[0]
    return [ofs_data + r.data_ofs for r in f.records if r.kind == "keyframed"]


def _same_table(a: decode.KeyTable, b: decode.KeyTable) -> None:
    for name in ("bone", "slot", "key_offsets", "frames", "flags", "word_offsets", "words"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert (a.end, a.start, a.frame_count) == (b.end, b.start, b.frame_count)
    assert np.array_equal(a.values(), b.values())
    assert all(np.array_equal(x, y) for x, y in zip(a.slopes(), b.slopes()))


@pytest.mark.parametrize("seed", [0, 7])
def test_decode_file_equals_decode_keyframed_on_generated_files(seed):
    """Every branch the generator covers (u2 frames, wide counts, no tracks, all masks)."""
    data = writer.to_bytes(generator.generate(seed))
    offsets = _keyframed_offsets(data)
    keys = filekeys.decode_file(data, offsets)
    assert len(keys.slow) < len(offsets)  # most records take the vectorized pass
    for i, o in enumerate(offsets):
        _same_table(keys.table(i, with_values=True), decode.decode_keyframed(data, o))


def test_decode_file_hands_damaged_records_to_the_slow_path():
    data = bytearray(writer.to_bytes(generator.generate(3)))
    offsets = _keyframed_offsets(bytes(data))
    damaged = offsets[len(offsets) // 2]
    struct.pack_into("<H", data, damaged + 6, 2)  # ofs_block3 below ofs_block2
    data = bytes(data)
    keys = filekeys.decode_file(data, offsets)
    for i, o in enumerate(offsets):
        got = keys.table(i)
        try:
            want = decode.decode_keyframed(data, o)
        except MotnError as exc:
            assert isinstance(got, MotnError) and (got.field, got.offset) == (exc.field, exc.offset)
            continue
        _same_table(got, want)
    assert isinstance(keys.table(offsets.index(damaged)), MotnError)


def test_decode_file_of_nothing():
    keys = filekeys.decode_file(b"\0" * 16, [])
    assert len(keys) == 0 and keys.slow == {}


def test_decode_file_of_records_without_tracks():
    data = motn_file([("A", 0), ("B", 1)], [keyframed_record(1, [], []),
                                           keyframed_record(3, [], [])])
    offsets = _keyframed_offsets(data)
    keys = filekeys.decode_file(data, offsets)
    assert not keys.slow
    for i, o in enumerate(offsets):
        _same_table(keys.table(i, with_values=True), decode.decode_keyframed(data, o))


def test_float_texts_are_repr_for_every_value_a_key_can_have():
    every = filekeys._unit_table()  # every binary16 word, in metres and in radians
    odd = np.array([0.0, -0.0, 1e-5, -1e-5, 1e-4, 9.99e-5, 1e16, -1e16, 1.5e-7, 5e-324,
                    np.nan, np.inf, -np.inf, 123456.789, 1e22])
    values = np.concatenate([every, odd])
    assert export.float_texts(values) == [repr(float(x)) for x in values]
    assert export.float_texts(np.zeros(0)) == []


def _damaged_model_bytes() -> bytes:
    data = bytearray(writer.to_bytes(generator.generate(5)))
    offsets = _keyframed_offsets(bytes(data))
    struct.pack_into("<H", data, offsets[3] + 6, 2)  # one record damaged
    return bytes(data)


@pytest.mark.parametrize("unit", ["rad", "deg"])
def test_encoded_dump_is_the_plain_document(unit):
    """The compact dump (tracks encoded record by record) says what the plain dict says,
    as the standard library encodes it."""
    import json
    plain = export.dump_dict(motn_kaitai.load(_damaged_model_bytes()), unit=unit)
    encoded = export.dump_dict(motn_kaitai.load(_damaged_model_bytes()), unit=unit, encoded=True)
    assert export.damaged(plain) and export.damaged(encoded) == export.damaged(plain)
    assert json.loads(export.encode_json(encoded)) == json.loads(json.dumps(plain))


@pytest.mark.parametrize("encoded", [True, False])
def test_json_chunks_join_to_the_encoded_dump(encoded):
    """motn dump writes the compact document record by record: the same bytes as one text,
    for a whole file with a damaged record, a selection and a file of no records."""
    f = motn_kaitai.load(_damaged_model_bytes())
    docs = [export.dump_dict(f, encoded=encoded),
            export.dump_dict(f, names=[f.sequences[-1].name], encoded=encoded),
            {"format": "x", "records": []}, {"records": [{"a": 1.5}], "last": None}]
    assert len(docs[0]["records"]) > 2 and export.damaged(docs[0])
    for doc in docs:
        chunks = list(export.json_chunks(doc))
        assert b"".join(chunks) == export.encode_json(doc)
    assert len(list(export.json_chunks(docs[0]))) == len(docs[0]["records"]) + 2


@pytest.mark.parametrize("unit", ["rad", "rev"])
def test_csv_rows_are_the_tracks_keys(unit):
    """Every CSV row against the Track API, key by key (repr of every float)."""
    f = motn_kaitai.load(_damaged_model_bytes())
    errors: list[str] = []
    lines = export.to_csv(f.sequences, errors, unit=unit).splitlines()
    assert lines[0] == ",".join(export.CSV_COLUMNS) and len(errors) == 1
    want = []
    for seq in f.sequences:
        if seq.record.error is not None or seq.error is not None:
            continue
        for t in seq.tracks:  # every kind: sampled and prop tracks have one key per frame
            values, (s_in, s_out) = t.values_in(unit), t.slopes_in(unit)
            node = getattr(t, "node_index", None)  # prop rows: a node, not a bone
            for j in range(t.num_keys):
                words = " ".join(f"{int(w):04x}" for w in t.key_words(j))
                want.append(",".join(str(x) for x in (
                    seq.index, seq.name, "" if node is not None else t.bone_id, t.bone_name or "",
                    t.channel, t.axis, j, int(t.frames[j]), int(t.flags[j]), words,
                    *(repr(float(x)) if np.isfinite(x) else "" for x in (values[j], s_in[j],
                                                                          s_out[j])),
                    export.value_unit(t.channel, unit), "" if node is None else node)))
    assert lines[1:] == want



def test_csv_chunks_are_the_rows_of_each_sequence_in_turn():
    """One piece per sequence after the header; entries sharing a record get its rows under
    their own index and name, quoted as the csv module quotes them (a name with a newline,
    a comma and quotes), and a record without keys gives no rows."""
    import csv
    import io
    words = [[0x3C00, 0x3800, 0x3400], [0x4000]]
    rec = keyframed_record(10, [(0, 0b111000), (3, 0b111000000)],
                           [([4], [0, 3, 1], words), ([], [0, 1], [[0x3555]])] * 3)
    odd = 'A\nB, "x"'
    data = motn_file([(odd, 0), ("EMPTY", 1), ("D", 0)], [rec, keyframed_record(1, [], [])])
    f = motn_kaitai.load(data)
    chunks = list(export.csv_chunks(f.sequences))
    assert len(chunks) == 1 + len(f.sequences) and chunks[2] == ""
    assert "".join(chunks) == export.to_csv(f.sequences)
    rows = [list(csv.reader(io.StringIO(c))) for c in chunks]
    assert rows[0] == [list(export.CSV_COLUMNS)]
    tracks = f[odd].tracks
    assert len(rows[1]) == len(rows[3]) == sum(t.num_keys for t in tracks) == 15
    for index, name, got in ((0, odd, rows[1]), (2, "D", rows[3])):
        want = []
        for t in tracks:
            for j in range(t.num_keys):
                s_in, s_out = t.slopes_in("rad")
                want.append([str(index), name, str(t.bone_id), t.bone_name or "", t.channel,
                             t.axis, str(j), str(int(t.frames[j])), str(int(t.flags[j])),
                             " ".join(f"{int(w):04x}" for w in t.key_words(j)),
                             repr(float(t.values[j])), repr(float(s_in[j])),
                             repr(float(s_out[j])), export.value_unit(t.channel), ""])
        assert got == want

def test_loaded_tracks_are_views_that_become_plain_when_edited():
    from motn_kaitai.model import Track, TrackView
    data = writer.to_bytes(generator.generate(2))
    f = motn_kaitai.load(data)
    rec = next(r for r in f.records if r.kind == "keyframed" and len(r.tracks) > 1)
    table = decode.decode_keyframed(data, rec.span[0])
    ko, wo = table.key_offsets, table.word_offsets
    for i, t in enumerate(rec.tracks):
        a, b = ko[i], ko[i + 1]
        assert type(t) is TrackView and t.num_keys == b - a
        assert np.array_equal(t.frames, table.frames[a:b])
        assert np.array_equal(t.words, table.words[wo[a]:wo[b]])
        assert np.array_equal(t.word_offsets, wo[a:b + 1] - wo[a])
        assert np.array_equal(t.values, table.values()[a:b])
        assert np.array_equal(t.values_in("deg"), Track.values_in(t, "deg"))
        assert not t.values.flags.writeable  # shared with the table: edit by assigning
    before = rec.key_table
    first = rec.tracks[0]
    bone, words = first.bone_id, first.words.copy()
    first.frames = np.array(first.frames)  # an edit: the track holds its own arrays now
    assert type(first) is Track and first.bone_id == bone
    assert np.array_equal(first.words, words)
    assert rec.key_table is not before  # gathered afresh from the tracks
    assert np.array_equal(rec.key_table.words, before.words)


def _shared_record_names(f) -> tuple[str, str]:
    by_record: dict[int, list[str]] = {}
    for s in f.sequences:
        by_record.setdefault(id(s.record), []).append(s.name)
    return next(tuple(names[:2]) for names in by_record.values() if len(names) > 1)


def test_objects_made_on_demand_are_the_ones_the_lists_hold():
    """A loaded file makes a sequence and its record when first looked up: the same
    objects the lists hold later, and entries that share a record share its object."""
    data = writer.to_bytes(generator.generate(3))
    first, second = _shared_record_names(motn_kaitai.load(data))
    f = motn_kaitai.load(data)
    assert len(f) == len(motn_kaitai.load(data).sequences)
    a, b, last = f[first], f[second], f[-1]
    assert a.record is b.record and f[first] is a
    assert f.sequences[a.index] is a and f.sequences[-1] is last
    assert a.record in f.records
    assert f.names == [s.name for s in f.sequences]
    with pytest.raises(KeyError, match="close matches"):
        f[first.lower()]


def test_edits_before_the_lists_exist_are_kept_and_written():
    """Renaming a sequence or editing its record before ``sequences`` was read: lookups,
    names and the writer see the edit (the file is no longer its original bytes)."""
    data = writer.to_bytes(generator.generate(3))
    f = motn_kaitai.load(data)
    seq = f[5]
    old = seq.name
    new = "Q" * len(old)  # the same length: the name padding stays valid
    seq.name = new
    assert f[new] is seq and new in f.names
    with pytest.raises(KeyError):
        f[old]
    assert f.unchanged_original() is None
    again = motn_kaitai.load(writer.to_bytes(f))
    assert again.names == f.names

    g = motn_kaitai.load(data)
    rec = next(g[i].record for i in range(len(g))
               if g[i].kind == "keyframed" and g[i].frame_count > 2)
    rec.frame_count -= 1
    assert g.unchanged_original() is None
    assert motn_kaitai.load(data).unchanged_original() == data  # untouched: the bytes as read


def test_decode_all_before_the_lists_exist():
    data = writer.to_bytes(generator.generate(4))
    f = motn_kaitai.load(data)
    motn_kaitai.loader.decode_all(f, with_values=True)
    plain = motn_kaitai.load(data, parser="kaitai")
    for s, p in zip(f.sequences, plain.sequences):
        if s.kind == "keyframed" and s.record.error is None:
            for t, u in zip(s.tracks, p.tracks):
                assert np.array_equal(t.frames, u.frames) and np.array_equal(t.values, u.values)


def test_in_place_edits_of_file_wide_views_are_written_and_untouched_walks_are_not():
    """After the one-pass decode, tracks view the file-wide arrays; what the writer compares
    them against is decoded afresh from the file's bytes, so an edit made in place in a
    viewed array is written, and a walk that edits nothing writes the file byte for byte."""
    data = writer.to_bytes(generator.generate(12))
    f = motn_kaitai.load(data)
    motn_kaitai.loader.decode_all(f)
    for s in f.sequences:  # every record's tracks made, nothing edited
        for t in s.tracks:
            t.frames, t.words, t.values
    assert motn_kaitai.to_bytes(f) == data
    rec = next(r for r in reversed(f.records) if r.kind == "keyframed" and r.tracks)
    assert rec.key_table.batch is not None  # rows of the one-pass decode
    track = rec.tracks[-1]
    old = int(track.words[-1])
    track.words[-1] = old ^ 0x0001  # in place, in the file-wide array
    assert rec.unchanged_original() is None
    out = motn_kaitai.to_bytes(f)
    assert out != data
    again = motn_kaitai.load(out)
    edited = next(r for r in reversed(again.records) if r.kind == "keyframed" and r.tracks)
    assert int(edited.tracks[-1].words[-1]) == old ^ 0x0001


def _with_pointers(data: bytes, order: list[int]) -> bytes:
    """``data`` with name pointer i set to the pointer that entry ``order[i]`` had."""
    _, ofs_names, _, attributes = struct.unpack_from("<4I", data, 0)
    n = (attributes & 0xFFF) - 1
    pointers = struct.unpack_from(f"<{n}I", data, ofs_names)
    out = bytearray(data)
    struct.pack_into(f"<{n}I", out, ofs_names, *[pointers[j] for j in order])
    return bytes(out)


@pytest.mark.parametrize("order", [[0, 1, 2, 3], [3, 2, 1, 0], [1, 1, 0, 1], [2, 3, 3, 0]])
def test_names_read_at_once_are_the_ones_read_name_by_name(order):
    # The packed table is split in one call; shared or reordered pointers are sliced.
    base = motn_file([("A_WALK", 0), ("B", 0), ("", 0), ("LONGER_NAME", 0)],
                     [keyframed_record(4, [(0, 0x100)], [([1], [1, 2, 1], [[1], [2, 3], [4]])])])
    data = _with_pointers(base, order)
    layout = checks.check_header(data)
    f = motn_kaitai.load(data)
    assert f.names == [checks.check_name(data, layout, i) for i in range(4)]
    assert f.names == motn_kaitai.load(data, parser="kaitai").names
    assert motn_kaitai.to_bytes(f) == data


def test_non_finite_keyframed_values_are_empty_csv_fields_and_null_json():
    """A NaN or infinity word (no retail key has one) is an empty CSV field, as the frame
    rows' are and as docs/DUMP-JSON.md says, and null in the JSON."""
    f = motn_kaitai.load(writer.to_bytes(generator.generate(2)))
    seq = next(s for s in f.sequences if s.kind == "keyframed" and s.tracks)
    track = seq.tracks[0]
    words = np.array(track.words)
    ends = np.asarray(track.word_offsets)[1:][np.asarray(track.flags) > 0] - 1
    assert len(ends) >= 2
    words[ends[0]], words[ends[1]] = 0x7E00, 0x7C00  # NaN, +infinity as values
    track.words = words
    data = motn_kaitai.to_bytes(f, strict=False)  # strict refuses such words
    again = motn_kaitai.load(data)
    rows = [r for r in csv.DictReader(io.StringIO(export.to_csv(again.sequences)))
            if r["sequence"] == seq.name and r["bone_id"] == str(track.bone_id)
            and (r["channel"], r["axis"]) == (track.channel, track.axis)]
    values = [r["value"] for r in rows]
    assert values.count("") == 2 and "nan" not in values and "inf" not in values
    assert all(v == "" or np.isfinite(float(v)) for v in values)
    doc = export.dump_dict(again)
    dumped = [k["value"] for rec in doc["records"] for t in rec.get("tracks", [])
              if (t["bone_id"], t["channel"], t["axis"]) == (track.bone_id, track.channel,
                                                             track.axis)
              for k in t["keyframes"]]
    assert None in dumped
