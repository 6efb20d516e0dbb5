#pragma once
// The MovingAI grid benchmark formats (Sturtevant, "Benchmarks for Grid-Based Pathfinding", IEEE
// TCIAIG 4(2), 2012): `.map` terrain grids and `.scen` problem files whose last column is the
// optimal length. docs/datasets.md describes both and the movement rule the lengths assume.
//
// Both readers check everything they read and throw core::InputError naming the file and line:
// a header whose size disagrees with the rows, ragged rows, unknown terrain characters, a
// scenario whose map name or size does not match the map, end points outside the map or on a
// blocked cell, and fields that are not numbers.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "urabench/core/cell.hpp"
#include "urabench/core/grid.hpp"

namespace urabench::datasets::movingai {

// The terrain characters of the format. Passable: '.' (ground), 'G' (ground), 'S' (swamp).
// Blocked: '@' (out of bounds), 'O' (out of bounds), 'T' (trees). 'W' (water) can be entered only
// from water; urabench's planners take a per-cell passability map, so water is planned as blocked
// and a scenario that starts on water is refused (see passable_mask).
enum class Terrain : std::uint8_t { passable, blocked, water };

// Terrain of a character, or nullopt for a character the format does not define.
std::optional<Terrain> terrain_of(char c) noexcept;

struct Map {
  std::filesystem::path file;
  std::string type;  // the header's type line: "octile" in every published set
  core::Grid<Terrain> terrain;
  int width() const noexcept { return terrain.width(); }
  int height() const noexcept { return terrain.height(); }
};

// Reads a .map file: "type T", "height H", "width W" (in any order, each once), "map", then H
// rows of exactly W terrain characters. CRLF line ends are accepted; trailing blank lines too.
Map read_map(const std::filesystem::path& file);

// 1 where a path from a land cell may go ('.', 'G', 'S'), 0 elsewhere (blocked and water cells).
core::BinaryGrid passable_mask(const Map& map);

struct Scenario {
  int line = 0;         // 1-based line in the .scen file (the problem's id is line - 2)
  int bucket = 0;       // the optimal length lies in [4 * bucket, 4 * bucket + 4)
  std::string map;      // the map field as written (may carry a directory, e.g. "maps/dao/x.map")
  int map_width = 0, map_height = 0;
  core::Cell start, goal;
  double optimal_length = 0.0;
  int optimal_decimals = 0;  // decimals written in the optimal length, for its rounding
};

// Reads a .scen file: the line "version 1" (or "version 1.0"), then one problem per line of nine
// tab- or space-separated fields: bucket, map, map width, map height, start x, start y, goal x,
// goal y, optimal length. Blank lines are skipped. Coordinates are (x = column, y = row).
std::vector<Scenario> read_scenarios(const std::filesystem::path& file);

// Checks a scenario against its map: the map field names the map's file (its last path part),
// the sizes agree, and both end points lie on passable land cells. Throws core::InputError naming
// the .scen file and line.
void check_scenario(const Scenario& s, const Map& map, const std::filesystem::path& scenario_file);

// How far a reproduced optimal length may lie from the written one and still count as equal: the
// rounding of the written value, plus 1e-7 per unit of length for the precision the generator
// computed with, plus 1e-9 of slack for our own sum. (Some published lengths were computed with a
// single-precision sqrt(2), 2.4e-8 short, which moves their rounding: den520d's 235.764 is
// 235.7645020 in double precision.) The published files write 8
// decimals or 6 significant digits with trailing zeros dropped, so the written value's rounding is
// half a unit of its last decimal, or of its 6th significant digit when that is finer ("4786" is
// 4786.00 to within 0.005: a length off by one diagonal, 0.41, cannot pass).
double optimal_length_tolerance(const Scenario& s);

// A folder of X.map beside X.map.scen (every such pair, by map stem), or a single .scen file with
// its map found beside it (by the map field's last path part). Sorted by map stem.
struct MapScenarios {
  std::string stem;  // the map's file name without ".map"
  std::filesystem::path map_file, scenario_file;
};
std::vector<MapScenarios> list_benchmark(const std::filesystem::path& folder_or_scen);

// A bucket filter as written in an experiment: "all", "B" or "B1-B2" (inclusive).
struct BucketRange {
  int first = 0;
  int last = -1;  // < first: all buckets
  bool contains(int bucket) const noexcept { return last < first || (bucket >= first && bucket <= last); }
};
BucketRange parse_buckets(const std::string& text, const std::string& what);

}  // namespace urabench::datasets::movingai
