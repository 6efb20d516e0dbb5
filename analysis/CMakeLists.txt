urabench_library(analysis
  SOURCES src/metrics.cpp src/overlay.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json fmt::fmt)
