urabench_library(harness
  SOURCES src/cli_parse.cpp src/planning_input.cpp src/experiment.cpp src/record_writer.cpp src/progress.cpp
          src/manifest.cpp src/run_directory.cpp src/experiment_identity.cpp src/movingai_cases.cpp src/case_runners.cpp src/replanner_cases.cpp src/runner.cpp src/merge.cpp src/map_scores.cpp src/sweep.cpp
          src/case_replay.cpp src/run_figures.cpp
          src/commands/plan_command.cpp src/commands/run_command.cpp
          src/commands/synth_command.cpp src/commands/problems_command.cpp
          src/commands/figures_command.cpp
          src/commands/compare_command.cpp
          src/commands/merge_command.cpp src/commands/planners_command.cpp
  DEPS urabench::core urabench::planners urabench::replanning urabench::analysis urabench::datasets CLI11::CLI11 nlohmann_json::nlohmann_json
       fmt::fmt TBB::tbb tomlplusplus::tomlplusplus)
target_compile_definitions(urabench_harness PRIVATE URABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(urabench src/main.cpp)
target_link_libraries(urabench PRIVATE urabench::harness urabench::warnings)
target_include_directories(urabench PRIVATE src)
# The modules it may load (cmake/Modules.cmake) are built with it, beside it; none is linked.
add_dependencies(urabench urabench_modules)
if(TARGET urabench_segmentation)
  # LibTorch: `segment` and the `model` source, in a module loaded on demand (src/modules/torch_module.hpp).
  urabench_module(urabench_torch_module
    SOURCES src/modules/torch_module.cpp src/commands/segment_command.cpp src/cli_parse.cpp
    DEPS urabench::segmentation urabench::datasets urabench::core CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
  target_include_directories(urabench_torch_module PRIVATE include)
  target_compile_definitions(urabench PRIVATE URABENCH_HAVE_TORCH)
endif()
