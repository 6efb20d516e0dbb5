# urabench::segmentation: U-Net / DeepLabV3+ on ResNet encoders in LibTorch (URA* paper, Section III-A).
# LibTorch stays inside this folder: the public headers do not include it.
# Torch's imported targets must be visible where urabench::segmentation is linked (harness, tests).
set(CMAKE_FIND_PACKAGE_TARGETS_GLOBAL ON)
find_package(Torch QUIET)
if(NOT Torch_FOUND AND NOT TORCH_FOUND)
  message(STATUS "LibTorch not found: building without segmentation")
  return()
endif()

urabench_library(segmentation
  SOURCES
    src/model_config.cpp src/rgb_image.cpp src/mrd_split.cpp src/label_resize.cpp src/augmentation.cpp src/metrics.cpp src/road_label_check.cpp
    src/segmentation_table.cpp src/ensemble.cpp src/prediction_cache.cpp src/model_source.cpp src/model_source_registration.cpp src/training_config.cpp src/batch_prediction.cpp
    # The translation units that include LibTorch:
    src/resnet_encoder.cpp src/unet.cpp src/plain_unet.cpp src/plain_encoder.cpp src/deeplabv3plus.cpp src/segmentation_model.cpp
    src/encoder_weights.cpp src/inference.cpp src/training.cpp
  DEPS urabench::core urabench::datasets opencv_core opencv_imgproc fmt::fmt
  # Private: the public headers do not include LibTorch, so its flags stay inside this folder.
  PRIVATE_DEPS ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
urabench_position_independent(urabench_segmentation)  # linked into the LibTorch module
