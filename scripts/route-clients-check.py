#!/usr/bin/env python3
"""Checks usvplan's route exports through clients that are not ours (docs/routes.md):
gpsbabel (GPX and KML, converted to unicsv) and GDAL's ogrinfo (GPX, KML, GeoJSON) must read
the same number of points as the CLI's own JSON says, at coordinates within 1e-6 degrees, with
the names kept; the QGroundControl plan and the Mission Planner file are parsed here and their
items checked. Standard library only; gpsbabel and ogrinfo on PATH.

  route-clients-check.py DIR

DIR holds what scripts/test-parts/route-clients.sh wrote: run.json (usvplan simulate --json) and
run.gpx, run.kml, run.geojson, run.plan, run.waypoints from the same run; plan.json and
plan.gpx from usvplan plan. Prints one line per check; exit 1 on any mismatch.
"""
import csv
import io
import json
import os
import re
import subprocess
import sys

TOL = 1e-6  # degrees
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def close(got, want):
    """Index of the first [lat, lon] pair further than TOL from the wanted one, or None."""
    for i, (g, w) in enumerate(zip(got, want)):
        if abs(g[0] - w[0]) > TOL or abs(g[1] - w[1]) > TOL:
            return i
    return None


def same_points(what, got, want):
    check(len(got) == len(want), f"{what}: {len(got)} points (want {len(want)})")
    if len(got) == len(want):
        bad = close(got, want)
        check(bad is None, f"{what}: coordinates within {TOL} deg" +
              ("" if bad is None else f" (point {bad}: {got[bad]} vs {want[bad]})"))


def route_names(n):
    return ["start"] + [f"WP{i}" for i in range(1, n - 1)] + ["goal"]


# ---- gpsbabel ---------------------------------------------------------------------------------

def babel(fmt, path, kind):
    """gpsbabel's unicsv of the waypoints (-w), routes (-r) or tracks (-t): rows as dicts."""
    text = run("gpsbabel", kind, "-i", fmt, "-f", path, "-o", "unicsv", "-F", "-")
    return list(csv.DictReader(io.StringIO(text)))


def latlon(rows):
    return [[float(r["Latitude"]), float(r["Longitude"])] for r in rows]


# ---- ogrinfo ----------------------------------------------------------------------------------

GEOM = re.compile(r"^\s+(POINT|LINESTRING|MULTILINESTRING)( Z| M| ZM)? \((.*)\)\s*$")


def ogr_layers(path):
    """{layer: [feature]} from `ogrinfo -ro -al`; a feature is {"fields": {...}, "geometry":
    (type, [[lat, lon], ...])} (ogrinfo writes lon lat)."""
    text = run("ogrinfo", "-ro", "-al", path)
    layers, feature = {}, None
    for line in text.splitlines():
        m = re.match(r"^OGRFeature\((.*)\):\d+$", line)
        if m:
            feature = {"fields": {}, "geometry": None}
            layers.setdefault(m.group(1), []).append(feature)
            continue
        if feature is None:
            continue
        g = GEOM.match(line)
        if g:
            pts = []
            for tuple_ in re.split(r"\s*,\s*", g.group(3).replace("(", "").replace(")", "")):
                xy = tuple_.split()
                if len(xy) >= 2:
                    pts.append([float(xy[1]), float(xy[0])])
            feature["geometry"] = (g.group(1), pts)
            continue
        f = re.match(r"^\s+(\S+) \((\w+)\) = (.*)$", line)
        if f:
            feature["fields"][f.group(1)] = f.group(3)
    return layers


