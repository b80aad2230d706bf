#include "app/cli_args.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "lfmformat/cli/exit_codes.h"

namespace lfm::app {

ArgCursor::ArgCursor(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) args_.emplace_back(argv[i]);
}

Result<std::string> ArgCursor::value(const std::string& option) {
  if (done()) return invalidArgument(option + " needs a value");
  return next();
}

Result<uint32_t> parseUnsignedOption(const std::string& option, const std::string& text, uint32_t min, uint32_t max) {
  uint64_t number = 0;
  const char* end = text.data() + text.size();
  auto [ptr, error] = std::from_chars(text.data(), end, number);
  if (text.empty() || error != std::errc() || ptr != end || number < min || number > max) {
    return invalidArgument(option + ": '" + text + "' is not a whole number in " + std::to_string(min) + " ... " +
                           std::to_string(max));
  }
  return uint32_t(number);
}

Result<std::string> parseChoice(const std::string& option, const std::string& text,
                                const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), text) != allowed.end()) return text;
  std::string list;
  for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
  return invalidArgument(option + ": '" + text + "' is not one of " + list);
}

Result<std::vector<std::string>> parseNameList(const std::string& option, const std::string& text,
                                               const std::vector<std::string>& allowed) {
  std::vector<std::string> names;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    LFM_ASSIGN_OR_RETURN(std::string name, parseChoice(option, text.substr(start, comma - start), allowed));
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      return invalidArgument(option + ": '" + name + "' is listed twice");
    }
    names.push_back(name);
    start = comma + 1;
  }
  return names;
}

Result<bool> parseCommonOption(const std::string& arg, ArgCursor* cursor, CommonOptions* options) {
  if (arg == "--validation") {
    options->validation = true;
    return true;
  }
  if (arg == "--quiet") {
    options->quiet = true;
    return true;
  }
  if (arg != "--device") return false;
  LFM_ASSIGN_OR_RETURN(std::string value, cursor->value(arg));
  if (value.empty()) return invalidArgument("--device: expected a device name (substring) or index");
  // All digits: an index into vkEnumeratePhysicalDevices; anything else: a name substring.
  if (std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    LFM_ASSIGN_OR_RETURN(uint32_t index, parseUnsignedOption(arg, value, 0, 1023));
    options->device.index = int(index);
  } else {
    options->device.name = value;
  }
  return true;
}

std::string commonOptionsUsage() {
  return "  --device NAME|INDEX   Vulkan device: a name substring or an index of --list-devices [best]\n"
         "  --validation          Khronos validation layer on; any warning or error it reports fails\n"
         "                        the command (exit 1)\n"
         "  --quiet               no progress on stderr\n";
}

Result<RenderSession> createRenderSession(const CommonOptions& options) {
  RenderSession session;
  renderer::RendererOptions renderer_options;
  renderer_options.instance.validation = options.validation;
  renderer_options.instance.messages = session.messages.get();
  renderer_options.device = options.device;
  LFM_ASSIGN_OR_RETURN(session.renderer, renderer::Renderer::create(renderer_options));
  return session;
}

int finishRenderSession(RenderSession* session, int exit_code) {
  session->renderer.reset();
  const std::vector<std::string> messages = session->messages->take();
  for (const std::string& message : messages) std::fprintf(stderr, "vulkan validation: %s\n", message.c_str());
  if (!messages.empty()) {
    std::fprintf(stderr, "lfmview: the validation layer reported %zu warning(s) or error(s)\n", messages.size());
    if (exit_code == kExitOk) return kExitInternal;
  }
  return exit_code;
}

int reportFailure(const Status& status) {
  std::fprintf(stderr, "lfmview: %s\n", status.toString().c_str());
  return exitCodeFor(status);
}

int listDevices(bool validation) {
  renderer::DebugMessages messages;
  renderer::InstanceOptions options;
  options.validation = validation;
  options.messages = &messages;
  auto instance = renderer::createInstance(options);
  if (!instance.isOk()) return reportFailure(instance.status());
  const std::vector<std::string> lines = renderer::describePhysicalDevices(instance.value().instance);
  for (const std::string& line : lines) std::printf("%s\n", line.c_str());
  renderer::destroyInstance(&instance.value());
  if (lines.empty()) {
    std::fprintf(stderr, "lfmview: no Vulkan device found\n");
    return kExitNoDevice;
  }
  for (const std::string& message : messages.take()) std::fprintf(stderr, "vulkan validation: %s\n", message.c_str());
  return kExitOk;
}

}  // namespace lfm::app
