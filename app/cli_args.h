#pragma once
// lfmview's command-line helpers, shared by its commands: the options every rendering command
// takes (--device, --validation, --quiet) on lfm_cli's parser, and the renderer such a command
// creates from them.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lfmformat/cli/args.h"
#include "lfmformat/cli/output_paths.h"
#include "lfmformat/status.h"
#include "offline/capture/cameras_nerf.h"
#include "renderer/renderer.h"

namespace lfm::app {

struct CommonOptions {
  renderer::DeviceOptions device;  // --device NAME|INDEX
  bool validation = false;         // --validation: the Khronos layer, any message fails the command
  bool quiet = false;              // --quiet: no progress on stderr
  // --help or --version among the command's arguments: answered (answerRequest) instead of running.
  cli::Request request = cli::Request::Run;
};

// Adds the common options to a command's parser (lfm_cli's conventions, see lfmformat/cli/args.h).
// --device: all digits is an index into vkEnumeratePhysicalDevices (0-1023), anything else a name
// substring; empty is an error.
void addCommonOptions(CLI::App& app, CommonOptions* options);
// Help lines of the common options.
std::string commonOptionsUsage();
// Prints what `request` asks for on stdout: Help: `usage` (a command's own, or all of lfmview's)
// followed by the -h/--help and --version lines and the exit codes; Version: lfmview's version.
// Returns kExitOk.
int answerRequest(cli::Request request, const std::string& usage);

// The one scene file of a command from its positional arguments; none: InvalidArgument(none_message).
Status takeScene(const std::vector<std::string>& given, const std::string& none_message, std::string* scene);

// Checks a command's outputs before any work: each names a file in a folder that takes files
// (IoError), none is an input or another output (InvalidArgument); see cli::checkOutputPaths. Then
// removes the temps that killed runs left beside them, one "lfmview: removed ..." line each on
// stderr.
Status prepareOutputs(const std::vector<cli::NamedPath>& outputs, const std::vector<cli::NamedPath>& inputs);

// --pose-keys reject|ignore|undo for a command that reads a transforms.json (lfmconvert's option:
// what to do with applied_transform, scale and offset; offline/capture/cameras_nerf.h).
void addPoseKeysOption(CLI::App& app, PoseKeys* pose_keys);

// A parser for one lfmview command: the house conventions (lfmview --version among them).
void configureCommand(CLI::App* app);
// Parses a command's arguments with cli::parse; --help or --version end up in common->request.
Status parseCommand(CLI::App& app, const std::vector<std::string>& args, CommonOptions* common);
// The option list of a command for lfmview --help: `add` fills a fresh parser; no --help lines.
std::string commandOptionsHelp(const std::string& title, const std::function<void(CLI::App&)>& add);

// A renderer made from CommonOptions, with the validation layer's messages collected. Members are
// destroyed in reverse order, so `messages` outlives the renderer (leak reports land in it).
struct RenderSession {
  std::unique_ptr<renderer::DebugMessages> messages = std::make_unique<renderer::DebugMessages>();
  std::unique_ptr<renderer::Renderer> renderer;
};

Result<RenderSession> createRenderSession(const CommonOptions& options);

// Destroys the renderer; when validation is on and the layer reported anything, prints the
// messages on stderr and turns `exit_code` 0 into kExitInternal. Returns the exit code to use.
int finishRenderSession(RenderSession* session, int exit_code);

// Prints "lfmview: <message>" on stderr and returns the exit code for it.
int reportFailure(const Status& status);

// `lfmview --list-devices [--validation]`: one line per Vulkan device on stdout.
int listDevices(bool validation);

}  // namespace lfm::app
