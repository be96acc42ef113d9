"""Outputs that answer the questions modders ask (issue 25, points 8-14): curve ranges and
the bones that move in ``info``, knees moved through IK targets in ``sample``, plot
limits, ``list --grep`` as grep does it, the same words for the same faults, FILE and SEQ
swapped, and a reader that goes away. Through the command line (and ``plot``'s limits)."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

from motn_kaitai import load, sample_path

from cli_files import ROOT, assert_one_line_error, motn

WALK = "A_WALK_L_02"


# ------------------------------------------------------------------------- 8. info: curves, movers, constants

def test_info_json_gives_key_and_curve_ranges(real_path):
    r = motn("info", str(real_path), WALK, "--unit", "deg", "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    foot = next(t for t in info["tracks"] if t["bone_name"] == "RightFoot"
                and t["channel"] == "rot" and t["axis"] == "x")
    assert foot["max"] == pytest.approx(6.10, abs=0.01)  # the keys' peak
    assert foot["curve_max"] == pytest.approx(11.99, abs=0.01)  # the curve's, between keys
    assert foot["curve_min"] <= foot["min"]
    for t in info["tracks"]:
        assert t["curve_min"] <= t["min"] + 1e-9 and t["curve_max"] >= t["max"] - 1e-9


def test_info_text_shows_both_ranges_and_which_tracks_never_change(real_path):
    r = motn("info", str(real_path), WALK, "--unit", "deg")
    assert r.returncode == 0, r.stderr
    header = next(line for line in r.stdout.splitlines() if line.lstrip().startswith("bone"))
    assert "keys" in header and "curve" in header
    line = next(line for line in r.stdout.splitlines() if "RightFoot" in line and "rot" in line)
    assert "6.097" in line and "11.993" in line
    info = json.loads(motn("info", str(real_path), WALK, "--json").stdout)
    constant = [t for t in info["tracks"] if t["curve_min"] == t["curve_max"]]
    assert constant and "never change" in r.stdout
    assert f"{len(constant)} tracks never change" in r.stdout


def test_info_top_ranks_bones_by_how_much_they_move(real_path):
    r = motn("info", str(real_path), WALK, "--unit", "deg", "--top", "3", "--json")
    assert r.returncode == 0, r.stderr
    movers = json.loads(r.stdout)["movers"]
    assert len(movers) == 3
    spans = [m["rotation_span"] for m in movers]
    assert spans == sorted(spans, reverse=True)
    text = motn("info", str(real_path), WALK, "--unit", "deg", "--top", "3").stdout
    assert "move most" in text
    for m in movers:
        assert m["bone_name"] in text


# ------------------------------------------------------------------------- 9. knees and IK targets

@pytest.mark.parametrize("bone,target", [("RightKnee", "RightFootIKTarget"),
                                         ("LeftElbow", "LeftHandIKTarget")])
def test_sample_of_a_knee_in_a_keyframed_record_names_the_ik_target(real_path, bone, target):
    r = motn("sample", str(real_path), WALK, "--bone", bone)
    assert_one_line_error(r, bone, "IK target", target)


def test_plot_of_a_knee_says_the_same(real_path, tmp_path):
    pytest.importorskip("matplotlib")
    r = motn("plot", str(real_path), WALK, "--bone", "RightKnee", "-o", str(tmp_path / "k.svg"))
    assert_one_line_error(r, "IK target", "RightFootIKTarget")


# ------------------------------------------------------------------------- 10. plot limits

def test_plot_x_limits_leave_room_for_the_first_and_last_key():
    from motn_kaitai.plot import frame_limits
    lo, hi = frame_limits(37)
    assert lo < 0 and hi > 36


@pytest.mark.parametrize("unit,channel,minimum", [("deg", "rot", 1.0), ("rad", "rot", 0.017),
                                                  ("rev", "rot", 0.0027), ("m", "pos", 0.01)])
def test_plot_y_limits_of_a_constant_channel_have_a_minimum_span(unit, channel, minimum):
    from motn_kaitai.plot import value_limits
    lo, hi = value_limits(0.0, 0.0007, unit, channel)
    assert hi - lo >= minimum
    assert lo <= 0.0 and hi >= 0.0007
    lo, hi = value_limits(-50.0, 50.0, unit, channel)
    assert lo <= -50 and hi >= 50 and hi - lo < 120  # a real span is left as it is


# ------------------------------------------------------------------------- 11. list --grep as grep

def test_list_grep_with_no_match_is_grep_status_1(small):
    r = motn("list", small, "--grep", "NOMATCH")
    assert r.returncode == 1 and r.stdout == "" and "Traceback" not in r.stderr
    r = motn("list", small, "--grep", "NOMATCH", "--json")
    assert r.returncode == 1 and json.loads(r.stdout) == []


# ------------------------------------------------------------------------- 12. same faults, same words

def test_sample_and_plot_name_bones_the_same_way(tmp_path):
    pytest.importorskip("matplotlib")
    a = motn("sample", "GEN_CODES", "--bone", "Hip")
    b = motn("plot", "GEN_CODES", "--bone", "Hip", "-o", str(tmp_path / "p.svg"))
    assert_one_line_error(a)
    assert_one_line_error(b)
    tail_a = a.stderr.split(";", 1)[1].strip()
    tail_b = b.stderr.split(";", 1)[1].strip()
    assert tail_a == tail_b and "0:Root" in tail_a


def test_sample_and_plot_errors_on_a_damaged_file_name_the_file(damaged, tmp_path):
    pytest.importorskip("matplotlib")
    from motn_kaitai import MotnError
    f = load(damaged)

    def broken(s) -> bool:
        try:
            s.tracks
        except MotnError:
            return True
        return False
    bad = next(s.name for s in f.sequences if broken(s))
    for command in (["sample", str(damaged), bad], ["plot", str(damaged), bad, "-o", str(tmp_path / "p.svg")]):
        assert_one_line_error(motn(*command), str(damaged), bad)


def test_audit_words_a_truncated_file_as_list_does(tmp_path):
    cut = tmp_path / "cut.motn"
    cut.write_bytes(sample_path().read_bytes()[:5000])
    listed = motn("list", str(cut))
    assert_one_line_error(listed, "len_file")
    words = listed.stderr.split("len_file", 1)[1].strip().rstrip("\n")
    audited = motn("audit", str(cut))
    assert audited.returncode == 1
    assert words in audited.stdout


# ------------------------------------------------------------------------- 13. FILE and SEQ swapped

def test_file_and_seq_swapped_says_file_comes_first(real_path):
    r = motn("info", WALK, str(real_path))
    assert_one_line_error(r, "FILE comes first", f"motn info {real_path} {WALK}")


# ------------------------------------------------------------------------- 14. a reader that goes away

def test_dump_into_head_ends_quietly(real_path):
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}
    p = subprocess.run(f"{sys.executable} -m motn_kaitai dump {real_path} --indent 2 | head -c 100 "
                       f"> /dev/null; echo ${{PIPESTATUS[0]}}", shell=True, executable="/bin/bash",
                       capture_output=True, text=True, env=env, cwd=ROOT, timeout=120)
    assert p.stderr == ""
    assert p.stdout.strip() in ("0", "141")
