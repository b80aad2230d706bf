#include "lfmformat/cli/exit_codes.h"

#include <gtest/gtest.h>

namespace lfm {
namespace {

// The numbers are an interface (scripts, tests and `lfmview --help` name them): pinned here.
TEST(ExitCodes, EveryStatusCodeHasItsDocumentedExitCode) {
  const struct {
    StatusCode code;
    int exit_code;
  } expected[] = {{StatusCode::Ok, 0},          {StatusCode::Internal, 1},        {StatusCode::InvalidArgument, 2},
                  {StatusCode::InvalidData, 3}, {StatusCode::Unsupported, 3},     {StatusCode::IoError, 4},
                  {StatusCode::NoDevice, 10},   {StatusCode::MissingFeature, 11}, {StatusCode::OutOfMemory, 12},
                  {StatusCode::DeviceLost, 13}, {StatusCode::Timeout, 14}};
  for (const auto& e : expected) EXPECT_EQ(exitCodeFor(Status(e.code, "x")), e.exit_code) << statusCodeName(e.code);
  EXPECT_EQ(kExitNoDisplay, 20);
}

TEST(ExitCodes, MessagesStartWithTheCodesName) {
  EXPECT_EQ(Status(StatusCode::MissingFeature, "no BC1").toString(), "MissingFeature: no BC1");
  EXPECT_EQ(Status(StatusCode::DeviceLost, "vkQueueSubmit2").toString(), "DeviceLost: vkQueueSubmit2");
  EXPECT_EQ(Status::ok().toString(), "Ok");
}

}  // namespace
}  // namespace lfm
