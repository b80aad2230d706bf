#include "lfmformat/cli/args.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "lfmformat/cli/exit_codes.h"
#include "lfmformat/layout.h"

namespace lfm::cli {
namespace {

constexpr size_t kColumnWidth = 26;  // "  --surface-resolution S  ": the longest option and its value

// The checks' messages without the option: CLI11 prefixes "--option: " to a validator's message.
std::string wholeNumberError(const std::string& text, uint64_t min, uint64_t max) {
  uint64_t number = 0;
  const char* end = text.data() + text.size();
  auto [ptr, error] = std::from_chars(text.data(), end, number);
  if (!text.empty() && error == std::errc() && ptr == end && number >= min && number <= max) return "";
  return "'" + text + "' is not a whole number in " + std::to_string(min) + " ... " + std::to_string(max);
}

std::string formatNumber(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out << x;
  return out.str();
}

std::string realNumberError(const std::string& text, double min, double max, bool min_open, bool max_open) {
  double x = 0;
  const char* end = text.data() + text.size();
  auto [ptr, error] = std::from_chars(text.data(), end, x);
  const bool above = min_open ? x > min : x >= min;
  const bool below = max_open ? x < max : x <= max;
  if (!text.empty() && error == std::errc() && ptr == end && std::isfinite(x) && above && below) return "";
  const std::string expected = std::isinf(max) ? (min_open ? "> " : ">= ") + formatNumber(min)
                                               : "in " + std::string(min_open ? "(" : "[") + formatNumber(min) + ", " +
                                                     formatNumber(max) + (max_open ? ")" : "]");
  return "'" + text + "' is not a number " + expected;
}

std::string choiceError(const std::string& text, const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), text) != allowed.end()) return "";
  std::string list;
  for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
  return "'" + text + "' is not one of " + list;
}

std::string nameListError(const std::string& text, const std::vector<std::string>& allowed,
                          std::vector<std::string>* names) {
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    if (std::string error = choiceError(name, allowed); !error.empty()) return error;
    if (std::find(names->begin(), names->end(), name) != names->end()) return "'" + name + "' is listed twice";
    names->push_back(name);
    start = comma + 1;
  }
  return "";
}

// CLI11's "--json: 1 required TEXT missing" in our words; other messages already name the option.
std::string describe(const CLI::ParseError& error) {
  const std::string message = error.what();
  const size_t colon = message.find(": ");
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error) && colon != std::string::npos &&
      message.ends_with(" missing")) {
    return message.substr(0, colon) + " needs a value";
  }
  return message;
}

// Our description starts with the usage lines, so CLI11's own "Usage: tool [OPTIONS]" goes.
class Formatter : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App*, std::string) const override { return ""; }
};

}  // namespace

std::string versionText(const std::string& tool, const std::string& role) {
  const std::string version = std::to_string(layout::kMajorVersion) + "." + std::to_string(layout::kMinorVersion);
  return tool + " " LFM_PROJECT_VERSION " (" + (role.empty() ? ".lfm format " : role + " .lfm ") + version + ")";
}

void configureApp(CLI::App* app, const std::string& version, const std::string& description,
                  const std::string& footer) {
  // CLI11 ends the description with its own line break.
  app->description(description.ends_with('\n') ? description.substr(0, description.size() - 1) : description);
  app->footer(footer);
  app->formatter(std::make_shared<Formatter>());
  app->set_help_flag("-h,--help", "this text");
  app->set_version_flag("--version", version, "the tool's version and the .lfm format version");
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app->allow_extras();
  app->get_formatter()->column_width(kColumnWidth);
}

std::vector<std::string> arguments(int argc, char** argv) { return std::vector<std::string>(argv + 1, argv + argc); }

Result<Parsed> parse(CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return Parsed{Request::Help, app.help()};
  } catch (const CLI::CallForVersion& version) {
    return Parsed{Request::Version, std::string(version.what()) + "\n"};
  } catch (const CLI::ParseError& error) {
    return invalidArgument(describe(error));
  }
  for (const std::string& arg : app.remaining()) {
    if (arg.starts_with("-")) return invalidArgument("unknown option '" + arg.substr(0, arg.find('=')) + "'");
    return invalidArgument("unexpected argument '" + arg + "'");
  }
  return Parsed{};
}

std::optional<int> answer(const std::string& tool, const Result<Parsed>& parsed) {
  if (!parsed.isOk()) return usageError(tool, parsed.status());
  if (parsed.value().request == Request::Run) return std::nullopt;
  std::fputs(parsed.value().text.c_str(), stdout);
  return kExitOk;
}

