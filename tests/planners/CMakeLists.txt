urabench_test(test_planners
  SOURCES indexed_heap_test.cpp astar_test.cpp registry_test.cpp
  DEPS urabench::planners urabench::analysis)
