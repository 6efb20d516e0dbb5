// The one FNV-1a (core/fnv1a.hpp): FNV's published vectors, the incremental property, the field
// separator, and the run-hash basis pinned to values computed by the loops it replaced (a change
// of basis would change every params_hash, experiment hash and case seed of existing runs).
#include "urabench/core/fnv1a.hpp"

#include <gtest/gtest.h>

#include <string>

namespace urabench::core {
namespace {

TEST(Fnv1a, PublishedVectorsAndIncrementalHashing) {
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(fnv1a("bar", fnv1a("foo")), fnv1a("foobar"));
  const std::string with_nul("a\0b", 3);  // bytes, not a C string
  EXPECT_NE(fnv1a(with_nul), fnv1a("a"));
  EXPECT_EQ(fnv1a(std::string(1, '\xff')), (kFnv1aOffsetBasis ^ 0xffu) * kFnv1aPrime);  // bytes read unsigned
}

TEST(Fnv1a, RunHashBasisKeepsTheHashesOfExistingRuns) {
  EXPECT_EQ(kRunHashBasis, 1469598103934665603ull);
  EXPECT_NE(kRunHashBasis, kFnv1aOffsetBasis);
  EXPECT_EQ(fnv1a(R"({"alpha":1000.0})", kRunHashBasis), 0x639fea14cb738a38ull);
  // Fields are separated: ("ab", "c") and ("a", "bc") differ.
  EXPECT_EQ(fnv1a_field(fnv1a_field(kRunHashBasis, "ab"), "c"), 0x8f445394c4cd6293ull);
  EXPECT_EQ(fnv1a_field(fnv1a_field(kRunHashBasis, "a"), "bc"), 0x33b43574e9506a95ull);
}

// Pinned to values of existing runs: 6850402803676886073 is the case seed that experiments/quick.toml
// (seed 7) recorded for synthetic/test/synthetic-000 before case_seed and cell_seed shared this
// helper; both values were also recomputed by an independent Python transcription of FNV-1a and
// splitmix64. A change here would change every run's maps and every table's bootstrap intervals.
TEST(Fnv1a, SeedFromFieldsKeepsTheSeedsOfExistingRuns) {
  EXPECT_EQ(seed_from_fields(7, {"synthetic", "test", "synthetic-000", ""}), 6850402803676886073ull);
  EXPECT_EQ(seed_from_fields(7, {"static", "mrd", "astar", "expanded"}), 2623540623941910629ull);
  EXPECT_NE(seed_from_fields(7, {"synthetic", "test", "synthetic-000"}),
            seed_from_fields(7, {"synthetic", "test", "synthetic-000", ""}));  // an empty field counts
  EXPECT_NE(seed_from_fields(7, {"ab", "c"}), seed_from_fields(7, {"a", "bc"}));
  EXPECT_NE(seed_from_fields(7, {"a"}), seed_from_fields(8, {"a"}));
}

}  // namespace
}  // namespace urabench::core
