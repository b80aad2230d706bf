#pragma once
// Shared by viewer_test.cpp and soak_test.cpp: a fixture that opens a Viewer (on the display
// xvfb_environment.cpp provides) with the validation layer on, and fails the test on any
// warning or error it reports, including leaks reported while the viewer is destroyed.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "app/app_test_capture.h"
#include "app/viewer.h"

namespace lfm::app_testing {

class WindowTest : public ::testing::Test {
 protected:
  // Opens viewer_ on the small test capture's .lfm (options.scene_path filled in when empty).
  void openViewer(app::ViewerOptions options) {
    if (options.scene_path.empty()) options.scene_path = smallTestCapture().lfm;
    options.validation = true;
    options.messages = &messages_;
    app::ViewerFailure failure;
    viewer_ = app::Viewer::create(options, &failure);
    ASSERT_TRUE(viewer_) << failure.message;
    ASSERT_TRUE(viewer_->renderer().validationEnabled());
  }

  // Presents frames until `count` more were presented (skipped ones do not count, at most
  // 4 × count tries), failing the test on a failed frame.
  void presentFrames(uint64_t count) {
    const uint64_t target = viewer_->stats().presented + count;
    for (uint64_t tries = 0; tries < 4 * count + 8 && viewer_->stats().presented < target; ++tries) {
      const app::FrameOutcome outcome = viewer_->frame();
      ASSERT_NE(outcome, app::FrameOutcome::Failed) << viewer_->failure().message;
      ASSERT_NE(outcome, app::FrameOutcome::Closed);
    }
    ASSERT_EQ(viewer_->stats().presented, target);
  }

  void TearDown() override {
    viewer_.reset();
    const std::vector<std::string> messages = messages_.take();
    std::string joined;
    for (const std::string& m : messages) joined += m + "\n";
    EXPECT_TRUE(messages.empty()) << "validation reported " << messages.size() << " message(s):\n" << joined;
  }

  renderer::DebugMessages messages_;  // outlives viewer_
  std::unique_ptr<app::Viewer> viewer_;
};

}  // namespace lfm::app_testing
