#pragma once
// SPIR-V modules compiled from shaders/ at build time and embedded in the binary, so the
// renderer needs no shader files at run time.

#include <cstdint>
#include <span>

namespace lfm::renderer {

enum class ShaderId {
  TriangleVertex,       // lfm_triangle.vert: every scene pass
  DiffuseFragment,      // lfm_diffuse.frag
  TermFragment,         // lfm_term.frag: multi-pass mode, one term and atlas pair per draw
  FusedFragment,        // lfm_fused.frag: every term in one pass
  FusedDirectFragment,  // lfm_fused_direct.frag: the same with one slot per term's atlas (no switch)
  ResolveVertex,        // lfm_resolve.vert
  ResolveFragment,      // lfm_resolve.frag
  OverlayVertex,        // lfm_overlay.vert: text rectangles over a presented frame
  OverlayFragment,      // lfm_overlay.frag
  // The scene-pass shaders above built with LFM_REFLECT=1 (lfm_scene.glsl): for files with a
  // reflected term (SceneVariant::Reflect in renderer/pipelines.h).
  TriangleVertexReflect,
  DiffuseFragmentReflect,
  TermFragmentReflect,
  FusedFragmentReflect,
  FusedDirectFragmentReflect,
};
inline constexpr ShaderId kAllShaders[] = {ShaderId::TriangleVertex,         ShaderId::DiffuseFragment,
                                           ShaderId::TermFragment,           ShaderId::FusedFragment,
                                           ShaderId::FusedDirectFragment,    ShaderId::ResolveVertex,
                                           ShaderId::ResolveFragment,        ShaderId::OverlayVertex,
                                           ShaderId::OverlayFragment,        ShaderId::TriangleVertexReflect,
                                           ShaderId::DiffuseFragmentReflect, ShaderId::TermFragmentReflect,
                                           ShaderId::FusedFragmentReflect,   ShaderId::FusedDirectFragmentReflect};

// The module's words (never empty).
std::span<const uint32_t> shaderSpirv(ShaderId id);

}  // namespace lfm::renderer
