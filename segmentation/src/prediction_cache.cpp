// Prediction cache; see prediction_cache.hpp. Entries are .npy files named by the key.
#include "urabench/segmentation/prediction_cache.hpp"

#include <fmt/format.h>

#include <array>
#include <atomic>
#include <fstream>

#include <unistd.h>

#include "urabench/core/error.hpp"
#include "urabench/core/fnv1a.hpp"
#include "urabench/core/map_io.hpp"
#include "urabench/core/npy.hpp"

namespace urabench::segmentation {

std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(fmt::format("{}: cannot read", file.string()));
  std::uint64_t h = core::kFnv1aOffsetBasis;
  std::array<char, 1 << 16> buf;
  while (in) {
    in.read(buf.data(), buf.size());
    h = core::fnv1a(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())), h);
  }
  return fmt::format("{:016x}", h);
}

std::string tiling_key(const TilingOptions& t) {
  // Without flips (or transposes) the key is what it was before they existed, so older caches still hit.
  return fmt::format("tile={},overlap={}{}{}", t.tile, t.overlap, t.flips ? ",flips" : "",
                     t.flips && t.transposes ? ",transposes" : "");
}

std::string PredictionCache::key(const std::string& model_hash, const std::string& image_hash,
                                 const std::string& options) {
  const std::string all = model_hash + "|" + image_hash + "|" + options;
  return fmt::format("{:016x}", core::fnv1a(all));
}

std::optional<core::ProbabilityGrid> PredictionCache::find(const std::string& key) const {
  const auto file = dir_ / (key + ".npy");
  if (!std::filesystem::is_regular_file(file)) return std::nullopt;
  try {
    return core::load_probability_map(file);
  } catch (const core::InputError&) {
    return std::nullopt;  // a damaged entry is recomputed
  }
}

void PredictionCache::store(const std::string& key, const core::ProbabilityGrid& probability) const {
  std::filesystem::create_directories(dir_);
  // Write then rename, so an interrupted run never leaves a half-written entry behind. The temporary
  // name is the writer's own (host, pid, a per-process serial): array tasks sharing a cache folder on
  // a cluster file system, or two threads, may store the same key at once, and each rename then
  // installs a complete file.
  static std::atomic<unsigned> serial{0};
  std::array<char, 256> host{};
  ::gethostname(host.data(), host.size() - 1);
  const auto tmp = dir_ / fmt::format("{}.npy.tmp.{}.{}.{}", key, host.data(), ::getpid(), serial.fetch_add(1));
  core::write_npy(tmp, probability);
  std::filesystem::rename(tmp, dir_ / (key + ".npy"));
}

}  // namespace urabench::segmentation
