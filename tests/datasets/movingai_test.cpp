// The MovingAI readers: every terrain character, every malformed input of both formats, and the
// scenario files' optimal lengths reproduced by an independent Dijkstra (tests/support/oracles.hpp)
// under the benchmark's movement rule, which checks the reader, the rule and the tolerance at once.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "datasets/shared_data.hpp"
#include "support/oracles.hpp"
#include "urabench/core/error.hpp"
#include "urabench/datasets/movingai.hpp"

namespace {

namespace fs = std::filesystem;
namespace movingai = urabench::datasets::movingai;
using urabench::core::InputError;
using urabench::testing::TempDir;

fs::path write(const TempDir& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir.path() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// The message of the InputError that f throws ("" when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kSmallMap = "type octile\nheight 3\nwidth 4\nmap\n.G@S\nOTW.\n....\n";

TEST(MovingAiMap, ReadsEveryTerrainCharacter) {
  TempDir dir("movingai_terrain");
  const auto m = movingai::read_map(write(dir, "small.map", kSmallMap));
  ASSERT_EQ(m.width(), 4);
  ASSERT_EQ(m.height(), 3);
  EXPECT_EQ(m.type, "octile");
  using T = movingai::Terrain;
  const std::vector<T> row0{T::passable, T::passable, T::blocked, T::passable};
  const std::vector<T> row1{T::blocked, T::blocked, T::water, T::passable};
  for (int x = 0; x < 4; ++x) {
    EXPECT_EQ((m.terrain[{x, 0}]), row0[static_cast<std::size_t>(x)]) << x;
    EXPECT_EQ((m.terrain[{x, 1}]), row1[static_cast<std::size_t>(x)]) << x;
    EXPECT_EQ((m.terrain[{x, 2}]), T::passable) << x;
  }
  const auto mask = movingai::passable_mask(m);
  EXPECT_EQ((mask[{1, 0}]), 1);  // G
  EXPECT_EQ((mask[{3, 0}]), 1);  // S
  EXPECT_EQ((mask[{2, 1}]), 0);  // W: entered only from water
  EXPECT_EQ((mask[{1, 1}]), 0);  // T
}

TEST(MovingAiMap, AcceptsCrlfHeaderInAnyOrderAndTrailingBlankLines) {
  TempDir dir("movingai_crlf");
  const auto m = movingai::read_map(write(dir, "c.map", "width 2\r\ntype octile\r\nheight 2\r\nmap\r\n..\r\n.@\r\n\r\n\n"));
  EXPECT_EQ(m.width(), 2);
  EXPECT_EQ(m.height(), 2);
  EXPECT_EQ((m.terrain[{1, 1}]), movingai::Terrain::blocked);
}

TEST(MovingAiMap, EveryMalformedInputIsAnErrorNamingFileAndLine) {
  TempDir dir("movingai_bad_maps");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"type octile\nheight 3\nwidth 2\nmap\n..\n..\n", "says height 3 but 2 row(s)"},
      {"type octile\nheight 1\nwidth 2\nmap\n..\n..\n", "says height 1 but 2 row(s)"},
      {"type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "bad.map:6: row 1 has 2 character(s)"},
      {"type octile\nheight 1\nwidth 2\nmap\n.x\n", "bad.map:5: column 1: unknown terrain character 'x'"},
      {"type octile\nheight 1\nwidth 2\nmap\n. \n", "unknown terrain character ' '"},
      {"type octile\nheight 1\nwidth two\nmap\n..\n", "bad.map:3: width: expected an integer, got 'two'"},
      {"type octile\nheight 0\nwidth 2\nmap\n", "height 0: expected 1..65536"},
      {"type octile\nheight 99999999\nwidth 99999999\nmap\n.\n", "expected 1..65536"},
      {"type octile\nwidth 2\nmap\n..\n", "no 'height' line"},
      {"height 1\nwidth 2\nmap\n..\n", "no 'type' line"},
      {"type octile\nheight 1\nheight 1\nwidth 2\nmap\n..\n", "bad.map:3: 'height' given twice"},
      {"type octile\nheight 1\nwidth 2\n", "no 'map' line"},
      {"type octile\ncolour 3\nheight 1\nwidth 2\nmap\n..\n", "bad.map:2: unknown header key 'colour'"},
      {"type hex\nheight 1\nwidth 2\nmap\n..\n", "only 'octile'"},
      {"", "no 'map' line"},
  };
  for (const auto& [text, expected] : cases) {
    const auto file = write(dir, "bad.map", text);
    const std::string message = error_of([&] { movingai::read_map(file); });
    EXPECT_NE(message.find(expected), std::string::npos) << "input:\n" << text << "\nmessage: " << message;
    EXPECT_NE(message.find("bad.map"), std::string::npos) << message;
  }
  EXPECT_NE(error_of([&] { movingai::read_map(dir.path() / "none.map"); }).find("not found"), std::string::npos);
  EXPECT_NE(error_of([&] { movingai::read_map(dir.path()); }).find("not a regular file"), std::string::npos);
}

TEST(MovingAiScenarios, ReadsFieldsTabsOrSpacesAndDecimals) {
  TempDir dir("movingai_scen");
  const auto file = write(dir, "small.map.scen",
                          "version 1\n0\tmaps/x/small.map\t4\t3\t0\t0\t3\t2\t3.82842712\n\n1 small.map 4 3 3 2 0 2 3\n");
  const auto s = movingai::read_scenarios(file);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].line, 2);
  EXPECT_EQ(s[0].bucket, 0);
  EXPECT_EQ(s[0].map, "maps/x/small.map");
  EXPECT_EQ(s[0].goal.x, 3);
  EXPECT_EQ(s[0].goal.y, 2);
  EXPECT_DOUBLE_EQ(s[0].optimal_length, 3.82842712);
  EXPECT_EQ(s[0].optimal_decimals, 8);
  EXPECT_EQ(s[1].line, 4);
  EXPECT_EQ(s[1].bucket, 1);
  EXPECT_EQ(s[1].optimal_decimals, 0);
  // Half a unit of the last written decimal, plus 1e-7 per unit of length.
  EXPECT_NEAR(movingai::optimal_length_tolerance(s[0]), 0.5e-8 + 1e-7 * (3.82842712 + 1.0), 2e-9);
  movingai::Scenario maze;  // a long integer length: 4786.00, not 4786 +- 0.5
  maze.optimal_length = 4786;
  EXPECT_LT(movingai::optimal_length_tolerance(maze), 0.0056);
  EXPECT_GT(movingai::optimal_length_tolerance(maze), 0.005);
  // "3" is exact to 6 significant digits (3.00000): trailing zeros are dropped in the files.
  EXPECT_NEAR(movingai::optimal_length_tolerance(s[1]), 0.5e-5 + 1e-7 * 4.0, 1e-8);

  const auto map = movingai::read_map(write(dir, "small.map", kSmallMap));
  EXPECT_NO_THROW(movingai::check_scenario(s[0], map, file));
}

