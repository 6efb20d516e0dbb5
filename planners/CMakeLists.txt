urabench_library(planners
  SOURCES src/search_support.cpp src/astar.cpp src/urastar.cpp src/rrtstar.cpp src/registry.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json fmt::fmt)

# OMPL's RRTstar as a baseline, when OMPL was found (its headers are SYSTEM: their warnings are not ours).
if(URABENCH_WITH_OMPL AND OMPL_FOUND)
  target_sources(urabench_planners PRIVATE src/ompl_rrtstar.cpp)
  target_include_directories(urabench_planners SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  # Only libompl itself: OMPL_LIBRARIES also names Boost .so links that Debian's runtime packages lack,
  # and libompl.so already records its own dependencies.
  list(GET OMPL_LIBRARIES 0 URABENCH_OMPL_LIBRARY)
  target_link_libraries(urabench_planners PRIVATE ${URABENCH_OMPL_LIBRARY})
  target_compile_definitions(urabench_planners PUBLIC URABENCH_HAVE_OMPL)
endif()

# The simulated robot and the replanners (RRA*, D* Lite, URD*) are their own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/replanning/CMakeLists.txt)
  add_subdirectory(replanning)
endif()
