"""``tango build ROBOT -o MAP``: build and save a C-space map (one option per build field).

ROBOT is a built-in name or a robot file (``--robot-file FILE`` says the same); a robot can
also be given inline with ``--urdf FILE --srdf FILE --tcp FRAME [--package-dir DIR]
[--lock JOINT=VALUE ...] [--joints J1,J2,...]`` (:mod:`tango_planner.cli.robots`).
"""

from __future__ import annotations

import argparse
import dataclasses
import types
import typing
from typing import Any

from tango_planner.errors import ConfigError
from tango_planner.mapping.options import (
    FLAT,
    OPTION_STAGES,
    ROBOT_FIELDS,
    BuildOptions,
    get_path,
    set_path,
)
from tango_planner.robots.defaults import per_robot_text


def _integer(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None


def _auto_or_number(text: str) -> float | str:
    if text == "auto":
        return text
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected 'auto' or a number, got {text!r}") from None


def _converter(tp: Any) -> Any:
    """argparse type for a BuildOptions field annotation (ranges are checked by BuildOptions,
    before any work, with the field's limits)."""
    args = set(typing.get_args(tp)) - {type(None)}
    # float | Literal["auto"] reads as float | str
    args = {str if typing.get_origin(a) is typing.Literal else a for a in args}
    origin = typing.get_origin(tp)
    if origin is typing.Literal:
        return str
    if tp is int or args == {int}:
        return _integer
    if tp is float or args == {float}:
        return _number
    if args == {float, str}:
        return _auto_or_number
    if origin in (typing.Union, types.UnionType) and int in args:
        return _integer
    return str


def _flag_field(path: str) -> tuple[Any, dataclasses.Field[Any], Any]:
    """(type hint, dataclass field, build default) of a nested option ``path``."""
    owner_path, _, name = path.rpartition(".")
    base = BuildOptions()
    owner = get_path(base, owner_path) if owner_path else base
    f = next(f for f in dataclasses.fields(owner) if f.name == name)
    return typing.get_type_hints(type(owner))[name], f, getattr(owner, name)


def _help(flat: str, f: dataclasses.Field[Any], default: Any) -> str:
    """The field's one-line help and its default, shown once."""
    text = str(f.metadata.get("help", ""))
    if flat in ROBOT_FIELDS:
        return f"{text} ({per_robot_text(flat)})"
    return text if default is None else f"{text} (default: {default})"


def add_build_options(p: argparse.ArgumentParser) -> None:
    """Add one ``--flag`` per flat build option (:data:`FLAT`, the CLI contract), generated
    from the nested stage fields (type, help, default), and ``--build-option PATH=VALUE``."""
    g = p.add_argument_group("build options (defaults: the paper's parameters for the robot)")
    for flat, path in FLAT.items():
        tp, f, default = _flag_field(path)
        kw: dict[str, Any] = {"dest": flat, "default": None, "type": _converter(tp),
                              "help": _help(flat, f, default)}
        if typing.get_origin(tp) is typing.Literal:
            kw["choices"] = list(typing.get_args(tp))
        g.add_argument("--" + flat.replace("_", "-"), **kw)
    g.add_argument("--build-option", metavar="PATH=VALUE", action="append", default=[],
                   dest="build_option",
                   help="any nested stage option, e.g. iris.certificate.bisection_steps=4 or "
                        "tt.cross.kick=3 (repeatable; names: the stage structs' fields)")


def _nested_value(item: str) -> tuple[str, Any]:
    """``PATH=VALUE`` of ``--build-option``, the value converted by the field's type."""
    path, sep, text = item.partition("=")
    if not sep:
        raise ConfigError(f"--build-option: expected PATH=VALUE, got {item!r}")
    try:
        tp = _flag_field(path)[0]
    except (AttributeError, StopIteration, KeyError):
        raise ConfigError(f"--build-option: no build option {path!r} (stages: "
                          f"{', '.join(OPTION_STAGES)})") from None
    if tp is bool or (text in ("none", "None") and type(None) in typing.get_args(tp)):
        return path, (None if text in ("none", "None") else text in ("1", "true", "True"))
    try:
        return path, _converter(tp)(text)
    except argparse.ArgumentTypeError as exc:
        raise ConfigError(f"--build-option {path}: {exc}") from None


def options_from_args(args: argparse.Namespace) -> BuildOptions:
    """The build options the arguments give (flags not given keep the library's defaults).

    Raises
    ------
    ConfigError
        An unknown ``--build-option`` path or a value out of range.
    """
    flat = {k: getattr(args, k) for k in FLAT if getattr(args, k, None) is not None}
    options = BuildOptions(**flat)
    for item in getattr(args, "build_option", []):
        path, value = _nested_value(item)
        stage, _, rest = path.partition(".")
        if not rest:
            raise ConfigError(f"--build-option: {path!r} is not a stage field")
        options = dataclasses.replace(
            options, **{stage: set_path(getattr(options, stage), rest, value)})
    return options


#: Extensions accepted for a map file.
MAP_SUFFIXES = (".tmap",)


def register(sub: Any) -> None:
    from tango_planner.cli._common import MAX_SEED, bounded_int

    p = sub.add_parser(
        "build", help="build a C-space map (TT, samples, obstacles, regions, graph)",
        description="Build a C-space map. The output path is checked before any work: its "
        "directory must exist, it must end in .tmap, and an existing file is refused unless "
        "--force (then it is replaced atomically; a symlink is followed and its target "
        "replaced). Temporary files left by a killed earlier run are removed. Parallel stages "
        "run on local worker processes (--executor local) or on Dask (--executor dask); the "
        "map bytes do not depend on the executor or the worker count.")
    p.add_argument("robot", nargs="?", default=None,
                   help="built-in robot name (see 'tango robots') or a robot file (.yaml, "
                        "docs/robots.md); or give --robot-file or --urdf")
    p.add_argument("-o", "--output", required=True,
                   help="map file to write (.tmap; written atomically)")
    p.add_argument("-f", "--force", action="store_true",
                   help="replace an existing output file (default: refuse)")
    p.add_argument("--seed", type=bounded_int(0, MAX_SEED), default=0,
                   help="random seed, an integer in [0, 2^63 - 1] (default 0)")
    p.add_argument("--executor", choices=["local", "dask"], default="local",
                   help="where the parallel stages run: local worker processes (default) or a "
                        "Dask cluster (needs pip install 'tango-planner[dask]')")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="with --executor dask: scheduler address (tcp://host:8786) or scheduler "
                        "file (.json); default: a local Dask cluster of --workers processes "
                        "(with a scheduler, tasks are sized for the larger of --workers and "
                        "the cluster's thread count; results do not depend on it)")
    p.add_argument("--scene", metavar="FILE", default=None,
                   help="obstacles in the robot's workspace (base frame): a MoveIt "
                        "planning-scene YAML (e.g. MotionBenchMaker's sceneNNNN.yaml) or a "
                        "tango scene YAML; embedded in the map, and part of the safe set "
                        "(robots with collision geometry: every robot but the planar arms)")
    p.add_argument("--finger-opening", metavar="M", type=float, default=None,
                   help="built-in robots with a finger_opening parameter (panda4, panda7): "
                        "lock both fingers at this opening in m, in [0, 0.04] (default 0: "
                        "closed; grasp goals of a scene usually need 0.04)")
    from tango_planner.cli.robots import add_robot_source_arguments

    add_robot_source_arguments(p)
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--quiet", action="store_true",
                   help="no progress line: only the final summary (stdout) and errors")
    p.add_argument("--record-timings", action="store_true",
                   help="store wall-clock timings in the map (equal builds then differ in bytes)")
    add_build_options(p)
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from tango_planner.cli._common import (
        check_input_file,
        check_output_path,
        clean_stale_outputs,
        print_json,
    )
    from tango_planner.cli.robots import robot_from_args
    from tango_planner.mapping.build import build_map, format_summary
    from tango_planner.mapping.cspace_map import save_map
    from tango_planner.robots.registry import builtin_params

    robot = robot_from_args(args)
    if args.finger_opening is not None:
        if "finger_opening" not in builtin_params(robot):
            raise ConfigError(f"--finger-opening applies to built-in robots with fingers "
                              f"(the Pandas), not {robot.name!r}")
        from tango_planner.robots import RobotSpec, load_robot

        robot = load_robot(RobotSpec(name=robot.name,
                                     params=(("finger_opening", args.finger_opening),)))
    if args.scene is not None:
        from tango_planner.scenes import load_scene

        robot = robot.with_scene(load_scene(check_input_file(args.scene, "scene"),
                                            base_frame=robot.base_frame))
    options = options_from_args(args)
    if args.scheduler is not None and args.executor != "dask":
        raise ConfigError("--scheduler needs --executor dask")
    check_output_path(args.output, MAP_SUFFIXES, force=args.force, what="map")
    clean_stale_outputs(args.output)
    if args.executor == "dask":
        from tango_planner._parallel import dask_executor

        with dask_executor(args.scheduler, options.workers) as ex:
            m = build_map(robot, options, rng=args.seed, progress=not args.quiet, executor=ex)
    else:
        m = build_map(robot, options, rng=args.seed, progress=not args.quiet)
    digest = save_map(m, args.output, include_timings=args.record_timings)
    # the file as written passes the full check once (`tango check`), and the verdict is
    # remembered, so loading it later checks its integrity only (docs/map-file.md)
    from tango_planner.mapping.loading import check_map_file

    checked = check_map_file(args.output)
    if args.json:
        out = m.info()
        out["file"] = args.output
        out["sha256"] = digest
        out["content_sha256"] = checked.content_sha256
        out["verified"] = True
        print_json(out)
    else:
        print(format_summary(m))
        print(f"map written to {args.output} (sha256 {digest[:16]}…), checked in full "
              f"({checked.integrity_cpu_s + checked.derived_cpu_s:.2f} CPU s)")
    return 0
