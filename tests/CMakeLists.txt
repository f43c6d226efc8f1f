find_package(GTest REQUIRED)
include(GoogleTest)
# One test file per module (test_<module>.cpp); all link into one binary so adding a test is adding a file.
file(GLOB USVPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The S-57 tests write their charts with GDAL's S57 driver: built only when GDAL is in.
usvplan_sources_need(USVPLAN_HAVE_GDAL USVPLAN_TEST_SOURCES ".*/test_ogr_.*\\.cpp$")
# The gpsd tests talk to gpsd through the libgps client: built only when libgps is in.
usvplan_sources_need(USVPLAN_HAVE_GPSD USVPLAN_TEST_SOURCES ".*/test_live_gpsd.*\\.cpp$")
add_executable(usvplan_tests ${USVPLAN_TEST_SOURCES})
target_link_libraries(usvplan_tests PRIVATE usvplan GTest::gtest_main usvplan_options)
# The reader tests write their own Shapefiles with shapelib: libusvplan is shared and keeps its
# dependencies private, so the tests link what they call themselves.
target_include_directories(usvplan_tests SYSTEM PRIVATE ${SHAPELIB_INCLUDE_DIR})
target_link_libraries(usvplan_tests PRIVATE ${SHAPELIB_LIBRARY})
# The route tests parse the written GPX/KML back with pugixml.
target_link_libraries(usvplan_tests PRIVATE pugixml::pugixml)
if(USVPLAN_HAVE_GDAL)
  target_link_libraries(usvplan_tests PRIVATE GDAL::GDAL)
endif()
target_compile_definitions(usvplan_tests PRIVATE
  USVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  USVPLAN_CLI="$<TARGET_FILE:usvplan_cli>")
add_dependencies(usvplan_tests usvplan_cli)
# Suites named Long* (whole-scene figures, many seeds) get the label `long`: `make test` and CI
# leave them out (ctest -LE long); `ctest -L long` runs them.
gtest_discover_tests(usvplan_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-Long*" PROPERTIES LABELS unit)
gtest_discover_tests(usvplan_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "Long*" PROPERTIES LABELS long TIMEOUT 3600)
# No include runs against the layering (docs/architecture.md, "Layers"): scripts/check-layers.py.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(layering PROPERTIES LABELS unit)
endif()
