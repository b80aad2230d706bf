#pragma once
// The check every culling test makes: culling changes which draws run, never a pixel.

#include <functional>

#include "renderer/renderer.h"

namespace lfm::render_testing {

// The same view with a culling switch on and off (set_culling(settings, on) sets it), in every
// mode the device has: bit-identical accumulation and output (no tolerance: culled triangles add
// nothing to any pixel, and the others keep their order), except for at most
// max_differing_fraction of the covered pixels where the caller says why some may differ;
// `check(culled, unculled)` adds each test's own expectations on the pair.
void expectCullingChangesNoPixel(
    renderer::Renderer& renderer, const renderer::ViewCamera& camera,
    const std::function<void(renderer::FrameSettings&, bool)>& set_culling,
    const std::function<void(const renderer::FrameImages&, const renderer::FrameImages&)>& check,
    double max_differing_fraction = 0);

// The same for frustum culling (FrameSettings::cull_segments).
void expectCullingChangesNoPixel(
    renderer::Renderer& renderer, const renderer::ViewCamera& camera,
    const std::function<void(const renderer::FrameImages&, const renderer::FrameImages&)>& check);

}  // namespace lfm::render_testing
