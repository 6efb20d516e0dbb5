urabench_test(test_analysis
  SOURCES metrics_test.cpp tables_test.cpp
  DEPS urabench::analysis)
