#pragma once
// What `lfminfo --export-gltf` and `--export-atlases` do: read an .lfm strictly, build the
// exported files, and write them all as one crash-safe batch (README, "Guarantees").

#include <iosfwd>
#include <string>

namespace lfm {

struct ExportOptions {
  std::string gltf_path;  // --export-gltf: the .glb to write; empty = none
  std::string atlas_dir;  // --export-atlases: the folder to write into (created if missing); empty = none
};

// Checks the outputs (lfmformat/cli/output_paths.h) before reading `path`, then exports; one
// line per written output on `out`, errors as "lfminfo: …" on `err`. Returns the process exit
// code (exit_codes.h): 3 for a file without what an export needs (no diffuse layer, no atlases).
int runLfmExport(const std::string& path, const ExportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace lfm
