urabench_test(test_cli
  SOURCES plan_command_test.cpp
  DEPS urabench::core urabench::planners)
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
  SOURCES experiments_test.cpp
  DEPS urabench::harness)
target_compile_definitions(test_experiments PRIVATE URABENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

urabench_test(test_merge
  SOURCES merge_test.cpp
  DEPS urabench::analysis)
add_dependencies(test_merge urabench)
target_compile_definitions(test_merge PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")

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
