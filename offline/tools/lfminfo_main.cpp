// lfminfo: prints what an .lfm file holds, and with --validate proves it is well-formed.

#include <iostream>
#include <string>

#include "lfmformat/cli/args.h"
#include "offline/tools/lfminfo_export.h"
#include "offline/tools/lfminfo_report.h"

namespace {

const char* kDescription =
    "usage: lfminfo [--json] [--validate] FILE.lfm\n"
    "       lfminfo [--export-gltf OUT.glb] [--export-atlases DIR] FILE.lfm\n"
    "\n"
    "Prints the format version, the chunk table (type, required/optional, offset, size, CRC-32)\n"
    "and the metadata JSON (provenance, settings, statistics) of an .lfm file.\n"
    "With an --export option it reads the file strictly and writes what other tools open instead\n"
    "(docs/lfminfo.md): the mesh with its diffuse layer as glTF, or the atlases as DDS (BC1) and\n"
    "EXR (RGBA8, RGBA16F) files with a JSON index of tiles.\n";

const char* kFooter =
    "Exit codes: 0 ok, 1 internal error, 2 bad arguments, 3 invalid or unsupported file,\n"
    "4 a file could not be read or written (an existing output is left untouched).\n";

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
  lfm::ExportOptions exports;
  app.add_option("--export-gltf", exports.gltf_path,
                 "write the mesh with its diffuse layer as a glTF binary: an unlit material\n"
                 "(KHR_materials_unlit) per diffuse atlas, baked to an sRGB PNG texture, turned\n"
                 "so that the capture's up (META capture.up_axis, else +z) is glTF's +y; exit 3\n"
                 "if the file has no diffuse layer")
      ->type_name("OUT.glb");
  app.add_option("--export-atlases", exports.atlas_dir,
                 "write every atlas into DIR (made if missing): BC1 as DDS (DXT1, blocks as\n"
                 "stored), RGBA16F as half EXR, RGBA8 as float EXR (byte / 255), and atlases.json,\n"
                 "which tile of which file each triangle and vertex uses")
      ->type_name("DIR");
  app.add_option("FILE", path, "the .lfm file")->type_name("")->required();
  if (std::optional<int> exit = lfm::cli::answer("lfminfo", lfm::cli::parse(app, lfm::cli::arguments(argc, argv))))
    return *exit;
  const bool exporting = !exports.gltf_path.empty() || !exports.atlas_dir.empty();
  if (exporting && (options.json || options.validate))
    return lfm::cli::usageError("lfminfo", lfm::invalidArgument("--export-gltf and --export-atlases print no report: "
                                                                "leave out --json and --validate (an export reads "
                                                                "the file strictly anyway)"));
  if (exporting) return lfm::runLfmExport(path, exports, std::cout, std::cerr);
  return lfm::runLfmInfo(path, options, std::cout, std::cerr);
}
