urabench_library(core
  SOURCES src/grid.cpp src/npy.cpp src/map_io.cpp src/module.cpp src/image_codecs.cpp src/file_write.cpp
          src/input_file.cpp src/image_file.cpp src/json_file.cpp src/csv_file.cpp src/png_file.cpp
  DEPS opencv_core opencv_imgproc fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE_DEPS ${CMAKE_DL_LIBS} JPEG::JPEG PNG::PNG)
target_include_directories(urabench_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
urabench_position_independent(urabench_core)
set_source_files_properties(src/module.cpp PROPERTIES COMPILE_DEFINITIONS
  "URABENCH_MODULE_ABI=\"${URABENCH_MODULE_ABI}\";URABENCH_BUILD_MODULE_DIR=\"${URABENCH_MODULE_OUTPUT_DIR}\"")

# OpenCV's imgcodecs is loaded on the first image read or write only (image_codecs.hpp): every
# program that links urabench::core may need the module at run time, so core depends on it.
urabench_module(urabench_imgcodecs_module SOURCES src/imgcodecs_module.cpp DEPS opencv_core opencv_imgcodecs)
target_include_directories(urabench_imgcodecs_module PRIVATE include)
target_include_directories(urabench_imgcodecs_module SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(urabench_core urabench_imgcodecs_module)
