#!/usr/bin/env python3
"""Makes the real-data demo's files in scenarios/demo-coast/ (see docs/real-data.md).

  gshhs-great-belt.geojson  the GSHHS crude L1 land polygons around the Great Belt (Storebaelt,
                            Denmark), copied from the shapefile that Debian's
                            python-cartopy-data ships, so the demo works without it
  currents.nc               a documented SYNTHETIC current (below), CMEMS-style: uo/vo as int16
                            with scale_factor/add_offset, _FillValue on land nodes, a
                            latitude/longitude grid, one depth level, a time axis in
                            "hours since 2024-01-01"; written as CDL and turned into NetCDF
                            by ncgen (netcdf-bin)
  ais.csv                   three AIS-style ships in MarineCadastre's CSV layout

The current is not a forecast: it is made up, to exercise the readers and the planners:
  - a tidal-like uniform flow along the belt: (u, v) = (0.05, 0.30) + (0.05, 0.45) cos(2 pi t / 12.42 h)
    m/s (a mean northward outflow plus an M2-period oscillation), the same everywhere;
  - two Lamb-Oseen eddies (v_theta = K/r (1 - exp(-1.2564 r^2 / rc^2)), peak speed on the
    core radius rc): "south" at 55.02N 10.98E, clockwise, 1.2 m/s peak, rc = 4 km; "north" at
    55.33N 10.86E, counter-clockwise, 1.0 m/s peak, rc = 5 km; fixed in place;
  - nodes inside a GSHHS land polygon are land (_FillValue).

Standard library only (numpy is not needed). Deterministic: the same files every run.
Usage: scripts/make-demo-data.py [--gshhs PATH] [--out DIR] [--no-ncgen]
"""
import argparse
import json
import math
import os
import random
import shutil
import struct
import subprocess
import sys
import tempfile

GSHHS = "/usr/share/cartopy/data/shapefiles/gshhs/c/GSHHS_c_L1.shp"
# Longitude/latitude window of the extract and of the current grid (covers the scenario's
# bounds, about 55.2N 10.85E +- 25 km east-west and -40...+45 km north-south, with margin).
WINDOW = (10.20, 54.70, 11.60, 55.80)
GRID_LON = (10.30, 11.40, 0.025)
GRID_LAT = (54.78, 55.66, 0.02)
HOURS = 13  # 0, 1, ..., 12 h after 2024-01-01T00:00:00Z
M2 = 12.42  # h
EDDIES = [  # lat, lon, peak m/s, core radius m, +1 counter-clockwise / -1 clockwise
    (55.02, 10.98, 1.2, 4000.0, -1),
    (55.33, 10.86, 1.0, 5000.0, +1),
]
SCALE = 0.001  # int16 packing: 1 mm/s
FILL = -32767


def read_shapefile_polygons(path):
    """Polygon records of an ESRI shapefile as lists of rings of (lon, lat)."""
    with open(path, "rb") as f:
        data = f.read()
    pos, out = 100, []
    while pos + 8 <= len(data):
        _, words = struct.unpack(">ii", data[pos:pos + 8])
        rec = data[pos + 8:pos + 8 + 2 * words]
        pos += 8 + 2 * words
        shape_type = struct.unpack("<i", rec[:4])[0]
        if shape_type == 0:
            out.append(None)
            continue
        if shape_type not in (5, 15, 25):
            raise SystemExit(f"{path}: record of shape type {shape_type} is not a polygon")
        nparts, npoints = struct.unpack("<ii", rec[36:44])
        parts = list(struct.unpack(f"<{nparts}i", rec[44:44 + 4 * nparts])) + [npoints]
        base = 44 + 4 * nparts
        pts = [struct.unpack("<2d", rec[base + 16 * i:base + 16 * i + 16]) for i in range(npoints)]
        out.append([pts[parts[k]:parts[k + 1]] for k in range(nparts)])
    return out


