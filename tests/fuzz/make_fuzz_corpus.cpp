// make_fuzz_corpus DIR: writes the fuzzer's seed files, each reference .lfm in both modes.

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
  const lfm::LfmFile models[] = {lfm::makeSampleLfm(), lfm::test::minimalLfm(), no_terms};
  int n = 0;
  for (const lfm::LfmFile& model : models) {
    std::vector<uint8_t> bytes = lfm::test::bytesOf(model);
    for (uint8_t mode : {0, 1}) {
      std::ofstream out(std::string(argv[1]) + "/seed" + std::to_string(n++) + ".bin", std::ios::binary);
      out.put(char(mode));
      out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    }
  }
  std::cout << "wrote " << n << " seeds to " << argv[1] << "\n";
  return 0;
}
