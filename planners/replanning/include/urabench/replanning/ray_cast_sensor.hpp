#pragma once
// The simulated range sensor of the paper's replanning experiments (section III-C): from the robot
// cell, N rays evenly spread over 360 degrees out to radius R, rasterised with Bresenham (1965).
// Along each ray every cell up to and including the first ground-truth obstacle gets its true
// state in the belief; rays are clipped at the grid border. Defaults R = 100, N = 500 follow the
// paper (the authors' D* Lite used 300 rays).
#include <cstdint>
#include <string>
#include <vector>

#include "urabench/core/cell.hpp"
#include "urabench/core/grid.hpp"
#include "urabench/replanning/belief.hpp"

namespace urabench::replanning {

// Where the rays go and which cells they cover:
//  urabench - ray r at angle 2 pi r / N, its end offset rounded, rasterised by core::bresenham;
//  authors  - as the authors' replanners cast them (DLITE.py / URD.py castRays and bresenham): N
//             angles from numpy's linspace(0, 2 pi, N), so the last repeats the first; the end
//             point truncated towards zero in absolute coordinates; their own Bresenham variant
//             (the minor coordinate steps when the error term is > 0, not >= 0).
enum class RayPattern { urabench, authors };

RayPattern parse_ray_pattern(const std::string& name);  // throws core::InputError
std::string to_string(RayPattern pattern);

class RayCastSensor {
 public:
  // Throws core::InputError for radius < 0 or rays < 1.
  RayCastSensor(int radius = 100, int rays = 500, RayPattern pattern = RayPattern::urabench);

  // The authors' D* Lite and URD* write only the obstacles a ray finds (their free-cell branch
  // compares against a colour their belief never holds); a free cell keeps its belief, though it
  // counts as observed. Default: every observed cell gets its true state.
  void set_obstacles_only(bool on) noexcept { obstacles_only_ = on; }

  int radius() const noexcept { return radius_; }
  int rays() const noexcept { return rays_; }

  // Senses from `robot`: updates `belief` from `ground_truth` (1 = traversable) and appends the
  // index of every cell whose belief changed to `changed` (each at most once per scan). Returns the
  // number of cells appended. Allocates nothing once `changed` has grown to its working size.
  std::size_t scan(Cell robot, const core::BinaryGrid& ground_truth, BeliefMap& belief,
                   std::vector<std::uint32_t>& changed) const;

  // The same, and also marks every observed cell in `seen` (one flag per cell, owned by the caller
  // because the sensor keeps no state), adding first observations to `newly_seen`. Cells already
  // marked are taken to hold their true state in `belief` (as this scan leaves them) and are not
  // revealed again: the caller must not write the belief of a seen cell otherwise.
  std::size_t scan(Cell robot, const core::BinaryGrid& ground_truth, BeliefMap& belief,
                   std::vector<std::uint32_t>& changed, std::vector<std::uint8_t>& seen,
                   std::uint64_t& newly_seen) const;

 private:
  template <class OnCell>
  void cast(Cell robot, const core::BinaryGrid& ground_truth, OnCell&& on_cell) const;
  // The authors' pattern, computed per scan (their end points depend on the robot cell).
  template <class OnCell>
  void cast_authors(Cell robot, const core::BinaryGrid& ground_truth, OnCell&& on_cell) const;

  int radius_;
  int rays_;
  RayPattern pattern_ = RayPattern::urabench;
  bool obstacles_only_ = false;
  std::vector<double> authors_cos_, authors_sin_;  // radius * cos, radius * sin of their angles
  // Ray r covers offsets_[ray_begin_[r] .. ray_begin_[r + 1]), origin first; computed once.
  std::vector<Cell> offsets_;
  std::vector<std::uint32_t> ray_begin_;
};

}  // namespace urabench::replanning
