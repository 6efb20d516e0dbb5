urabench_test(test_datasets
  SOURCES shared_data.cpp listing_test.cpp synthetic_test.cpp problems_csv_test.cpp problem_generator_test.cpp movingai_test.cpp
          authors_points_test.cpp keypoints_test.cpp probability_source_test.cpp committed_problems_test.cpp
  DEPS urabench::datasets urabench::core)
