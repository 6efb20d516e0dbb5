urabench_library(planners
  SOURCES src/search_support.cpp src/astar.cpp src/registry.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json fmt::fmt)
