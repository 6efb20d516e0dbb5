#include "urabench/replanning/ray_cast_sensor.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "urabench/core/bresenham.hpp"
#include "urabench/core/error.hpp"

namespace urabench::replanning {

RayCastSensor::RayCastSensor(int radius, int rays) : radius_(radius), rays_(rays) {
  if (radius < 0) throw core::InputError(fmt::format("sensor radius must be >= 0, got {}", radius));
  if (rays < 1) throw core::InputError(fmt::format("sensor rays must be >= 1, got {}", rays));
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
void RayCastSensor::cast(Cell robot, const core::BinaryGrid& ground_truth, OnCell&& on_cell) const {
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
    if (belief.reveal(i, traversable)) changed.push_back(i);
  });
  return changed.size() - before;
}

}  // namespace urabench::replanning
