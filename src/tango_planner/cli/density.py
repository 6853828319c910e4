"""``tango density ROBOT --q ...``: the metric and density at one configuration."""

from __future__ import annotations

import argparse
from typing import Any

from tango_planner.cli._common import bounded_float, parse_vector, print_json

#: σ: 'auto' or a reference radius in m (same range as the build option).
_sigma = bounded_float(0.0, 1e3, lo_open=True, allow=("auto",))


def register(sub: Any) -> None:
    p = sub.add_parser("density", help="print ξ or w and p = exp(−γ C) for one configuration")
    p.add_argument("robot", help="built-in robot name (see 'tango robots') or a robot file "
                                 "(.yaml, docs/robots.md)")
    p.add_argument("--q", required=True, help="configuration in rad, e.g. '0.1,-0.5,1.2'")
    p.add_argument("--metric", choices=["riemannian", "yoshikawa"], default="riemannian",
                   help="density metric: Riemannian singularity index ξ or Yoshikawa "
                        "manipulability w (default: riemannian)")
    p.add_argument(
        "--gamma",
        type=bounded_float(0.0, 1e3, lo_open=True),
        default=None,
        help="density scale γ (default: the robot's, as in the paper: 1.0 for planar3 "
        "Riemannian, else 0.1; see 'tango robots --json')",
    )
    p.add_argument(
        "--sigma", type=_sigma, default="auto", help="reference radius σ in m, or 'auto'"
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from tango_planner.metrics import DensityOptions, make_density
    from tango_planner.robots import default_gamma
    from tango_planner.robots.robot_file import resolve_robot

    robot = resolve_robot(args.robot)
    q = robot.check_configs(parse_vector(args.q))
    gamma = args.gamma if args.gamma is not None else default_gamma(robot, args.metric)
    density = make_density(robot, DensityOptions(metric=args.metric, gamma=gamma, sigma=args.sigma))
    vals = density.evaluate(q)
    colliding = robot.colliding_pairs(q[0])
    out: dict[str, Any] = {
        "robot": robot.name,
        "q": q[0].tolist(),
        "metric": density.metric,
        "cost": float(vals.cost[0]),
        "sigma": density.sigma,
        "sigma_auto": density.sigma_auto,
        "gamma": density.gamma,
        "p": float(vals.p[0]),
        "w": float(vals.w[0]),
        "singular_values": vals.singular_values[0].tolist(),
        "tcp_frame": robot.tcp_frame,
        "tcp_position": robot.tcp_position(q)[0].tolist(),
        "locked": robot.locked_dict,
        "self_collision": bool(colliding),
        "colliding_pairs": [list(pair) for pair in colliding],
    }
    if vals.xi is not None:
        out["xi"] = float(vals.xi[0])
    if density.w_max is not None:
        out["w_max"] = density.w_max
    if args.json:
        print_json(out)
        return 0
    name = "ξ" if vals.xi is not None else "C_Y = −ln(w/w_max)"
    print(f"robot {robot.name}  q = {', '.join(f'{v:.4f}' for v in out['q'])}")
    print(
        f"metric {density.metric}  γ = {density.gamma:g}  σ = {density.sigma:.4g} m"
        f"{' (auto)' if density.sigma_auto else ''}"
    )
    print(
        "singular values "
        + ", ".join(f"{s:.4g}" for s in out["singular_values"])
        + f"  w = {out['w']:.4g}"
    )
    print(f"{name} = {out['cost']:.6g}   p = {out['p']:.6g}")
    if colliding:
        print("self-collision: " + ", ".join(f"{a}–{b}" for a, b in colliding))
    return 0
