#include "renderer/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

#include "lfmformat/half_float.h"
#include "renderer/gpu_layout.h"

namespace lfm::renderer {

namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create(const RendererOptions& options) {
  std::unique_ptr<Renderer> r(new Renderer);
  r->options_ = options;
  LFM_ASSIGN_OR_RETURN(r->instance_, createInstance(options.instance));
  DeviceOptions device = options.device;
  if (options.create_surface) {
    LFM_ASSIGN_OR_RETURN(r->surface_, options.create_surface(r->instance_.instance));
    device.present_surface = r->surface_;
  }
  LFM_ASSIGN_OR_RETURN(r->device_, createDevice(r->instance_.instance, device));
  LFM_ASSIGN_OR_RETURN(r->commands_, createCommandContext(r->device_));
  LFM_ASSIGN_OR_RETURN(r->pipelines_, createPipelines(r->device_));
  if (r->device_.timestamp_valid_bits > 0) {
    VkQueryPoolCreateInfo queries{};
    queries.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    queries.queryType = VK_QUERY_TYPE_TIMESTAMP;
    queries.queryCount = 2;
    const VkResult created = vkCreateQueryPool(r->device_.device, &queries, nullptr, &r->timestamps_);
    if (created != VK_SUCCESS) return statusFromVk(created, "creating the timestamp query pool");
  }
  return r;
}

Renderer::~Renderer() {
  if (device_.device != VK_NULL_HANDLE) vkDeviceWaitIdle(device_.device);  // a lost device returns at once
  for (FrameSlot& slot : slots_) {
    if (slot.present) destroyPresentTarget(device_, slot.present.get());
    if (slot.targets) destroyFrameTargets(device_, slot.targets.get());
    if (slot.commands.pool != VK_NULL_HANDLE) destroyCommandContext(device_, &slot.commands);
  }
  if (targets_) destroyFrameTargets(device_, targets_.get());
  if (scene_) destroyScene(device_, scene_.get());
  if (device_.device != VK_NULL_HANDLE) {
    if (timestamps_ != VK_NULL_HANDLE) vkDestroyQueryPool(device_.device, timestamps_, nullptr);
    if (pass_timestamps_ != VK_NULL_HANDLE) vkDestroyQueryPool(device_.device, pass_timestamps_, nullptr);
    destroyPipelines(device_, &pipelines_);
    destroyCommandContext(device_, &commands_);
  }
  destroyDevice(&device_);
  if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance_.instance, surface_, nullptr);
  destroyInstance(&instance_);
}

Status Renderer::loadScene(const LfmFile& file) {
  LFM_RETURN_IF_ERROR(waitForSwapchainFrames());  // they read the scene about to be replaced
  if (scene_) {
    destroyScene(device_, scene_.get());
    scene_.reset();
  }
  LFM_ASSIGN_OR_RETURN(GpuScene scene, uploadScene(device_, commands_, pipelines_, file, options_.bc1_upload,
                                                   options_.triangle_order, options_.fence_timeout_ns));
  if (scene.variant == SceneVariant::Reflect) {  // compiled once, for the first file that needs them
    const Status made = createReflectPipelines(device_, &pipelines_);
    if (!made.isOk()) {
      destroyScene(device_, &scene);
      return made;
    }
  }
  scene_ = std::make_unique<GpuScene>(std::move(scene));
  return Status::ok();
}

uint32_t Renderer::sceneTermCount() const { return scene_ ? scene_->tables.term_count : 0; }
uint32_t Renderer::sceneSegmentCount() const { return scene_ ? uint32_t(scene_->tables.segments.size()) : 0; }
bool Renderer::sceneFusedDirect() const { return scene_ && scene_->direct_set != VK_NULL_HANDLE; }
SceneVariant Renderer::sceneVariant() const { return scene_ ? scene_->variant : SceneVariant::View; }
uint32_t Renderer::sceneTriangleCount() const { return scene_ ? uint32_t(scene_->tables.triangles.size()) : 0; }

