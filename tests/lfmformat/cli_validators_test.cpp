// lfm_cli's value checks as options use them (lfmformat/cli/args.h).

#include <gtest/gtest.h>

#include "lfmformat/cli/args.h"

namespace lfm::cli {
namespace {

// Regression: a whole-number option that also takes a word crashed on every valid number
// (std::out_of_range from editing an empty error message), e.g. --surface-resolution 40.
TEST(CliValidators, WholeNumberWithWordsAcceptsNumbersAndTheWords) {
  const CLI::Validator check = wholeNumber(2, 4096, {"auto"});
  std::string number = "40", word = "auto", too_big = "5000", junk = "x";
  EXPECT_EQ(check(number), "");
  EXPECT_EQ(check(word), "");
  EXPECT_NE(check(too_big).find("auto or"), std::string::npos) << check(too_big);
  EXPECT_NE(check(junk).find("auto or"), std::string::npos) << check(junk);
}

TEST(CliValidators, WordsKeepTheirOrderInTheMessage) {
  const CLI::Validator check = wholeNumber(0, 9, {"auto", "none"});
  std::string junk = "x";
  EXPECT_NE(check(junk).find("auto or none or"), std::string::npos) << check(junk);
}

TEST(CliValidators, WholeNumberOptionThroughTheParser) {
  CLI::App app;
  configureApp(&app, "t 1", "", "");
  std::string value;
  app.add_option("--s", value)->check(wholeNumber(2, 4096, {"auto"}));
  for (const char* good : {"2", "40", "4096", "auto"}) {
    Result<Parsed> parsed = parse(app, {"--s", good});
    EXPECT_TRUE(parsed.isOk()) << good << ": " << parsed.status().toString();
  }
  for (const char* bad : {"1", "4097", "-3", "4e1", "", "autox"}) {
    Result<Parsed> parsed = parse(app, {"--s", bad});
    EXPECT_FALSE(parsed.isOk()) << bad;
  }
}

}  // namespace
}  // namespace lfm::cli

namespace lfm::cli {
namespace {

TEST(CliValidators, ByteSizesTakeBinarySuffixes) {
  EXPECT_EQ(byteSize("1M"), uint64_t(1) << 20);
  EXPECT_EQ(byteSize("24G"), uint64_t(24) << 30);
  EXPECT_EQ(byteSize("2T"), uint64_t(2) << 40);
  EXPECT_EQ(byteSize("1048576"), uint64_t(1) << 20);
  EXPECT_EQ(byteSize("1024K"), uint64_t(1) << 20);
  for (const char* bad : {"", "G", "1", "1000K", "12g", "1.5G", "-1G", "1GB", "99999999999T", "18446744073709551616"})
    EXPECT_FALSE(byteSize(bad).has_value()) << bad;
}

}  // namespace
}  // namespace lfm::cli
