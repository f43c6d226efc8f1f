#!/usr/bin/env python3
"""Fails when an include runs against usvplan's layering (docs/architecture.md, "Layers").

Every library module is a folder of include/usvplan/ and src/. A module may include its own
headers and those of the modules listed before it in LAYERS; an include of a module listed
after it runs back up the layering and is reported. Files outside the library (apps/, python/,
bench/, fuzz/, tests/, examples/) sit above every module and are not checked.

    scripts/check-layers.py [ROOT]      exit 0: clean; 1: violations (one line each); 2: unknown module
"""
import pathlib
import re
import sys

# Lowest first. The order is the contract; docs/architecture.md draws it.
LAYERS = [
    "core",      # Vec2, angles, Rng, errors, timers, parameter tables
    "env",       # currents, obstacles, ship tracks
    "cost",      # eq. 4 path length, eq. 6 sailing time
    "vessel",    # vessel spec and models (kinematic, 3-DOF)
    "scenario",  # the validated Scenario
    "global",    # global planners, their registry and parameters
    "local",     # local planners, critics, COLREGs rules, their registries and parameters
    "mission",   # the order of several targets, fleet allocation
    "sim",       # the staged simulator, metrics, the COLREGs judge
    "data",      # readers: scenario YAML, NetCDF, coastlines, S-57, AIS, GPX, geo referencing
    "report",    # writers and renderers: JSON, CSV, pictures, replay page, route exports
    "live",      # gpsd, NMEA, AIS, the autopilot link
    "study",     # sweeps, tuning, robustness runs
    "bench",     # the paper's tables
]
RANK = {m: i for i, m in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]usvplan/([a-z_]+)/')


def module_of(path: pathlib.Path, root: pathlib.Path):
    rel = path.relative_to(root).parts
    if rel[0] == "src" and len(rel) > 2:
        return rel[1]
    if rel[:2] == ("include", "usvplan") and len(rel) > 3:
        return rel[2]
    return None


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    problems, unknown, checked = [], set(), 0
    for path in sorted(list((root / "src").rglob("*.[ch]pp")) + list((root / "include").rglob("*.hpp"))):
        mod = module_of(path, root)
        if mod is None:
            continue
        if mod not in RANK:
            unknown.add(mod)
            continue
        checked += 1
        for lineno, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target = m.group(1)
            if target not in RANK:
                unknown.add(target)
                continue
            if RANK[target] > RANK[mod]:
                problems.append(f"{path.relative_to(root)}:{lineno}: {mod} includes {target}, "
                                f"which sits above it ({' < '.join(LAYERS)})")
    for p in problems:
        print(p)
    if unknown:
        print("check-layers: modules not in LAYERS (add them in their place): " + ", ".join(sorted(unknown)))
        return 2
    print(f"check-layers: {checked} files, {len(problems)} include(s) against the layering")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
