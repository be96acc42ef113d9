"""The viewer page as text (motn_kaitai.viewer) and `motn view`, without a browser.

What the page does in a browser is tests/test_viewer_browser.py; here: it is one
self-contained file (every script inline, nothing fetched), the file is embedded exactly,
the bundled scripts are the ones tools/viewer-bundle.js builds, and the command's outputs.
"""
from __future__ import annotations

import base64
import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

import motn_kaitai
from motn_kaitai.cli import main
from motn_kaitai.viewer import PAGE_SCRIPTS, build_page, write_page

ROOT = Path(__file__).resolve().parent.parent
BUNDLE = ROOT / "motn_kaitai" / "viewer" / "bundle" / "vendor.js"


def _data(page: str) -> dict:
    m = re.search(r'<script id="motn-data" type="application/json">(.*?)</script>', page, re.S)
    assert m, "no data element"
    return json.loads(m.group(1))


def test_page_is_self_contained():
    page = build_page()
    assert not re.search(r"<script[^>]+src=|<link[^>]+href=|@import|url\(\s*['\"]?https?:", page)
    assert "default-src 'none'" in page  # the Content-Security-Policy forbids every request
    # One <script> of data and one of code; no script text ends its element early.
    assert page.count("<script") == 2 and page.count("</script>") == 2
    for needle in ("Motn_.Motn = Motn", "KaitaiStream", "uPlot", "var MotnCurves",
                   "var MotnReader", "var MotnPreview", "window.motn ="):
        assert needle in page, needle
    assert not re.search(r"\{\{[A-Z]+\}\}", page)  # every placeholder filled


def test_file_is_embedded_exactly_and_sample_always():
    sample = Path(motn_kaitai.sample_path()).read_bytes()
    data = bytes(range(256)) * 3
    page = build_page(data, "odd </script> name.motn")
    payload = _data(page)
    assert base64.b64decode(payload["file"]["base64"]) == data
    assert payload["file"]["name"] == "odd </script> name.motn"
    assert base64.b64decode(payload["sample"]["base64"]) == sample
    assert _data(build_page())["file"] is None
    assert "<title>odd &lt;/script&gt; name.motn - motn view</title>" in page


def test_page_size_is_modest():
    """The page without a file stays well under the issue's 1.5 MB (the bench row has the figure)."""
    assert len(build_page().encode()) < 600_000


def test_write_page_is_atomic_and_checks_the_directory(tmp_path):
    target = tmp_path / "view.html"
    assert write_page(target) == target and target.read_text().startswith("<!doctype html>")
    with pytest.raises(OSError):
        write_page(tmp_path / "missing" / "view.html")
    assert not list(tmp_path.glob(".*motn-*"))


def test_bundle_is_fresh():
    """tools/regen --check fails when motn_kaitai/viewer/bundle/ is stale (CI runs it too)."""
    node = shutil.which("node")
    if node is None or not (ROOT / "tools" / "node_modules" / "uplot").is_dir():
        pytest.skip("node or tools/node_modules (uplot) is missing")
    proc = subprocess.run([node, str(ROOT / "tools" / "viewer-bundle.js"), "--check"],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    assert (ROOT / "generated" / "javascript" / "Motn.js").read_text() in BUNDLE.read_text() \
        .replace("<\\/script", "</script")


def test_page_scripts_are_package_data():
    import importlib.resources as res
    pkg = res.files("motn_kaitai.viewer")
    for name in PAGE_SCRIPTS + ("page.html", "page.css", "bundle/vendor.css"):
        assert pkg.joinpath(name).is_file(), name


def test_view_writes_the_page(tmp_path, capsys, monkeypatch):
    opened = []
    monkeypatch.setattr("webbrowser.open", lambda url: opened.append(url) or True)
    out = tmp_path / "page.html"
    assert main(["view", str(motn_kaitai.sample_path()), "-o", str(out)]) == 0
    assert "wrote " + str(out) in capsys.readouterr().err
    assert _data(out.read_text())["file"]["name"] == "sample.motn"
    assert opened == []
    assert main(["view", "-o", str(out), "--open"]) == 0
    assert opened == [out.resolve().as_uri()] and _data(out.read_text())["file"] is None


def test_view_without_output_opens_a_temporary_page(tmp_path, capsys, monkeypatch):
    opened = []
    monkeypatch.setattr("webbrowser.open", lambda url: opened.append(url) or True)
    monkeypatch.setattr("tempfile.tempdir", str(tmp_path))
    assert main(["view", str(motn_kaitai.sample_path())]) == 0
    pages = list(tmp_path.glob("motn-view-sample.motn-*.html"))
    assert len(pages) == 1 and opened == [pages[0].resolve().as_uri()]
    assert f"wrote {pages[0]}" in capsys.readouterr().err


def test_view_to_stdout(capsys):
    assert main(["view", "-o", "-"]) == 0
    assert capsys.readouterr().out.startswith("<!doctype html>")


def test_view_refuses_what_is_not_motn(tmp_path, capsys):
    bad = tmp_path / "bad.motn"
    bad.write_bytes(b"not a motn file at all, but long enough for a header\n")
    out = tmp_path / "page.html"
    assert main(["view", str(bad), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("motn: error: ") and "bad.motn" in err and "field file_header" in err
    assert not out.exists()
