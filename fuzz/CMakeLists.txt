# libFuzzer targets (clang only): configure with CXX=clang++ -DUSVPLAN_FUZZ=ON; scripts/fuzz.sh does it.
file(GLOB USVPLAN_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${USVPLAN_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE usvplan usvplan_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
