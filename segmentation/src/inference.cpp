// Inference: whole-image or overlapping-tile prediction with linear blending of the overlaps, so
// images larger than the network input (MRD's 1500 px tiles) come out without seams.
#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "model_impl.hpp"
#include "urabench/core/error.hpp"
#include "urabench/segmentation/rgb_image.hpp"

namespace urabench::segmentation {
namespace detail {
namespace {

// ImageNet statistics, RGB order.
constexpr float kMean[3] = {0.485f, 0.456f, 0.406f};
constexpr float kStd[3] = {0.229f, 0.224f, 0.225f};
constexpr int kEncoderStride = 32;

int round_up(int v, int m) { return (v + m - 1) / m * m; }

cv::Mat pad_to(const cv::Mat& rgb, int width, int height) {
  if (rgb.cols == width && rgb.rows == height) return rgb;
  cv::Mat out;
  // Reflection keeps the padding looking like imagery; falls back to replication for tiny images.
  const bool reflect = width - rgb.cols < rgb.cols && height - rgb.rows < rgb.rows;
  cv::copyMakeBorder(rgb, out, 0, height - rgb.rows, 0, width - rgb.cols,
                     reflect ? cv::BORDER_REFLECT_101 : cv::BORDER_REPLICATE);
  return out;
}

// Tile origins along one axis: every `stride`, the last one flush with the end.
std::vector<int> tile_origins(int length, int tile, int stride) {
  std::vector<int> o;
  for (int p = 0;; p += stride) {
    if (p + tile >= length) {
      o.push_back(length - tile);
      break;
    }
    o.push_back(p);
  }
  return o;
}

// Blending weight along one tile axis: a linear ramp over the overlap at both ends; never zero, so
// pixels covered by a single tile (at the image border) keep their value after normalisation.
std::vector<float> ramp(int tile, int overlap) {
  std::vector<float> w(static_cast<std::size_t>(tile), 1.0f);
  if (overlap <= 0) return w;
  for (int i = 0; i < tile; ++i) {
    const float edge = static_cast<float>(std::min(i, tile - 1 - i)) + 0.5f;
    w[static_cast<std::size_t>(i)] = std::clamp(edge / static_cast<float>(overlap), 1e-3f, 1.0f);
  }
  return w;
}

cv::Mat to_mat(const torch::Tensor& probability_hw) {
  const torch::Tensor cpu = probability_hw.to(torch::kCPU, torch::kFloat32).contiguous();
  cv::Mat m(static_cast<int>(cpu.size(0)), static_cast<int>(cpu.size(1)), CV_32F);
  std::memcpy(m.data, cpu.data_ptr<float>(), sizeof(float) * static_cast<std::size_t>(cpu.numel()));
  return m;
}

// P(traversable) of a batch, (N, H, W); with `flips`, the mean over the four mirror images, and
// with `transposes` as well over the four of the transposed batch.
torch::Tensor batch_probability(SegmentationNetwork& net, const torch::Tensor& batch, bool flips,
                                bool transposes = false) {
  if (!flips) return traversable_probability(net, batch);
  // Counted from the end, W is -1 and H is -2 in both the (N, 3, H, W) input and the (N, H, W) output.
  const auto mirrored_mean = [&](const torch::Tensor& input) {
    torch::Tensor sum = traversable_probability(net, input);
    for (const std::vector<int64_t>& dims : {std::vector<int64_t>{-1}, {-2}, {-2, -1}}) {
      sum += traversable_probability(net, input.flip(dims)).flip(dims);
    }
    return sum / 4.0;
  };
  if (!transposes) return mirrored_mean(batch);
  return (mirrored_mean(batch) + mirrored_mean(batch.transpose(-2, -1).contiguous()).transpose(-2, -1)) / 2.0;
}

cv::Mat predict_padded(SegmentationModel::Impl& impl, const cv::Mat& rgb, bool flips, bool transposes) {
  const cv::Mat padded = pad_to(rgb, round_up(rgb.cols, kEncoderStride), round_up(rgb.rows, kEncoderStride));
  const torch::Tensor p = batch_probability(*impl.net, to_input_batch({padded}, impl.device), flips, transposes);
  return to_mat(p[0])(cv::Rect(0, 0, rgb.cols, rgb.rows)).clone();
}

cv::Mat predict_tiles(SegmentationModel::Impl& impl, const cv::Mat& rgb, const TilingOptions& tiling) {
  const int tile = impl.config.input_size;
  const int overlap = std::clamp(tiling.overlap < 0 ? tile / 4 : tiling.overlap, 0, tile / 2);
  const cv::Mat image = pad_to(rgb, std::max(rgb.cols, tile), std::max(rgb.rows, tile));
  const std::vector<int> xs = tile_origins(image.cols, tile, tile - overlap);
  const std::vector<int> ys = tile_origins(image.rows, tile, tile - overlap);
  const std::vector<float> w1 = ramp(tile, overlap);
  cv::Mat weight(tile, tile, CV_32F);
  for (int y = 0; y < tile; ++y) {
    for (int x = 0; x < tile; ++x) weight.at<float>(y, x) = w1[static_cast<std::size_t>(y)] * w1[static_cast<std::size_t>(x)];
  }
  cv::Mat sum = cv::Mat::zeros(image.size(), CV_32F), weights = cv::Mat::zeros(image.size(), CV_32F);
  std::vector<cv::Rect> rects;
  for (int y : ys) {
    for (int x : xs) rects.emplace_back(x, y, tile, tile);
  }
  const std::size_t batch = static_cast<std::size_t>(std::max(1, tiling.batch));
  for (std::size_t first = 0; first < rects.size(); first += batch) {
    const std::size_t last = std::min(rects.size(), first + batch);
    std::vector<cv::Mat> crops;
    for (std::size_t i = first; i < last; ++i) crops.push_back(image(rects[i]));
    const torch::Tensor p =
        batch_probability(*impl.net, to_input_batch(crops, impl.device), tiling.flips, tiling.transposes);
    for (std::size_t i = first; i < last; ++i) {
      const cv::Mat tile_p = to_mat(p[static_cast<int64_t>(i - first)]);
      sum(rects[i]) += tile_p.mul(weight);
      weights(rects[i]) += weight;
    }
  }
  cv::Mat out;
  cv::divide(sum, weights, out);
  return out(cv::Rect(0, 0, rgb.cols, rgb.rows)).clone();
}

}  // namespace

torch::Tensor to_input_batch(const std::vector<cv::Mat>& rgb, const torch::Device& device) {
  std::vector<torch::Tensor> items;
  for (const cv::Mat& m : rgb) {
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    torch::Tensor t = torch::from_blob(c.data, {c.rows, c.cols, 3}, torch::kUInt8).to(torch::kFloat32).div_(255.0);
    items.push_back(t.permute({2, 0, 1}).clone());
  }
  const torch::Tensor mean = torch::tensor({kMean[0], kMean[1], kMean[2]}).view({1, 3, 1, 1});
  const torch::Tensor stdev = torch::tensor({kStd[0], kStd[1], kStd[2]}).view({1, 3, 1, 1});
  return ((torch::stack(items) - mean) / stdev).to(device);
}

torch::Tensor traversable_probability(SegmentationNetwork& net, const torch::Tensor& batch) {
  return torch::softmax(net.forward(batch), 1).select(1, kTraversableClass);
}

}  // namespace detail

core::ProbabilityGrid SegmentationModel::predict(const cv::Mat& rgb, const TilingOptions& tiling) const {
  require_rgb(rgb, "predict");
  require_predictable_size(rgb.cols, rgb.rows, "predict");
  const ModelConfig& c = impl_->config;
  cv::Mat work = rgb;
  const int longer = std::max(rgb.cols, rgb.rows);
  if (c.image_size > 0 && longer != c.image_size) {
    // The network was trained at image_size; predict at that scale, then back to the image's size.
    const double s = static_cast<double>(c.image_size) / longer;
    const cv::Size size(std::max(1, static_cast<int>(std::lround(rgb.cols * s))),
                        std::max(1, static_cast<int>(std::lround(rgb.rows * s))));
    cv::resize(rgb, work, size, 0, 0, s < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  }
  const std::lock_guard<std::mutex> lock(impl_->predict_mutex);
  torch::NoGradGuard no_grad;
  impl_->net->eval();
  const bool whole = !tiling.tile || (work.cols <= c.input_size && work.rows <= c.input_size);
  cv::Mat p = whole ? detail::predict_padded(*impl_, work, tiling.flips, tiling.transposes)
                    : detail::predict_tiles(*impl_, work, tiling);
  if (p.size() != rgb.size()) cv::resize(p, p, rgb.size(), 0, 0, cv::INTER_LINEAR);
  core::ProbabilityGrid grid(rgb.cols, rgb.rows);
  for (int y = 0; y < p.rows; ++y) {
    const float* row = p.ptr<float>(y);
    for (int x = 0; x < p.cols; ++x) grid[{x, y}] = std::clamp(row[x], 0.0f, 1.0f);
  }
  return grid;
}

}  // namespace urabench::segmentation
