include(GoogleTest)
set(URABENCH_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# urabench_test(NAME SOURCES... [DEPS ...]): one GoogleTest binary, its tests discovered by CTest.
function(urabench_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${URABENCH_TESTS_DIR})
  # opencv_imgcodecs: tests write and read their fixtures with OpenCV directly (the libraries load it
  # through the image-codec module); urabench_modules: the modules the code under test may load.
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${ARG_DEPS} opencv_imgcodecs urabench::warnings)
  add_dependencies(${name} urabench_modules)
  target_compile_definitions(${name} PRIVATE
    URABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    URABENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

# One folder per area, mirroring the source tree; each has its own CMakeLists.txt.
foreach(area core planners replanning analysis datasets harness segmentation reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
