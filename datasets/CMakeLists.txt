urabench_library(datasets
  SOURCES src/data_root.cpp src/layouts.cpp src/scene.cpp src/synthetic.cpp src/components.cpp
          src/problems_csv.cpp src/problem_generator.cpp src/authors_points.cpp src/keypoints.cpp
          src/probability_source.cpp src/simulated_source.cpp src/movingai.cpp
  DEPS urabench::core nlohmann_json::nlohmann_json fmt::fmt opencv_core opencv_imgproc)
# The shared data samples beside the checkout, the last place data_root() looks.
target_compile_definitions(urabench_datasets PRIVATE
  URABENCH_SOURCE_DATA_ROOT="${PROJECT_SOURCE_DIR}/../shared/datasets")
urabench_position_independent(urabench_datasets)  # linked into the LibTorch module too
