#include "lfmformat/view_mapping.h"

#include <string>

namespace lfm {
namespace {

// "view_projection 1 (hemi-octahedral)"
std::string describe(const char* field, uint32_t value, const char* name) {
  return std::string(field) + " " + std::to_string(value) + " (" + name + ")";
}

// The parameterisations every evaluator implements (with the orthographic XY projection only).
bool evaluatedParameterisation(ViewParameterisation value) {
  return value == ViewParameterisation::VertexFrame || value == ViewParameterisation::ReflectedAboutNormal;
}

}  // namespace

const char* viewParameterisationName(ViewParameterisation value) {
  switch (value) {
    case ViewParameterisation::VertexFrame: return "view direction in the vertex frame";
    case ViewParameterisation::ReflectedAboutNormal: return "view direction reflected about the normal";
  }
  return "undefined";
}

const char* viewProjectionName(ViewProjection value) {
  switch (value) {
    case ViewProjection::OrthographicXY: return "orthographic XY map";
    case ViewProjection::HemiOctahedral: return "hemi-octahedral";
    case ViewProjection::Concentric: return "concentric";
  }
  return "undefined";
}

Status checkRenderableViewMapping(const LfmFile& file) {
  for (size_t k = 0; k < file.terms.size(); ++k) {
    const TermRecord& t = file.terms[k];
    std::string field;
    if (!evaluatedParameterisation(t.view_parameterisation))
      field = describe("view_parameterisation", uint32_t(t.view_parameterisation),
                       viewParameterisationName(t.view_parameterisation));
    else if (t.view_projection != ViewProjection::OrthographicXY)
      field = describe("view_projection", uint32_t(t.view_projection), viewProjectionName(t.view_projection));
    else
      continue;
    return {
        StatusCode::Unsupported,
        "TERM: term " + std::to_string(k + 1) + " of " + std::to_string(file.terms.size()) + " has " + field +
            "; the format defines it, but this build evaluates only " +
            describe("view_projection", 0, viewProjectionName(ViewProjection::OrthographicXY)) + " with " +
            describe("view_parameterisation", 0, viewParameterisationName(ViewParameterisation::VertexFrame)) + " or " +
            describe("view_parameterisation", 1, viewParameterisationName(ViewParameterisation::ReflectedAboutNormal))};
  }
  return Status::ok();
}

}  // namespace lfm
