urabench_test(test_core
  SOURCES grid_test.cpp bresenham_test.cpp npy_test.cpp map_io_test.cpp fnv1a_test.cpp strict_readers_test.cpp
          png_file_test.cpp neighbourhood_test.cpp
  DEPS urabench::core PNG::PNG)
