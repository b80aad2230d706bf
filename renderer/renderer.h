#pragma once
// Renders a loaded .lfm offscreen with Vulkan 1.3, or into a swapchain image the app hands it (no
// window code): the owner of the instance, the app's surface, the device, pipelines, uploaded
// scene and frame targets, destroyed in reverse order of creation.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lfmformat/model.h"
#include "renderer/atlas_textures.h"
#include "renderer/device.h"
#include "renderer/frame_commands.h"
#include "renderer/instance.h"
#include "renderer/present_target.h"
#include "renderer/term_lod.h"
#include "renderer/view_camera.h"
#include "renderer/vk_status.h"

namespace lfm::renderer {

struct RendererOptions {
  InstanceOptions instance;
  DeviceOptions device;
  uint64_t fence_timeout_ns = 20'000'000'000ull;  // per submission; lavapipe at 4K needs seconds
  Bc1Upload bc1_upload = Bc1Upload::Auto;         // how loadScene uploads BC1 atlases
  // The order of loadScene's draw lists within each draw (the image is the same either way).
  TriangleOrder triangle_order = TriangleOrder::Clustered;
  // For a window: called once the instance exists (with instance.extensions enabled), before the
  // device is chosen; the surface it returns becomes device.present_surface and is owned by the
  // renderer from then on (destroyed after the device, before the instance), also when create
  // fails later. Empty: offscreen only. An error it returns is create's error.
  std::function<Result<VkSurfaceKHR>(VkInstance)> create_surface;
};

// Axis-aligned bounds of a loaded scene, world space.
struct SceneBounds {
  Vec3 min, max;
};

enum class BackFaceCulling { Off, WhereSafe, Always };

struct FrameSettings {
  RenderMode mode = RenderMode::MultiPass;
  uint32_t term_count = UINT32_MAX;     // terms drawn: min(this, K), progressive 0 … K
  float exposure = 1.0f;                // linear multiplier before sRGB encoding
  std::vector<uint32_t> segment_order;  // empty: front to back from the camera
  bool readback = true;                 // copy the images back (off for timing)
  bool draw_scene = true;               // false: clear and resolve only (a benchmark's fixed cost)
  // Skip segments whose stored box is wholly outside the view (boxOutsideView), and the parts of
  // draw lists in a culling chunk outside it (SceneTables::chunk_bounds_min/max): no pass draws
  // them. The images are bit-identical either way (they add nothing to any pixel); off only to
  // measure what culling saves.
  bool cull_segments = true;
  // Back faces culled in every pass (FramePlan::cull_back_faces). WhereSafe (the default): when
  // the file says its mesh is closed and outward-oriented (Geometry::closed_oriented) and the
  // near plane cannot cut into its box (nearPlaneMayCutBox); back faces are hidden behind front
  // faces then, so the image is Off's, bit for bit but at the rare silhouette pixel where a back
  // face's depth rounded to the front face's and won (culled, it shows the front face). Off
  // exists to measure what culling saves.
  // Always: whatever the file and eye, which shows an open or inward-wound mesh's back faces as
  // holes (for inspecting winding, and for tests that need culling to show).
  BackFaceCulling back_face_culling = BackFaceCulling::WhereSafe;
  // Terms by need (term_lod.h): each segment leaves out the trailing terms its projected size
  // makes invisible within term_lod_limits (FramePlan::segment_terms). Off: every segment draws
  // min(term_count, its stored count), bit-identical to a renderer without LOD.
  bool term_lod = false;
  TermLodLimits term_lod_limits;
  // render() only: a GPU timestamp after every pass (FrameImages::gpu_passes). Each one makes
  // lavapipe finish the work before it, so such a frame is slower than one without.
  bool pass_timestamps = false;
};

// GPU time of one pass of a frame (framePassNames: "diffuse", "term1" … "termK", "resolve").
struct GpuPassTime {
  std::string name;
  double seconds = 0;
};

struct FrameImages {
  uint32_t width = 0, height = 0;
  std::vector<float> accumulation;  // width × height × 4: linear RGB + coverage, rows top to bottom
  std::vector<uint8_t> output;      // width × height × 4: sRGB-encoded RGBA8 after exposure
  uint32_t draws = 0;               // draw calls recorded (resolve included)
  double seconds = 0;               // submission to fence signal, wall clock
  double gpu_seconds = -1;          // GPU timestamps at the frame's start and end; −1: unsupported
  uint32_t segments_drawn = 0;      // segments left after culling (FrameSettings::cull_segments)
  uint32_t chunks_culled = 0;       // of SceneTables' culling chunks (≤ kCullChunkTriangles each)
  bool back_faces_culled = false;   // this frame culled back faces (FrameSettings::back_face_culling)
  // Over the segments drawn, weighted by their triangles: the mean of the terms each draws
  // (min(term_count, its stored count), fewer with term LOD); and how many term LOD reduced.
  double mean_terms_drawn = 0;
  uint32_t segments_reduced = 0;
  // With FrameSettings::pass_timestamps on a device with timestamps: every pass in order (the
  // first includes the clears; readback copies are in none); empty otherwise.
  std::vector<GpuPassTime> gpu_passes;
};

class Renderer {
 public:
  // Creates instance and device and the pipelines. Errors: createInstance's, createDevice's.
  static Result<std::unique_ptr<Renderer>> create(const RendererOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads `file` (replacing any scene loaded before). Errors: InvalidData for a file the
  // renderer cannot draw, Unsupported for a term whose view mapping the shaders do not evaluate
  // (checkRenderableViewMapping: a projection other than the XY map; both the exit code of a bad
  // file), MissingFeature for BC1 with Bc1Upload::Native on a device without BC1 sampling, Vulkan
  // failures. The file may be dropped afterwards.
  Status loadScene(const LfmFile& file);

  // Renders the loaded scene. Errors: InvalidArgument (no scene, a camera without positive
  // focal lengths or size, a segment_order that is not a permutation), MissingFeature (Fused on a
  // device without fused_mode), Unsupported (Fused on a file with more atlases than it binds), DeviceLost, OutOfMemory,
  // Timeout.
  Result<FrameImages> render(const ViewCamera& camera, const FrameSettings& settings);

  // Renders the loaded scene as render() does (settings.readback is ignored: nothing is read
  // back) and puts it into `image` (present_target.h): overlay, copy or blit, PRESENT_SRC_KHR
  // layout; the submission waits on image.wait and signals image.signal. Up to kFramesInFlight
  // frames run at once: the call records into frame slot waitForFrameSlot() (waiting for that
  // slot's previous frame) and returns after submitting, except with image.capture, where it
  // waits for its own frame. FrameImages: size, draws, segments_drawn, chunks_culled, mean_terms_drawn, segments_reduced; seconds is submission to observed end of
  // the frame waited for (this one with capture, else the slot's previous one; 0 when none);
  // output holds the image's pixels as RGBA8 when image.capture, else it is empty. Errors:
  // render()'s; InvalidArgument when image.extent differs from the camera's size or image.image
  // is null; MissingFeature for a format presentFormatSupported() rejects.
  Result<FrameImages> renderToSwapchainImage(const ViewCamera& camera, const FrameSettings& settings,
                                             const PresentImage& image);
  // The frame slot (0 … kFramesInFlight − 1) the next renderToSwapchainImage records into, once
  // the frame it held last has finished; the caller's per-slot objects (the acquire semaphore
  // that frame waited on) are free again after it. Errors: Timeout, DeviceLost.
  Result<uint32_t> waitForFrameSlot();
  // Waits for every submitted swapchain frame (loadScene does, before replacing the scene).
  Status waitForSwapchainFrames();

  const Device& device() const { return device_; }
  VkInstance instance() const { return instance_.instance; }
  VkSurfaceKHR presentSurface() const { return surface_; }  // from create_surface, or VK_NULL_HANDLE
  bool validationEnabled() const { return instance_.validation_enabled; }
  uint32_t sceneTermCount() const;
  uint32_t sceneSegmentCount() const;
  // Whether the fused mode draws the loaded scene with direct bindings (directAtlasSlots), one
  // slot per term's atlas pair, rather than selecting among every atlas per fetch.
  bool sceneFusedDirect() const;
  // The shader build the loaded scene draws with: Reflect when one of its terms is addressed by the
  // reflected direction, View otherwise (and with no scene).
  SceneVariant sceneVariant() const;
  uint32_t sceneTriangleCount() const;
  // The union of the segments' bounds; all zero when no scene is loaded.
  SceneBounds sceneBounds() const;
  // Bytes of the loaded scene on the GPU as allocated: its atlases (as uploaded: BC1 stays
  // 8 bytes per 4×4 block natively, 64 once decoded to RGBA8) and its storage buffers.
  uint64_t sceneTextureBytes() const;
  uint64_t sceneBufferBytes() const;
  // Replaces RendererOptions::fence_timeout_ns (the benchmark's --gpu-timeout-ms; tests force a
  // Timeout with 0).
  void setFenceTimeout(uint64_t timeout_ns) { options_.fence_timeout_ns = timeout_ns; }
  void setFenceTimeoutForTesting(uint64_t timeout_ns) { setFenceTimeout(timeout_ns); }
  // Applies to the next loadScene.
  void setBc1Upload(Bc1Upload bc1) { options_.bc1_upload = bc1; }
  void setTriangleOrder(TriangleOrder order) { options_.triangle_order = order; }

 private:
  Renderer() = default;
  Result<FramePlan> plan(const ViewCamera& camera, const FrameSettings& settings) const;
  // (Re)creates *targets for this size; the targets must be idle.
  Status ensureTargets(std::unique_ptr<FrameTargets>* targets, uint32_t width, uint32_t height);
  Status ensurePassTimestamps(uint32_t queries);  // (re)creates pass_timestamps_ with ≥ queries
  void readPassTimes(const FramePlan& plan, FrameImages* out) const;

  RendererOptions options_;
  Instance instance_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;  // created by options_.create_surface, owned
  Device device_;
  CommandContext commands_;
  Pipelines pipelines_;
  std::unique_ptr<GpuScene> scene_;
  std::unique_ptr<FrameTargets> targets_;
  // The swapchain frames in flight, one slot each, made by the first renderToSwapchainImage.
  struct FrameSlot {
    CommandContext commands;
    std::unique_ptr<FrameTargets> targets;
    std::unique_ptr<PresentTarget> present;  // per slot: its overlay buffer is written by the host
    bool pending = false;                    // submitted, fence not yet waited for
    double submitted_at = 0;                 // steady-clock seconds
  };
  Status waitForSlot(FrameSlot* slot, double* seconds);
  FrameSlot slots_[kFramesInFlight];
  uint32_t next_slot_ = 0;
  VkQueryPool timestamps_ = VK_NULL_HANDLE;  // 2 queries: frame start, frame end
  VkQueryPool pass_timestamps_ = VK_NULL_HANDLE;  // FrameSettings::pass_timestamps: 2 per pass + 2
  uint32_t pass_timestamp_count_ = 0;             // queries in pass_timestamps_
};

}  // namespace lfm::renderer
