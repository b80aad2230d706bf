// checkRenderableViewMapping: every view mapping the format defines but this build does not
// evaluate is refused with a message naming the term, the field and its value; such a file still
// reads, validates and round-trips, since the format defines it.

#include "lfmformat/view_mapping.h"

#include <gtest/gtest.h>

#include <string>

#include "lfmformat/reader.h"
#include "lfmformat/sample_file.h"
#include "lfmformat/validate.h"
#include "lfmformat/writer.h"

namespace lfm {
namespace {

void expectRefused(const LfmFile& file, const std::string& expected_field) {
  const Status s = checkRenderableViewMapping(file);
  ASSERT_FALSE(s.isOk()) << "expected a refusal naming " << expected_field;
  EXPECT_EQ(s.code(), StatusCode::Unsupported);
  EXPECT_NE(s.message().find("term 2 of 2 has " + expected_field), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("evaluates only view_projection 0 (orthographic XY map) with view_parameterisation 0 "
                             "(view direction in the vertex frame) or view_parameterisation 1"),
            std::string::npos)
      << s.message();
}

TEST(ViewMapping, VertexFrameXYMapIsRenderable) {
  EXPECT_TRUE(checkRenderableViewMapping(makeSampleLfm()).isOk());
  LfmFile no_terms;
  EXPECT_TRUE(checkRenderableViewMapping(no_terms).isOk());
}

// Both parameterisations with the XY map, per term: all reflected, or mixed in one file.
TEST(ViewMapping, ReflectedXYMapIsRenderableAlsoMixedWithTheVertexFrame) {
  LfmFile file = makeSampleLfm();
  ASSERT_EQ(file.terms.size(), 2u);
  file.terms[1].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  EXPECT_TRUE(checkRenderableViewMapping(file).isOk());
  file.terms[0].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  EXPECT_TRUE(checkRenderableViewMapping(file).isOk());
}

TEST(ViewMapping, EveryOtherDefinedValueIsRefusedNamingTermFieldAndValue) {
  LfmFile file = makeSampleLfm();
  ASSERT_EQ(file.terms.size(), 2u);
  file.terms[1].view_projection = ViewProjection::HemiOctahedral;
  expectRefused(file, "view_projection 1 (hemi-octahedral)");
  file.terms[1].view_projection = ViewProjection::Concentric;
  expectRefused(file, "view_projection 2 (concentric)");
  // The projection is refused whatever the parameterisation.
  file.terms[1].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  expectRefused(file, "view_projection 2 (concentric)");
  file.terms[1].view_projection = ViewProjection::HemiOctahedral;
  expectRefused(file, "view_projection 1 (hemi-octahedral)");
}

// A value outside the enum (which validateModel rejects too) is refused here on its own.
TEST(ViewMapping, UndefinedParameterisationIsRefused) {
  LfmFile file = makeSampleLfm();
  file.terms[1].view_parameterisation = static_cast<ViewParameterisation>(2);
  expectRefused(file, "view_parameterisation 2 (undefined)");
}

TEST(ViewMapping, RefusedFilesAreStillValidAndRoundTrip) {
  LfmFile file = makeSampleLfm();
  file.terms[0].view_parameterisation = ViewParameterisation::ReflectedAboutNormal;
  file.terms[1].view_projection = ViewProjection::Concentric;
  EXPECT_TRUE(validateModel(file).isOk());
  Result<std::vector<uint8_t>> bytes = serializeLfm(file);
  ASSERT_TRUE(bytes.isOk()) << bytes.status().toString();
  Result<LfmFile> read = readLfm(bytes.value());
  ASSERT_TRUE(read.isOk()) << read.status().toString();
  EXPECT_EQ(read.value().terms, file.terms);
  // The first offending term is the one named.
  const Status s = checkRenderableViewMapping(read.value());
  EXPECT_NE(s.message().find("term 2 of 2 has view_projection 2"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace lfm
