include(GoogleTest)

# urabench_test(NAME SOURCES... [DEPS ...]): one GoogleTest binary, its tests discovered by CTest.
function(urabench_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${ARG_DEPS} urabench::warnings)
  target_compile_definitions(${name} PRIVATE
    URABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    URABENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

urabench_test(test_core
  SOURCES core/grid_test.cpp core/bresenham_test.cpp core/npy_test.cpp core/map_io_test.cpp
  DEPS urabench::core)
urabench_test(test_planners
  SOURCES planners/indexed_heap_test.cpp planners/astar_test.cpp planners/registry_test.cpp
  DEPS urabench::planners urabench::analysis)
urabench_test(test_analysis
  SOURCES analysis/metrics_test.cpp
  DEPS urabench::analysis)
urabench_test(test_cli
  SOURCES harness/plan_command_test.cpp
  DEPS urabench::core urabench::planners)
add_dependencies(test_cli urabench)
target_compile_definitions(test_cli PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")
