#include "lfmformat/check.h"

#include <gtest/gtest.h>

namespace lfm {
namespace {

int evaluations = 0;
bool countedTrue() {
  ++evaluations;
  return true;
}

TEST(Check, PassingCheckEvaluatesItsConditionOnce) {
  evaluations = 0;
  LFM_CHECK(countedTrue());
  LFM_CHECK_MSG(countedTrue(), "never printed");
  EXPECT_EQ(evaluations, 2);
}

// The tests build as RelWithDebInfo (NDEBUG), where assert() would not fire: this proves the check
// stays on there.
TEST(CheckDeathTest, FailedCheckPrintsWhereAndWhatThenAborts) {
  const int answer = 41;
  EXPECT_DEATH(LFM_CHECK(answer == 42), "check_test\\.cpp:[0-9]+: check failed: answer == 42");
  EXPECT_DEATH(LFM_CHECK_MSG(answer > 50, "answers stay above 50"),
               "check_test\\.cpp:[0-9]+: check failed: answer > 50: answers stay above 50");
}

}  // namespace
}  // namespace lfm