int usageError(const std::string& tool, const Status& status) {
  std::fprintf(stderr, "%s: %s\nsee %s --help\n", tool.c_str(), status.message().c_str(), tool.c_str());
  return kExitUsage;
}

std::string optionsHelp(const CLI::App& app) {
  Formatter formatter;
  formatter.column_width(kColumnWidth);
  return formatter.make_groups(&app, CLI::AppFormatMode::Normal);
}

Result<uint64_t> parseWholeNumber(const std::string& option, const std::string& text, uint64_t min, uint64_t max) {
  if (std::string error = wholeNumberError(text, min, max); !error.empty())
    return invalidArgument(option + ": " + error);
  return std::stoull(text);
}

Result<double> parseRealNumber(const std::string& option, const std::string& text, double min, double max,
                               bool min_open, bool max_open) {
  if (std::string error = realNumberError(text, min, max, min_open, max_open); !error.empty())
    return invalidArgument(option + ": " + error);
  double x = 0;
  std::from_chars(text.data(), text.data() + text.size(), x);
  return x;
}

Result<std::string> parseChoice(const std::string& option, const std::string& text,
                                const std::vector<std::string>& allowed) {
  if (std::string error = choiceError(text, allowed); !error.empty()) return invalidArgument(option + ": " + error);
  return text;
}

Result<std::vector<std::string>> parseNameList(const std::string& option, const std::string& text,
                                               const std::vector<std::string>& allowed) {
  std::vector<std::string> names;
  if (std::string error = nameListError(text, allowed, &names); !error.empty())
    return invalidArgument(option + ": " + error);
  return names;
}

CLI::Validator wholeNumber(uint64_t min, uint64_t max, std::vector<std::string> words) {
  return CLI::Validator(
      [=](std::string& text) {
        if (std::find(words.begin(), words.end(), text) != words.end()) return std::string();
        std::string error = wholeNumberError(text, min, max);
        // "'x' is not a whole number …" becomes "'x' is not auto or a whole number …".
        const size_t at = error.find(" is not ");
        if (at == std::string::npos) return error;
        for (auto word = words.rbegin(); word != words.rend(); ++word) error.insert(at + 8, *word + " or ");
        return error;
      },
      "");
}

std::optional<uint64_t> byteSize(const std::string& text, uint64_t min_bytes) {
  constexpr uint64_t kMax = uint64_t(1) << 60;
  uint64_t number = 0;
  const char* end = text.data() + text.size();
  auto [ptr, error] = std::from_chars(text.data(), end, number);
  if (text.empty() || error != std::errc() || ptr == text.data()) return std::nullopt;
  int shift = 0;
  if (ptr != end) {
    const std::string suffix(ptr, end);
    if (suffix == "K") shift = 10;
    else if (suffix == "M") shift = 20;
    else if (suffix == "G") shift = 30;
    else if (suffix == "T") shift = 40;
    else return std::nullopt;
  }
  if (number > (kMax >> shift)) return std::nullopt;
  number <<= shift;
  if (number < min_bytes) return std::nullopt;
  return number;
}

CLI::Validator byteSizeCheck(uint64_t min_bytes) {
  const std::string least = min_bytes == kMebibyte ? "1M" : std::to_string(min_bytes);
  return CLI::Validator(
      [min_bytes, least](std::string& text) {
        return byteSize(text, min_bytes)
                   ? std::string()
                   : "'" + text + "' is not a size from " + least + " to 1048576T (bytes, or with K, M, G, T)";
      },
      "");
}

CLI::Validator realNumberOr(double min, double max, std::vector<std::string> words) {
  return CLI::Validator(
      [=](std::string& text) {
        if (std::find(words.begin(), words.end(), text) != words.end()) return std::string();
        const std::string error = realNumberError(text, min, max, false, false);
        return error.empty() ? error : error + " (or " + words.front() + ")";
      },
      "");
}

CLI::Validator realNumber(double min, double max, bool min_open, bool max_open) {
  return CLI::Validator([=](std::string& text) { return realNumberError(text, min, max, min_open, max_open); }, "");
}

CLI::Validator oneOf(std::vector<std::string> allowed) {
  return CLI::Validator([allowed](std::string& text) { return choiceError(text, allowed); }, "");
}

CLI::Validator nameList(std::vector<std::string> allowed) {
  return CLI::Validator(
      [allowed](std::string& text) {
        std::vector<std::string> names;
        return nameListError(text, allowed, &names);
      },
      "");
}

}  // namespace lfm::cli
