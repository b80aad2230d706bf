// lfminfo: prints what an .lfm file holds, and with --validate proves it is well-formed.

#include <iostream>
#include <string>

#include "lfmformat/cli/args.h"
#include "offline/tools/lfminfo_report.h"

namespace {

const char* kDescription =
    "usage: lfminfo [--json] [--validate] FILE.lfm\n"
    "\n"
    "Prints the format version, the chunk table (type, required/optional, offset, size, CRC-32)\n"
    "and the metadata JSON (provenance, settings, statistics) of an .lfm file.\n";

const char* kFooter =
    "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 3 invalid or unsupported file,\n"
    "4 file could not be read.\n";

}  // namespace

int main(int argc, char** argv) {
  lfm::InfoOptions options;
  std::string path;
  CLI::App app("", "lfminfo");
  lfm::cli::configureApp(&app, lfm::cli::versionText("lfminfo", "reads"), kDescription, kFooter);
  app.add_flag("--json", options.json, "machine-readable output on stdout");
  app.add_flag("--validate", options.validate,
               "also read the whole file strictly: every checksum, every chunk, every\n"
               "cross-reference; exits non-zero with the reason on stderr if anything is wrong");
  app.add_option("FILE", path, "the .lfm file")->type_name("")->required();
  if (std::optional<int> exit = lfm::cli::answer("lfminfo", lfm::cli::parse(app, lfm::cli::arguments(argc, argv))))
    return *exit;
  return lfm::runLfmInfo(path, options, std::cout, std::cerr);
}
