#include "urabench/analysis/record_schema.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "urabench/core/error.hpp"

namespace urabench::analysis {
namespace {

constexpr double kCount = static_cast<double>(std::numeric_limits<std::uint64_t>::max());
// No path on the largest grid urabench plans (65536 cells a side for MovingAI maps, 1e8 RRT*
// iterations, 1e8 robot moves) is longer than this many cells: a larger value is corrupt.
constexpr double kMaxLength = 1e13;
constexpr double kMaxSeconds = 1e9;  // as --time-budget
// normalized length = length / straight-line distance >= 1; the sum of a straight path's steps
// can round a few ulps below it.
constexpr double kMinNormalized = 1.0 - 1e-9;

bool has_bucket(const Record& r) { return r.bucket.has_value(); }
bool has_optimum(const Record& r) { return r.optimal_length.has_value(); }
bool has_optimality_failure(const Record& r) { return !r.optimality_failure.empty(); }

std::string range_text(double lo, double hi) {
  return hi == kCount ? fmt::format("[{}, 2^64-1]", lo) : fmt::format("[{}, {}]", lo, hi);
}

void check_number(const char* key, double v, const RecordField& f) {
  if (!std::isfinite(v) || v < f.lo || v > f.hi) {
    throw core::InputError(fmt::format("field '{}' must be in {}, got {}", key, range_text(f.lo, f.hi), v));
  }
}

}  // namespace

const std::vector<RecordField>& record_fields() {
  using R = Record;
  static const std::vector<RecordField> fields = {
      // Key
      {"dataset", &R::dataset, true},
      {"split", &R::split, true},
      {"image", &R::image, true},
      {"problem", &R::problem, true, nullptr, 0, std::numeric_limits<int>::max()},
      {"planner", &R::planner, true},
      // Inputs
      {"kind", &R::kind, false, nullptr, 0, 0, {"static", "dynamic"}},
      {"params_hash", &R::params_hash},
      {"source", &R::source},
      {"start", std::pair{&R::start_x, &R::start_y}, true, nullptr, 0, 65535},
      {"goal", std::pair{&R::goal_x, &R::goal_y}, true, nullptr, 0, 65535},
      {"grid", std::pair{&R::grid_width, &R::grid_height}, true, nullptr, 0, 65536},
      // Outcome
      {"reached_goal", &R::reached_goal, true},
      {"failure", &R::failure},
      {"error", &R::error},
      {"path_length", &R::path_length, false, nullptr, 0, kMaxLength},
      {"normalized_length", &R::normalized_length, false, nullptr, kMinNormalized, kMaxLength},
      {"path_accuracy", &R::path_accuracy, false, nullptr, 0, 100},
      {"cost", &R::cost, false, nullptr, 0, 1e30},
      {"expanded", &R::expanded, false, nullptr, 0, kCount},
      {"generated", &R::generated, false, nullptr, 0, kCount},
      {"seconds", &R::seconds, false, nullptr, 0, kMaxSeconds},
      {"iterations", &R::iterations, false, nullptr, 0, kCount},
      {"tree_size", &R::tree_size, false, nullptr, 0, kCount},
      {"steps", &R::steps, false, nullptr, 0, kCount},
      {"replans", &R::replans, false, nullptr, 0, kCount},
      {"resets", &R::resets, false, nullptr, 0, kCount},
      {"initial_seconds", &R::initial_seconds, false, nullptr, 0, kMaxSeconds},
      {"replan_seconds", &R::replan_seconds, false, nullptr, 0, kMaxSeconds},
      {"worst_replan_seconds", &R::worst_replan_seconds, false, nullptr, 0, kMaxSeconds},
      // Benchmarks with known optima
      {"bucket", &R::bucket, false, has_bucket, 0, 1e6},
      {"optimal_length", &R::optimal_length, false, has_optimum, 0, kMaxLength},
      {"optimal_tolerance", &R::optimal_tolerance, false, has_optimum, 0, kMaxLength},
      {"optimality_failure", &R::optimality_failure, false, has_optimality_failure},
  };
  return fields;
}

void check_record(const Record& r) {
  for (const RecordField& f : record_fields()) {
    std::visit(
        [&](auto member) {
          using M = decltype(member);
          if constexpr (std::is_same_v<M, std::string Record::*>) {
            const std::string& v = r.*member;
            if (!f.one_of.empty() && std::find(f.one_of.begin(), f.one_of.end(), v) == f.one_of.end()) {
              throw core::InputError(fmt::format("field '{}' = '{}' is not one of {}", f.key, v, fmt::join(f.one_of, ", ")));
            }
          } else if constexpr (std::is_same_v<M, bool Record::*>) {
          } else if constexpr (std::is_same_v<M, std::optional<double> Record::*> ||
                               std::is_same_v<M, std::optional<int> Record::*>) {
            if ((r.*member).has_value()) check_number(f.key, static_cast<double>(*(r.*member)), f);
          } else if constexpr (std::is_same_v<M, std::pair<int Record::*, int Record::*>>) {
            check_number(f.key, r.*member.first, f);
            check_number(f.key, r.*member.second, f);
          } else {
            check_number(f.key, static_cast<double>(r.*member), f);
          }
        },
        f.member);
  }
  // Cross-field: the ends lie on the grid (an error record may carry no grid).
  if (r.grid_width > 0 && r.grid_height > 0) {
    for (const auto& [key, x, y] : {std::tuple{"start", r.start_x, r.start_y}, std::tuple{"goal", r.goal_x, r.goal_y}}) {
      if (x >= r.grid_width || y >= r.grid_height) {
        throw core::InputError(fmt::format("field '{}' = ({}, {}) is outside the {}x{} grid", key, x, y, r.grid_width,
                                           r.grid_height));
      }
    }
  }
}

}  // namespace urabench::analysis
