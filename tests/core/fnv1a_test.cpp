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

}  // namespace
}  // namespace urabench::core
