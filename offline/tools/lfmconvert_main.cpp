// lfmconvert: mesh + calibrated photographs → .lfm light-field maps. main() parses, runs the
// conversion (offline/convert/run_conversion.h) and prints its table.

#include <iostream>
#include <optional>
#include <string>

#include "lfmformat/cli/args.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/cli/output_paths.h"
#include "lfmformat/cli/progress.h"
#include "offline/convert/convert_report.h"
#include "offline/convert/run_conversion.h"
#include "offline/tools/lfmconvert_args.h"

int main(int argc, char** argv) {
  lfm::tools::Arguments args;
  if (std::optional<int> exit =
          lfm::cli::answer("lfmconvert", lfm::tools::parseArguments(lfm::cli::arguments(argc, argv), &args)))
    return *exit;
  // One process, or a rank of `mpirun -np N lfmconvert ...` (offline/distribute/process_group.h).
  const lfm::Result<lfm::ProcessGroup*> group = lfm::ProcessGroup::world();
  if (!group.isOk()) {
    std::cerr << "lfmconvert: " << group.status().toString() << "\n";
    return lfm::exitCodeFor(group.status());
  }
  lfm::ProcessGroup& processes = *group.value();
  args.options.processes = &processes;
  if (!processes.root()) args.quiet = true;  // rank 0 speaks for the job
  lfm::ProgressPrinter printer("lfmconvert", args.quiet, lfm::progressStages(args.options));
  args.options.progress = [&](const std::string& stage, size_t done, size_t total) {
    printer.update(stage, done, total);
  };
  args.options.warning = [&](const std::string& text) { printer.message(text); };
  const lfm::ConvertInputs inputs{.mesh = args.mesh,
                                  .cameras = args.cameras,
                                  .colmap = args.colmap,
                                  .images = args.images,
                                  .masks = args.masks,
                                  .pose_keys = args.pose_keys,
                                  .max_image_size = args.max_image_size,
                                  .test_cameras = args.test_cameras,
                                  .out = args.out,
                                  .report = args.report,
                                  .write_fault = lfm::cli::writeFaultFromEnvironment()};
  const lfm::Result<lfm::ConvertRun> run = lfm::runConversion(inputs, args.options);
  if (!run.isOk()) {
    const std::string rank = processes.size() > 1 ? " (rank " + std::to_string(processes.rank()) + ")" : "";
    std::cerr << "lfmconvert" + rank + ": " + run.status().toString() + "\n";  // one write: ranks share stderr
    // Every rank meets the same input errors; one that fails alone would leave the rest waiting.
    processes.abortJob(lfm::exitCodeFor(run.status()));
    return lfm::exitCodeFor(run.status());
  }
  if (!processes.root()) return lfm::kExitOk;
  std::cout << lfm::convertReportTable(run.value().report, run.value().totals) << "wrote " << args.out << "\n";
  return lfm::kExitOk;
}
