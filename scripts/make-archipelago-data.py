#!/usr/bin/env python3
"""Writes the data of scenarios/archipelago/ (docs/real-data.md, "The archipelago voyage"):

  currents.nc   a SYNTHETIC surface current over the Turku archipelago, 25 hourly steps: a
                wind drift turning with the inertial period (13.85 h at 60 N), weaker in the
                sheltered inner archipelago than in the open outer one; NetCDF via ncgen
  ais.csv       20 AIS-style ships in MarineCadastre's CSV layout along fairway.csv (the
                voyage's own route): northbound ships meeting the USV head-on, slower
                southbound ones it overtakes, and ships crossing the outer archipelago

Both are synthetic: no forecast and no recorded traffic is shipped with usvplan. Deterministic:
the same files every time (a fixed random seed).

Usage: scripts/make-archipelago-data.py [--out DIR] [--no-ncgen]
"""
import argparse
import math
import os
import random
import subprocess
import tempfile

ORIGIN = (60.1, 21.75)  # lat, lon: the scenario's origin
GRID_LON = (21.10, 22.45, 0.025)
GRID_LAT = (59.66, 60.54, 0.02)
HOURS = 25
INERTIAL = 13.85  # h, 12 h / sin(60 deg)


def local_metres(lat, lon):
    """Equirectangular offsets from ORIGIN (m), enough to lay ships along a fairway."""
    r = 6371008.8
    return (math.radians(lon - ORIGIN[1]) * r * math.cos(math.radians(ORIGIN[0])), math.radians(lat - ORIGIN[0]) * r)


def to_degrees(x, y):
    r = 6371008.8
    return ORIGIN[0] + math.degrees(y / r), ORIGIN[1] + math.degrees(x / (r * math.cos(math.radians(ORIGIN[0]))))


def current(lat, lon, hours):
    """Drift of 0.10-0.30 m/s to the north-east, turning with the inertial period; the outer
    archipelago (south-west) is exposed, the inner (north-east) sheltered."""
    exposure = min(1.0, max(0.0, (60.45 - lat) / 0.7))
    phase = 2.0 * math.pi * hours / INERTIAL
    speed = 0.10 + 0.20 * exposure
    return speed * (0.6 + 0.4 * math.cos(phase)), speed * (0.5 + 0.4 * math.sin(phase))


def axis(lo, hi, step):
    n = int(round((hi - lo) / step)) + 1
    return [round(lo + i * step, 6) for i in range(n)]


def write_cdl(path):
    lons, lats = axis(*GRID_LON), axis(*GRID_LAT)
    u_rows, v_rows = [], []
    for t in range(HOURS):
        for lat in lats:
            uv = [current(lat, lon, float(t)) for lon in lons]
            u_rows.append(", ".join(f"{u:.4f}" for u, _ in uv))
            v_rows.append(", ".join(f"{v:.4f}" for _, v in uv))
    u_text, v_text = ",\n  ".join(u_rows), ",\n  ".join(v_rows)
    with open(path, "w") as f:
        f.write(f"""netcdf currents {{
dimensions:
\ttime = UNLIMITED ;
\tlatitude = {len(lats)} ;
\tlongitude = {len(lons)} ;
variables:
\tdouble time(time) ;
\t\ttime:standard_name = "time" ;
\t\ttime:units = "hours since 2024-06-01" ;
\t\ttime:calendar = "gregorian" ;
\tfloat latitude(latitude) ;
\t\tlatitude:standard_name = "latitude" ;
\t\tlatitude:units = "degrees_north" ;
\tfloat longitude(longitude) ;
\t\tlongitude:standard_name = "longitude" ;
\t\tlongitude:units = "degrees_east" ;
\tfloat uo(time, latitude, longitude) ;
\t\tuo:standard_name = "eastward_sea_water_velocity" ;
\t\tuo:units = "m s-1" ;
\tfloat vo(time, latitude, longitude) ;
\t\tvo:standard_name = "northward_sea_water_velocity" ;
\t\tvo:units = "m s-1" ;

// global attributes:
\t\t:Conventions = "CF-1.8" ;
\t\t:title = "usvplan archipelago: SYNTHETIC surface current, Turku archipelago (not a forecast)" ;
\t\t:source = "scripts/make-archipelago-data.py: inertially turning wind drift" ;
data:

 time = {", ".join(str(t) for t in range(HOURS))} ;

 latitude = {", ".join(str(x) for x in lats)} ;

 longitude = {", ".join(str(x) for x in lons)} ;

 uo =
  {u_text} ;

 vo =
  {v_text} ;
}}
""")
    return len(lons), len(lats)


def read_fairway(path):
    pts = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or line.startswith("lat"):
                continue
            lat, lon = line.strip().split(",")
            pts.append(local_metres(float(lat), float(lon)))
    return pts


def along(line, offset):
    """The polyline moved `offset` m to its right (ships keep to the starboard side of a fairway)."""
    out = []
    for i, (x, y) in enumerate(line):
        a, b = line[max(i - 1, 0)], line[min(i + 1, len(line) - 1)]
        dx, dy = b[0] - a[0], b[1] - a[1]
        n = math.hypot(dx, dy) or 1.0
        out.append((x + offset * dy / n, y - offset * dx / n))
    return out


def cut(line, start, length):
    """The part of the polyline from `start` m along it, `length` m long."""
    out, s = [], 0.0
    for a, b in zip(line, line[1:]):
        leg = math.hypot(b[0] - a[0], b[1] - a[1])
        lo, hi = max(start, s), min(start + length, s + leg)
        if lo < hi and leg > 0.0:
            for f in ((lo - s) / leg, (hi - s) / leg):
                p = (a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]))
                if not out or math.hypot(p[0] - out[-1][0], p[1] - out[-1][1]) > 1e-6:
                    out.append(p)
        s += leg
    return out


