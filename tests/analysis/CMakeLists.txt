urabench_test(test_analysis
  SOURCES metrics_test.cpp
  DEPS urabench::analysis)
