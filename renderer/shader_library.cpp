#include "renderer/shader_library.h"

#include "shaders/lfm_diffuse_frag.h"
#include "shaders/lfm_fused_direct_frag.h"
#include "shaders/lfm_fused_frag.h"
#include "shaders/lfm_overlay_frag.h"
#include "shaders/lfm_overlay_vert.h"
#include "shaders/lfm_resolve_frag.h"
#include "shaders/lfm_resolve_vert.h"
#include "shaders/lfm_term_frag.h"
#include "shaders/lfm_triangle_vert.h"

namespace lfm::renderer {

std::span<const uint32_t> shaderSpirv(ShaderId id) {
  switch (id) {
    case ShaderId::TriangleVertex: return lfm_triangle_vert;
    case ShaderId::DiffuseFragment: return lfm_diffuse_frag;
    case ShaderId::TermFragment: return lfm_term_frag;
    case ShaderId::FusedFragment: return lfm_fused_frag;
    case ShaderId::FusedDirectFragment: return lfm_fused_direct_frag;
    case ShaderId::ResolveVertex: return lfm_resolve_vert;
    case ShaderId::ResolveFragment: return lfm_resolve_frag;
    case ShaderId::OverlayVertex: return lfm_overlay_vert;
    case ShaderId::OverlayFragment: return lfm_overlay_frag;
  }
  return {};
}

}  // namespace lfm::renderer
