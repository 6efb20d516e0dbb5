// register_model_probability_source(), apart from the source itself: the LibTorch module links
// model_source.cpp but not the registry, which stays in the host (harness/src/main.cpp).
#include "urabench/datasets/probability_source.hpp"
#include "urabench/segmentation/model_source.hpp"

namespace urabench::segmentation {

void register_model_probability_source() {
  datasets::register_probability_source("model", make_model_probability_source);
}

}  // namespace urabench::segmentation
