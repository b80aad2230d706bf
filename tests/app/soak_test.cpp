// The viewer's soak test: 2,000 presented frames in a small window with the validation layer on;
// the process's resident memory, sampled after a warm-up, must not grow by 1 KiB per frame or
// more (least-squares slope), so a per-frame leak of host or driver memory shows.
//
// Freed memory is kept resident (no trimming, no mmap'd chunks): lavapipe's worker threads
// allocate and free ~3 MiB blocks in their own malloc arena, and glibc returning that block to
// the kernel or not made RSS swing by 2.9 MiB for hundreds of frames at a time, which a
// 1,800-frame slope reads as ~1.7 KiB/frame of "growth" (measured; malloc's in-use bytes stayed
// flat). With trimming off RSS is the high-water mark, and only memory that is never freed
// raises it.

#include <gtest/gtest.h>

#include <malloc.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include "app/window_test_support.h"

namespace lfm::app_testing {
namespace {

constexpr uint64_t kFrames = 2000, kWarmUp = 200, kSampleEvery = 10;

// Resident set size in bytes (/proc/self/statm's second field, in pages).
double residentBytes() {
  std::ifstream statm("/proc/self/statm");
  uint64_t size = 0, resident = 0;
  statm >> size >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE));
}

// Slope of the least-squares line through (x, y).
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= double(x.size());
  my /= double(y.size());
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  return sxx > 0 ? sxy / sxx : 0;
}

TEST_F(WindowTest, TwoThousandFramesWithoutMemoryGrowth) {
  ASSERT_EQ(mallopt(M_MMAP_THRESHOLD, 32 << 20), 1);  // glibc's largest: arenas, not mmap
  ASSERT_EQ(mallopt(M_TRIM_THRESHOLD, 1 << 30), 1);
  app::ViewerOptions options;
  options.width = 160;
  options.height = 120;
  options.vsync = false;  // as fast as the device goes
  openViewer(options);
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> frame, rss;
  while (viewer_->stats().presented < kFrames) {
    presentFrames(1);
    if (HasFatalFailure()) return;
    const uint64_t n = viewer_->stats().presented;
    if (n >= kWarmUp && n % kSampleEvery == 0) {
      frame.push_back(double(n));
      rss.push_back(residentBytes());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double bytes_per_frame = slope(frame, rss);
  std::printf("soak: %llu frames in %.1f s (%.2f ms/frame), RSS %.1f → %.1f MiB, slope %.1f bytes/frame\n",
              static_cast<unsigned long long>(kFrames), seconds, 1000 * seconds / kFrames, rss.front() / 1048576,
              rss.back() / 1048576, bytes_per_frame);
  EXPECT_LT(bytes_per_frame, 1024.0);
  EXPECT_EQ(viewer_->stats().swapchains_created, 1u);
}

}  // namespace
}  // namespace lfm::app_testing