TEST(MovingAiScenarios, EveryMalformedInputIsAnErrorNamingFileAndLine) {
  TempDir dir("movingai_bad_scen");
  const std::string ok = "0\tsmall.map\t4\t3\t0\t0\t3\t2\t3.8\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "empty scenario file"},
      {"version 2\n" + ok, "bad.scen:1: expected 'version 1'"},
      {ok, "bad.scen:1: expected 'version 1'"},
      {"version 1\n0\tsmall.map\t4\t3\t0\t0\t3\t2\n", "bad.scen:2: expected 9 fields"},
      {"version 1\n" + ok + "0\tsmall.map\t4\t3\t0\t0\t3\t2\t3.8\textra\n", "bad.scen:3: expected 9 fields"},
      {"version 1\nb\tsmall.map\t4\t3\t0\t0\t3\t2\t3.8\n", "bucket: expected an integer, got 'b'"},
      {"version 1\n0\tsmall.map\t4\t3\t0.5\t0\t3\t2\t3.8\n", "start x: expected an integer, got '0.5'"},
      {"version 1\n0\tsmall.map\t4\t3\t0\t0\t3\t2\tlong\n", "optimal length: expected a number >= 0, got 'long'"},
      {"version 1\n0\tsmall.map\t4\t3\t0\t0\t3\t2\t-1\n", "optimal length: expected a number >= 0"},
      {"version 1\n0\tsmall.map\t4\t3\t0\t0\t3\t2\tnan\n", "optimal length: expected a number >= 0"},
      {"version 1\n0\tsmall.map\t4\t3\t0\t0\t4\t2\t3.8\n", "bad.scen:2: goal (4, 2) lies outside the 4x3 map"},
      {"version 1\n0\tsmall.map\t4\t3\t-1\t0\t3\t2\t3.8\n", "start (-1, 0) lies outside"},
      {"version 1\n-1\tsmall.map\t4\t3\t0\t0\t3\t2\t3.8\n", "bucket -1: expected >= 0"},
      {"version 1\n0\tsmall.map\t0\t3\t0\t0\t3\t2\t3.8\n", "map size 0x3: expected positive"},
  };
  for (const auto& [text, expected] : cases) {
    const auto file = write(dir, "bad.scen", text);
    const std::string message = error_of([&] { movingai::read_scenarios(file); });
    EXPECT_NE(message.find(expected), std::string::npos) << "input:\n" << text << "\nmessage: " << message;
  }
}

