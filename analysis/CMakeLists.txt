urabench_library(analysis
  SOURCES src/metrics.cpp src/overlay.cpp src/record.cpp src/tables.cpp src/paper_values.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json fmt::fmt)