def clip_ring(ring, window):
    """Sutherland-Hodgman clip of a ring to the lon/lat window (only for very large rings)."""
    x0, y0, x1, y1 = window
    edges = [(lambda p: p[0] >= x0, lambda a, b: (x0, a[1] + (b[1] - a[1]) * (x0 - a[0]) / (b[0] - a[0]))),
             (lambda p: p[0] <= x1, lambda a, b: (x1, a[1] + (b[1] - a[1]) * (x1 - a[0]) / (b[0] - a[0]))),
             (lambda p: p[1] >= y0, lambda a, b: (a[0] + (b[0] - a[0]) * (y0 - a[1]) / (b[1] - a[1]), y0)),
             (lambda p: p[1] <= y1, lambda a, b: (a[0] + (b[0] - a[0]) * (y1 - a[1]) / (b[1] - a[1]), y1))]
    pts = list(ring[:-1] if ring[0] == ring[-1] else ring)
    for inside, cut in edges:
        if not pts:
            break
        out = []
        for i, cur in enumerate(pts):
            prev = pts[i - 1]
            if inside(cur):
                if not inside(prev):
                    out.append(cut(prev, cur))
                out.append(cur)
            elif inside(prev):
                out.append(cut(prev, cur))
        pts = out
    return pts + pts[:1] if len(pts) >= 3 else []


def extract_coast(gshhs, window):
    features = []
    for index, rings in enumerate(read_shapefile_polygons(gshhs)):
        if not rings:
            continue
        outer = rings[0]
        lons = [p[0] for p in outer]
        lats = [p[1] for p in outer]
        if max(lons) < window[0] or min(lons) > window[2] or max(lats) < window[1] or min(lats) > window[3]:
            continue
        ring = outer
        if len(outer) > 200:
            # A continent: keep only the part inside the window, and only when some of its
            # vertices are there (a ring that merely passes around the window clips to a
            # zero-area trace of the window's edges).
            if not any(window[0] <= x <= window[2] and window[1] <= y <= window[3] for x, y in outer):
                continue
            ring = clip_ring(outer, window)
        if len(ring) < 4 or abs(ring_area(ring)) < 1e-9:
            continue
        # GeoJSON (RFC 7946): exterior rings counter-clockwise; shapefile outer rings are clockwise.
        if ring_area(ring) < 0:
            ring = ring[::-1]
        features.append({"type": "Feature",
                         "properties": {"source": "GSHHS 2.3.7 crude, level 1 (land)", "gshhs_record": index,
                                        "clipped": len(outer) > 200},
                         "geometry": {"type": "Polygon",
                                      "coordinates": [[[round(x, 6), round(y, 6)] for x, y in ring]]}})
    return {"type": "FeatureCollection",
            "name": "GSHHS crude L1 land around the Great Belt (usvplan demo-coast)",
            "attribution": "GSHHG, Wessel and Smith (LGPL), via Debian python-cartopy-data",
            "features": features}


def ring_area(ring):
    return 0.5 * sum(ring[i][0] * ring[i + 1][1] - ring[i + 1][0] * ring[i][1] for i in range(len(ring) - 1))


def inside(ring, x, y):
    hit = False
    for i in range(len(ring) - 1):
        (ax, ay), (bx, by) = ring[i], ring[i + 1]
        if (by > y) != (ay > y) and x < ax + (y - ay) * (bx - ax) / (by - ay):
            hit = not hit
    return hit


def local_metres(lat0, lon0, lat, lon):
    """Small-area equirectangular offsets (m), good to ~0.1% over the eddies' few km."""
    r = 6371008.8
    return (math.radians(lon - lon0) * r * math.cos(math.radians(lat0)), math.radians(lat - lat0) * r)


def current(lat, lon, hours):
    phase = math.cos(2.0 * math.pi * hours / M2)
    u, v = 0.05 + 0.05 * phase, 0.30 + 0.45 * phase
    alpha = 1.25643  # peak of the Lamb-Oseen profile at r = rc
    for elat, elon, peak, rc, sense in EDDIES:
        dx, dy = local_metres(elat, elon, lat, lon)
        r = math.hypot(dx, dy)
        if r == 0.0:
            continue
        k = peak * rc / (1.0 - math.exp(-alpha))
        vt = k / r * (1.0 - math.exp(-alpha * r * r / (rc * rc)))
        u += sense * -dy / r * vt
        v += sense * dx / r * vt
    return u, v


def axis(lo, hi, step):
    n = int(round((hi - lo) / step)) + 1
    return [round(lo + i * step, 6) for i in range(n)]


def velocity(standard_name, long_name):
    """The attributes of one current component: int16 packed by SCALE, land as FILL."""
    return [("standard_name", f'"{standard_name}"'), ("long_name", f'"{long_name}"'), ("units", '"m s-1"'),
            ("scale_factor", SCALE), ("add_offset", "0."), ("_FillValue", f"{FILL}s"), ("_DeflateLevel", 5),
            ("_Shuffle", '"true"')]


