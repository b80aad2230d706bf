#include "renderer/shader_library.h"

#include "shaders/lfm_diffuse_frag.h"
#include "shaders/lfm_diffuse_frag_reflect.h"
#include "shaders/lfm_fused_direct_frag.h"
#include "shaders/lfm_fused_direct_frag_reflect.h"
#include "shaders/lfm_fused_frag.h"
#include "shaders/lfm_fused_frag_reflect.h"
#include "shaders/lfm_overlay_frag.h"
#include "shaders/lfm_overlay_vert.h"
#include "shaders/lfm_resolve_frag.h"
#include "shaders/lfm_resolve_vert.h"
#include "shaders/lfm_term_frag.h"
#include "shaders/lfm_term_frag_reflect.h"
#include "shaders/lfm_triangle_vert.h"
#include "shaders/lfm_triangle_vert_reflect.h"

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
    case ShaderId::TriangleVertexReflect: return lfm_triangle_vert_reflect;
    case ShaderId::DiffuseFragmentReflect: return lfm_diffuse_frag_reflect;
    case ShaderId::TermFragmentReflect: return lfm_term_frag_reflect;
    case ShaderId::FusedFragmentReflect: return lfm_fused_frag_reflect;
    case ShaderId::FusedDirectFragmentReflect: return lfm_fused_direct_frag_reflect;
  }
  return {};
}

}  // namespace lfm::renderer