SceneBounds Renderer::sceneBounds() const {
  if (!scene_ || scene_->tables.segments.empty()) return {};
  SceneBounds out{scene_->tables.segments.front().bounds_min, scene_->tables.segments.front().bounds_max};
  for (const DrawSegment& s : scene_->tables.segments) {
    out.min = {std::min(out.min.x, s.bounds_min.x), std::min(out.min.y, s.bounds_min.y),
               std::min(out.min.z, s.bounds_min.z)};
    out.max = {std::max(out.max.x, s.bounds_max.x), std::max(out.max.y, s.bounds_max.y),
               std::max(out.max.z, s.bounds_max.z)};
  }
  return out;
}

uint64_t Renderer::sceneTextureBytes() const {
  if (!scene_) return 0;
  uint64_t bytes = 0;
  for (const Image& atlas : scene_->textures.atlases) bytes += atlas.bytes;
  return bytes;
}

uint64_t Renderer::sceneBufferBytes() const {
  if (!scene_) return 0;
  return scene_->vertices.size + scene_->triangles.size + scene_->diffuse_refs.size + scene_->surface_refs.size +
         scene_->view_refs.size + scene_->draw_triangles.size + scene_->atlas_texel_size.size + scene_->normals.size;
}

namespace {

// FrameImages' figures of what the plan draws: segments, culled chunks, terms per segment.
void countDrawn(const FramePlan& plan, const SceneTables& tables, FrameImages* out) {
  out->segments_drawn = uint32_t(plan.segment_order.size());
  out->chunks_culled = uint32_t(std::count(plan.visible_chunks.begin(), plan.visible_chunks.end(), 0));
  double terms = 0, triangles = 0;
  for (uint32_t s : plan.segment_order) {
    const DrawSegment& seg = tables.segments[s];
    const uint32_t full = std::min(plan.term_count, seg.term_count);
    const uint32_t drawn = plan.segment_terms.empty() ? full : std::min(full, plan.segment_terms[s]);
    terms += double(seg.triangle_count) * drawn;
    triangles += seg.triangle_count;
    if (drawn < full) ++out->segments_reduced;
  }
  out->mean_terms_drawn = triangles > 0 ? terms / triangles : 0.0;
}

}  // namespace

