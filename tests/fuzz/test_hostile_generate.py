"""Issue 26 point 10: ``generate`` is bounded by its options, refused up front beyond the
limits of its profile (motn_kaitai.limits.MAX_GENERATE_SEQUENCES / MAX_GENERATE_SIZE),
through the public API and the CLI; the documented maxima are those limits."""
from __future__ import annotations

import pytest

import motn_kaitai
from motn_kaitai import MotnError, cli, limits


@pytest.mark.parametrize("profile", ["coverage", "realistic"])
def test_generate_beyond_its_profile_limits_is_refused_before_building(profile, monkeypatch):
    import random
    calls = []
    real_random = random.Random

    class Counting(real_random):  # every generator draws from a seeded Random
        def __init__(self, *a, **kw):
            calls.append(a)
            super().__init__(*a, **kw)
    monkeypatch.setattr(random, "Random", Counting)
    n, size = limits.MAX_GENERATE_SEQUENCES[profile], limits.MAX_GENERATE_SIZE[profile]
    for kwargs, name in (({"sequences": n + 1}, "MAX_GENERATE_SEQUENCES"),
                         ({"sequences": 4094}, "MAX_GENERATE_SEQUENCES"),
                         ({"target_size": size + 1}, "MAX_GENERATE_SIZE"),
                         ({"target_size": 4 << 20}, "MAX_GENERATE_SIZE")):
        with pytest.raises(MotnError, match=name):
            motn_kaitai.generate(1, profile=profile, **kwargs)
    assert calls == []  # nothing was drawn: refused from the options alone


@pytest.mark.parametrize("argv, what", [
    (["--sequences", "4094"], "MAX_GENERATE_SEQUENCES"),
    (["--profile", "realistic", "--sequences", "4094"], "MAX_GENERATE_SEQUENCES"),
    (["--profile", "realistic", "--target-size", "1793k"], "MAX_GENERATE_SIZE"),
    (["--target-size", "4M"], "--target-size"),
])
def test_the_cli_refuses_generate_beyond_the_limits(tmp_path, capsys, argv, what):
    out = tmp_path / "g.motn"
    try:
        rc = cli.main(["generate", "--seed", "1", "-o", str(out), *argv])
    except SystemExit as exc:  # argparse's own refusal of --target-size
        rc = exc.code
    err = capsys.readouterr().err
    assert rc == 2 and what in err and "Traceback" not in err
    assert not out.exists()


def test_the_help_states_the_limits(capsys):
    with pytest.raises(SystemExit):
        cli.main(["generate", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert f"{limits.MAX_GENERATE_SEQUENCES['coverage']:,}" in text
    assert f"{limits.MAX_GENERATE_SIZE['realistic'] >> 10}k realistic" in text
