urabench_library(planners
  SOURCES src/search_support.cpp src/astar.cpp src/registry.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json fmt::fmt)

# The simulated robot and the replanners (RRA*, D* Lite, URD*) are their own library.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/replanning/CMakeLists.txt)
  add_subdirectory(replanning)
endif()