# The CDL variables: declaration, then the attributes (name, CDL value), in the file's order.
CDL_VARIABLES = [
    ("double time(time)", [("standard_name", '"time"'), ("long_name", '"Time"'), ("units", '"hours since 2024-01-01"'),
                           ("calendar", '"gregorian"'), ("axis", '"T"')]),
    ("float depth(depth)", [("standard_name", '"depth"'), ("units", '"m"'), ("positive", '"down"'), ("axis", '"Z"')]),
    ("float latitude(latitude)", [("standard_name", '"latitude"'), ("units", '"degrees_north"'), ("axis", '"Y"')]),
    ("float longitude(longitude)", [("standard_name", '"longitude"'), ("units", '"degrees_east"'), ("axis", '"X"')]),
    ("short uo(time, depth, latitude, longitude)", velocity("eastward_sea_water_velocity", "Eastward velocity")),
    ("short vo(time, depth, latitude, longitude)", velocity("northward_sea_water_velocity", "Northward velocity")),
]


def cdl_variables():
    """The variables: section's body, one declaration a line and its attributes indented under it."""
    lines = []
    for declaration, attributes in CDL_VARIABLES:
        name = declaration.split()[1].split("(")[0]
        lines.append(f"\t{declaration} ;\n")
        lines.extend(f"\t\t{name}:{key} = {value} ;\n" for key, value in attributes)
    return "".join(lines)


def write_cdl(path, land_rings):
    lons, lats = axis(*GRID_LON), axis(*GRID_LAT)
    land = [[any(inside(r, lon, lat) for r in land_rings) for lon in lons] for lat in lats]
    u_rows, v_rows = [], []
    for t in range(HOURS):
        for j, lat in enumerate(lats):
            ur, vr = [], []
            for i, lon in enumerate(lons):
                if land[j][i]:
                    ur.append("_")
                    vr.append("_")
                    continue
                u, v = current(lat, lon, float(t))
                ur.append(str(int(round(u / SCALE))))
                vr.append(str(int(round(v / SCALE))))
            u_rows.append(", ".join(ur))
            v_rows.append(", ".join(vr))
    sea = sum(not x for row in land for x in row)
    u_text, v_text = ",\n  ".join(u_rows), ",\n  ".join(v_rows)
    with open(path, "w") as f:
        f.write(f"""netcdf currents {{
dimensions:
\ttime = UNLIMITED ;
\tdepth = 1 ;
\tlatitude = {len(lats)} ;
\tlongitude = {len(lons)} ;
variables:
{cdl_variables()}
// global attributes:
\t\t:Conventions = "CF-1.8" ;
\t\t:title = "usvplan demo-coast: SYNTHETIC surface current, Great Belt (not a forecast)" ;
\t\t:source = "scripts/make-demo-data.py: tidal-like uniform flow plus two Lamb-Oseen eddies" ;
\t\t:comment = "land nodes (inside GSHHS crude L1 polygons) are _FillValue; {sea} of {len(lats) * len(lons)} nodes are sea" ;
data:

 time = {", ".join(str(t) for t in range(HOURS))} ;

 depth = 0.494 ;

 latitude = {", ".join(str(x) for x in lats)} ;

 longitude = {", ".join(str(x) for x in lons)} ;

 uo =
  {u_text} ;

 vo =
  {v_text} ;
}}
""")
    return len(lons), len(lats), sea


# AIS: ships sail straight legs at constant speed; one report per minute with a little position
# noise, plus a few of AIS's own defects (not-available Heading 511, a repeated report).
# Timed so that each meets the USV's route (as it sails with coc-rrtstar + proposed, seed 1)
# within a few hundred metres if nobody gave way: KAROLINE is overtaken near 54.99N at
# t ~ 1200 s, BELT FERRY crosses from starboard near 55.23N at t ~ 3700 s, NORDIC TRADER
# meets it head-on near 55.34N at t ~ 4750 s.
SHIPS = [
    # mmsi, name, type, length, width, legs [(lat, lon)], speed kn, t0 s
    (219000101, "NORDIC TRADER", 70, 180, 30, [(55.62, 10.89), (55.30, 10.93), (54.80, 11.01)], 13.0, 0),
    (219000202, "BELT FERRY", 60, 110, 20, [(55.23, 11.22), (55.23, 10.62)], 15.0, 1700),
    (219000303, "KAROLINE", 30, 24, 7, [(54.957, 10.952), (55.12, 10.925)], 6.0, 0),
]


