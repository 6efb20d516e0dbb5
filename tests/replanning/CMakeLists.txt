urabench_test(test_replanning
  SOURCES sensor_test.cpp dstar_lite_test.cpp replanner_oracle_test.cpp replanner_cases_test.cpp registry_test.cpp bounded_reexpansion_test.cpp authors_mode_test.cpp
  DEPS urabench::replanning urabench::analysis)
# Its own binary: it replaces the global operator new to count allocations.
urabench_test(test_replanning_allocations SOURCES allocation_test.cpp DEPS urabench::replanning urabench::analysis)
