#include "renderer/frame_targets.h"

#include <gtest/gtest.h>

#include <cstring>

namespace lfm::renderer {
namespace {

// A device as checkFrameSize sees it: limits and memory heaps, no Vulkan objects.
Device deviceWith(uint32_t max_image, uint32_t max_framebuffer_width, uint32_t max_framebuffer_height,
                  uint64_t device_local_heap) {
  Device device;
  std::strcpy(device.properties.deviceName, "test device");
  device.properties.limits.maxImageDimension2D = max_image;
  device.properties.limits.maxFramebufferWidth = max_framebuffer_width;
  device.properties.limits.maxFramebufferHeight = max_framebuffer_height;
  // A larger host heap that is not device-local must not count.
  device.memory.memoryHeapCount = 2;
  device.memory.memoryHeaps[0] = {64ull << 30, 0};
  device.memory.memoryHeaps[1] = {device_local_heap, VK_MEMORY_HEAP_DEVICE_LOCAL_BIT};
  return device;
}

void expectRefused(const Status& status, const std::vector<std::string>& mentions) {
  EXPECT_EQ(status.code(), StatusCode::InvalidArgument) << status.toString();
  for (const std::string& text : mentions)
    EXPECT_NE(status.message().find(text), std::string::npos) << status.message() << "\nshould mention " << text;
}

// RGBA16F accumulation (8) + D32 depth (4) + RGBA8 output (4) + their readback buffers (8 + 4).
TEST(FrameTargets, BytesFollowTheTargetFormats) {
  EXPECT_EQ(frameTargetBytes(100, 10), 28u * 1000);
  EXPECT_EQ(frameTargetBytes(16384, 16384), 28ull << 28);  // no 32-bit overflow
}

TEST(FrameTargets, SidesBeyondTheImageOrFramebufferLimitsAreRefused) {
  const Device device = deviceWith(16384, 16384, 8192, 8ull << 30);
  EXPECT_TRUE(checkFrameSize(device, 16384, 8192).isOk());
  expectRefused(checkFrameSize(device, 16385, 1), {"16385x1", "16384x8192", "maxImageDimension2D 16384"});
  expectRefused(checkFrameSize(device, 1, 8193), {"1x8193", "maxFramebufferHeight 8192"});
  expectRefused(checkFrameSize(device, 0, 10), {"0x10"});
}

// On lavapipe's 2 GiB heap a 16384 x 16384 frame (7 GiB of targets) used to run into the GPU
// timeout after a minute; it is refused up front, with what it needs and what fits.
TEST(FrameTargets, FramesNeedingMoreThanHalfTheDeviceLocalHeapAreRefused) {
  const Device device = deviceWith(16384, 16384, 16384, 2ull << 30);
  EXPECT_TRUE(checkFrameSize(device, 6000, 6000).isOk());  // 0.94 GiB
  expectRefused(checkFrameSize(device, 16384, 16384),
                {"16384x16384", "7.00 GiB", "1.00 GiB of 2.00 GiB", "test device", "38 million pixels"});
  expectRefused(checkFrameSize(device, 8000, 6000), {"8000x6000"});
}

}  // namespace
}  // namespace lfm::renderer