Result<FramePlan> Renderer::plan(const ViewCamera& camera, const FrameSettings& settings) const {
  if (!scene_) return Status(StatusCode::InvalidArgument, "render: no scene loaded");
  if (camera.width == 0 || camera.height == 0 || !(camera.fx > 0) || !(camera.fy > 0))
    return Status(StatusCode::InvalidArgument, "render: the camera needs a size and positive focal lengths");
  if (settings.mode == RenderMode::Fused && !device_.capabilities.fused_mode)
    return Status(StatusCode::MissingFeature,
                  std::string("render: the fused mode binds ") + std::to_string(LFM_FUSED_MAX_ATLASES) +
                      " samplers per stage, more than \"" + device_.properties.deviceName + "\" allows");
  if (settings.mode == RenderMode::Fused && scene_->all_atlases_set == VK_NULL_HANDLE &&
      scene_->direct_set == VK_NULL_HANDLE)
    return Status(StatusCode::Unsupported, "render: the fused mode binds at most " +
                                               std::to_string(LFM_FUSED_MAX_ATLASES) + " atlases; this file has " +
                                               std::to_string(scene_->textures.atlases.size()));
  const SceneTables& tables = scene_->tables;
  FramePlan plan;
  plan.mode = settings.mode;
  plan.term_count = std::min(settings.term_count, tables.term_count);
  plan.readback = settings.readback;
  plan.draw_scene = settings.draw_scene;

  std::vector<Vec3> lo, hi;
  Vec3 all_lo = tables.segments.front().bounds_min, all_hi = tables.segments.front().bounds_max;
  for (const DrawSegment& s : tables.segments) {
    lo.push_back(s.bounds_min);
    hi.push_back(s.bounds_max);
    all_lo = {std::min(all_lo.x, s.bounds_min.x), std::min(all_lo.y, s.bounds_min.y),
              std::min(all_lo.z, s.bounds_min.z)};
    all_hi = {std::max(all_hi.x, s.bounds_max.x), std::max(all_hi.y, s.bounds_max.y),
              std::max(all_hi.z, s.bounds_max.z)};
  }
  double near_z = 0, far_z = 0;
  depthRange(camera, all_lo, all_hi, &near_z, &far_z);
  if (settings.segment_order.empty()) {
    plan.segment_order = frontToBack(camera, lo, hi);
  } else {
    std::vector<uint32_t> sorted = settings.segment_order;
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 0; i < sorted.size(); ++i)
      if (sorted.size() != tables.segments.size() || sorted[i] != i)
        return Status(StatusCode::InvalidArgument, "render: segment_order is not a permutation of the " +
                                                       std::to_string(tables.segments.size()) + " segments");
    plan.segment_order = settings.segment_order;
  }
  if (settings.cull_segments) {
    std::erase_if(plan.segment_order, [&](uint32_t s) { return boxOutsideView(camera, lo[s], hi[s], near_z, far_z); });
    plan.visible_chunks.resize(tables.chunk_bounds_min.size());
    for (size_t c = 0; c < plan.visible_chunks.size(); ++c)
      plan.visible_chunks[c] =
          !boxOutsideView(camera, tables.chunk_bounds_min[c], tables.chunk_bounds_max[c], near_z, far_z);
  }
  plan.cull_back_faces = settings.back_face_culling == BackFaceCulling::Always ||
                         (settings.back_face_culling == BackFaceCulling::WhereSafe && tables.closed_oriented &&
                          !nearPlaneMayCutBox(camera, tables.bounds_min, tables.bounds_max, near_z));
  if (settings.term_lod) {
    plan.segment_terms.resize(tables.segments.size());
    for (size_t s = 0; s < tables.segments.size(); ++s)
      plan.segment_terms[s] =
          termLodCount(tables.term_stats[s], std::min(plan.term_count, tables.segments[s].term_count),
                       projectedBoxPixels(camera, lo[s], hi[s]), settings.exposure, settings.term_lod_limits);
  }
  plan.push.clip_from_world = clipFromWorld(camera, near_z, far_z);
  plan.push.eye = {float(camera.position[0]), float(camera.position[1]), float(camera.position[2]), 1.0f};
  plan.push.triangle_count = uint32_t(tables.triangles.size());
  plan.push.vertex_count = uint32_t(tables.vertices.size());
  plan.push.exposure = settings.exposure;
  plan.push.reflected_terms_low = uint32_t(tables.reflected_terms);
  plan.push.reflected_terms_high = uint32_t(tables.reflected_terms >> 32);
  return plan;
}

Status Renderer::ensureTargets(std::unique_ptr<FrameTargets>* targets, uint32_t width, uint32_t height) {
  if (*targets && (*targets)->width == width && (*targets)->height == height) return Status::ok();
  if (*targets) destroyFrameTargets(device_, targets->get());
  targets->reset();
  LFM_ASSIGN_OR_RETURN(FrameTargets created, createFrameTargets(device_, pipelines_, width, height));
  *targets = std::make_unique<FrameTargets>(created);
  return Status::ok();
}

Status Renderer::waitForSlot(FrameSlot* slot, double* seconds) {
  if (!slot->pending) return Status::ok();
  const VkResult waited = vkWaitForFences(device_.device, 1, &slot->commands.fence, VK_TRUE, options_.fence_timeout_ns);
  if (waited == VK_TIMEOUT)
    return {StatusCode::Timeout, "the GPU did not finish a presented frame within " +
                                     std::to_string(options_.fence_timeout_ns / 1000000) + " ms"};
  if (waited != VK_SUCCESS) return statusFromVk(waited, "vkWaitForFences");
  slot->pending = false;
  if (seconds) *seconds = nowSeconds() - slot->submitted_at;
  return Status::ok();
}

Result<uint32_t> Renderer::waitForFrameSlot() {
  LFM_RETURN_IF_ERROR(waitForSlot(&slots_[next_slot_], nullptr));
  return next_slot_;
}

