# Segmentation tests exist only in builds with LibTorch.
if(NOT TARGET urabench_segmentation)
  return()
endif()
urabench_test(test_segmentation
  SOURCES label_resize_test.cpp metrics_test.cpp model_test.cpp model_file_tensors_test.cpp training_test.cpp data_test.cpp model_source_test.cpp
    synthetic_scene.hpp
  # LibTorch for model_file_tensors_test.cpp, which writes foreign model files with its archive API.
  DEPS urabench::segmentation urabench::datasets urabench::core torch)
if(TARGET urabench)
  urabench_test(test_segment_command
    SOURCES segment_command_test.cpp synthetic_scene.hpp
    DEPS urabench::segmentation urabench::core)
  add_dependencies(test_segment_command urabench)
  target_compile_definitions(test_segment_command PRIVATE URABENCH_EXE="$<TARGET_FILE:urabench>")
endif()