def main(d):
    sim = json.load(open(os.path.join(d, "run.json")))
    route = sim["global_path_geo"]
    track = sim["trajectory_geo"]
    names = route_names(len(route))
    plan = json.load(open(os.path.join(d, "plan.json")))
    print(f"route-clients: simulate route {len(route)} points, track {len(track)} fixes; plan {len(plan['path_geo'])} points")
    check(len(route) >= 3 and len(track) >= 10, "the run has a route with a turn and a track")

    # GPX through gpsbabel.
    gpx = os.path.join(d, "run.gpx")
    rte = babel("gpx", gpx, "-r")
    same_points("gpsbabel gpx route", latlon(rte), route)
    check([r.get("Name") for r in rte] == names, "gpsbabel gpx route: names start, WP1.., goal")
    trk = babel("gpx", gpx, "-t")
    same_points("gpsbabel gpx track", latlon(trk), track)
    check(trk and trk[0].get("Date") == "2024/06/01" and trk[0].get("Time", "").startswith("08:00:00"),
          f"gpsbabel gpx track: first fix at 2024-06-01T08:00:00Z (got {trk[0].get('Date')} {trk[0].get('Time')})")
    pgpx = os.path.join(d, "plan.gpx")
    same_points("gpsbabel gpx route (plan)", latlon(babel("gpx", pgpx, "-r")), plan["path_geo"])

    # KML through gpsbabel: placemarks are waypoints; the route LineString and the gx:Track are tracks.
    kml = os.path.join(d, "run.kml")
    wpt = babel("kml", kml, "-w")
    same_points("gpsbabel kml waypoints", latlon(wpt), route)
    check([r.get("Name") for r in wpt] == names, "gpsbabel kml waypoints: names kept")
    same_points("gpsbabel kml route line + track", latlon(babel("kml", kml, "-t")), route + track)

    # GPX through ogrinfo.
    L = ogr_layers(gpx)
    rp = L.get("route_points", [])
    same_points("ogrinfo gpx route_points", [f["geometry"][1][0] for f in rp], route)
    check([f["fields"].get("name") for f in rp] == names, "ogrinfo gpx route_points: names kept")
    routes = L.get("routes", [])
    check(len(routes) == 1, f"ogrinfo gpx routes: one route (got {len(routes)})")
    if routes:
        same_points("ogrinfo gpx routes geometry", routes[0]["geometry"][1], route)
    tp = L.get("track_points", [])
    same_points("ogrinfo gpx track_points", [f["geometry"][1][0] for f in tp], track)
    check(bool(tp) and tp[0]["fields"].get("time", "").startswith("2024/06/01 08:00:00"),
          "ogrinfo gpx track_points: times read")
    tracks = L.get("tracks", [])
    check(len(tracks) == 1, f"ogrinfo gpx tracks: one track (got {len(tracks)})")
    if tracks:
        same_points("ogrinfo gpx tracks geometry", tracks[0]["geometry"][1], track)

    # KML through ogrinfo (LIBKML or KML driver): one layer per folder.
    L = ogr_layers(kml)
    w = L.get("Waypoints", [])
    same_points("ogrinfo kml Waypoints", [f["geometry"][1][0] for f in w if f["geometry"]], route)
    check([f["fields"].get("Name", f["fields"].get("name")) for f in w] == names, "ogrinfo kml Waypoints: names kept")
    r = L.get("Route", [])
    check(len(r) == 1 and r[0]["geometry"] and r[0]["geometry"][0] == "LINESTRING", "ogrinfo kml Route: one LineString")
    if r and r[0]["geometry"]:
        same_points("ogrinfo kml Route", r[0]["geometry"][1], route)
    t = L.get("Track", [])
    check(len(t) == 1 and t[0]["geometry"] is not None, "ogrinfo kml Track: one track")
    if t and t[0]["geometry"]:
        same_points("ogrinfo kml Track", t[0]["geometry"][1], track)

    # GeoJSON through ogrinfo: the route LineString, a Point per waypoint, the track LineString.
    L = ogr_layers(os.path.join(d, "run.geojson"))
    check(len(L) == 1, f"ogrinfo geojson: one layer (got {list(L)})")
    feats = next(iter(L.values()), [])
    kinds = [f["fields"].get("kind") for f in feats]
    check(kinds == ["route"] + ["waypoint"] * len(route) + ["track"], "ogrinfo geojson: route, waypoints, track")
    if kinds == ["route"] + ["waypoint"] * len(route) + ["track"]:
        same_points("ogrinfo geojson route", feats[0]["geometry"][1], route)
        same_points("ogrinfo geojson waypoints", [f["geometry"][1][0] for f in feats[1:-1]], route)
        check([f["fields"].get("name") for f in feats[1:-1]] == names, "ogrinfo geojson waypoints: names kept")
        same_points("ogrinfo geojson track", feats[-1]["geometry"][1], track)

    # QGroundControl plan: parsed here.
    qgc = json.load(open(os.path.join(d, "run.plan")))
    m = qgc.get("mission", {})
    check(qgc.get("fileType") == "Plan" and qgc.get("version") == 1 and isinstance(qgc.get("groundStation"), str),
          "qgc plan: fileType Plan, version 1, groundStation")
    check(m.get("version") == 2 and m.get("firmwareType") == 3 and m.get("vehicleType") == 11,
          "qgc plan: mission version 2, ArduPilot (3), surface boat (11)")
    items = m.get("items", [])
    check(all(i.get("type") == "SimpleItem" and i.get("command") == 16 and i.get("frame") == 3 and
              i.get("autoContinue") is True and len(i.get("params", [])) == 7 for i in items),
          "qgc plan: every item a SimpleItem, command 16, frame 3, 7 params")
    same_points("qgc plan items", [[i["params"][4], i["params"][5]] for i in items], route)
    tol = [i["params"][1] for i in items]
    check(tol[-1] == 10 and all(x == 5 for x in tol[:-1]), f"qgc plan: acceptance radius = tolerance (got {tol})")
    same_points("qgc plan home", [m.get("plannedHomePosition", [0, 0])[:2]], route[:1])

    # Mission Planner waypoints.
    lines = open(os.path.join(d, "run.waypoints")).read().splitlines()
    check(lines[0] == "QGC WPL 110", "waypoints: header QGC WPL 110")
    rows = [l.split("\t") for l in lines[1:]]
    check(all(len(r) == 12 for r in rows), "waypoints: 12 tab-separated columns")
    check(rows[0][0] == "0" and all(r[3] == "16" and r[2] == "3" for r in rows[1:]),
          "waypoints: row 0 home, then command 16 frame 3")
    same_points("waypoints rows", [[float(r[8]), float(r[9])] for r in rows[1:]], route)

    if failures:
        print(f"route-clients: {len(failures)} check(s) FAILED")
        return 1
    print("route-clients: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
