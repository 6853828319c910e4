"""tango bench query: its table and JSON on the tiny map."""

from __future__ import annotations

import json

from tango_planner.cli import main


def _run_json(argv: list[str], capsys) -> tuple[int, dict]:
    capsys.readouterr()
    code = main(argv)
    return code, json.loads(capsys.readouterr().out)


def test_bench_query_table_names_statuses_plainly(tiny_map_path, capsys):
    """The query benchmark's table shows statuses as their JSON strings, not enum reprs."""
    capsys.readouterr()
    assert main(["bench", "query", str(tiny_map_path), "--pairs", "4", "--seed", "1"]) == 0
    out = capsys.readouterr().out
    assert "PlanStatus" not in out and "<" not in out.split("success", 1)[1].splitlines()[0]
    _code, data = _run_json(["bench", "query", str(tiny_map_path), "--pairs", "4", "--seed", "1",
                             "--json"], capsys)
    statuses = data["summary"]["statuses"] if "summary" in data else data["statuses"]
    assert sum(statuses.values()) == 4 and all(isinstance(k, str) for k in statuses)


def test_library_call_gives_the_command_s_rows(tiny_map, tiny_map_path, capsys):
    """``run_query_benchmark`` (what ``tango bench seeds`` calls) answers as the command does."""
    from tango_planner._format import to_jsonable
    from tango_planner.bench.query import run_query_benchmark

    _code, data = _run_json(["bench", "query", str(tiny_map_path), "--pairs", "3", "--seed", "2",
                             "--json"], capsys)
    obj = to_jsonable(run_query_benchmark(tiny_map, 3, 2, progress=False))
    timing = {"time_s", "cpu_s", "timings_s"}
    assert len(obj["rows"]) == len(data["rows"]) == 3
    for a, b in zip(obj["rows"], data["rows"], strict=True):
        assert {k: v for k, v in a.items() if k not in timing} == \
            {k: v for k, v in b.items() if k not in timing}
    for key in ("success_rate", "recheck_pass_rate", "statuses", "attached", "cost_median"):
        assert obj["summary"][key] == data["summary"][key]


def test_bench_query_reports_cpu_beside_wall(tiny_map_path, capsys):
    """Each row has its CPU time, the summary its quantiles, the table both lines."""
    _code, data = _run_json(["bench", "query", str(tiny_map_path), "--pairs", "3", "--seed", "2",
                             "--json"], capsys)
    assert all(r["cpu_s"] >= 0.0 for r in data["rows"])
    cpu = data["summary"]["query_cpu_ms_p10_median_p90_max"]
    assert len(cpu) == 4 and cpu[0] <= cpu[1] <= cpu[2] <= cpu[3]
    capsys.readouterr()
    assert main(["bench", "query", str(tiny_map_path), "--pairs", "3", "--seed", "2"]) == 0
    out = capsys.readouterr().out
    assert "query wall ms" in out and "query CPU ms" in out
