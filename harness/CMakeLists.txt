urabench_library(harness
  SOURCES src/cli_parse.cpp src/planning_input.cpp src/commands/plan_command.cpp
  DEPS urabench::core urabench::planners urabench::analysis CLI11::CLI11 nlohmann_json::nlohmann_json
       fmt::fmt TBB::tbb opencv_imgcodecs)
add_executable(urabench src/main.cpp)
target_link_libraries(urabench PRIVATE urabench::harness urabench::warnings)
