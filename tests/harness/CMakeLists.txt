urabench_test(test_cli
  SOURCES plan_command_test.cpp planners_command_test.cpp
  DEPS urabench::core urabench::planners urabench::replanning)
add_dependencies(test_cli urabench)
target_compile_definitions(test_cli PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")

urabench_test(test_run
  SOURCES run_test.cpp movingai_run_test.cpp
  DEPS urabench::analysis urabench::datasets)
add_dependencies(test_run urabench)
target_compile_definitions(test_run PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")

urabench_test(test_datasets_cli
  SOURCES datasets_cli_test.cpp
  DEPS urabench::datasets urabench::core)
add_dependencies(test_datasets_cli urabench)
target_compile_definitions(test_datasets_cli PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")

urabench_test(test_experiments
  SOURCES experiments_test.cpp sweep_test.cpp
  DEPS urabench::harness)
target_compile_definitions(test_experiments PRIVATE URABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The catalogue's registration API, with a toy planner registered by the test (in process).
urabench_test(test_catalogue
  SOURCES catalogue_test.cpp
  DEPS urabench::harness urabench::analysis)
target_compile_definitions(test_catalogue PRIVATE URABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

urabench_test(test_merge
  SOURCES merge_test.cpp
  DEPS urabench::analysis)
add_dependencies(test_merge urabench)
target_compile_definitions(test_merge PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")

# The executable links neither LibTorch nor OMPL (nor OpenCV's imgcodecs); what needs them works
# through the modules, and a missing module is a clear error (cmake/Modules.cmake).
urabench_test(test_startup
  SOURCES startup_test.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json)
add_dependencies(test_startup urabench)
target_compile_definitions(test_startup PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>"
  URABENCH_IMGCODECS_MODULE="$<TARGET_FILE:urabench_imgcodecs_module>")
foreach(module torch ompl)
  if(TARGET urabench_${module}_module)
    string(TOUPPER ${module} upper)
    target_compile_definitions(test_startup PRIVATE URABENCH_${upper}_MODULE="$<TARGET_FILE:urabench_${module}_module>")
  endif()
endforeach()

urabench_test(test_run_dir
  SOURCES run_directory_test.cpp
  DEPS urabench::analysis urabench::planners urabench::replanning)
add_dependencies(test_run_dir urabench)
target_compile_definitions(test_run_dir PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")

# The soak test (issue 20): concurrent runs, a SIGKILL storm and a full disk; a few tens of seconds.
urabench_test(test_soak
  SOURCES soak_test.cpp
  DEPS urabench::analysis)
add_dependencies(test_soak urabench)
target_compile_definitions(test_soak PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")

# CaseReplay (the replay behind `urabench figures`) against a run made in process.
urabench_test(test_case_replay
  SOURCES case_replay_test.cpp
  DEPS urabench::harness urabench::analysis)
target_compile_definitions(test_case_replay PRIVATE URABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
