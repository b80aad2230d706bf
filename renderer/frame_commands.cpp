#include "renderer/frame_commands.h"

#include <algorithm>
#include <cmath>

#include "renderer/gpu_layout.h"

namespace lfm::renderer {

namespace {

constexpr VkShaderStageFlags kPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

void setViewport(VkCommandBuffer commands, uint32_t width, uint32_t height) {
  const VkViewport viewport{0, 0, float(width), float(height), 0, 1};
  const VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(commands, 0, 1, &viewport);
  vkCmdSetScissor(commands, 0, 1, &scissor);
}

// Draws a triangle list (lfm_triangle.vert reads triangle draw_triangles[gl_VertexIndex / 3]):
// one draw per run of its visible chunks (FramePlan::visible_chunks), in order, so that the
// triangles drawn keep their order. Returns the number of draws.
uint32_t drawList(VkCommandBuffer commands, const FramePlan& plan, const SceneTables& tables, const DrawList& list) {
  if (plan.visible_chunks.empty()) {
    vkCmdDraw(commands, list.count * 3, 1, list.first * 3, 0);
    return 1;
  }
  const std::vector<uint32_t>& first = tables.chunk_first;  // the list starts a chunk
  const uint32_t end = list.first + list.count;
  size_t chunk = size_t(std::lower_bound(first.begin(), first.end(), list.first) - first.begin());
  uint32_t draws = 0;
  while (chunk + 1 < first.size() && first[chunk] < end) {
    while (chunk + 1 < first.size() && first[chunk] < end && !plan.visible_chunks[chunk]) ++chunk;
    const size_t run = chunk;
    while (chunk + 1 < first.size() && first[chunk] < end && plan.visible_chunks[chunk]) ++chunk;
    if (chunk == run) break;
    vkCmdDraw(commands, (first[chunk] - first[run]) * 3, 1, first[run] * 3, 0);
    ++draws;
  }
  return draws;
}

void bindAtlases(VkCommandBuffer commands, const Pipelines& pipelines, const GpuScene& scene, AtlasPair pair) {
  const VkDescriptorSet set = pairSet(scene, pair);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.pair_layout, LFM_SET_ATLASES, 1, &set, 0,
                          nullptr);
}

// Marker `index` of plan.pass_timestamps (query 2 × index), when the plan times its passes: taken
// once every command before it has finished. Each marker is followed by a spare query (2 × index
// + 1, not read) because lavapipe runs a timestamp with the batch of work recorded after it: the
// spare one closes a batch that holds the marker alone, so the marker is taken when the pass ends
// rather than when the next one does. On other devices the spare query costs nothing.
void markPass(VkCommandBuffer commands, const FramePlan& plan, uint32_t index) {
  if (plan.pass_timestamps == VK_NULL_HANDLE) return;
  vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, plan.pass_timestamps, 2 * index);
  vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, plan.pass_timestamps, 2 * index + 1);
}

void push(VkCommandBuffer commands, VkPipelineLayout layout, const gpu::GpuPush& values) {
  vkCmdPushConstants(commands, layout, kPushStages, 0, sizeof(values), &values);
}

// The whole frame in one draw per segment: each term's atlas pair in its own slot where the file
// allows it (GpuScene::direct_set), else every atlas bound.
uint32_t recordFusedPass(VkCommandBuffer commands, const Pipelines& pipelines, const GpuScene& scene,
                         const FramePlan& plan) {
  gpu::GpuPush values = plan.push;
  values.pass = LFM_PASS_FUSED;
  values.term_count = plan.term_count;
  const bool direct = scene.direct_set != VK_NULL_HANDLE;
  const ScenePipelines& variant = scenePipelines(pipelines, scene.variant);
  const VkPipelineLayout layout = direct ? pipelines.direct_layout : pipelines.fused_layout;
  const VkDescriptorSet sets[2] = {scene.scene_set, direct ? scene.direct_set : scene.all_atlases_set};
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 2, sets, 0, nullptr);
  // A direct scene has ≤ LFM_DIRECT_MAX_TERMS terms; its pipelines are one per term count.
  auto bindFor = [&](uint32_t terms) {
    vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS,
                      direct ? variant.fused_direct[std::min(terms, uint32_t(LFM_DIRECT_MAX_TERMS))] : variant.fused);
    values.term_count = terms;
    push(commands, layout, values);
  };
  bindFor(plan.term_count);
  uint32_t draws = 0, bound = plan.term_count;
  for (uint32_t s : plan.segment_order) {
    // Term LOD: each segment with its own count, rebinding only where it changes.
    if (!plan.segment_terms.empty() && plan.segment_terms[s] != bound) bindFor(bound = plan.segment_terms[s]);
    draws += drawList(commands, plan, scene.tables, scene.tables.segment_lists[s]);
  }
  return draws;
}

