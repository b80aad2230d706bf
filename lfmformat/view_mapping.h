#pragma once
// Which of the TERM view mappings (view_parameterisation × view_projection, docs/lfm-format.md)
// this build can evaluate. The format defines more than the renderer and the reference decoder
// implement; a file using the others is valid, but evaluating it with the §5.1 mapping would
// show wrong view-dependent colour without a word, so every evaluator of terms refuses it here.

#include <cstdint>

#include "lfmformat/model.h"
#include "lfmformat/status.h"

namespace lfm {

// The format's words for each value ("reflected about the normal", "hemi-octahedral"), or
// "undefined" for a value outside the enum.
const char* viewParameterisationName(ViewParameterisation value);
const char* viewProjectionName(ViewProjection value);

// Ok when every term of `file` uses view_projection 0 (orthographic XY map) with
// view_parameterisation 0 (view direction in the vertex frame) or 1 (reflected about the
// interpolated normal, docs/light-field-maps.md "Reflected view maps"), the mappings this build
// evaluates; a file without terms is Ok. Otherwise Unsupported, naming the first such term
// (1-based, as the validator does), the field, its value and what this build supports. Checks no
// other field: run validateModel for those.
Status checkRenderableViewMapping(const LfmFile& file);

}  // namespace lfm
