"""Scene.events against `toptrace simulate --events`: the same events, the same doubles."""
import numpy as np
import pytest

import toptrace

from conftest import run_cli


def test_events_are_the_clis_bit_for_bit(tmp_path, textbook_top):
    rules = ["turning:theta", "crossing:theta_dot"]
    run_cli("simulate", textbook_top, "--events", ",".join(rules), "--duration", "2",
            "-o", tmp_path / "cli.csv")
    lines = (tmp_path / "cli.csv").read_text().splitlines()
    assert lines[0] == "t,event,observable,value"
    got = toptrace.load(textbook_top).events(rules, duration=2, quiet=True)
    assert got.dtype.names == ("t", "event", "observable", "value")
    assert len(got) == len(lines) - 1
    assert len(got) > 2
    for row, line in zip(got, lines[1:]):
        t, event, observable, value = line.split(",")
        assert np.float64(t).view(np.uint64) == np.float64(row["t"]).view(np.uint64)
        assert np.float64(value).view(np.uint64) == np.float64(row["value"]).view(np.uint64)
        assert (row["event"], row["observable"]) == (event, observable)
    assert set(got["event"]) == {"max", "min", "crossing"}
    assert np.all(np.diff(got["t"]) >= 0)
    # A maximum of θ is where θ̇ crosses zero: the two rules find the same times.
    turning = got[got["observable"] == "theta"]["t"]
    crossing = got[got["observable"] == "theta_dot"]["t"]
    assert len(turning) == len(crossing)
    assert np.allclose(turning, crossing, atol=1e-9, rtol=0)


def test_events_take_one_string_too_and_refuse_an_unknown_rule(textbook_top):
    top = toptrace.load(textbook_top)
    a = top.events("turning:theta", duration=1, quiet=True)
    b = top.events(["turning:theta"], duration=1, quiet=True)
    assert np.array_equal(a, b)
    with pytest.raises(toptrace.SceneError, match="--events: found 'peak:theta'"):
        top.events(["peak:theta"], quiet=True)
