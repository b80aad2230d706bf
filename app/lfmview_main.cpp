// lfmview: the viewer of .lfm light-field maps, its offscreen benchmark and screenshots.
// main() only picks the command, from argv[1] alone: a later argument is a value or an option of
// that command (an output file may well be called "--benchmark"). Each command parses its own
// options, --help and --version among them.

#include <cstdio>
#include <string>
#include <vector>

#include "app/benchmark.h"
#include "app/cli_args.h"
#include "app/screenshot.h"
#include "app/viewer.h"
#include "lfmformat/cli/exit_codes.h"

namespace {

std::string usage() {
  return "usage: lfmview scene.lfm [viewer options]        a window with an orbit camera\n"
         "       lfmview --benchmark scene.lfm [options]    offscreen frame timing (and error)\n"
         "       lfmview --screenshot out.png scene.lfm [options]\n"
         "       lfmview --list-devices [--validation]      the Vulkan devices, with indices for --device\n"
         "The command is the first argument; --help after it shows that command's options only.\n"
         "\n"
         "Options take their value as --opt VALUE or --opt=VALUE; [defaults] in brackets.\n\n" +
         lfm::app::viewerUsage() + "\n" + lfm::app::benchmarkUsage() + "\n" + lfm::app::screenshotUsage() +
         lfm::app::commonOptionsUsage();
}

// `lfmview --list-devices [--validation]`; `args` follow --list-devices.
int listDevicesCommand(const std::vector<std::string>& args) {
  bool validation = false;
  for (const std::string& arg : args) {
    if (arg == "--help" || arg == "-h") return lfm::app::answerRequest(lfm::cli::Request::Help, usage());
    if (arg == "--version") return lfm::app::answerRequest(lfm::cli::Request::Version, "");
    if (arg != "--validation")
      return lfm::cli::usageError("lfmview", lfm::invalidArgument("--list-devices takes only --validation"));
    validation = true;
  }
  return lfm::app::listDevices(validation);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args = lfm::cli::arguments(argc, argv);
  const std::string command = args.empty() ? "" : args[0];
  if (command == "--help" || command == "-h") return lfm::app::answerRequest(lfm::cli::Request::Help, usage());
  if (command == "--version") return lfm::app::answerRequest(lfm::cli::Request::Version, "");
  if (command == "--list-devices") return listDevicesCommand({args.begin() + 1, args.end()});
  if (command == "--benchmark") {
    lfm::Result<lfm::app::BenchmarkOptions> options = lfm::app::parseBenchmarkArguments(args);
    if (!options.isOk()) return lfm::cli::usageError("lfmview", options.status());
    if (options.value().common.request != lfm::cli::Request::Run)
      return lfm::app::answerRequest(options.value().common.request,
                                     lfm::app::benchmarkUsage() + lfm::app::commonOptionsUsage());
    return lfm::app::runBenchmark(options.value());
  }
  if (command == "--screenshot") {
    lfm::Result<lfm::app::ScreenshotOptions> options = lfm::app::parseScreenshotArguments(args);
    if (!options.isOk()) return lfm::cli::usageError("lfmview", options.status());
    if (options.value().common.request != lfm::cli::Request::Run)
      return lfm::app::answerRequest(options.value().common.request,
                                     lfm::app::screenshotUsage() + lfm::app::commonOptionsUsage());
    return lfm::app::runScreenshot(options.value());
  }
  return lfm::app::runViewerCommand(args);
}
