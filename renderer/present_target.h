#pragma once
// Putting a rendered frame into an image the caller owns, typically a swapchain image (issue 6).
// The renderer never sees a window: the app acquires and presents; this records, after the
// normal frame, (1) the overlay's rectangles alpha-blended into the offscreen sRGB output,
// (2) a copy or blit of that output into the caller's image, (3) optionally a copy of the image
// to host memory (a window screenshot), (4) the transition to PRESENT_SRC_KHR.

#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "renderer/frame_targets.h"
#include "renderer/gpu_memory.h"

namespace lfm::renderer {

// Presented frames the CPU may have submitted and not yet seen finish: while the GPU draws one,
// the CPU records the next. Each has its own commands, targets and PresentTarget (Renderer), and
// the window its own acquire semaphore (app/window_surface.h).
inline constexpr uint32_t kFramesInFlight = 2;

// One overlay rectangle (text is made of them: stb_easy_font draws axis-aligned bars). The
// instance attributes of shaders/lfm_overlay.vert; 4-byte floats only, offsets static_asserted.
struct OverlayRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels from the image's top-left corner, x0 < x1, y0 < y1
  float colour[4] = {1, 1, 1, 1};        // linear RGB and alpha (blended SRC_ALPHA, ONE_MINUS_SRC_ALPHA)
};

// The image to draw into, and how the submission synchronises with the presentation engine.
struct PresentImage {
  VkImage image = VK_NULL_HANDLE;         // created with TRANSFER_DST usage (and TRANSFER_SRC for capture)
  VkFormat format = VK_FORMAT_UNDEFINED;  // presentFormatSupported() must say yes
  VkExtent2D extent{};                    // must equal the camera's width × height
  VkSemaphore wait = VK_NULL_HANDLE;      // binary, signalled when the image is acquired (waited at transfer)
  VkSemaphore signal = VK_NULL_HANDLE;    // binary, signalled when the image may be presented
  std::span<const OverlayRect> overlay;   // drawn in order over the frame; empty: none
  bool capture = false;                   // read the finished image back (FrameImages::output)
};

// Whether frames can be put into images of `format`: R8G8B8A8_SRGB / _UNORM by a copy (the bytes
// are sRGB-encoded either way), B8G8R8A8_SRGB by a blit (sRGB to sRGB: the decode and encode
// cancel) where the device can blit into it. Other formats would need a shader pass.
bool presentFormatSupported(const Device& device, VkFormat format);

// The overlay pipeline (into kOutputFormat) and the host-visible buffers of presented frames.
struct PresentTarget {
  VkPipelineLayout overlay_layout = VK_NULL_HANDLE;
  VkPipeline overlay = VK_NULL_HANDLE;
  Buffer overlay_rects;  // OverlayRects, host-visible; grows (doubling) and is kept
  Buffer capture;        // extent × 4 bytes of the last captured image; grows and is kept
};

Result<PresentTarget> createPresentTarget(const Device& device);
void destroyPresentTarget(const Device& device, PresentTarget* target);

// Records (1)–(4) after recordFrame(readback off), which leaves `targets.output` in
// COLOR_ATTACHMENT_OPTIMAL; the output ends in TRANSFER_SRC_OPTIMAL, `image.image` in
// PRESENT_SRC_KHR. Grows the target's buffers first (hence not const), so it must not be called
// while a previous frame recorded with this target is still executing (one target per frame in
// flight). Errors: Vulkan allocation failures.
Status recordPresent(VkCommandBuffer commands, const Device& device, PresentTarget* target, const FrameTargets& targets,
                     const PresentImage& image);

// Ends `commands` and submits them waiting on image.wait (at the transfer stage), signalling
// image.signal and `fence` (reset here); returns without waiting. Errors: Vulkan failures.
Status submitPresent(const Device& device, VkCommandBuffer commands, VkFence fence, const PresentImage& image);

// The captured image as RGBA8 rows top to bottom (BGRA formats swizzled); after submitPresent.
void copyCapturedPixels(const PresentTarget& target, const PresentImage& image, uint8_t* rgba);

}  // namespace lfm::renderer
