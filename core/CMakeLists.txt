urabench_library(core
  SOURCES src/grid.cpp src/npy.cpp src/map_io.cpp src/file_write.cpp
  DEPS opencv_core opencv_imgproc opencv_imgcodecs fmt::fmt)
target_include_directories(urabench_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