Status Renderer::waitForSwapchainFrames() {
  for (FrameSlot& slot : slots_) LFM_RETURN_IF_ERROR(waitForSlot(&slot, nullptr));
  return Status::ok();
}

Status Renderer::ensurePassTimestamps(uint32_t queries) {
  if (pass_timestamps_ != VK_NULL_HANDLE && pass_timestamp_count_ >= queries) return Status::ok();
  if (pass_timestamps_ != VK_NULL_HANDLE) vkDestroyQueryPool(device_.device, pass_timestamps_, nullptr);  // idle
  pass_timestamps_ = VK_NULL_HANDLE;
  pass_timestamp_count_ = 0;
  VkQueryPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = queries;
  const VkResult created = vkCreateQueryPool(device_.device, &info, nullptr, &pass_timestamps_);
  if (created != VK_SUCCESS) return statusFromVk(created, "creating the per-pass timestamp query pool");
  pass_timestamp_count_ = queries;
  return Status::ok();
}

void Renderer::readPassTimes(const FramePlan& plan, FrameImages* out) const {
  const std::vector<std::string> names = framePassNames(plan);
  std::vector<uint64_t> queries(2 * (names.size() + 1));  // the markers and their spares (recordFrame)
  if (vkGetQueryPoolResults(device_.device, pass_timestamps_, 0, uint32_t(queries.size()),
                            queries.size() * sizeof(uint64_t), queries.data(), sizeof(uint64_t),
                            VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
    return;  // not available: no per-pass times rather than wrong ones
  std::vector<uint64_t> ticks(names.size() + 1);
  for (size_t i = 0; i < ticks.size(); ++i) ticks[i] = queries[2 * i];
  // Differences modulo 2^validBits, so that a counter wrapping between two queries still subtracts.
  const uint64_t mask = device_.timestamp_valid_bits >= 64 ? ~0ull : (1ull << device_.timestamp_valid_bits) - 1;
  for (size_t i = 0; i < names.size(); ++i) {
    const double seconds = double((ticks[i + 1] - ticks[i]) & mask) * device_.properties.limits.timestampPeriod * 1e-9;
    out->gpu_passes.push_back({names[i], seconds});
  }
}

Result<FrameImages> Renderer::renderToSwapchainImage(const ViewCamera& camera, const FrameSettings& settings,
                                                     const PresentImage& image) {
  FrameSettings no_readback = settings;
  no_readback.readback = false;
  LFM_ASSIGN_OR_RETURN(FramePlan frame, plan(camera, no_readback));
  if (image.image == VK_NULL_HANDLE) return Status(StatusCode::InvalidArgument, "renderToSwapchainImage: no image");
  if (image.extent.width != camera.width || image.extent.height != camera.height)
    return Status(StatusCode::InvalidArgument, "renderToSwapchainImage: the image is " +
                                                   std::to_string(image.extent.width) + "x" +
                                                   std::to_string(image.extent.height) + ", the camera " +
                                                   std::to_string(camera.width) + "x" + std::to_string(camera.height));
  if (!presentFormatSupported(device_, image.format))
    return Status(StatusCode::MissingFeature,
                  "renderToSwapchainImage: cannot copy or blit R8G8B8A8_SRGB into format " +
                      std::to_string(int(image.format)) + " on \"" + device_.properties.deviceName +
                      "\" (supported: R8G8B8A8_SRGB, R8G8B8A8_UNORM, B8G8R8A8_SRGB with blits)");
  FrameImages out;
  out.width = camera.width;
  out.height = camera.height;
  FrameSlot& slot = slots_[next_slot_];
  LFM_RETURN_IF_ERROR(waitForSlot(&slot, &out.seconds));  // its targets and buffers are free after
  if (slot.commands.pool == VK_NULL_HANDLE) {
    LFM_ASSIGN_OR_RETURN(slot.commands, createCommandContext(device_));
  }
  if (!slot.present) {
    LFM_ASSIGN_OR_RETURN(PresentTarget target, createPresentTarget(device_));
    slot.present = std::make_unique<PresentTarget>(target);
  }
  LFM_RETURN_IF_ERROR(ensureTargets(&slot.targets, camera.width, camera.height));
  LFM_RETURN_IF_ERROR(beginCommands(device_, slot.commands));
  countDrawn(frame, scene_->tables, &out);
  out.back_faces_culled = frame.cull_back_faces;
  out.draws = recordFrame(slot.commands.commands, pipelines_, *scene_, *slot.targets, frame);
  LFM_RETURN_IF_ERROR(recordPresent(slot.commands.commands, device_, slot.present.get(), *slot.targets, image));
  slot.submitted_at = nowSeconds();
  LFM_RETURN_IF_ERROR(submitPresent(device_, slot.commands.commands, slot.commands.fence, image));
  slot.pending = true;
  next_slot_ = (next_slot_ + 1) % kFramesInFlight;
  if (image.capture) {
    LFM_RETURN_IF_ERROR(waitForSlot(&slot, &out.seconds));
    out.output.resize(size_t(out.width) * out.height * 4);
    copyCapturedPixels(*slot.present, image, out.output.data());
  }
  return out;
}

Result<FrameImages> Renderer::render(const ViewCamera& camera, const FrameSettings& settings) {
  LFM_ASSIGN_OR_RETURN(FramePlan frame, plan(camera, settings));
  LFM_RETURN_IF_ERROR(ensureTargets(&targets_, camera.width, camera.height));
  const bool time_passes = settings.pass_timestamps && timestamps_ != VK_NULL_HANDLE;
  if (time_passes) {
    LFM_RETURN_IF_ERROR(ensurePassTimestamps(2 * (uint32_t(framePassNames(frame).size()) + 1)));
    frame.pass_timestamps = pass_timestamps_;
  }
  LFM_RETURN_IF_ERROR(beginCommands(device_, commands_));
  FrameImages out;
  out.width = camera.width;
  out.height = camera.height;
  countDrawn(frame, scene_->tables, &out);
  out.back_faces_culled = frame.cull_back_faces;
  if (time_passes) vkCmdResetQueryPool(commands_.commands, pass_timestamps_, 0, pass_timestamp_count_);
  // Timestamps only at the frame's ends unless asked: between passes they force lavapipe to flush.
  if (timestamps_ != VK_NULL_HANDLE) {
    vkCmdResetQueryPool(commands_.commands, timestamps_, 0, 2);
    vkCmdWriteTimestamp2(commands_.commands, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps_, 0);
  }
  out.draws = recordFrame(commands_.commands, pipelines_, *scene_, *targets_, frame);
  if (timestamps_ != VK_NULL_HANDLE)
    vkCmdWriteTimestamp2(commands_.commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps_, 1);
  const auto start = std::chrono::steady_clock::now();
  LFM_RETURN_IF_ERROR(submitAndWait(device_, commands_, options_.fence_timeout_ns));
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (timestamps_ != VK_NULL_HANDLE) {
    uint64_t ticks[2] = {};
    if (vkGetQueryPoolResults(device_.device, timestamps_, 0, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                              VK_QUERY_RESULT_64_BIT) == VK_SUCCESS) {
      const uint64_t mask = device_.timestamp_valid_bits >= 64 ? ~0ull : (1ull << device_.timestamp_valid_bits) - 1;
      out.gpu_seconds = double((ticks[1] - ticks[0]) & mask) * device_.properties.limits.timestampPeriod * 1e-9;
    }
  }
  if (time_passes) readPassTimes(frame, &out);
  if (!settings.readback) return out;

  const size_t pixels = size_t(out.width) * out.height;
  out.accumulation.resize(pixels * 4);
  const auto* half = static_cast<const uint16_t*>(targets_->accumulation_readback.mapped);
  for (size_t i = 0; i < pixels * 4; ++i) out.accumulation[i] = halfToFloat(half[i]);
  out.output.resize(pixels * 4);
  std::memcpy(out.output.data(), targets_->output_readback.mapped, pixels * 4);
  return out;
}

}  // namespace lfm::renderer
