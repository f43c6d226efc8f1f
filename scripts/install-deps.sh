#!/usr/bin/env bash
# Installs the Debian 12 packages usvplan needs, by group:
#
#   scripts/install-deps.sh [GROUP...]     GROUP: build, test, package, ci (default: all four)
#
#   build    the toolchain and every library the library and the CLI link (`make run`)
#   test     what the tests, benchmarks, sanitizers, fuzzers, the Python module and the browser
#            test add (`make test`, `make test-sanitize`, `make bench`, scripts/fuzz.sh)
#   package  what `make package` adds (the man page, CPack's dependency computation)
#   ci       what .ci/run adds (bare Debian roots, the installed package's man page check)
#
# Works on a bare Debian 12 (as root, or as a user with sudo): runs apt-get update before the
# first install. Idempotent: when every package of the groups is present it changes nothing and
# needs no network. Nothing is downloaded from outside Debian's archive.
# To add a package: append it to its group's list below (one list per group).
set -euo pipefail

BUILD_PACKAGES=(
  # toolchain (make, g++ and dpkg-dev come with build-essential)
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
  # polygon offsetting: the safety margin in metres (obstacles.margin, Clipper)
  libpolyclipping-dev
  # real data: NetCDF currents, Shapefiles, projections
  libnetcdf-dev libshp-dev libproj-dev proj-data
  # S-57 charts through GDAL/OGR (USVPLAN_WITH_GDAL=AUTO uses it when present). In the build
  # group, with OMPL, so that the CLI `make run` builds is the very build `make test` tests.
  libgdal-dev
  # GSHHG coastlines through GMT's C API (coastlines: [{gshhg: full}]; USVPLAN_WITH_GMT=AUTO uses
  # it when present), and GSHHG at full resolution, which the coast demo and the archipelago
  # voyage read (41 MB); the other resolutions are in the test group below
  libgmt-dev gmt-gshhg-full
  # OMPL peer planners (USVPLAN_WITH_OMPL, on by default)
  libompl-dev
  # live mode: gpsd's client library, which `usvplan live` reads gpsd with (USVPLAN_WITH_GPSD=AUTO
  # uses it when present; without it the gpsd client and its tests are left out)
  libgps-dev
)

TEST_PACKAGES=(
  # GoogleTest and Google Benchmark
  libgtest-dev libgmock-dev libbenchmark-dev
  # real data: ncgen writes NetCDF files (scripts/make-*.py), GDAL's tools beside the S-57
  # path, the GSHHS coast of scenarios/demo-coast (a test reads it; the demo has a fallback)
  netcdf-bin gdal-bin python-cartopy-data
  # GSHHG at low/intermediate/crude resolution, and gmt for `gmt select`, the independent
  # land/water test of tests/test_gshhg.cpp
  gmt gmt-gshhg-low
  # sanitizers and fuzzing (clang's libFuzzer and sanitizer runtimes)
  clang libclang-rt-14-dev
  # Python module and its tests
  pybind11-dev python3-dev python3-numpy python3-pytest
  # replay page browser test: Debian packages npm apart from nodejs
  chromium nodejs npm
  # SVG well-formedness check in tests/test_plot.cpp (optional there: it has its own check too)
  libxml2-utils
  # route round trips through a client that is not ours (scripts/test-parts/route-clients.sh;
  # GDAL's ogrinfo comes with gdal-bin above)
  gpsbabel
  # live mode tests: the gpsd daemon the tests start on a loopback port (never as a system
  # service), and gpsd-clients for gpsdecode (the AIVDM reference decoder) and gpsfake
  gpsd gpsd-clients
  # the man page, made from `usvplan --help` (built with the rest of the tree)
  help2man
  # GNU parallel: the encounter benchmark's shards as separate processes, here or over ssh
  # (scripts/encounters-parallel.sh and its test part scripts/test-parts/encounters-parallel.sh)
  parallel
)

PACKAGE_PACKAGES=(
  # `make package`: the man page, and CPack's DEB generator (dpkg-shlibdeps, file)
  help2man dpkg-dev file
  # the Python module that goes into the package
  pybind11-dev python3-dev python3-numpy
)

CI_PACKAGES=(
  # .ci/run: bare Debian roots (../shared/tools/fresh-debian.sh) and the man page check
  debootstrap man-db
)

groups=("$@")
[ ${#groups[@]} -gt 0 ] || groups=(build test package ci)
wanted=()
for g in "${groups[@]}"; do
  case "$g" in
    build) wanted+=("${BUILD_PACKAGES[@]}") ;;
    test) wanted+=("${TEST_PACKAGES[@]}") ;;
    package) wanted+=("${PACKAGE_PACKAGES[@]}") ;;
    ci) wanted+=("${CI_PACKAGES[@]}") ;;
    all) wanted+=("${BUILD_PACKAGES[@]}" "${TEST_PACKAGES[@]}" "${PACKAGE_PACKAGES[@]}" "${CI_PACKAGES[@]}") ;;
    *) echo "install-deps: unknown group '$g' (build, test, package, ci or all)" >&2; exit 2 ;;
  esac
done
mapfile -t wanted < <(printf '%s\n' "${wanted[@]}" | sort -u)

# Present: installed, or provided by an installed package (a machine whose nodejs is not
# Debian's may carry npm inside it and provide `npm`; installing Debian's npm would conflict).
installed=$(dpkg-query -W -f='${db:Status-Abbrev}|${Package}|${Provides}\n' 2>/dev/null \
  | awk -F'|' '$1 ~ /^ii/ { print $2; n = split($3, p, ","); for (i = 1; i <= n; i++) { sub(/^ +/, "", p[i]); sub(/ .*/, "", p[i]); print p[i] } }' \
  | sort -u)
missing=()
for p in "${wanted[@]}"; do
  grep -qxF "$p" <<< "$installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#wanted[@]} packages of ${groups[*]} present"
  exit 0
fi

SUDO=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo > /dev/null || { echo "install-deps: not root and no sudo: run as root, or install sudo; missing: ${missing[*]}" >&2; exit 2; }
  SUDO=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
"${SUDO[@]}" apt-get update -q
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