// Per segment, one draw per diffuse atlas (SceneTables::diffuse_lists: triangles without a
// diffuse map, black, go with the first). The depth written here is what the term passes meet
// with EQUAL.
uint32_t recordDiffusePass(VkCommandBuffer commands, const Pipelines& pipelines, const GpuScene& scene,
                           const FramePlan& plan) {
  uint32_t draws = 0;
  gpu::GpuPush values = plan.push;
  values.pass = LFM_PASS_DIFFUSE;
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, scenePipelines(pipelines, scene.variant).diffuse);
  push(commands, pipelines.pair_layout, values);
  for (uint32_t s : plan.segment_order) {
    const std::vector<uint32_t>& atlases = scene.tables.diffuse_atlases[s];
    const std::vector<DrawList>& lists = scene.tables.diffuse_lists[s];
    for (size_t i = 0; i < lists.size(); ++i) {
      const uint32_t atlas = atlases.empty() ? LFM_NO_ATLAS : atlases[i];
      bindAtlases(commands, pipelines, scene, {atlas, atlas});
      draws += drawList(commands, plan, scene.tables, lists[i]);
    }
  }
  return draws;
}

// Algorithm 5.3's texture-centric traversal: per term, per segment front to back, per atlas pair,
// each draw only the triangles with a corner in that pair (SceneTables::term_lists).
uint32_t recordTermPasses(VkCommandBuffer commands, const Pipelines& pipelines, const GpuScene& scene,
                          const FramePlan& plan) {
  uint32_t draws = 0;
  gpu::GpuPush values = plan.push;
  values.pass = LFM_PASS_TERM;
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, scenePipelines(pipelines, scene.variant).term);
  for (uint32_t k = 0; k < plan.term_count; ++k) {
    values.term = k;
    for (uint32_t s : plan.segment_order) {
      if (!plan.segment_terms.empty() && k >= plan.segment_terms[s]) continue;  // term LOD dropped it
      const std::vector<AtlasPair>& pairs = scene.tables.atlas_pairs[k][s];
      for (size_t i = 0; i < pairs.size(); ++i) {
        values.surface_atlas = pairs[i].surface_atlas;
        values.view_atlas = pairs[i].view_atlas;
        bindAtlases(commands, pipelines, scene, pairs[i]);
        push(commands, pipelines.pair_layout, values);
        draws += drawList(commands, plan, scene.tables, scene.tables.term_lists[k][s][i]);
      }
    }
    markPass(commands, plan, 2 + k);  // term k done (query 1 ended the diffuse pass)
  }
  return draws;
}

uint32_t recordScenePasses(VkCommandBuffer commands, const Pipelines& pipelines, const GpuScene& scene,
                           const FramePlan& plan) {
  // Every scene pipeline has a dynamic cull mode (GraphicsPipelineDesc::dynamic_cull_mode), so
  // one setting holds for the diffuse, term and fused draws that follow.
  vkCmdSetCullMode(commands, plan.cull_back_faces ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE);
  if (plan.mode == RenderMode::Fused) {
    const uint32_t fused_draws = recordFusedPass(commands, pipelines, scene, plan);
    markPass(commands, plan, 1);
    return fused_draws;
  }
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.pair_layout, LFM_SET_SCENE, 1,
                          &scene.scene_set, 0, nullptr);
  const uint32_t diffuse_draws = recordDiffusePass(commands, pipelines, scene, plan);
  markPass(commands, plan, 1);
  return diffuse_draws + recordTermPasses(commands, pipelines, scene, plan);
}

