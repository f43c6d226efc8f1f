#!/usr/bin/env python3
"""Plans scene 1 with four planners and prints a table like the paper's Table 4.

    PYTHONPATH=build/python python3 examples/plan_scene1.py [--runs N]
"""
import argparse
import pathlib
import statistics

import usvplan

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5, help="seeds per sampling planner")
    args = ap.parse_args()
    s = usvplan.load_scenario(str(ROOT / "scenarios" / "scene1-currents.yaml"))
    print(f"{'planner':<16} {'path length (m)':>18} {'sailing time (s)':>18} {'compute (s)':>12}")
    for planner in ["rrtstar", "astar", "astar-bspline", "coc-rrtstar"]:
        runs = [usvplan.plan(s, planner=planner, seed=k) for k in range(1, args.runs + 1)]
        ok = [r for r in runs if r.feasible]
        if not ok:
            print(f"{planner:<16} {'infeasible':>18}")
            continue
        length = statistics.mean(r.path_length for r in ok)
        time = statistics.mean(r.sailing_time for r in ok)
        cpu = statistics.mean(r.compute_time for r in ok)
        print(f"{planner:<16} {length:18.2f} {time:18.2f} {cpu:12.3f}")


if __name__ == "__main__":
    main()
