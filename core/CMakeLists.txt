urabench_library(core
  SOURCES src/grid.cpp src/npy.cpp src/map_io.cpp src/input_file.cpp src/image_file.cpp
  DEPS opencv_core opencv_imgproc opencv_imgcodecs fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE_DEPS JPEG::JPEG)
target_include_directories(urabench_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
