# A project outside usvplan's build that uses the installed package, as any other program would:
#
#   cmake --install build --prefix /tmp/usvplan            (or the Debian package, prefix /usr)
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=/tmp/usvplan
#   cmake --build /tmp/consumer && /tmp/consumer/plan_scene1
#
# It loads the installed scene 1, plans it with A* and prints the sailing time. CI (.ci/run)
# builds and runs it against a temporary prefix.
cmake_minimum_required(VERSION 3.25)
project(usvplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(usvplan CONFIG REQUIRED)
message(STATUS "usvplan ${usvplan_VERSION} from ${usvplan_DIR}; scenarios in ${usvplan_SCENARIO_DIR}")

add_executable(plan_scene1 plan_scene1.cpp)
target_link_libraries(plan_scene1 PRIVATE usvplan::usvplan)
target_compile_definitions(plan_scene1 PRIVATE USVPLAN_SCENARIO_DIR="${usvplan_SCENARIO_DIR}")
