#pragma once
// SPIR-V modules compiled from shaders/ at build time and embedded in the binary, so the
// renderer needs no shader files at run time.

#include <cstdint>
#include <span>

namespace lfm::renderer {

enum class ShaderId {
  TriangleVertex,   // lfm_triangle.vert: every scene pass
  DiffuseFragment,  // lfm_diffuse.frag
  TermFragment,     // lfm_term.frag: multi-pass mode, one term and atlas pair per draw
  FusedFragment,    // lfm_fused.frag: every term in one pass
  FusedDirectFragment,  // lfm_fused_direct.frag: the same with one slot per term's atlas (no switch)
  ResolveVertex,    // lfm_resolve.vert
  ResolveFragment,  // lfm_resolve.frag
  OverlayVertex,    // lfm_overlay.vert: text rectangles over a presented frame
  OverlayFragment,  // lfm_overlay.frag
};
inline constexpr ShaderId kAllShaders[] = {
    ShaderId::TriangleVertex, ShaderId::DiffuseFragment, ShaderId::TermFragment,  ShaderId::FusedFragment,
    ShaderId::FusedDirectFragment, ShaderId::ResolveVertex,  ShaderId::ResolveFragment, ShaderId::OverlayVertex, ShaderId::OverlayFragment};

// The module's words (never empty).
std::span<const uint32_t> shaderSpirv(ShaderId id);

}  // namespace lfm::renderer
