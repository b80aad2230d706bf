// lfmsample: writes the built-in sample .lfm (lfmformat/sample_file.h), crash-safely.

#include <iostream>
#include <string>
#include <vector>

#include "lfmformat/cli/args.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/cli/output_paths.h"
#include "lfmformat/sample_file.h"
#include "lfmformat/writer.h"

int main(int argc, char** argv) {
  std::string out;
  CLI::App app("", "lfmsample");
  lfm::cli::configureApp(&app, lfm::cli::versionText("lfmsample", "writes"),
                         "usage: lfmsample OUT.lfm\n"
                         "Writes a small built-in .lfm (an octahedron with two synthetic PCA terms). An existing\n"
                         "OUT.lfm is replaced only if the new file was written completely.\n",
                         "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 4 write failed.\n");
  app.add_option("OUT", out, "the .lfm to write")->type_name("")->required();
  if (std::optional<int> exit = lfm::cli::answer("lfmsample", lfm::cli::parse(app, lfm::cli::arguments(argc, argv))))
    return *exit;
  const lfm::Result<std::vector<std::string>> removed = lfm::cli::prepareOutputPaths({{"OUT", out}}, {});
  for (const std::string& line : removed.isOk() ? removed.value() : std::vector<std::string>{})
    std::cerr << "lfmsample: " << line << "\n";
  lfm::Status status = removed.isOk() ? lfm::writeLfmFile(out, lfm::makeSampleLfm()) : removed.status();
  if (!status.isOk()) {
    std::cerr << "lfmsample: " << status.message() << "\n";
    return lfm::exitCodeFor(status);
  }
  std::cout << "wrote " << out << "\n";
  return lfm::kExitOk;
}
