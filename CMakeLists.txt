cmake_minimum_required(VERSION 3.25)
# The version lives here only: version.hpp (usvplan --version, the Python module's __version__),
# the shared library's SONAME, the CMake package and the Debian package all take it from here.
project(usvplan VERSION 0.2.0 LANGUAGES CXX
  DESCRIPTION "Current-aware, COLREGs-aware path planning and simulation for unmanned surface vessels")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(USVPLAN_WERROR "Treat warnings as errors" OFF)
option(USVPLAN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# Tests and benchmarks: by default built when their packages are found (GoogleTest, Google
# Benchmark), so the library and the CLI configure on a machine with the build packages only
# (scripts/install-deps.sh build). The default is taken at the first configure of a build tree;
# `make test` passes ON explicitly, which fails loudly when the packages are missing.
find_package(GTest QUIET)
find_package(benchmark QUIET)
set(_usvplan_tests_default OFF)
set(_usvplan_bench_default OFF)
if(GTest_FOUND OR GTEST_FOUND)
  set(_usvplan_tests_default ON)
endif()
if(benchmark_FOUND)
  set(_usvplan_bench_default ON)
endif()
option(USVPLAN_BUILD_TESTS "Build the GoogleTest suite (default: on when GoogleTest is found)" ${_usvplan_tests_default})
option(USVPLAN_BUILD_BENCH "Build the benchmarks (default: on when Google Benchmark is found)" ${_usvplan_bench_default})
option(USVPLAN_WITH_OMPL "Build the OMPL peer planners" ON)
option(USVPLAN_WITH_PYTHON "Build the Python module (needs pybind11)" ON)
option(USVPLAN_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# GDAL/OGR (Debian libgdal-dev) reads S-57 electronic charts as coastlines (src/data/ogr_coastline.cpp).
# AUTO: use it when find_package(GDAL) finds it; ON: required; OFF: never (S-57 files are refused).
set(USVPLAN_WITH_GDAL AUTO CACHE STRING "Read S-57 charts with GDAL: AUTO (if found), ON (required) or OFF")
set_property(CACHE USVPLAN_WITH_GDAL PROPERTY STRINGS AUTO ON OFF)
# libgps (Debian libgps-dev, gpsd's client library) connects `usvplan live` to gpsd
# (src/live/gpsd_*.cpp). AUTO: use it when pkg-config finds it; ON: required; OFF: never (the
# gpsd client and its tests are left out; the NMEA, AIVDM, UDP and plausibility code stays).
# GMT (Debian libgmt-dev) reads GSHHG coastlines (coastlines: [{gshhg: full}], src/data/gshhg_coastline.cpp).
set(USVPLAN_WITH_GMT AUTO CACHE STRING "Read GSHHG coastlines through GMT: AUTO (if found), ON (required) or OFF")
set_property(CACHE USVPLAN_WITH_GMT PROPERTY STRINGS AUTO ON OFF)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
set(USVPLAN_WITH_GPSD AUTO CACHE STRING "Connect to gpsd with libgps: AUTO (if found), ON (required) or OFF")
set_property(CACHE USVPLAN_WITH_GPSD PROPERTY STRINGS AUTO ON OFF)

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# pugixml (Debian libpugixml-dev): the GPX/KML route writers and the GPX stations reader
# (src/report/route_export.cpp, src/data/gpx_reader.cpp).
find_package(pugixml REQUIRED)
find_package(netCDF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET proj)
# NLopt (Debian libnlopt-dev): the derivative-free optimisers of `usvplan tune` (src/study/tune.cpp).
# Required: scripts/install-deps.sh installs it; without it CMake stops here and says so.
pkg_check_modules(NLOPT IMPORTED_TARGET nlopt)
if(NOT NLOPT_FOUND)
  message(FATAL_ERROR "NLopt not found (pkg-config nlopt): `usvplan tune` needs it. On Debian: apt-get install libnlopt-dev (or run scripts/install-deps.sh)")
endif()
# Clipper (Debian libpolyclipping-dev): the safety margin's polygon offset (src/env/obstacles.cpp).
pkg_check_modules(POLYCLIPPING IMPORTED_TARGET polyclipping)
if(NOT POLYCLIPPING_FOUND)
  message(FATAL_ERROR "Clipper not found (pkg-config polyclipping): the safety margin (obstacles.margin) needs it. On Debian: apt-get install libpolyclipping-dev (or run scripts/install-deps.sh)")
endif()
find_path(SHAPELIB_INCLUDE_DIR shapefil.h REQUIRED)
find_library(SHAPELIB_LIBRARY shp REQUIRED)
find_package(Threads REQUIRED)
# An AUTO/ON/OFF dependency: `option` (USVPLAN_WITH_GDAL) chooses; the search (a find_package or
# pkg_check_modules call: the command and its arguments after the package's name, QUIET added
# for AUTO) sets `found`; ON stops with "<option>=ON but <missing>" when it finds nothing. Sets
# `have` (USVPLAN_HAVE_GDAL) ON when the dependency is in, OFF when not. A macro: the search's
# variables (GDAL_VERSION, ...) stay visible.
macro(usvplan_optional_dependency option have found missing search package)
  string(TOUPPER "${${option}}" _usvplan_mode)
  set(_usvplan_off "^(OFF|NO|FALSE|N|0|IGNORE|NOTFOUND)$")
  if(_usvplan_mode STREQUAL "AUTO")
    cmake_language(CALL ${search} ${package} QUIET ${ARGN})
  elseif(_usvplan_mode MATCHES "^(ON|YES|TRUE|Y|1)$")
    cmake_language(CALL ${search} ${package} ${ARGN})
    if(NOT ${found})
      message(FATAL_ERROR "${option}=ON but ${missing}, or configure with -D${option}=OFF")
    endif()
  elseif(NOT _usvplan_mode MATCHES "${_usvplan_off}")
    message(FATAL_ERROR "${option} must be AUTO, ON or OFF, not '${${option}}'")
  endif()
  if(${found} AND NOT _usvplan_mode MATCHES "${_usvplan_off}")
    set(${have} ON)
  else()
    set(${have} OFF)
  endif()
endmacro()

usvplan_optional_dependency(USVPLAN_WITH_GDAL USVPLAN_HAVE_GDAL GDAL_FOUND
  "GDAL was not found. On Debian: apt-get install libgdal-dev (or run scripts/install-deps.sh)" find_package GDAL)
if(USVPLAN_HAVE_GDAL)
  message(STATUS "S-57 charts: with GDAL ${GDAL_VERSION}")
else()
  message(STATUS "S-57 charts: without GDAL (USVPLAN_WITH_GDAL=${USVPLAN_WITH_GDAL}; Debian package libgdal-dev)")
endif()
usvplan_optional_dependency(USVPLAN_WITH_GPSD USVPLAN_HAVE_GPSD LIBGPS_FOUND
  "libgps was not found (pkg-config libgps). On Debian: apt-get install libgps-dev (or run scripts/install-deps.sh)"
  pkg_check_modules LIBGPS IMPORTED_TARGET libgps)
if(USVPLAN_HAVE_GPSD)
  message(STATUS "gpsd client: with libgps ${LIBGPS_VERSION}")
else()
  message(STATUS "gpsd client: without libgps (USVPLAN_WITH_GPSD=${USVPLAN_WITH_GPSD}; Debian package libgps-dev)")
endif()

usvplan_optional_dependency(USVPLAN_WITH_GMT USVPLAN_HAVE_GMT GMT_FOUND
  "GMT was not found (gmt/gmt.h, libgmt). On Debian: apt-get install libgmt-dev (or run scripts/install-deps.sh)"
  find_package GMT)
if(USVPLAN_HAVE_GMT)
  message(STATUS "GSHHG coastlines: with GMT ${GMT_VERSION}")
else()
  message(STATUS "GSHHG coastlines: without GMT (USVPLAN_WITH_GMT=${USVPLAN_WITH_GMT}; Debian package libgmt-dev)")
endif()

# Warnings and sanitizers apply to our own targets only.
add_library(usvplan_options INTERFACE)
target_compile_options(usvplan_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
# GCC 12's maybe-uninitialized fires inside Boost.Geometry templates at -O3 (false positives in
# rescale_policy.hpp): keep it a warning, not an error, so a Release -Werror build stays honest.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(usvplan_options INTERFACE -Wno-error=maybe-uninitialized)
  # GCC 12 bug 105329: -Wrestrict false positives in std::string concatenation at -O3.
  target_compile_options(usvplan_options INTERFACE -Wno-error=restrict)
endif()
if(USVPLAN_WERROR)
  target_compile_options(usvplan_options INTERFACE -Werror)
endif()
if(USVPLAN_SANITIZE)
  target_compile_options(usvplan_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(usvplan_options INTERFACE -fsanitize=address,undefined)
endif()
if(USVPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "USVPLAN_FUZZ needs clang (CXX=clang++)")
  endif()
  target_compile_options(usvplan_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(usvplan_options INTERFACE -fsanitize=address,undefined)
endif()

# The library: every module under src/ (one folder per module, see docs/architecture.md).
file(GLOB_RECURSE USVPLAN_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
# Leaves the files matching `regex` out of the list `sources` unless `condition` holds: the
# sources of an optional dependency that is not in (the tests use it too).
function(usvplan_sources_need condition sources regex)
  if(NOT ${condition})
    list(FILTER ${sources} EXCLUDE REGEX "${regex}")
    set(${sources} "${${sources}}" PARENT_SCOPE)
  endif()
endfunction()
usvplan_sources_need(USVPLAN_WITH_OMPL USVPLAN_SOURCES ".*/src/global/ompl_.*\\.cpp$")
usvplan_sources_need(USVPLAN_HAVE_GDAL USVPLAN_SOURCES ".*/src/data/ogr_.*\\.cpp$")
usvplan_sources_need(USVPLAN_HAVE_GMT USVPLAN_SOURCES ".*/src/data/gshhg_.*\\.cpp$")
usvplan_sources_need(USVPLAN_HAVE_GPSD USVPLAN_SOURCES ".*/src/live/gpsd_.*\\.cpp$")
# A shared library (libusvplan.so.MAJOR.MINOR while the major version is 0: every 0.x release may
# change the ABI), so that its private dependencies (yaml-cpp, netCDF, cairo, PROJ, NLopt,
# shapelib, OMPL, GDAL) stay inside it and do not reach the programs that link it.
add_library(usvplan SHARED ${USVPLAN_SOURCES})
add_library(usvplan::usvplan ALIAS usvplan)
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(USVPLAN_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(USVPLAN_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(usvplan PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${USVPLAN_SOVERSION})
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Without it GCC must assume every exported function of a shared library may be interposed
  # and stops inlining them into each other inside the library: the planners' hot loops slow down.
  target_compile_options(usvplan PRIVATE -fno-semantic-interposition)
endif()
# The version header, generated from project(): usvplan/version.hpp in the build tree's include
# folder, installed beside the other public headers.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/usvplan/version.hpp @ONLY)
target_include_directories(usvplan PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(usvplan SYSTEM PRIVATE ${SHAPELIB_INCLUDE_DIR})
target_link_libraries(usvplan
  PUBLIC Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json fmt::fmt Threads::Threads
  PRIVATE yaml-cpp netCDF::netcdf PkgConfig::CAIRO PkgConfig::PROJ PkgConfig::NLOPT PkgConfig::POLYCLIPPING ${SHAPELIB_LIBRARY} pugixml::pugixml
          $<BUILD_INTERFACE:usvplan_options>)

if(USVPLAN_WITH_OMPL)
  pkg_check_modules(OMPL REQUIRED IMPORTED_TARGET ompl)
  # OMPL's pkg-config asks for -std=c++14; we keep C++20 and take only its include dirs and libs.
  target_include_directories(usvplan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(usvplan PRIVATE ompl)
  target_compile_definitions(usvplan PUBLIC USVPLAN_HAVE_OMPL=1)
endif()

if(USVPLAN_HAVE_GDAL)
  target_link_libraries(usvplan PRIVATE GDAL::GDAL)
  target_compile_definitions(usvplan PUBLIC USVPLAN_HAVE_GDAL=1)
endif()

if(USVPLAN_HAVE_GMT)
  target_link_libraries(usvplan PRIVATE GMT::GMT)
  target_compile_definitions(usvplan PUBLIC USVPLAN_HAVE_GMT=1)
endif()

if(USVPLAN_HAVE_GPSD)
  target_link_libraries(usvplan PRIVATE PkgConfig::LIBGPS)
  target_compile_definitions(usvplan PUBLIC USVPLAN_HAVE_GPSD=1)
endif()

# The command-line program.
file(GLOB USVPLAN_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/usvplan/*.cpp)
add_executable(usvplan_cli ${USVPLAN_APP_SOURCES})
set_target_properties(usvplan_cli PROPERTIES OUTPUT_NAME usvplan)
target_link_libraries(usvplan_cli PRIVATE usvplan CLI11::CLI11 usvplan_options)
# Installed programs find the library relative to themselves, so an install into any prefix
# works (the build tree uses CMake's build RPATH).
file(RELATIVE_PATH USVPLAN_BIN_TO_LIB /_/${CMAKE_INSTALL_BINDIR} /_/${CMAKE_INSTALL_LIBDIR})
set_target_properties(usvplan_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${USVPLAN_BIN_TO_LIB}")

if(USVPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(USVPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(USVPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
if(USVPLAN_WITH_PYTHON)
  # Build against Debian's interpreter (its NumPy and pytest come from Debian packages), not
  # whatever python3 comes first on PATH.
  if(EXISTS /usr/bin/python3 AND NOT DEFINED Python3_EXECUTABLE)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 QUIET COMPONENTS Interpreter Development)
  if(Python3_FOUND AND NOT DEFINED PYTHON_EXECUTABLE)
    set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})  # pybind11's own interpreter lookup
  endif()
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(pybind11_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
    add_subdirectory(python)
    message(STATUS "Python module: for ${Python3_EXECUTABLE} ${Python3_VERSION}")
  else()
    message(STATUS "Python module: not built (needs python3-dev and pybind11-dev; scripts/install-deps.sh test)")
  endif()
endif()


# The man page, made at build time from the CLI's own help (`usvplan --help` and each
# subcommand's --help) with help2man (cmake/man.cmake). Built with `all` when help2man is there.
find_program(HELP2MAN_EXECUTABLE help2man)
if(HELP2MAN_EXECUTABLE AND NOT USVPLAN_SANITIZE AND NOT USVPLAN_FUZZ)
  set(USVPLAN_MAN_PAGE ${PROJECT_BINARY_DIR}/man/usvplan.1.gz)
  add_custom_command(OUTPUT ${USVPLAN_MAN_PAGE}
    COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:usvplan_cli> -DHELP2MAN=${HELP2MAN_EXECUTABLE}
            -DOUT=${USVPLAN_MAN_PAGE} -P ${PROJECT_SOURCE_DIR}/cmake/man.cmake
    DEPENDS usvplan_cli ${PROJECT_SOURCE_DIR}/cmake/man.cmake
    COMMENT "Man page usvplan.1 from usvplan --help (help2man)" VERBATIM)
  add_custom_target(usvplan_man ALL DEPENDS ${USVPLAN_MAN_PAGE})
  install(FILES ${USVPLAN_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  if(USVPLAN_BUILD_TESTS)
    # The page has its title and a section for every subcommand (here: the main job's).
    add_test(NAME man_page COMMAND sh -c "zcat '${USVPLAN_MAN_PAGE}' | grep -q '^\\.TH USVPLAN' && zcat '${USVPLAN_MAN_PAGE}' | grep -q '^\\.SS \"usvplan simulate\"'")
    set_tests_properties(man_page PROPERTIES LABELS unit)
  endif()
else()
  message(STATUS "Man page: not built (needs help2man; scripts/install-deps.sh package)")
endif()

# Install and export, so another project can find_package(usvplan CONFIG REQUIRED) and link
# usvplan::usvplan (examples/consumer; docs/install.md).
install(TARGETS usvplan EXPORT usvplanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS usvplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/usvplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/usvplan/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/usvplan)
install(EXPORT usvplanTargets NAMESPACE usvplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/usvplan)
# The scenarios (with the coast demo's data and the encounter set): relative file names inside
# them resolve against each scenario's folder, so the tree is installed as it is.
set(USVPLAN_INSTALL_SCENARIODIR ${CMAKE_INSTALL_DATADIR}/usvplan/scenarios)
install(DIRECTORY scenarios/ DESTINATION ${USVPLAN_INSTALL_SCENARIODIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md" PATTERN "bench-results" EXCLUDE)
install(DIRECTORY docs/img DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/usvplanConfig.cmake.in ${PROJECT_BINARY_DIR}/usvplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/usvplan
  PATH_VARS USVPLAN_INSTALL_SCENARIODIR)
# 0.x: a minor release may break the API, so only the same minor version is compatible.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/usvplanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
else()
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/usvplanConfigVersion.cmake COMPATIBILITY SameMajorVersion)
endif()
install(FILES ${PROJECT_BINARY_DIR}/usvplanConfig.cmake ${PROJECT_BINARY_DIR}/usvplanConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/usvplan)

# The Debian package (`make package`: usvplan_<version>_amd64.deb; docs/install.md). Installed
# under /usr. Its dependencies on shared libraries are computed from what the library, the CLI
# and the Python module link (dpkg-shlibdeps), not kept by hand.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME usvplan)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "Plans and simulates the voyage of an unmanned surface vessel through ocean currents,
islands and moving ships: COC-RRT* and its baselines, DWA with COLREGs, a 3-DOF vessel model and
the simulator of Yu et al.'s three scenes. The package holds the usvplan program, the shared
library with its headers and CMake package (find_package(usvplan)), the Python module for
/usr/bin/python3, the scenarios (/usr/share/usvplan/scenarios) and the documentation.")
set(CPACK_PACKAGE_CONTACT "usvplan maintainers <maintainers@users.noreply.usvplan.example>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
# dpkg-shlibdeps sees shared libraries only. The Python module also needs the interpreter it
# was built for and NumPy, which it imports at run time: those two are named by hand.
if(TARGET usvplan_python)
  math(EXPR _py_next "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${_py_next}), python3-numpy")
endif()
# The headers' own dependencies, for building against the library (find_package(usvplan)).
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libeigen3-dev, libboost-dev, nlohmann-json3-dev, libfmt-dev, cmake, g++, python-cartopy-data, gmt-gshhg-full")
include(CPack)
