#pragma once
// Records one frame (issue 6): (1) diffuse pass, depth LESS_OR_EQUAL with write; (2) per term k,
// per segment in the given order, per atlas pair of that segment and term: additive (ONE, ONE)
// into the RGBA16F accumulation, depth EQUAL, no write; each draw one of SceneTables' triangle
// lists; (3) resolve: × exposure → sRGB output, shaded in the scene's projected rectangle only;
// then, optionally, copies of the accumulation and output into the readback buffers.
// The fused mode replaces (1) and (2) by one pass that sums every term.

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/frame_targets.h"
#include "renderer/gpu_scene.h"

namespace lfm::renderer {

enum class RenderMode {
  MultiPass,  // texture-centric term passes (the default, and the design's)
  Fused,      // every term in one pass (DeviceCapabilities::fused_mode): one slot per term's atlas
              // pair where the file allows it (directAtlasSlots), else all atlases bound
};

struct FramePlan {
  RenderMode mode = RenderMode::MultiPass;
  uint32_t term_count = 0;              // terms drawn, ≤ the scene's K
  std::vector<uint32_t> segment_order;  // the scene's segments to draw, in order (culled ones left out)
  // [chunk of SceneTables::draw_triangles]: 1 where it may be seen; empty: all. Each draw list is
  // drawn as its runs of visible chunks, in order (one draw when none is culled).
  std::vector<uint8_t> visible_chunks;
  // [segment of the scene]: the terms drawn for it (term LOD, term_lod.h), each ≤ term_count;
  // empty: term_count for every segment (LOD off, the frame as without LOD). Term passes skip a
  // segment past its count; the fused pass draws each segment with its own count.
  std::vector<uint32_t> segment_terms;
  gpu::GpuPush push{};                  // clip_from_world, eye, exposure, counts filled in
  bool readback = true;
  bool draw_scene = true;  // false: clear and resolve only
  // Every scene pass culls back faces (dynamic cull mode; front = counter-clockwise on screen,
  // which is counter-clockwise from outside because clipFromWorld keeps the image upright).
  bool cull_back_faces = false;
  // When set (reset by the caller, 2 × (framePassNames(plan).size() + 1) queries): query 0 at the
  // frame's start, query 2 (i + 1) once pass i has finished; the odd ones are spares (recordFrame).
  VkQueryPool pass_timestamps = VK_NULL_HANDLE;
};

// The passes recordFrame records for `plan`, in order: "fused" or "diffuse", "term1" … "termN"
// (N = plan.term_count), then "resolve".
std::vector<std::string> framePassNames(const FramePlan& plan);

// Records into `commands` (begun by the caller). Layouts: every target starts UNDEFINED (its
// previous contents are discarded) and ends in TRANSFER_SRC (readback) or SHADER_READ_ONLY
// (accumulation) / COLOR_ATTACHMENT (output) without it. Returns the number of draws recorded.
uint32_t recordFrame(VkCommandBuffer commands, const Pipelines& pipelines, const GpuScene& scene,
                     const FrameTargets& targets, const FramePlan& plan);

}  // namespace lfm::renderer
