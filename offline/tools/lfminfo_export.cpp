#include "offline/tools/lfminfo_export.h"

#include <filesystem>
#include <ostream>

#include "lfmformat/atomic_file.h"
#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/cli/output_paths.h"
#include "lfmformat/reader.h"
#include "offline/export/atlas_export.h"
#include "offline/export/gltf_export.h"

namespace lfm {
namespace {

namespace fs = std::filesystem;

struct PlannedOutput {
  std::string path;
  std::vector<uint8_t> bytes;
};

// The export folder may be new; then it is checked as a file that could be created there, which
// proves its parent exists and takes new entries, and that it is no input.
Status checkAtlasFolder(const std::string& dir, const std::string& input, bool* exists) {
  std::error_code error;
  *exists = fs::exists(dir, error);
  if (*exists && !fs::is_directory(dir, error))
    return ioError(dir + ": --export-atlases needs a folder, this is a file");
  if (*exists) return Status::ok();
  return cli::checkOutputPaths({{"--export-atlases", dir}}, {{"the .lfm file", input}});
}

Result<std::vector<PlannedOutput>> buildOutputs(const LfmFile& file, const std::string& path,
                                                const ExportOptions& options) {
  std::vector<PlannedOutput> outputs;
  if (!options.gltf_path.empty()) {
    Result<std::vector<uint8_t>> glb = exportDiffuseGlb(file);
    if (!glb.isOk()) return Status(glb.status().code(), path + ": --export-gltf: " + glb.status().message());
    outputs.push_back({options.gltf_path, std::move(glb).value()});
  }
  if (!options.atlas_dir.empty()) {
    Result<std::vector<ExportedFile>> files = exportAtlases(file, fs::path(path).filename().string());
    if (!files.isOk()) return Status(files.status().code(), path + ": --export-atlases: " + files.status().message());
    for (ExportedFile& f : files.value())
      outputs.push_back({(fs::path(options.atlas_dir) / f.name).string(), std::move(f.bytes)});
  }
  return outputs;
}

// Writes every output in one batch; a new export folder is made first and removed again if the
// batch fails, so that a failed run leaves nothing behind.
Status writeOutputs(const std::vector<PlannedOutput>& outputs, const std::string& input, const ExportOptions& options,
                    bool atlas_dir_exists, std::ostream& out) {
  std::error_code error;
  const bool made_dir = !options.atlas_dir.empty() && !atlas_dir_exists;
  if (made_dir && !fs::create_directory(options.atlas_dir, error))
    return ioError(options.atlas_dir + ": cannot create the folder: " + error.message());
  std::vector<cli::NamedPath> named;
  for (const PlannedOutput& o : outputs) named.push_back({"an export", o.path});
  Status status = Status::ok();
  Result<std::vector<std::string>> removed = cli::prepareOutputPaths(named, {{"the .lfm file", input}});
  if (removed.isOk()) {
    for (const std::string& line : removed.value()) out << line << "\n";
    OutputBatch batch(cli::writeFaultFromEnvironment());
    for (const PlannedOutput& o : outputs)
      if (status.isOk()) status = batch.add(o.path, o.bytes);
    if (status.isOk()) status = batch.commit();
  } else {
    status = removed.status();
  }
  if (!status.isOk() && made_dir) fs::remove(options.atlas_dir, error);  // only removes it if empty
  return status;
}

}  // namespace

int runLfmExport(const std::string& path, const ExportOptions& options, std::ostream& out, std::ostream& err) {
  auto fail = [&](const Status& status) {
    err << "lfminfo: " << status.message() << "\n";
    return exitCodeFor(status);
  };
  bool atlas_dir_exists = false;
  if (!options.gltf_path.empty()) {
    Status status = cli::checkOutputPaths({{"--export-gltf", options.gltf_path}}, {{"the .lfm file", path}});
    if (!status.isOk()) return fail(status);
  }
  if (!options.atlas_dir.empty()) {
    Status status = checkAtlasFolder(options.atlas_dir, path, &atlas_dir_exists);
    if (!status.isOk()) return fail(status);
  }
  Result<LfmFile> file = readLfmFile(path);
  if (!file.isOk()) return fail(file.status());  // the message names the path
  Result<std::vector<PlannedOutput>> outputs = buildOutputs(file.value(), path, options);
  if (!outputs.isOk()) return fail(outputs.status());
  Status written = writeOutputs(outputs.value(), path, options, atlas_dir_exists, out);
  if (!written.isOk()) return fail(written);
  if (!options.gltf_path.empty())
    out << "wrote " << options.gltf_path << " (" << outputs.value().front().bytes.size() << " bytes, "
        << file.value().geometry.triangleCount() << " triangles, diffuse layer only)\n";
  if (!options.atlas_dir.empty())
    out << "wrote " << file.value().atlases.size() << " atlases and " << kAtlasIndexName << " into "
        << options.atlas_dir << "\n";
  return kExitOk;
}

}  // namespace lfm
