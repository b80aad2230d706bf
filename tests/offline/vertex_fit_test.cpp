// Term selection: the fewest terms meeting the error target, a term only while it pays.

#include "offline/fit/vertex_fit.h"

#include <gtest/gtest.h>

namespace lfm {
namespace {

// Energies over 100 entries: max_error 0.1 is a target energy of 0.1² · 100 = 1.
TEST(ChooseTermCount, StopsAtTheFirstCountMeetingTheTarget) {
  EXPECT_EQ(chooseTermCount({8, 4, 0.5, 0.1}, 100, 0.1, 0.05), 2);
  EXPECT_EQ(chooseTermCount({0.9, 0.1, 0.0}, 100, 0.1, 0.05), 0);  // the base layer already meets it
}

TEST(ChooseTermCount, StopsWhenATermRemovesTooLittle) {
  // The second term removes 1 % of the remaining 4: below the 5 % gain, so one term.
  EXPECT_EQ(chooseTermCount({8, 4, 3.96, 0.1}, 100, 0.1, 0.05), 1);
}

TEST(ChooseTermCount, ZeroTargetAndZeroGainTakeEveryImprovingTerm) {
  EXPECT_EQ(chooseTermCount({8, 4, 2, 1}, 100, 0.0, 0.0), 3);
  EXPECT_EQ(chooseTermCount({8, 4, 4, 1}, 100, 0.0, 0.0), 1);  // no gain at all stops the count
}

}  // namespace
}  // namespace lfm
