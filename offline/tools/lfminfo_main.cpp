// lfminfo: prints what an .lfm file holds, and with --validate proves it is well-formed.

#include <cstring>
#include <iostream>
#include <string>

#include "lfmformat/cli/exit_codes.h"
#include "offline/tools/lfminfo_report.h"

namespace {

const char* kUsage =
    "usage: lfminfo [--json] [--validate] FILE.lfm\n"
    "\n"
    "Prints the format version, the chunk table (type, required/optional, offset, size, CRC-32)\n"
    "and the metadata JSON (provenance, settings, statistics) of an .lfm file.\n"
    "\n"
    "  --json      machine-readable output on stdout\n"
    "  --validate  also read the whole file strictly: every checksum, every chunk, every\n"
    "              cross-reference; exits non-zero with the reason on stderr if anything is wrong\n"
    "  --help      this text\n"
    "\n"
    "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 3 invalid or unsupported file,\n"
    "4 file could not be read.\n";

}  // namespace

int main(int argc, char** argv) {
  lfm::InfoOptions options;
  std::string path;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return lfm::kExitOk;
    } else if (arg == "--json") {
      options.json = true;
    } else if (arg == "--validate") {
      options.validate = true;
    } else if (arg.starts_with("-") || !path.empty()) {
      std::cerr << "lfminfo: unexpected argument '" << arg << "'\n" << kUsage;
      return lfm::kExitUsage;
    } else {
      path = arg;
    }
  }
  if (path.empty()) {
    std::cerr << "lfminfo: no FILE given\n" << kUsage;
    return lfm::kExitUsage;
  }
  return lfm::runLfmInfo(path, options, std::cout, std::cerr);
}