def write_ais(path):
    rng = random.Random(20240101)
    rows = []
    for mmsi, name, vtype, length, width, legs, knots, t0 in SHIPS:
        speed = knots * 1852.0 / 3600.0
        t = float(t0)
        for (alat, alon), (blat, blon) in zip(legs, legs[1:]):
            dx, dy = local_metres(alat, alon, blat, blon)
            leg = math.hypot(dx, dy)
            cog = (math.degrees(math.atan2(dx, dy)) + 360.0) % 360.0  # compass: clockwise from north
            steps = int(leg / speed // 60)
            for k in range(steps + 1):
                f = k * 60.0 * speed / leg
                lat = alat + f * (blat - alat) + rng.gauss(0.0, 0.00005)
                lon = alon + f * (blon - alon) + rng.gauss(0.0, 0.00008)
                when = t + 60.0 * k
                hh, mm, ss = int(when // 3600), int(when % 3600 // 60), int(when % 60)
                heading = "511" if rng.random() < 0.1 else str(int(round(cog)))
                rows.append((when, [str(mmsi), f"2024-01-01T{hh:02d}:{mm:02d}:{ss:02d}", f"{lat:.5f}", f"{lon:.5f}",
                                    f"{knots + rng.gauss(0.0, 0.2):.1f}", f"{cog:.1f}", heading, name, "", "",
                                    str(vtype), "0", str(length), str(width), "", "", "A"]))
            t += leg / speed
    rows.sort(key=lambda r: (r[0], r[1][0]))
    rows.insert(10, rows[9])  # AIS receivers repeat reports: the reader keeps the first
    with open(path, "w") as f:
        f.write("MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,IMO,CallSign,VesselType,Status,Length,Width,"
                "Draft,Cargo,TransceiverClass\n")
        for _, r in rows:
            f.write(",".join(r) + "\n")
    return len(rows)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gshhs", default=GSHHS, help="GSHHS level-1 shapefile (default: %(default)s)")
    ap.add_argument("--out", default=os.path.join(here, "..", "scenarios", "demo-coast"))
    ap.add_argument("--no-ncgen", action="store_true", help="write currents.cdl and stop")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    coast_path = os.path.join(args.out, "gshhs-great-belt.geojson")
    if os.path.exists(args.gshhs):
        coast = extract_coast(args.gshhs, WINDOW)
        with open(coast_path, "w") as f:
            json.dump(coast, f, indent=1)
            f.write("\n")
        print(f"make-demo-data: {coast_path}: {len(coast['features'])} land polygons from {args.gshhs}")
    elif os.path.exists(coast_path):
        with open(coast_path) as f:
            coast = json.load(f)
        print(f"make-demo-data: {args.gshhs} missing (apt-get install python-cartopy-data); reusing {coast_path}")
    else:
        sys.exit(f"make-demo-data: neither {args.gshhs} nor {coast_path} exists")
    land = [feat["geometry"]["coordinates"][0] for feat in coast["features"]]
    land = [[tuple(p) for p in ring] for ring in land]

    nc_path = os.path.join(args.out, "currents.nc")
    with tempfile.TemporaryDirectory() as tmp:
        cdl = os.path.join(args.out if args.no_ncgen else tmp, "currents.cdl")
        nx, ny, sea = write_cdl(cdl, land)
        if args.no_ncgen:
            print(f"make-demo-data: {cdl}: {nx}x{ny} nodes x {HOURS} hours, {sea} sea nodes")
        else:
            if shutil.which("ncgen") is None:
                sys.exit("make-demo-data: ncgen not found (apt-get install netcdf-bin)")
            # -k nc7: netCDF-4 classic model, so _DeflateLevel compresses the packed data.
            subprocess.run(["ncgen", "-k", "nc7", "-o", nc_path, cdl], check=True)
            print(f"make-demo-data: {nc_path}: {nx}x{ny} nodes x {HOURS} hours, {sea} sea nodes, "
                  f"{os.path.getsize(nc_path)} bytes")
    n = write_ais(os.path.join(args.out, "ais.csv"))
    print(f"make-demo-data: {os.path.join(args.out, 'ais.csv')}: {n} reports of {len(SHIPS)} ships")


if __name__ == "__main__":
    main()
