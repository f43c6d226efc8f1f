#!/usr/bin/env python3
"""Writes the seed corpora of the reader fuzz targets (fuzz/fuzz_*.cpp, scripts/fuzz.sh):

  fuzz/corpus/netcdf/     tests/data/real/*.cdl through ncgen, as classic, 64-bit-offset and
                          netCDF-4 (HDF5) files
  fuzz/corpus/shapefile/  small hand-built shapefiles in the fuzz_shapefile input encoding
                          (a flags byte, then the .shp; see fuzz/fuzz_shapefile.cpp)
  fuzz/corpus/geojson/    tests/data/real/coast.geojson and a few small geometries
  fuzz/corpus/ais/        tests/data/real/ais.csv and variants, each after a flags byte

All near 59.9N 10.6E (the fuzz targets' origin) or in metres inside +-4 km. Standard library
and ncgen (netcdf-bin) only; deterministic. Usage: scripts/make-fuzz-corpus.py
"""
import os
import struct
import subprocess
import tempfile

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
CORPUS = os.path.join(ROOT, "fuzz", "corpus")
REAL = os.path.join(ROOT, "tests", "data", "real")


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def netcdf():
    for cdl in ("currents_latlon.cdl", "currents_xy.cdl"):
        stem = cdl[:-4]
        for kind, tag in (("classic", "nc3"), ("64-bit offset", "nc6"), ("netCDF-4", "nc4")):
            with tempfile.TemporaryDirectory() as tmp:
                out = os.path.join(tmp, "x.nc")
                subprocess.run(["ncgen", "-k", kind, "-o", out, os.path.join(REAL, cdl)], check=True)
                with open(out, "rb") as f:
                    write("netcdf", f"{stem}-{tag}.nc", f.read())


def shp_file(shape_type, records):
    """records: list of parts lists, each part a list of (x, y)."""
    body = b""
    xs = [p[0] for parts in records for part in parts for p in part]
    ys = [p[1] for parts in records for part in parts for p in part]
    box = (min(xs), min(ys), max(xs), max(ys))
    for n, parts in enumerate(records, 1):
        pts = [p for part in parts for p in part]
        starts, k = [], 0
        for part in parts:
            starts.append(k)
            k += len(part)
        rx = [p[0] for p in pts]
        ry = [p[1] for p in pts]
        content = struct.pack("<i4d2i", shape_type, min(rx), min(ry), max(rx), max(ry), len(parts), len(pts))
        content += struct.pack(f"<{len(starts)}i", *starts)
        for x, y in pts:
            content += struct.pack("<2d", x, y)
        body += struct.pack(">2i", n, len(content) // 2) + content
    header = struct.pack(">7i", 9994, 0, 0, 0, 0, 0, (100 + len(body)) // 2)
    header += struct.pack("<2i4d4d", 1000, shape_type, *box, 0, 0, 0, 0)
    return header + body


def shx_file(shp):
    out, pos = bytearray(shp[:100]), 100
    while pos + 8 <= len(shp):
        _, words = struct.unpack(">2i", shp[pos:pos + 8])
        out += struct.pack(">2i", pos // 2, words)
        pos += 8 + 2 * words
    out[24:28] = struct.pack(">i", len(out) // 2)
    return bytes(out)


def shapefile():
    # Outer rings clockwise, holes counter-clockwise (ESRI).
    square = [(10.59, 59.91), (10.59, 59.92), (10.61, 59.92), (10.61, 59.91), (10.59, 59.91)]
    lake = [(10.595, 59.913), (10.605, 59.913), (10.605, 59.917), (10.595, 59.917), (10.595, 59.913)]
    rock = [(10.56, 59.90), (10.56, 59.905), (10.57, 59.905), (10.56, 59.90)]
    metres = [(-500, -500), (-500, 500), (500, 500), (500, -500), (-500, -500)]
    poly = shp_file(5, [[square, lake], [rock]])
    write("shapefile", "polygons-degrees.bin", bytes([0]) + poly)
    write("shapefile", "polygons-prj.bin", bytes([2]) + poly)
    write("shapefile", "polygon-metres.bin", bytes([4]) + shp_file(5, [[metres]]))
    write("shapefile", "closed-arc.bin", bytes([2]) + shp_file(3, [[square]]))
    shx = shx_file(poly)
    write("shapefile", "explicit-shx.bin", bytes([1]) + struct.pack("<H", len(shx)) + shx + poly)


def geojson():
    with open(os.path.join(REAL, "coast.geojson"), "rb") as f:
        write("geojson", "coast.geojson", f.read())
    write("geojson", "polygon-metres.geojson",
          '{"type": "Polygon", "coordinates": [[[-500, -500], [500, -500], [500, 500], [-500, 500], [-500, -500]]]}')
    write("geojson", "closed-line.geojson",
          '{"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": '
          '[[10.59, 59.91], [10.61, 59.91], [10.61, 59.92], [10.59, 59.91]]}}')
    write("geojson", "collection.geojson",
          '{"type": "GeometryCollection", "geometries": [{"type": "Point", "coordinates": [10.6, 59.9]}, '
          '{"type": "MultiPolygon", "coordinates": [[[[10.6, 59.9], [10.62, 59.9], [10.61, 59.91], [10.6, 59.9]]]]}]}')


def ais():
    with open(os.path.join(REAL, "ais.csv"), "rb") as f:
        real = f.read()
    write("ais", "real.csv", bytes([0]) + real)
    write("ais", "real-capped.csv", bytes([1 | 4]) + real)
    write("ais", "minimal.csv", bytes([0]) + b"MMSI,BaseDateTime,LAT,LON\n1,2024-01-01T00:00:00Z,59.9,10.6\n"
          b"1,2024-01-01 00:01:00,59.901,10.6\n2,2024/01/01T00:00:30+01:00,59.89,10.59\n")
    write("ais", "single-report.csv", bytes([8]) + b"MMSI,BaseDateTime,LAT,LON,SOG,COG,Length\n"
          b"7,2024-01-01T00:00:00,59.9,10.6,10,45,\"30\"\n")


if __name__ == "__main__":
    netcdf()
    shapefile()
    geojson()
    ais()