def ships(fairway):
    """(mmsi, name, type, length, width, class, legs in metres, knots, t0 s): 20 ships."""
    north = list(reversed(fairway))  # the fairway runs north to south
    total = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(fairway, fairway[1:]))
    out = []
    # Northbound, head-on to the USV: from the south end or part-way, at 8-14 kn.
    for k, (start, knots, t0, length) in enumerate([(0, 12, 0, 120), (9000, 9, 400, 60), (20000, 14, 900, 140),
                                                    (30000, 8, 300, 40), (45000, 11, 0, 90), (5000, 13, 2500, 150),
                                                    (15000, 10, 3200, 70), (0, 9, 4200, 45)]):
        legs = cut(along(north, 120.0), start, total - start)
        out.append((230100000 + k, f"NORTHBOUND {k + 1}", 70 if length > 80 else 60, length, length // 6, "A", legs, knots, t0))
    # Southbound ahead of the USV, slower: to be overtaken.
    for k, (start, knots, t0, length, cls) in enumerate([(6000, 5, 0, 25, "B"), (18000, 6, 0, 30, "B"),
                                                         (32000, 7, 300, 50, "A"), (50000, 5, 0, 15, "B"),
                                                         (60000, 6, 1200, 35, "A"), (40000, 4, 2000, 12, "B")]):
        legs = cut(along(fairway, 120.0), start, total - start)
        out.append((230200000 + k, f"SOUTHBOUND {k + 1}", 36 if cls == "B" else 30, length, max(4, length // 5), cls, legs,
                    knots, t0))
    # Crossing the outer archipelago (open water south of y = -10 km), east-west and back.
    for k, (y, x0, x1, knots, t0, length) in enumerate([(-12000, 24000, -24000, 10, 4500, 80), (-20000, -24000, 24000, 12, 5200, 100),
                                                        (-26000, 24000, -24000, 9, 6200, 60), (-30000, -24000, 24000, 11, 6800, 90),
                                                        (-34000, 20000, -24000, 8, 7000, 50), (-16000, -24000, 24000, 13, 5000, 120)]):
        out.append((230300000 + k, f"CROSSING {k + 1}", 70, length, length // 6, "A", [(x0, y), (x1, y)], knots, t0))
    return out


def write_ais(path, fairway):
    rng = random.Random(20240601)
    rows = []
    for mmsi, name, vtype, length, width, cls, legs, knots, t0 in ships(fairway):
        speed = knots * 1852.0 / 3600.0
        report = 10.0 if cls == "A" else 30.0  # ITU-R M.1371: class A under way every 2-10 s, class B 30 s
        t = float(t0)
        for (ax, ay), (bx, by) in zip(legs, legs[1:]):
            leg = math.hypot(bx - ax, by - ay)
            if leg <= 0.0:
                continue
            cog = (math.degrees(math.atan2(bx - ax, by - ay)) + 360.0) % 360.0
            steps = int(leg / speed // report)
            for k in range(steps + 1):
                f = k * report * speed / leg
                lat, lon = to_degrees(ax + f * (bx - ax) + rng.gauss(0.0, 3.0), ay + f * (by - ay) + rng.gauss(0.0, 3.0))
                when = int(round(t + report * k))  # whole seconds, as AIS feeds time-stamp
                if when >= 24 * 3600:
                    break
                hh, mm, ss = when // 3600, when % 3600 // 60, when % 60
                rows.append((when, mmsi, [str(mmsi), f"2024-06-01T{hh:02d}:{mm:02d}:{ss:02d}", f"{lat:.6f}",
                                          f"{lon:.6f}", f"{knots + rng.gauss(0.0, 0.1):.1f}", f"{cog:.1f}",
                                          str(int(round(cog))), name, "", "", str(vtype), "0", str(length), str(width), "", "",
                                          cls]))
            t += leg / speed
    rows.sort(key=lambda r: (r[0], r[1]))
    with open(path, "w") as f:
        f.write("MMSI,BaseDateTime,LAT,LON,SOG,COG,Heading,VesselName,IMO,CallSign,VesselType,Status,Length,Width,"
                "Draft,Cargo,TransceiverClass\n")
        for _, _, r in rows:
            f.write(",".join(r) + "\n")
    return len(rows)


def main():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios", "archipelago")
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=here, help="folder to write into (default: scenarios/archipelago)")
    ap.add_argument("--no-ncgen", action="store_true", help="write currents.cdl and stop")
    args = ap.parse_args()
    fairway = read_fairway(os.path.join(here, "fairway.csv"))
    n = write_ais(os.path.join(args.out, "ais.csv"), fairway)
    print(f"make-archipelago-data: {os.path.join(args.out, 'ais.csv')}: {n} reports of 20 ships")
    with tempfile.TemporaryDirectory() as tmp:
        cdl = os.path.join(args.out if args.no_ncgen else tmp, "currents.cdl")
        nx, ny = write_cdl(cdl)
        if args.no_ncgen:
            print(f"make-archipelago-data: {cdl}: {nx}x{ny} nodes x {HOURS} hours")
            return
        nc = os.path.join(args.out, "currents.nc")
        subprocess.run(["ncgen", "-k", "nc4", "-o", nc, cdl], check=True)
        print(f"make-archipelago-data: {nc}: {nx}x{ny} nodes x {HOURS} hours")


if __name__ == "__main__":
    main()
