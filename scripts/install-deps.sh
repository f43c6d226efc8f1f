#!/usr/bin/env bash
# Installs every Debian 12 package that usvplan's build, tests and benchmarks need.
# Idempotent: safe to run again; nothing is downloaded from outside Debian's archive.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake pkg-config git
  # core libraries (DESIGN.md, "Dependencies")
  libeigen3-dev libboost-dev libnanoflann-dev libyaml-cpp-dev nlohmann-json3-dev
  libcli11-dev libfmt-dev libspdlog-dev
  # XML for the GPX/KML route writers and the GPX stations reader (docs/routes.md)
  libpugixml-dev
  # pictures
  libcairo2-dev
  # derivative-free optimisers of `usvplan tune`
  libnlopt-dev
  # real data: NetCDF currents (ncgen makes test files), Shapefiles, projections, GSHHS coast
  libnetcdf-dev netcdf-bin libshp-dev libproj-dev proj-data python-cartopy-data
  # optional S-57 support (electronic charts through GDAL/OGR; USVPLAN_WITH_GDAL=AUTO uses it when
  # present): the build works without them, but CI installs them so the GDAL path gets tested
  libgdal-dev gdal-bin
  # OMPL: benchmark peer
  libompl-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # route round trips through a client that is not ours (scripts/test-parts/route-clients.sh;
  # GDAL's ogrinfo comes with gdal-bin above)
  gpsbabel
  # sanitizers and fuzzing
  clang libclang-rt-14-dev
  # Python module
  pybind11-dev python3-dev python3-numpy python3-pytest
  # replay page browser test
  chromium nodejs
  # live mode (build): gpsd's client library, which `usvplan live` reads gpsd with (USVPLAN_WITH_GPSD=AUTO
  # uses it when present; without it the gpsd client and its tests are left out)
  libgps-dev
  # live mode (tests): the gpsd daemon the tests start on a loopback port (never as a system service),
  # and gpsd-clients for gpsdecode (the AIVDM reference decoder) and gpsfake (log replay)
  gpsd gpsd-clients
  # SVG well-formedness check in tests/test_plot.cpp (optional there: it has its own check too)
  libxml2-utils
  # GNU parallel: the encounter benchmark's shards as separate processes, here or over ssh
  # (scripts/encounters-parallel.sh and its test part scripts/test-parts/encounters-parallel.sh)
  parallel
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
