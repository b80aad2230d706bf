// make_fuzz_corpus DIR: writes the fuzzer's seed files, each reference .lfm in both modes: the
// reference models as current files (compact FRMC, DIFC, SRFC, VRFC), the sample as a 1.0 file,
// the sample with a frame FRMC cannot hold (a current file with an f32 FRAM), and the sample with
// GEOM's closed_oriented flag.

#include <cmath>
#include <fstream>
#include <iostream>

#include "lfmformat/lfm_test_files.h"
#include "lfmformat/sample_file.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_fuzz_corpus DIR\n";
    return 2;
  }
  lfm::LfmFile no_terms = lfm::makeSampleLfm();
  no_terms.terms.clear(), no_terms.surface_refs.clear(), no_terms.view_refs.clear();
  for (lfm::Segment& s : no_terms.segments) s.term_count = 0;
  lfm::LfmFile f32_frames = lfm::makeSampleLfm();
  f32_frames.frames[0].tangent.x = std::nextafter(f32_frames.frames[0].tangent.x, 2.0f);
  lfm::LfmFile closed = lfm::makeSampleLfm();
  closed.geometry.closed_oriented = true;  // 1.2's GEOM flag: the fuzzer reaches the closure check
  lfm::WriteOptions legacy;
  legacy.legacy_1_0 = true;
  const std::vector<uint8_t> files[] = {lfm::test::bytesOf(lfm::makeSampleLfm()),
                                        lfm::test::bytesOf(lfm::test::minimalLfm()),
                                        lfm::test::bytesOf(no_terms),
                                        lfm::test::bytesOf(lfm::makeSampleLfm(), legacy),
                                        lfm::test::bytesOf(f32_frames),
                                        lfm::test::bytesOf(closed)};
  int n = 0;
  for (const std::vector<uint8_t>& bytes : files) {
    for (uint8_t mode : {0, 1}) {
      std::ofstream out(std::string(argv[1]) + "/seed" + std::to_string(n++) + ".bin", std::ios::binary);
      out.put(char(mode));
      out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
  }
  std::cout << "wrote " << n << " seeds to " << argv[1] << "\n";
  return 0;
}
