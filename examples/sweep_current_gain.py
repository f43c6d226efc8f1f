#!/usr/bin/env python3
"""Sweeps COC-RRT*'s current gain F_oc on scene 1 as in the paper's Fig. 11 and prints (and, if
matplotlib is present, plots) the sailing time against it.

    PYTHONPATH=build/python python3 examples/sweep_current_gain.py [--runs N] [--png out/fig11-sweep.png]
"""
import argparse
import pathlib
import re
import statistics

import usvplan

ROOT = pathlib.Path(__file__).resolve().parents[1]


def scene_with_gain(text, gain, folder):
    # The scenario is edited as text (no YAML library needed) and loaded through the same validation.
    edited = re.sub(r"current_gain: [0-9.]+", f"current_gain: {gain}", text)
    path = folder / f"scene1-gain-{gain}.yaml"
    path.write_text(edited)
    return usvplan.load_scenario(str(path))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--gains", default="0.6,0.9,1.2,1.5,1.8")
    ap.add_argument("--png", default="")
    args = ap.parse_args()
    text = (ROOT / "scenarios" / "scene1-currents.yaml").read_text()
    folder = ROOT / "out" / "sweep-example"
    folder.mkdir(parents=True, exist_ok=True)
    gains = [float(g) for g in args.gains.split(",")]
    means, sds = [], []
    print(f"{'F_oc':>6} {'sailing time (s)':>20} {'path length (m)':>18}")
    for g in gains:
        s = scene_with_gain(text, g, folder)
        runs = [usvplan.plan(s, planner="coc-rrtstar", seed=k) for k in range(1, args.runs + 1)]
        times = [r.sailing_time for r in runs if r.feasible]
        lengths = [r.path_length for r in runs if r.feasible]
        m = statistics.mean(times)
        sd = statistics.stdev(times) if len(times) > 1 else 0.0
        means.append(m)
        sds.append(sd)
        print(f"{g:6.2f} {m:12.2f} ± {sd:5.2f} {statistics.mean(lengths):18.2f}")
    if args.png:
        try:
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib not installed: no plot")
            return
        plt.errorbar(gains, means, yerr=sds, marker="o")
        plt.xlabel("current gain F_oc")
        plt.ylabel("sailing time (s)")
        plt.title("COC-RRT* on scene 1: sailing time against F_oc")
        plt.savefig(args.png, dpi=120)
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