TEST(MovingAiScenarios, ScenariosThatDoNotFitTheirMapAreRefused) {
  TempDir dir("movingai_mismatch");
  const auto map = movingai::read_map(write(dir, "small.map", kSmallMap));
  const auto check = [&](const std::string& line) {
    const auto file = write(dir, "s.scen", "version 1\n" + line + "\n");
    return error_of([&] { movingai::check_scenario(movingai::read_scenarios(file).at(0), map, file); });
  };
  EXPECT_NE(check("0\tother.map\t4\t3\t0\t0\t3\t2\t3.8").find("s.scen:2: the scenario is for map 'other.map'"),
            std::string::npos);
  EXPECT_NE(check("0\tsmall.map\t5\t3\t0\t0\t3\t2\t3.8").find("says the map is 5x3 but small.map is 4x3"),
            std::string::npos);
  EXPECT_NE(check("0\tsmall.map\t4\t3\t2\t0\t3\t2\t3.8").find("the start (2, 0) is on a blocked cell"),
            std::string::npos);
  EXPECT_NE(check("0\tsmall.map\t4\t3\t0\t0\t1\t1\t3.8").find("the goal (1, 1) is on a blocked cell"),
            std::string::npos);
  EXPECT_NE(check("0\tsmall.map\t4\t3\t2\t1\t3\t2\t3.8").find("the start (2, 1) is on water"), std::string::npos);
  EXPECT_EQ(check("0\tdir\\small.map\t4\t3\t0\t0\t3\t2\t3.8"), "");  // either separator before the name
}

TEST(MovingAiBenchmark, ListsPairsOfAFolderOrOneScenarioFile) {
  TempDir dir("movingai_list");
  write(dir, "b.map", kSmallMap);
  write(dir, "b.map.scen", "version 1\n0\tb.map\t4\t3\t0\t0\t3\t2\t3.8\n");
  write(dir, "a.map", kSmallMap);
  write(dir, "a.map.scen", "version 1\n0\ta.map\t4\t3\t0\t0\t3\t2\t3.8\n");
  write(dir, "lonely.map", kSmallMap);  // no scenarios: not listed
  const auto all = movingai::list_benchmark(dir.path());
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].stem, "a");
  EXPECT_EQ(all[1].stem, "b");
  const auto one = movingai::list_benchmark(dir.path() / "b.map.scen");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].map_file, dir.path() / "b.map");
  EXPECT_NE(error_of([&] { movingai::list_benchmark(dir.path() / "a.map"); }).find("expected a folder"),
            std::string::npos);
  EXPECT_NE(error_of([&] { movingai::list_benchmark(dir.path() / "nothing"); }).find("no such folder"),
            std::string::npos);
  TempDir empty("movingai_list_empty");
  EXPECT_NE(error_of([&] { movingai::list_benchmark(empty.path()); }).find("no X.map beside X.map.scen"),
            std::string::npos);
}

TEST(MovingAiBenchmark, BucketRanges) {
  EXPECT_TRUE(movingai::parse_buckets("all", "d").contains(1000));
  const auto one = movingai::parse_buckets("7", "d");
  EXPECT_TRUE(one.contains(7));
  EXPECT_FALSE(one.contains(8));
  const auto range = movingai::parse_buckets("100-127", "d");
  EXPECT_TRUE(range.contains(100));
  EXPECT_TRUE(range.contains(127));
  EXPECT_FALSE(range.contains(99));
  EXPECT_FALSE(range.contains(128));
  for (const char* bad : {"", "-", "3-", "-3", "5-2", "x", "1-2-3", "1.5"}) {
    EXPECT_THROW(movingai::parse_buckets(bad, "d"), InputError) << bad;
  }
}

// The published optimal lengths, reproduced by a Dijkstra that shares no code with the planners.
TEST(MovingAiBenchmark, IndependentDijkstraReproducesThePublishedOptimalLengths) {
  URABENCH_REQUIRE_SHARED(root);
  std::size_t checked = 0;
  for (const auto& [name, limit] : {std::pair{"arena", 1000}, std::pair{"den520d", 60}, std::pair{"maze512-1-0", 15},
                                    std::pair{"Berlin_0_512", 15}}) {
    const fs::path map_file = root / "movingai" / (std::string(name) + ".map");
    const fs::path scen_file = root / "movingai" / (std::string(name) + ".map.scen");
    const auto map = movingai::read_map(map_file);
    const auto mask = movingai::passable_mask(map);
    const auto scenarios = movingai::read_scenarios(scen_file);
    // Spread the checked scenarios over the buckets (the file is sorted by bucket).
    const std::size_t stride = std::max<std::size_t>(1, scenarios.size() / static_cast<std::size_t>(limit));
    for (std::size_t i = 0; i < scenarios.size(); i += stride) {
      const auto& s = scenarios[i];
      movingai::check_scenario(s, map, scen_file);
      const auto oracle = urabench::testing::dijkstra_oracle(
          map.width(), map.height(), s.start.x, s.start.y, [&](int x, int y) { return mask[{x, y}] != 0; },
          [](int x0, int y0, int x1, int y1) { return std::hypot(x1 - x0, y1 - y0); }, /*corner_cutting=*/false);
      const double d = oracle.distance[static_cast<std::size_t>(s.goal.y) * map.width() + s.goal.x];
      EXPECT_NEAR(d, s.optimal_length, movingai::optimal_length_tolerance(s)) << name << " line " << s.line;
      ++checked;
    }
  }
  EXPECT_GT(checked, 150u);
}

}  // namespace
