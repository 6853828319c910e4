"""Numeric `tango bench` options are bounded; an out-of-memory request is one line, exit 2."""

from __future__ import annotations

import pytest

from tango_planner.cli import main
from tango_planner.cli import robots as robots_cli


@pytest.mark.parametrize("argv, option", [
    (["bench", "robots", "--n", "-5"], "--n"),
    (["bench", "query", "x.tmap", "--pairs", "nan"], "--pairs"),
    (["bench", "plan", "x.tmap", "--time-limit", "inf"], "--time-limit"),
    (["bench", "gcs", "--regions", "10", "-3"], "--regions"),
    (["bench", "study", "q1", "--seeds", "-1"], "--seeds"),
    (["bench", "seeds", "planar3", "--pairs", "1e99"], "--pairs"),
])
def test_bench_numeric_options_are_bounded(argv, option, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and option in err[0] and "expected" in err[0], err


def test_out_of_memory_is_one_line_exit_2(monkeypatch, capsys):
    def handler(args):
        raise MemoryError("Unable to allocate 52.0 GiB")

    monkeypatch.setattr(robots_cli, "run", handler)
    capsys.readouterr()
    assert main(["robots"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("tango: out of memory")
