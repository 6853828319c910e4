"""Every option of every ``tango`` sub-command (``tango bench <each>`` included) explains itself.

The parser is built without running anything (:func:`tango_planner.cli.build_parser`) and walked
down every sub-parser. For each option, on the help text argparse prints (``%(default)s``
expanded):

* it is not empty;
* it states its default at most once (the word "default" appears at most once: e.g.
  ``(default: quantile) (default: paper)`` says it twice, once wrongly);
* an option whose value carries a unit says the unit (see :data:`UNIT_RULES`).

All failures are collected and reported in one message, so a fix can be checked at once.
"""

from __future__ import annotations

import argparse
import re
from collections.abc import Iterator

import pytest

from tango_planner.cli import build_parser

#: Which options carry a unit, by option name, and how their help must say it. The list is kept
#: to values that are physical quantities with one unit throughout the project: durations (the
#: CLI measures time budgets and limits in seconds), lengths in the workspace (metres: σ, the
#: finger opening, the TCP's escape distance, the near-singular σ_min threshold), joint-space
#: distances and configurations (radians; all built-in robots have revolute joints), and rates
#: (Hz or "per second"). Fractions, counts and factors (``--clearance``, ``--speed``,
#: ``--seed-separation``, ``--tau-margin``) have no unit and are not listed.
UNIT_RULES: tuple[tuple[str, str, str], ...] = (
    (r"time|timeout", r"\bs\b|\bseconds?\b|\bms\b|SECONDS", "seconds"),
    (r"distance|opening|^--fingers$|^--sigma$|smin-threshold", r"\bm\b|metres?|meters?", "metres"),
    (r"resolution|recheck|radius|^--q$|^--start$|^--goal$", r"\brad\b", "radians"),
    (r"^--rate$", r"\bHz\b|per second", "Hz"),
)

#: Actions argparse adds itself (their help is argparse's own).
_SKIPPED = (argparse._HelpAction, argparse._VersionAction, argparse._SubParsersAction)


def walk(parser: argparse.ArgumentParser, path: tuple[str, ...] = ("tango",)
         ) -> Iterator[tuple[tuple[str, ...], argparse.ArgumentParser]]:
    """``(command path, parser)`` of ``parser`` and of every sub-parser below it."""
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from walk(sub, (*path, name))


def subcommand_helps(parser: argparse.ArgumentParser) -> dict[str, str]:
    """The one-line help of each sub-command of ``parser`` (as ``--help`` lists it)."""
    out = {}
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for choice in action._choices_actions:
                out[choice.dest] = choice.help or ""
    return out


def rendered_help(parser: argparse.ArgumentParser, action: argparse.Action) -> str:
    """The help text of ``action`` as ``--help`` prints it, unwrapped."""
    if not action.help:
        return ""
    return parser._get_formatter()._expand_help(action)


def option_name(action: argparse.Action) -> str:
    """The long option string (``--x``) or, for a positional, its dest."""
    longs = [s for s in action.option_strings if s.startswith("--")]
    return longs[0] if longs else (action.option_strings[0] if action.option_strings
                                   else action.dest)


def help_problems(parser: argparse.ArgumentParser) -> list[str]:
    """Every help-text problem under ``parser``, one line each."""
    problems = []
    for path, sub in walk(parser, (parser.prog,)):
        where = " ".join(path)
        for name, text in subcommand_helps(sub).items():
            if not text.strip():
                problems.append(f"{where} {name}: the sub-command has no help line")
        for action in sub._actions:
            if isinstance(action, _SKIPPED):
                continue
            name = option_name(action)
            text = rendered_help(sub, action)
            if not text.strip():
                problems.append(f"{where} {name}: empty help")
                continue
            n_default = len(re.findall(r"default", text, flags=re.IGNORECASE))
            if n_default > 1:
                problems.append(f"{where} {name}: states its default {n_default} times: {text!r}")
            for name_re, unit_re, unit in UNIT_RULES:
                if re.search(name_re, name) and not re.search(unit_re, text):
                    problems.append(f"{where} {name}: value in {unit}, but the help does not "
                                    f"say so: {text!r}")
    return problems


def test_walk_reaches_every_subcommand_and_bench_benchmark():
    paths = {path for path, _ in walk(build_parser())}
    for command in ("robots", "density", "build", "check", "info", "plan", "serve", "demo",
                    "bench"):
        assert ("tango", command) in paths, command
    bench = {p[2] for p in paths if len(p) >= 3 and p[1] == "bench"}
    assert {"robots", "tt", "iris", "build", "gcs", "query", "plan", "planar3", "seeds",
            "trajectory", "serve", "study", "mbm", "iriszo"} <= bench
    assert ("tango", "bench", "study", "q1") in paths  # nested sub-commands too


def test_top_level_help_lists_the_registered_summaries():
    """`tango --help` is built from SUMMARIES without importing the sub-commands: it must print
    what the full parser prints."""
    from tango_planner.cli import COMMANDS, SUMMARIES

    assert tuple(SUMMARIES) == COMMANDS
    assert subcommand_helps(build_parser()) == SUMMARIES
    assert build_parser(summaries=True).format_help() == build_parser().format_help()


def test_checks_catch_each_kind_of_problem():
    parser = argparse.ArgumentParser(prog="t")
    sub = parser.add_subparsers().add_parser("x", help="")
    sub.add_argument("--a", type=int)
    sub.add_argument("--b", default="q", help="b (default: %(default)s) (default: paper)")
    sub.add_argument("--time-limit", type=float, help="limit per query")
    sub.add_argument("--goal", help="goal configuration")
    sub.add_argument("--rate", type=float, help="samples per second (default 1000)")
    sub.add_argument("--sigma", help="reference radius σ in m")
    problems = help_problems(parser)
    joined = "\n".join(problems)
    assert "t x: the sub-command has no help line" in joined
    assert "t x --a: empty help" in joined
    assert "t x --b: states its default 2 times: 'b (default: q) (default: paper)'" in joined
    assert "t x --time-limit: value in seconds" in joined
    assert "t x --goal: value in radians" in joined
    assert len(problems) == 5, problems  # --rate and --sigma say their unit


def test_every_option_has_one_clear_help_text():
    problems = help_problems(build_parser())
    if problems:
        pytest.fail(f"{len(problems)} help-text problems:\n" + "\n".join(problems))
