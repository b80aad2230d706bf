// lfmsample: writes the built-in sample .lfm (see sample_lfm.h), crash-safely.

#include <iostream>
#include <string>

#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/writer.h"
#include "lfmformat/sample_file.h"

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cerr << "usage: lfmsample OUT.lfm\n"
                 "Writes a small built-in .lfm (an octahedron with two synthetic PCA terms). An existing\n"
                 "OUT.lfm is replaced only if the new file was written completely.\n"
                 "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 4 write failed.\n";
    return argc == 2 ? lfm::kExitOk : lfm::kExitUsage;
  }
  lfm::Status status = lfm::writeLfmFile(argv[1], lfm::makeSampleLfm());
  if (!status.isOk()) {
    std::cerr << "lfmsample: " << status.message() << "\n";
    return lfm::exitCodeFor(status);
  }
  std::cout << "wrote " << argv[1] << "\n";
  return lfm::kExitOk;
}
