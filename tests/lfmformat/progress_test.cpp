#include "lfmformat/cli/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace lfm {
namespace {

TEST(Progress, DurationsReadAsAPersonSaysThem) {
  EXPECT_EQ(durationText(0.4), "under 1 s");
  EXPECT_EQ(durationText(42.2), "42 s");
  EXPECT_EQ(durationText(185), "3 min 05 s");
  EXPECT_EQ(durationText(3720), "1 h 02 min");
  EXPECT_EQ(durationText(-3), "under 1 s");
}

TEST(Progress, TimeLeftIsALinearExtrapolationOnceThereIsSomethingToGoOn) {
  EXPECT_DOUBLE_EQ(secondsLeft(2, 1, 4), 6);
  EXPECT_DOUBLE_EQ(secondsLeft(10, 4, 4), 0);
  EXPECT_LT(secondsLeft(2, 0, 4), 0);                   // nothing done yet
  EXPECT_LT(secondsLeft(kEtaMinSeconds / 2, 1, 4), 0);  // too early to tell
  EXPECT_LT(secondsLeft(2, 5, 4), 0);                   // a caller that overshoots its total
}

// What a printer wrote to its sink.
class Captured {
 public:
  Captured() : file_(std::tmpfile()) {}
  ~Captured() { std::fclose(file_); }
  ProgressSink sink(bool terminal) const { return {file_, terminal}; }
  std::string text() const {
    std::fflush(file_);
    std::rewind(file_);
    std::string out;
    for (int c; (c = std::fgetc(file_)) != EOF;) out += char(c);
    return out;
  }

 private:
  std::FILE* file_;
};

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Progress, LogLinesNameTheStagesPlaceAndComeOncePerTenth) {
  Captured out;
  {
    ProgressPrinter printer("tool", false, {"load", "fit"}, out.sink(false));
    for (size_t i = 1; i <= 1000; ++i) printer.update("fit", i, 1000);
    printer.update("extra", 1, 1);
  }
  const std::string text = out.text();
  EXPECT_EQ(count(text, "\n"), 12u) << text;  // tenths 0 … 9, the end, then the extra stage
  EXPECT_NE(text.find("tool: [2/2] fit 1/1000 ("), std::string::npos) << text;
  EXPECT_NE(text.find("tool: [2/2] fit 1000/1000 ("), std::string::npos) << text;
  EXPECT_NE(text.find("tool: extra 1/1 ("), std::string::npos) << text;  // not a listed stage: no number
}

TEST(Progress, QuietPrintsNoProgressButStillTheMessages) {
  Captured out;
  {
    ProgressPrinter printer("tool", true, {}, out.sink(false));
    printer.update("fit", 1, 2);
    printer.message("warning: something");
  }
  EXPECT_EQ(out.text(), "tool: warning: something\n");
}

TEST(Progress, AStageInsideAnotherLeavesTheOuterOnesLinesAsTheyWere) {
  Captured out;
  {
    ProgressPrinter printer("tool", false, {"outer"}, out.sink(false));
    printer.update("outer", 1, 4);
    for (size_t i = 1; i <= 5; ++i) printer.update("inner", i, 5);
    printer.update("outer", 1, 4);  // the same tenth again: not repeated
    printer.update("outer", 2, 4);
    for (size_t i = 1; i <= 5; ++i) printer.update("inner", i, 5);  // inner runs again, whole
  }
  const std::string text = out.text();
  EXPECT_EQ(count(text, "[1/1] outer 1/4"), 1u) << text;
  EXPECT_EQ(count(text, "[1/1] outer 2/4"), 1u) << text;
  EXPECT_EQ(count(text, "inner 5/5"), 2u) << text;
}

TEST(Progress, ATerminalGetsOneRedrawnBarPerStage) {
  Captured out;
  {
    ProgressPrinter printer("tool", false, {"fit"}, out.sink(true));
    printer.update("fit", 1, 2);
    printer.update("fit", 2, 2);
    printer.message("done");
  }
  const std::string text = out.text();
  EXPECT_EQ(count(text, "\r"), 2u) << text;
  EXPECT_NE(text.find("[1/1] fit"), std::string::npos) << text;
  EXPECT_NE(text.find("[###############...............] 1/2"), std::string::npos) << text;
  EXPECT_NE(text.find("[##############################] 2/2"), std::string::npos) << text;
  EXPECT_EQ(count(text, "\n"), 2u) << text;  // the finished bar's line and the message
}

}  // namespace
}  // namespace lfm
