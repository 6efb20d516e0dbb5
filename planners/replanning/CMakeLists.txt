urabench_library(replanning
  SOURCES src/belief.cpp src/ray_cast_sensor.cpp src/edge_costs.cpp src/replan_heuristic.cpp src/dstar_lite_core.cpp
          src/simulate.cpp src/dstar_lite.cpp src/rra_star.cpp src/ura_tree.cpp src/urd_star.cpp
          src/registry.cpp
  DEPS urabench::planners nlohmann_json::nlohmann_json fmt::fmt)
