urabench_library(planners
  SOURCES src/search_support.cpp src/astar.cpp src/urastar.cpp src/rrtstar.cpp src/registry.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json fmt::fmt)
urabench_position_independent(urabench_planners)

# OMPL's RRTstar as a baseline, when OMPL was found: a module (urabench_ompl_module.so) that the
# registry loads on the first request for `ompl-rrtstar`, so only those processes load libompl.
# Its headers are SYSTEM: their warnings are not ours.
if(URABENCH_WITH_OMPL AND OMPL_FOUND)
  urabench_module(urabench_ompl_module
    SOURCES src/ompl_module.cpp src/ompl_rrtstar.cpp
    DEPS urabench::planners urabench::core nlohmann_json::nlohmann_json fmt::fmt)
  target_include_directories(urabench_ompl_module SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # Only libompl itself: OMPL_LIBRARIES also names Boost .so links that Debian's runtime packages lack,
  # and libompl.so already records its own dependencies.
  list(GET OMPL_LIBRARIES 0 URABENCH_OMPL_LIBRARY)
  target_link_libraries(urabench_ompl_module PRIVATE ${URABENCH_OMPL_LIBRARY})
  target_compile_definitions(urabench_planners PUBLIC URABENCH_HAVE_OMPL)
endif()

# The simulated robot and the replanners (RRA*, D* Lite, URD*) are their own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/replanning/CMakeLists.txt)
  add_subdirectory(replanning)
endif()