// The pixels the scene can cover: the bounds of its box's 8 corners projected, plus a pixel of
// margin; the whole target when a corner is not in front of the eye.
VkRect2D sceneRect(const SceneTables& tables, const gpu::mat4& clip_from_world, uint32_t width, uint32_t height) {
  const VkRect2D all{{0, 0}, {width, height}};
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  const float* m = clip_from_world.m;  // column-major
  for (int i = 0; i < 8; ++i) {
    const Vec3& lo = tables.bounds_min;
    const Vec3& hi = tables.bounds_max;
    const double p[3] = {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z};
    double clip[4];
    for (int r = 0; r < 4; ++r) clip[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    if (!(clip[3] > 1e-6)) return all;
    const double x = (clip[0] / clip[3] + 1) * 0.5 * width, y = (clip[1] / clip[3] + 1) * 0.5 * height;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  const double left = std::clamp(std::floor(x0) - 1, 0.0, double(width));
  const double top = std::clamp(std::floor(y0) - 1, 0.0, double(height));
  const double right = std::clamp(std::ceil(x1) + 1, 0.0, double(width));
  const double bottom = std::clamp(std::ceil(y1) + 1, 0.0, double(height));
  return {{int32_t(left), int32_t(top)}, {uint32_t(right - left), uint32_t(bottom - top)}};
}

VkRenderingAttachmentInfo colourAttachment(VkImageView view, VkAttachmentLoadOp load) {
  VkRenderingAttachmentInfo a{};
  a.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
  a.imageView = view;
  a.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  a.loadOp = load;
  a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  a.clearValue.color = {{0, 0, 0, 0}};
  return a;
}

void copyToBuffer(VkCommandBuffer commands, const Image& image, const Buffer& buffer) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {image.width, image.height, 1};
  vkCmdCopyImageToBuffer(commands, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer, 1, &region);
}

void recordReadback(VkCommandBuffer commands, const FrameTargets& t) {
  transitionImage(commands, t.accumulation.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  transitionImage(commands, t.output.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
  copyToBuffer(commands, t.accumulation, t.accumulation_readback);
  copyToBuffer(commands, t.output, t.output_readback);
  hostReadBarrier(commands, VK_PIPELINE_STAGE_2_COPY_BIT);
}

}  // namespace

std::vector<std::string> framePassNames(const FramePlan& plan) {
  if (plan.mode == RenderMode::Fused) return {"fused", "resolve"};
  std::vector<std::string> names{"diffuse"};
  for (uint32_t k = 1; k <= plan.term_count; ++k) names.push_back("term" + std::to_string(k));
  names.push_back("resolve");
  return names;
}

uint32_t recordFrame(VkCommandBuffer commands, const Pipelines& pipelines, const GpuScene& scene, const FrameTargets& t,
                     const FramePlan& plan) {
  markPass(commands, plan, 0);
  transitionImage(commands, t.accumulation.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  transitionImage(commands, t.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  const VkRenderingAttachmentInfo accumulation = colourAttachment(t.accumulation.view, VK_ATTACHMENT_LOAD_OP_CLEAR);
  VkRenderingAttachmentInfo depth{};
  depth.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
  depth.imageView = t.depth.view;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
  rendering.renderArea = {{0, 0}, {t.width, t.height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &accumulation;
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(commands, &rendering);
  setViewport(commands, t.width, t.height);
  uint32_t draws = 0;
  if (plan.draw_scene) {
    draws = recordScenePasses(commands, pipelines, scene, plan);
  } else {  // the passes are empty, but each still has its timestamp
    const uint32_t passes = uint32_t(framePassNames(plan).size());
    for (uint32_t i = 1; i < passes; ++i) markPass(commands, plan, i);
  }
  vkCmdEndRendering(commands);

  transitionImage(commands, t.accumulation.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  transitionImage(commands, t.output.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
  // Outside the scene's rectangle the accumulation is 0 and so is its resolve: clearing the output
  // there is much cheaper on lavapipe than shading it (a memset per tile).
  const VkRect2D resolved = sceneRect(scene.tables, plan.push.clip_from_world, t.width, t.height);
  const VkRenderingAttachmentInfo output = colourAttachment(t.output.view, VK_ATTACHMENT_LOAD_OP_CLEAR);
  rendering.pColorAttachments = &output;
  rendering.pDepthAttachment = nullptr;
  vkCmdBeginRendering(commands, &rendering);
  setViewport(commands, t.width, t.height);
  vkCmdSetScissor(commands, 0, 1, &resolved);
  vkCmdBindPipeline(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.resolve);
  vkCmdBindDescriptorSets(commands, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.resolve_layout, 0, 1, &t.resolve_set, 0,
                          nullptr);
  vkCmdPushConstants(commands, pipelines.resolve_layout, kPushStages, 0, sizeof(plan.push), &plan.push);
  vkCmdDraw(commands, 3, 1, 0, 0);
  vkCmdEndRendering(commands);
  markPass(commands, plan, uint32_t(framePassNames(plan).size()));

  if (plan.readback) recordReadback(commands, t);
  return draws + 1;
}

}  // namespace lfm::renderer
