#include "app/cli_args.h"

#include <algorithm>
#include <cstdio>

#include "lfmformat/cli/exit_codes.h"

namespace lfm::app {

namespace {

bool allDigits(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string helpAndExitCodesUsage() {
  return "  -h,--help               this text\n"
         "  --version               lfmview's version and the .lfm format version it reads\n"
         "\nExit codes: 0 ok, 1 internal error (also: a validation message with --validation), 2 bad\n"
         "arguments, 3 invalid input, 4 I/O error, 10 no Vulkan device, 11 missing device feature,\n"
         "12 out of memory, 13 device lost, 14 GPU timeout, 20 no display (the viewer).\n";
}

}  // namespace

void addCommonOptions(CLI::App& app, CommonOptions* options) {
  const CLI::Validator device_check(
      [](std::string& text) -> std::string {
        if (text.empty()) return "expected a device name (substring) or index";
        return allDigits(text) ? cli::wholeNumber(0, 1023)(text) : "";
      },
      "");
  app.add_option_function<std::string>(
         "--device",
         [options](const std::string& value) {
           if (allDigits(value))
             options->device.index = std::stoi(value);
           else
             options->device.name = value;
         },
         "Vulkan device: a name substring or an index of --list-devices [best]")
      ->option_text("NAME|INDEX")
      ->check(device_check);
  app.add_flag("--validation", options->validation,
               "Khronos validation layer on; any warning or error it reports fails\nthe command (exit 1)");
  app.add_flag("--quiet", options->quiet, "no progress on stderr");
}

void addPoseKeysOption(CLI::App& app, PoseKeys* pose_keys) {
  app.add_option_function<std::string>(
         "--pose-keys",
         [pose_keys](const std::string& text) {
           Result<PoseKeys> keys = parsePoseKeys(text);
           if (!keys.isOk()) throw CLI::ValidationError(keys.status().message());
           *pose_keys = keys.value();
         },
         "a transforms.json's applied_transform/scale/offset: reject, ignore or\nundo, as lfmconvert --pose-keys [reject]")
      ->option_text("reject|ignore|undo");
}

std::string commonOptionsUsage() {
  CommonOptions unused;
  return commandOptionsHelp("Common options", [&](CLI::App& app) { addCommonOptions(app, &unused); });
}

int answerRequest(cli::Request request, const std::string& usage) {
  if (request == cli::Request::Version)
    std::printf("%s\n", cli::versionText("lfmview", "reads").c_str());
  else
    std::fputs((usage + helpAndExitCodesUsage()).c_str(), stdout);
  return kExitOk;
}

Status takeScene(const std::vector<std::string>& given, const std::string& none_message, std::string* scene) {
  if (given.empty()) return invalidArgument(none_message);
  if (given.size() > 1)
    return invalidArgument("more than one scene file given: '" + given[0] + "' and '" + given[1] + "'");
  *scene = given[0];
  return Status::ok();
}

Status prepareOutputs(const std::vector<cli::NamedPath>& outputs, const std::vector<cli::NamedPath>& inputs) {
  LFM_ASSIGN_OR_RETURN(const std::vector<std::string> removed, cli::prepareOutputPaths(outputs, inputs));
  for (const std::string& line : removed) std::fprintf(stderr, "lfmview: %s\n", line.c_str());
  return Status::ok();
}

void configureCommand(CLI::App* app) { cli::configureApp(app, cli::versionText("lfmview", "reads"), "", ""); }

Status parseCommand(CLI::App& app, const std::vector<std::string>& args, CommonOptions* common) {
  LFM_ASSIGN_OR_RETURN(const cli::Parsed parsed, cli::parse(app, args));
  common->request = parsed.request;
  return Status::ok();
}

std::string commandOptionsHelp(const std::string& title, const std::function<void(CLI::App&)>& add) {
  CLI::App app;
  app.set_help_flag();
  app.option_defaults()->group(title);
  add(app);
  return cli::optionsHelp(app);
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
