"""Issue 26 (hostile input, round three): ``motn pack``, the dump's ``file.original``,
``corpus`` and the JSON paths of errors. Each test names its point; every input is built
by code (tests/fuzz/surfaces.py) and reached through the CLI or the public API."""
from __future__ import annotations

import json
import re

import pytest

import motn_kaitai
from motn_kaitai import MotnError, cli, export

import surfaces
from surfaces import fresh, pack_dict


def _cli(capsys, *argv: str) -> tuple[int, str]:
    rc = cli.main(list(argv))
    return rc, capsys.readouterr().err


def _one_error_line(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("motn: error: "), err
    return lines[0]


# --- point 1: pack never overwrites its input --------------------------------------------------

def test_pack_refuses_to_overwrite_its_input_or_a_link_to_it(tmp_path, capsys):
    src = tmp_path / "g.motn"
    src.write_bytes(motn_kaitai.to_bytes(motn_kaitai.generate(1)))
    doc = tmp_path / "d.json"
    assert _cli(capsys, "dump", str(src), "-o", str(doc))[0] == 0
    text = doc.read_bytes()
    link = tmp_path / "link.json"
    link.symlink_to(doc.name)
    for out in (doc, link):
        rc, err = _cli(capsys, "pack", str(doc), "-o", str(out))
        assert rc == 2 and "input" in _one_error_line(err), err
        assert doc.read_bytes() == text  # still the JSON
    assert _cli(capsys, "pack", str(doc), "-o", str(tmp_path / "p.motn"))[0] == 0
    assert (tmp_path / "p.motn").read_bytes() == src.read_bytes()


# --- point 2: an edit is never undone by file.original -----------------------------------------

def _edits():
    def rename(f):
        f.rename_sequence("AA", "CC")

    def remove(f):
        f.remove_sequence("AA")

    def alias(f):
        f.alias("AA", "BB")

    def repoint(f):
        f.repoint("BB", f["AA"].record)

    def trailer(f):
        f.trailer = b"edited trailer".ljust(32, b"\0")

    def attributes(f):
        f.attributes_high = 5
    return [rename, remove, alias, repoint, trailer, attributes]


@pytest.mark.parametrize("edit", _edits(), ids=lambda e: e.__name__)
def test_the_dump_of_an_edited_model_packs_to_the_edited_file(edit):
    data = surfaces.swapped_names_file()
    assert "original" in surfaces.dump(motn_kaitai.load(data), data)["file"]  # the premise
    f = motn_kaitai.load(data)
    edit(f)
    expected = motn_kaitai.load(motn_kaitai.to_bytes(f, strict=False))
    for doc in (export.dump_dict(f), surfaces.dump(f, data)):
        packed = pack_dict(doc)
        assert packed != data, f"{edit.__name__}: the edit was undone"
        back = motn_kaitai.load(packed)
        assert back.names == expected.names
        assert [s.record.original for s in back] == [s.record.original for s in expected]
        assert (back.trailer, back.attributes_high) == (expected.trailer, expected.attributes_high)


def test_an_unedited_dump_still_packs_to_the_table_layout_of_its_file():
    data = surfaces.swapped_names_file()
    assert pack_dict(surfaces.dump(motn_kaitai.load(data), data)) == data


# --- point 3: file.original is checked, never written blindly ----------------------------------

@pytest.mark.parametrize("replacement", ["ff", "other"])
def test_a_file_original_that_disagrees_with_the_document_is_refused(tmp_path, capsys, replacement):
    data = surfaces.swapped_names_file()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    other = surfaces.other_swapped_names_file()
    assert "original" in surfaces.dump(motn_kaitai.load(other), other)["file"]
    doc["file"]["original"] = ("ff" * len(data)) if replacement == "ff" else other.hex()
    with pytest.raises(MotnError) as info:
        pack_dict(doc)
    assert surfaces.is_refusal(info.value, "file.original"), str(info.value)
    path = tmp_path / "d.json"
    path.write_text(json.dumps(doc))
    rc, err = _cli(capsys, "pack", str(path), "-o", str(tmp_path / "p.motn"))
    assert rc == 2 and "file.original" in _one_error_line(err)
    assert not (tmp_path / "p.motn").exists()


# --- point 4: pack never writes a file that loads damaged where the input was not --------------

def test_a_cut_sampled_record_is_not_packed_into_a_damaged_file(tmp_path, capsys):
    data = surfaces.struct_built()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    k = surfaces.record_index(doc, "sampled")
    doc["records"][k]["raw"] = doc["records"][k]["raw"][:-4]  # 2 bytes short
    try:
        packed = pack_dict(doc)
    except MotnError as exc:
        assert surfaces.is_refusal(exc, f"records[{k}]"), str(exc)
    else:
        surfaces.loads_back(packed)  # accepted only if nothing is damaged
    path = tmp_path / "d.json"
    path.write_text(json.dumps(doc))
    rc, err = _cli(capsys, "pack", str(path), "-o", str(tmp_path / "p.motn"))
    assert rc in (1, 2), err
    if rc == 2:
        assert f"records[{k}]" in _one_error_line(err)
    else:  # written, and the damage is said, naming the sequence
        assert "SAMPLED" in err


@pytest.mark.parametrize("kind", ["sampled", "prop"])
@pytest.mark.parametrize("extra", ["00", "0000", "01020304"])
def test_bytes_after_a_raw_record_are_not_packed_into_another_record(kind, extra):
    # tools/fuzz --json (seed 26): "hex append00 records[k].raw" packed with exit 0 and
    # the bytes came back as an orphan record (a record's extent is its header's)
    data = surfaces.struct_built()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    k = surfaces.record_index(doc, kind)
    doc["records"][k]["raw"] += extra
    with pytest.raises(MotnError) as info:
        pack_dict(doc)
    assert surfaces.is_refusal(info.value, f"records[{k}].raw"), str(info.value)


# --- point 5: corpus never writes through a link out of its folder -----------------------------

@pytest.mark.parametrize("name", ["manifest.json", "coverage-1.motn"])
def test_corpus_force_does_not_follow_a_link_out_of_the_folder(tmp_path, capsys, name):
    outside = tmp_path / "outside.txt"
    outside.write_text("keep me")
    folder = tmp_path / "suite"
    folder.mkdir()
    (folder / name).symlink_to(outside)
    rc, err = _cli(capsys, "corpus", str(folder), "--force")
    assert outside.read_text() == "keep me"
    assert rc == 2 and name in _one_error_line(err), err


# --- point 6: edits in the JSON take effect or are refused naming the field --------------------

def _events_file() -> tuple[bytes, dict, int]:
    model = motn_kaitai.generate(1)
    data = motn_kaitai.to_bytes(model)
    doc = surfaces.dump(motn_kaitai.load(data), data)
    i = next(i for i, b in enumerate(doc["extra_blocks"]) if b["events"])
    return data, doc, i


def test_an_edited_event_frame_takes_effect_or_is_refused():
    _, doc, i = _events_file()
    event = doc["extra_blocks"][i]["events"][0]
    event["frame"] += 1
    try:
        packed = pack_dict(doc)
    except MotnError as exc:
        assert surfaces.is_refusal(exc, f"extra_blocks[{i}].events"), str(exc)
        return
    back = surfaces.dump(motn_kaitai.load(packed), packed)
    user = next(e for e in doc["sequences"] if e["extra"] == doc["extra_blocks"][i]["id"])
    entry = next(e for e in back["sequences"] if e["name"] == user["name"])
    block = next(b for b in back["extra_blocks"] if b["id"] == entry["extra"])
    assert block["events"][0]["frame"] == event["frame"]


@pytest.mark.parametrize("kind", ["prop", "keyframed"])
def test_a_relabelled_kind_takes_effect_or_is_refused(kind):
    data = surfaces.struct_built()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    k = surfaces.record_index(doc, "sampled")
    doc["records"][k]["kind"] = kind
    try:
        packed = pack_dict(doc)
    except MotnError as exc:
        assert surfaces.is_refusal(exc, f"records[{k}]"), str(exc)
        return
    assert motn_kaitai.load(packed)["SAMPLED"].kind == kind


def test_an_extra_block_no_entry_uses_does_not_merge_into_another():
    data = surfaces.own_blocks_file()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    doc["sequences"] = [e for e in doc["sequences"] if e["name"] != "B"]  # its block is left
    try:
        packed = pack_dict(doc)
    except MotnError as exc:
        assert surfaces.is_refusal(exc, "extra_blocks[1]"), str(exc)
        return
    back = motn_kaitai.load(packed)
    assert back.names == ["A", "C"]
    assert [bytes(s.extra) for s in back] == [bytes(s.extra) for s in motn_kaitai.load(data)
                                              if s.name != "B"]


def test_removing_every_entry_keeps_no_record_as_trailer_bytes():
    data = surfaces.orphan_record_file()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    assert any(r["orphan"] for r in doc["records"])
    doc["sequences"], doc["extra_blocks"] = [], []  # (a block no entry uses is refused too)
    try:
        packed = pack_dict(doc)
    except MotnError as exc:
        assert surfaces.is_refusal(exc, "records") or surfaces.is_refusal(exc, "sequences"), str(exc)
        return
    back = motn_kaitai.load(packed)
    assert len(back.records) == len(doc["records"]) and back.trailer == motn_kaitai.load(data).trailer


# --- point 7: huge integers are one error naming the JSON path ---------------------------------

def _int_leaves(obj, path=""):
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _int_leaves(v, f"{path}.{k}" if path else k)
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _int_leaves(v, f"{path}[{i}]")
    elif type(obj) is int:
        yield path


def _set(doc, path, value):
    parts = re.findall(r"[^.\[\]]+|\[\d+\]", path)
    node = doc
    for p in parts[:-1]:
        node = node[int(p[1:-1])] if p.startswith("[") else node[p]
    last = parts[-1]
    if last.startswith("["):
        node[int(last[1:-1])] = value
    else:
        node[last] = value


#: Informative fields pack does not read (docs/DUMP-JSON.md): a value there changes nothing.
INFORMATIVE = ("source.", "tool.", "frame_rate", ".data_ofs", ".index", ".num_samples",
               ".len_frame", ".sampled.", ".prop.", "frame_tracks")


@pytest.mark.parametrize("huge", [2 ** 63, 2 ** 64 + 3, -(2 ** 63) - 1])
def test_every_integer_field_refuses_a_huge_value_by_its_path(huge):
    data = surfaces.struct_built()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    leaves = list(_int_leaves(doc))
    # one of each field: the first few keys of each track are enough
    seen, checked = set(), 0
    for path in leaves:
        shape = re.sub(r"\[\d+\]", "[]", path)
        if shape in seen:
            continue
        seen.add(shape)
        mutant = fresh(doc)
        _set(mutant, path, huge)
        try:
            pack_dict(mutant)
        except MotnError as exc:
            assert getattr(exc, "path", None), f"{path}: {exc}"
            assert path.startswith(exc.path), f"{path}: refused as {exc.path}: {exc}"
            checked += 1
            continue
        assert any(m in path for m in INFORMATIVE), f"{path} = {huge} was accepted"
    assert checked > 10


def test_huge_key_integers_give_one_error_line_naming_the_path(tmp_path, capsys):
    data = surfaces.struct_built()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    k = surfaces.record_index(doc, "keyframed")
    for field in ("frame", "flags", "words"):
        mutant = fresh(doc)
        key = mutant["records"][k]["tracks"][0]["keyframes"][1]
        key[field] = [2 ** 64] if field == "words" else 2 ** 64
        path = tmp_path / f"{field}.json"
        path.write_text(json.dumps(mutant))
        rc, err = _cli(capsys, "pack", str(path), "-o", str(tmp_path / "p.motn"))
        assert rc == 2, err
        assert f"records[{k}].tracks[0].keyframes[1].{field}" in _one_error_line(err)
        assert "internal error" not in err


# --- point 9: pack and the schema agree on hex ---------------------------------------------------

@pytest.mark.parametrize("spelling", ["spaces", "upper", "odd", "prefix"])
def test_pack_refuses_hex_the_schema_refuses(spelling):
    data = surfaces.struct_built()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    trailer = doc["file"]["trailer"]
    doc["file"]["trailer"] = {"spaces": " ".join(trailer[i:i + 2] for i in range(0, len(trailer), 2)),
                              "upper": trailer.upper(), "odd": trailer + "0",
                              "prefix": "0x" + trailer}[spelling]
    import jsonschema
    valid = jsonschema.Draft202012Validator(surfaces.dump_schema()).is_valid(doc)
    try:
        pack_dict(doc)
        packed = True
    except MotnError as exc:
        assert surfaces.is_refusal(exc, "file.trailer"), str(exc)
        packed = False
    assert packed == valid, f"pack {'accepts' if packed else 'refuses'} what the schema " \
                            f"{'accepts' if valid else 'refuses'}"


# --- point 11: the JSON dump bound counts a shared record once -----------------------------------

def test_dumping_many_aliases_of_a_heavy_record_is_bounded_by_what_is_written(tmp_path, capsys):
    import hostile
    path = tmp_path / "aliases.motn"
    path.write_bytes(hostile.aliased_heavy_record())
    rc, err = _cli(capsys, "dump", str(path), "-o", str(tmp_path / "d.json"))
    assert rc == 0, err
    doc = json.loads((tmp_path / "d.json").read_text())
    assert len(doc["sequences"]) == 4094 and len(doc["records"]) == 1
    assert pack_dict(doc) == path.read_bytes()
    # the CSV writes the record again for every entry: still refused by its bound
    rc, err = _cli(capsys, "dump", str(path), "--format", "csv", "-o", str(tmp_path / "d.csv"))
    assert rc == 2 and "MAX_EXPORT_KEYS" in _one_error_line(err)



# --- found by the long JSON campaign (seed 26) --------------------------------------------------

def test_events_that_are_not_an_array_are_refused_by_their_path():
    data = surfaces.own_blocks_file()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    for bad in (-1, "x", {"frame": 1}):
        doc["extra_blocks"][0]["events"] = bad
        with pytest.raises(MotnError) as exc:
            pack_dict(doc)
        assert surfaces.is_refusal(exc.value, "extra_blocks[0].events"), str(exc.value)


def test_an_edit_of_a_sampled_raw_is_not_undone_by_its_unedited_frame_tracks():
    data = surfaces.struct_built()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    k = surfaces.record_index(doc, "sampled")
    record = doc["records"][k]
    raw = bytearray.fromhex(record["raw"])
    raw[-1] ^= 0x40  # a byte of the last frame's last word: inside the frame data
    record["raw"] = raw.hex()
    with pytest.raises(MotnError) as exc:
        pack_dict(doc)
    assert surfaces.is_refusal(exc.value, f"records[{k}].frame_tracks"), str(exc.value)
    assert "disagree" in str(exc.value)
    del record["frame_tracks"]  # 'raw' alone: packed as it is
    back = motn_kaitai.load(pack_dict(doc))
    assert bytes(back.records[k].raw) == bytes(raw)


def test_a_key_whose_words_are_removed_is_encoded_from_its_value():
    data = motn_kaitai.to_bytes(motn_kaitai.generate(1))
    doc = surfaces.dump(motn_kaitai.load(data), data)
    k = surfaces.record_index(doc, "keyframed")
    t, j = next((t, j) for t, track in enumerate(doc["records"][k]["tracks"])
                for j, key in enumerate(track["keyframes"][1:-1], 1) if key["value"])
    key = doc["records"][k]["tracks"][t]["keyframes"][j]
    del key["words"]
    key["value"] *= 0.5
    packed = pack_dict(doc)
    again = surfaces.dump(motn_kaitai.load(packed), packed)["records"][k]["tracks"][t]["keyframes"][j]
    assert again["frame"] == key["frame"]
    assert again["value"] == pytest.approx(key["value"], rel=2 ** -10)
    assert again["value"] != pytest.approx(key["value"] * 2, rel=2 ** -10)


def test_a_changed_rotation_unit_reads_every_value_in_it_sampled_and_prop_too():
    """The dump's values are in its unit: changing ``units.rotation`` without converting
    them packs those numbers in the new unit, per-frame tracks as keyframed ones (the JSON
    campaign's oracle had taken a sampled or prop record's raw bytes as what was asked)."""
    data = surfaces.struct_built()
    doc = surfaces.dump(motn_kaitai.load(data), data)
    doc["units"]["rotation"] = "deg"
    packed = pack_dict(doc)
    again = export.dump_dict(motn_kaitai.load(packed), unit="deg")
    checked = 0
    for kind in ("sampled", "prop"):
        k = surfaces.record_index(doc, kind)
        for asked, got in zip(doc["records"][k]["frame_tracks"], again["records"][k]["frame_tracks"]):
            for a, g in zip(asked["keyframes"], got["keyframes"]):
                if asked["encoding"] == "angle16":
                    assert abs(a["value"] - g["value"]) <= 360 / 65536 / 2 + 1e-9, (kind, a, g)
                    checked += a["value"] != 0
    assert checked > 0  # some angle moved: the record was rewritten in degrees


def test_narrow_key_counts_are_refused_where_a_track_needs_wide_ones():
    """``wide_key_counts: false`` on a record with a track of more than 255 inner keys was
    widened without a word; left out, the writer still chooses (the JSON campaign's case
    38994 deleted it)."""
    model = motn_kaitai.generate(2)
    data = motn_kaitai.to_bytes(model)
    doc = surfaces.dump(motn_kaitai.load(data), data)
    k = next(k for k, r in enumerate(doc["records"]) if r["kind"] == "keyframed"
             and any(len(t["keyframes"]) - 2 > 255 for t in r["tracks"]))
    doc["records"][k]["wide_key_counts"] = False
    with pytest.raises(MotnError) as exc:
        pack_dict(doc)
    assert surfaces.is_refusal(exc.value, f"records[{k}].wide_key_counts"), str(exc.value)
    del doc["records"][k]["wide_key_counts"]
    assert motn_kaitai.load(pack_dict(doc)).records[k].wide_key_counts
