urabench_test(test_planners
  SOURCES indexed_heap_test.cpp index_divider_test.cpp grid_workspace_test.cpp ordered_key_test.cpp ara_workspace_test.cpp ara_star_test.cpp astar_test.cpp registry_test.cpp urastar_test.cpp rrtstar_test.cpp rrtstar_authors_test.cpp urastar_authors_test.cpp
  DEPS urabench::planners urabench::analysis)
urabench_test(test_queues SOURCES queue_test.cpp DEPS urabench::planners)
