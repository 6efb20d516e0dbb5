urabench_test(test_cli
  SOURCES plan_command_test.cpp
  DEPS urabench::core urabench::planners)
add_dependencies(test_cli urabench)
target_compile_definitions(test_cli PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")
