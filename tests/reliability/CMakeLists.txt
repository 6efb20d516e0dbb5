# Reliability: every bad input of docs/reliability.md gives its message, a run survives bad cases,
# SIGKILL and --resume lose and duplicate nothing, and runs respect memory and time limits.
find_package(ZLIB REQUIRED)  # hand-made PNG files
urabench_test(test_reliability
  SOURCES bad_maps_test.cpp bad_problems_test.cpp bad_configs_test.cpp case_isolation_test.cpp
          crash_resume_test.cpp limits_test.cpp bad_params_test.cpp images_frames_test.cpp
          records_test.cpp bad_inputs_test.cpp
  DEPS urabench::core urabench::datasets urabench::analysis urabench::harness ZLIB::ZLIB)
add_dependencies(test_reliability urabench)
target_compile_definitions(test_reliability PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")
