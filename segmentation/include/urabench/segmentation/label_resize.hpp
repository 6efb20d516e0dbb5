#pragma once
// Resizing of labels and no-data masks (0/1 CV_8U) beside an image resized with INTER_AREA or
// INTER_LINEAR.
#include <opencv2/core.hpp>

namespace urabench::segmentation {

// Nearest-neighbour resize with pixel centres aligned: destination pixel x samples source pixel
// floor((x + 0.5) * src / dst), as INTER_AREA and INTER_LINEAR place it, and as PIL, scikit-image
// and MATLAB do. OpenCV's INTER_NEAREST samples floor(x * src / dst) instead, which shifts the
// label towards the origin against the image: by 0.4 px on average for a 1500 px MRD label at
// 600 px and 0.5 px at 1024 px, enough to cost 1.4-1.8 points of test IoU on roads a few pixels
// wide (docs/segmentation.md, "Labels aligned with their images").
cv::Mat resize_label(const cv::Mat& label, cv::Size size);

}  // namespace urabench::segmentation
