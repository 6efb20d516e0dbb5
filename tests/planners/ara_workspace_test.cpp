#include "urabench/planners/search/ara_workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace urabench::planners::search {
namespace {

// The stamp encodes touched / CLOSED / INCONS; this runs a few passes and two searches and
// checks each state after each step, also across the sweeps at the end of the 32-bit counter.
void check_passes_and_searches(AraWorkspace& ws) {
  ws.begin(16);
  ws.begin_pass();
  EXPECT_FALSE(ws.touched(3));
  EXPECT_TRUE(std::isinf(ws.g_of(3)));
  ws.touch(3);
  ws.cells.cell[3].g = 5.0;
  ws.touch(3);  // a second touch keeps g
  EXPECT_EQ(ws.g_of(3), 5.0);
  EXPECT_FALSE(ws.closed(3));
  ws.close(3);
  EXPECT_TRUE(ws.closed(3));
  ws.add_incons(3);
  ws.add_incons(3);  // once per pass
  EXPECT_EQ(ws.incons.size(), 1u);
  EXPECT_TRUE(ws.closed(3));  // an INCONS state stays CLOSED
  ws.touch(4);
  ws.close(4);

  ws.begin_pass();  // CLOSED and INCONS empty, g stays
  EXPECT_FALSE(ws.closed(3));
  EXPECT_FALSE(ws.closed(4));
  EXPECT_TRUE(ws.incons.empty());
  EXPECT_TRUE(ws.touched(3));
  EXPECT_EQ(ws.g_of(3), 5.0);
  ws.close(4);
  ws.add_incons(3);  // INCONS again in the new pass (the caller only adds CLOSED states)
  EXPECT_EQ(ws.incons.size(), 1u);

  ws.begin(16);  // a new search: nothing touched
  ws.begin_pass();
  for (std::uint32_t i = 0; i < 16; ++i) {
    EXPECT_FALSE(ws.touched(i)) << i;
    EXPECT_FALSE(ws.closed(i)) << i;
  }
  ws.touch(4);
  EXPECT_TRUE(std::isinf(ws.g_of(4)));
  EXPECT_EQ(ws.cells.heap_pos[4], kNotQueued);
}

TEST(AraWorkspace, StampsTrackClosedInconsAndSearches) {
  AraWorkspace ws;
  check_passes_and_searches(ws);
  check_passes_and_searches(ws);  // reused
}

TEST(AraWorkspace, CounterSweepsKeepTheStates) {
  for (std::uint32_t before_limit = 0; before_limit <= 10; ++before_limit) {
    AraWorkspace ws;
    ws.begin(8);
    ws.begin_pass();
    ws.touch(1);
    ws.cells.cell[1].g = 2.0;
    ws.close(1);
    ws.advance_stamps_for_testing(AraWorkspace::kStampLimit - before_limit);
    for (int pass = 0; pass < 8; ++pass) {  // crosses the limit within this search
      ws.begin_pass();
      ASSERT_TRUE(ws.touched(1)) << before_limit << " " << pass;
      ASSERT_FALSE(ws.closed(1)) << before_limit << " " << pass;
      ASSERT_FALSE(ws.touched(2)) << before_limit << " " << pass;
      ASSERT_EQ(ws.g_of(1), 2.0);
      ws.close(1);
      ASSERT_TRUE(ws.closed(1));
    }
    check_passes_and_searches(ws);  // and a new search after it
  }
}

}  // namespace
}  // namespace urabench::planners::search
