// data_root(): where the datasets are, in the order option, $URABENCH_DATA, ../shared/datasets.
#include <fmt/format.h>

#include <cstdlib>

#include "urabench/core/error.hpp"
#include "urabench/datasets/dataset.hpp"

namespace urabench::datasets {

namespace fs = std::filesystem;

std::optional<fs::path> data_root(const std::optional<fs::path>& override) {
  if (override) {
    if (!fs::is_directory(*override)) {
      throw core::InputError(fmt::format("data root '{}': no such directory", override->string()));
    }
    return *override;
  }
  if (const char* env = std::getenv("URABENCH_DATA"); env != nullptr && *env != '\0') {
    if (!fs::is_directory(env)) {
      throw core::InputError(fmt::format("URABENCH_DATA='{}': no such directory", env));
    }
    return fs::path(env);
  }
  std::error_code ec;
  const fs::path relative = fs::current_path(ec) / ".." / "shared" / "datasets";
  if (!ec && fs::is_directory(relative)) return fs::weakly_canonical(relative);
#ifdef URABENCH_SOURCE_DATA_ROOT
  if (fs::is_directory(URABENCH_SOURCE_DATA_ROOT)) return fs::weakly_canonical(URABENCH_SOURCE_DATA_ROOT);
#endif
  return std::nullopt;
}

std::vector<std::string> known_datasets() { return {"aerial-offroad", "deepglobe", "mrd", "rural-roads", "synthetic"}; }

}  // namespace urabench::datasets
