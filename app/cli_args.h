#pragma once
// lfmview's command-line helpers, shared by its commands: a cursor over the arguments, value
// parsers whose errors name the option, the options every rendering command takes (--device,
// --validation, --quiet), and the renderer such a command creates from them.

#include <memory>
#include <string>
#include <vector>

#include "lfmformat/status.h"
#include "renderer/renderer.h"

namespace lfm::app {

// The arguments after the program name (and after any the caller skipped).
class ArgCursor {
 public:
  explicit ArgCursor(std::vector<std::string> args) : args_(std::move(args)) {}
  ArgCursor(int argc, char** argv);  // argv[1 … argc)

  bool done() const { return next_ >= args_.size(); }
  // The next argument; done() must be false.
  const std::string& next() { return args_[next_++]; }
  // The argument after `option`, for options that take a value. Error: InvalidArgument
  // "--frames needs a value" at the end of the list.
  Result<std::string> value(const std::string& option);

 private:
  std::vector<std::string> args_;
  size_t next_ = 0;
};

// A whole number in [min, max]; the error names the option and the range.
Result<uint32_t> parseUnsignedOption(const std::string& option, const std::string& text, uint32_t min, uint32_t max);
// Comma-separated names, each one of `allowed`, no repeats, at least one.
Result<std::vector<std::string>> parseNameList(const std::string& option, const std::string& text,
                                               const std::vector<std::string>& allowed);
// One of `allowed`.
Result<std::string> parseChoice(const std::string& option, const std::string& text,
                                const std::vector<std::string>& allowed);

struct CommonOptions {
  renderer::DeviceOptions device;  // --device NAME|INDEX
  bool validation = false;         // --validation: the Khronos layer, any message fails the command
  bool quiet = false;              // --quiet: no progress on stderr
};

// Consumes `arg` (and its value from `cursor`) when it is a common option: true when it was,
// false when it is none of them, an error for a bad value.
Result<bool> parseCommonOption(const std::string& arg, ArgCursor* cursor, CommonOptions* options);
// Help lines of the common options.
std::string commonOptionsUsage();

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
