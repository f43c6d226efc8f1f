#!/usr/bin/env python3
"""A local planner of one's own, in Python, run through usvplan's simulator on equal terms.

    PYTHONPATH=build/python python3 examples/python_local_planner.py [--scene scenarios/scene2-ships.yaml]

The planner below is a deliberately simple baseline: steer for the line-of-sight point on the
global path, and while any ship's closest point of approach (constant velocities) comes within
a safety distance in the next minute, alter 40 degrees to starboard. The simulator gives it
exactly what it gives the built-in planners (the observation dict, see help(usvplan.simulate)),
and the same stages, collision monitor, metrics and COLREGs judge score both.
"""
import argparse
import math
import pathlib

import usvplan

ROOT = pathlib.Path(__file__).resolve().parents[1]
SAFE = 60.0      # m: CPA below which we give way
HORIZON = 60.0   # s: how far ahead a CPA counts
ALTER = math.radians(40)


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def starboard_on_risk(obs):
    """(u, r) from the observation: course for the lookahead point, 40 deg to starboard on risk."""
    own, v = obs["own"], obs["vessel"]
    lx, ly = obs["lookahead"]
    wanted = math.atan2(ly - own["y"], lx - own["x"])
    vx, vy = own["u"] * math.cos(own["heading"]), own["u"] * math.sin(own["heading"])
    for ship in obs["ships"]:
        rx, ry = ship["x"] - own["x"], ship["y"] - own["y"]
        wx, wy = ship["vx"] - vx, ship["vy"] - vy
        w2 = wx * wx + wy * wy
        tcpa = -(rx * wx + ry * wy) / w2 if w2 > 1e-9 else 0.0
        dcpa = math.hypot(rx + wx * tcpa, ry + wy * tcpa)
        if 0.0 < tcpa < HORIZON and dcpa < SAFE + ship["radius"] + v["radius"]:
            wanted = own["heading"] - ALTER  # negative yaw: starboard in this frame
            break
    error = wrap(wanted - own["heading"])
    r = max(-v["max_yaw_rate"], min(v["max_yaw_rate"], 1.5 * error))
    return v["speed"], r


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default=str(ROOT / "scenarios" / "scene2-ships.yaml"))
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    s = usvplan.load_scenario(args.scene)
    print(f"{'local planner':<20} {'goal':>5} {'collisions':>10} {'sailing (s)':>12}  COLREGs")
    for local in ["proposed", starboard_on_risk]:
        r = usvplan.simulate(s, global_planner="coc-rrtstar", local=local, seed=args.seed)
        name = local if isinstance(local, str) else local.__name__
        verdicts = ", ".join(f"{e['ship']}: {'ok' if e['compliant'] else 'NOT ' + e['reason']}" for e in r.encounters)
        print(f"{name:<20} {str(r.reached_goal):>5} {r.collisions:>10} {r.sailing_time:12.2f}  {verdicts}")


if __name__ == "__main__":
    main()
