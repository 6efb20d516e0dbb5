#include "urabench/replanning/ray_cast_sensor.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "urabench/core/bresenham.hpp"
#include "urabench/core/error.hpp"

namespace urabench::replanning {

RayPattern parse_ray_pattern(const std::string& name) {
  if (name == "urabench") return RayPattern::urabench;
  if (name == "authors") return RayPattern::authors;
  throw core::InputError(fmt::format("sensor_pattern must be \"urabench\" or \"authors\", got \"{}\"", name));
}

std::string to_string(RayPattern pattern) { return pattern == RayPattern::authors ? "authors" : "urabench"; }

RayCastSensor::RayCastSensor(int radius, int rays, RayPattern pattern) : radius_(radius), rays_(rays), pattern_(pattern) {
  if (radius < 0) throw core::InputError(fmt::format("sensor radius must be >= 0, got {}", radius));
  if (rays < 1) throw core::InputError(fmt::format("sensor rays must be >= 1, got {}", rays));
  if (pattern == RayPattern::authors) {
    // numpy.linspace(0, 2 pi, N): k * step, the last one exactly 2 pi.
    const double step = rays > 1 ? 2.0 * std::numbers::pi / (rays - 1) : 0.0;
    for (int k = 0; k < rays; ++k) {
      const double theta = k == rays - 1 && rays > 1 ? 2.0 * std::numbers::pi : k * step;
      authors_cos_.push_back(radius * std::cos(theta));
      authors_sin_.push_back(radius * std::sin(theta));
    }
    return;
  }
  ray_begin_.reserve(static_cast<std::size_t>(rays) + 1);
  for (int r = 0; r < rays; ++r) {
    const double theta = 2.0 * std::numbers::pi * r / rays;
    const Cell end{static_cast<int>(std::lround(radius * std::cos(theta))),
                   static_cast<int>(std::lround(radius * std::sin(theta)))};
    ray_begin_.push_back(static_cast<std::uint32_t>(offsets_.size()));
    core::bresenham({0, 0}, end, [&](Cell c) {
      offsets_.push_back(c);
      return true;
    });
  }
  ray_begin_.push_back(static_cast<std::uint32_t>(offsets_.size()));
}

template <class OnCell>
void RayCastSensor::cast_authors(Cell robot, const core::BinaryGrid& ground_truth, OnCell&& on_cell) const {
  const int w = ground_truth.width(), h = ground_truth.height();
  // Visits (x, y); false when the ray stops there (an obstacle, which it does see).
  const auto visit = [&](int x, int y) {
    const auto i = static_cast<std::uint32_t>(y * w + x);
    const bool traversable = ground_truth.data()[i] != 0;
    on_cell(i, traversable);
    return traversable;
  };
  for (int r = 0; r < rays_; ++r) {
    int x0 = robot.x, y0 = robot.y;
    const int x1 = static_cast<int>(robot.x + authors_cos_[static_cast<std::size_t>(r)]);  // truncation, as int()
    const int y1 = static_cast<int>(robot.y + authors_sin_[static_cast<std::size_t>(r)]);
    if (!visit(x0, y0)) continue;
    const int xi = x1 - x0 > 0 ? 1 : -1, yi = y1 - y0 > 0 ? 1 : -1;
    const int dx = std::abs(x1 - x0), dy = std::abs(y1 - y0);
    const bool x_major = dy < dx;
    int d = x_major ? 2 * dy - dx : 2 * dx - dy;
    while (x_major ? x0 != x1 : y0 != y1) {
      if (x_major) {
        if (d > 0) {
          y0 += yi;
          d -= 2 * dx;
        }
        d += 2 * dy;
        x0 += xi;
      } else {
        if (d > 0) {
          x0 += xi;
          d -= 2 * dy;
        }
        d += 2 * dx;
        y0 += yi;
      }
      if (x0 < 0 || y0 < 0 || x0 >= w || y0 >= h) break;
      if (!visit(x0, y0)) break;
    }
  }
}

template <class OnCell>
void RayCastSensor::cast(Cell robot, const core::BinaryGrid& ground_truth, OnCell&& on_cell) const {
  if (pattern_ == RayPattern::authors) {
    cast_authors(robot, ground_truth, on_cell);
    return;
  }
  const int w = ground_truth.width(), h = ground_truth.height();
  const std::uint8_t* truth = ground_truth.data();
  // With the whole disk inside the grid (most robot positions) no ray can leave it: no bounds tests.
  const bool inside = robot.x >= radius_ && robot.y >= radius_ && robot.x + radius_ < w && robot.y + radius_ < h;
  const std::int64_t origin = static_cast<std::int64_t>(robot.y) * w + robot.x;
  for (int r = 0; r < rays_; ++r) {
    const std::uint32_t end = ray_begin_[static_cast<std::size_t>(r) + 1];
    for (std::uint32_t k = ray_begin_[static_cast<std::size_t>(r)]; k < end; ++k) {
      const Cell o = offsets_[k];
      if (!inside) {
        const int x = robot.x + o.x, y = robot.y + o.y;
        if (x < 0 || y < 0 || x >= w || y >= h) break;  // clipped at the border
      }
      const auto i = static_cast<std::uint32_t>(origin + static_cast<std::int64_t>(o.y) * w + o.x);
      const bool traversable = truth[i] != 0;
      on_cell(i, traversable);
      if (!traversable) break;  // the ray stops at the first obstacle, which it does see
    }
  }
}

std::size_t RayCastSensor::scan(Cell robot, const core::BinaryGrid& ground_truth, BeliefMap& belief,
                                std::vector<std::uint32_t>& changed) const {
  const std::size_t before = changed.size();
  cast(robot, ground_truth, [&](std::uint32_t i, bool traversable) {
    if (obstacles_only_ && traversable) return;
    if (belief.reveal(i, traversable)) changed.push_back(i);
  });
  return changed.size() - before;
}

std::size_t RayCastSensor::scan(Cell robot, const core::BinaryGrid& ground_truth, BeliefMap& belief,
                                std::vector<std::uint32_t>& changed, std::vector<std::uint8_t>& seen,
                                std::uint64_t& newly_seen) const {
  const std::size_t before = changed.size();
  cast(robot, ground_truth, [&](std::uint32_t i, bool traversable) {
    // A cell seen before holds its true state in the belief ever since (the truth does not change
    // and only reveal() writes sensed cells), so revealing it again would change nothing.
    if (seen[i]) return;
    seen[i] = 1;
    ++newly_seen;
    if (obstacles_only_ && traversable) return;
    if (belief.reveal(i, traversable)) changed.push_back(i);
  });
  return changed.size() - before;
}

}  // namespace urabench::replanning
