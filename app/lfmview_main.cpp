// lfmview: the viewer of .lfm light-field maps, its offscreen benchmark and screenshots.
// main() only picks the command; each command parses its own options.

#include <cstdio>
#include <string>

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
         "\n"
         "Options take their value as --opt VALUE or --opt=VALUE; [defaults] in brackets.\n\n" +
         lfm::app::viewerUsage() + "\n" + lfm::app::benchmarkUsage() + "\n" + lfm::app::screenshotUsage() +
         lfm::app::commonOptionsUsage() +
         "  -h,--help               this text\n"
         "  --version               lfmview's version and the .lfm format version it reads\n"
         "\nExit codes: 0 ok, 1 internal error (also: a validation message with --validation), 2 bad\n"
         "arguments, 3 invalid input, 4 I/O error, 10 no Vulkan device, 11 missing device feature,\n"
         "12 out of memory, 13 device lost, 14 GPU timeout, 20 no display (the viewer).\n";
}

bool hasArgument(int argc, char** argv, const std::string& name) {
  for (int i = 1; i < argc; ++i) {
    if (argv[i] == name) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (hasArgument(argc, argv, "--help") || hasArgument(argc, argv, "-h")) {
    std::fputs(usage().c_str(), stdout);
    return lfm::kExitOk;
  }
  if (hasArgument(argc, argv, "--version")) {
    std::printf("%s\n", lfm::cli::versionText("lfmview", "reads").c_str());
    return lfm::kExitOk;
  }
  const bool benchmark = hasArgument(argc, argv, "--benchmark");
  const bool screenshot = hasArgument(argc, argv, "--screenshot");
  if (benchmark && screenshot)
    return lfm::cli::usageError("lfmview", lfm::invalidArgument("--benchmark and --screenshot exclude each other"));
  if (hasArgument(argc, argv, "--list-devices")) {
    if (benchmark || screenshot || argc > 3 || (argc == 3 && !hasArgument(argc, argv, "--validation")))
      return lfm::cli::usageError("lfmview", lfm::invalidArgument("--list-devices takes only --validation"));
    return lfm::app::listDevices(hasArgument(argc, argv, "--validation"));
  }
  if (benchmark) {
    lfm::Result<lfm::app::BenchmarkOptions> options =
        lfm::app::parseBenchmarkArguments(lfm::cli::arguments(argc, argv));
    if (!options.isOk()) return lfm::cli::usageError("lfmview", options.status());
    return lfm::app::runBenchmark(options.value());
  }
  if (screenshot) {
    lfm::Result<lfm::app::ScreenshotOptions> options =
        lfm::app::parseScreenshotArguments(lfm::cli::arguments(argc, argv));
    if (!options.isOk()) return lfm::cli::usageError("lfmview", options.status());
    return lfm::app::runScreenshot(options.value());
  }
  return lfm::app::runViewerCommand(argc, argv);
}
