#pragma once
// The command-line conventions every tool follows, on CLI11: `--opt value` and `--opt=value`,
// --help and --version, value checks whose errors name the option, the bad value and what was
// expected, and one line per error plus "see TOOL --help" with exit code kExitUsage.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lfmformat/status.h"

namespace lfm::cli {

// "lfmconvert 0.1.0 (writes .lfm 1.0)": the tool, the project version (CMake PROJECT_VERSION) and
// what it does with which .lfm format version. `role`: "writes", "reads"; empty for a tool that
// touches no .lfm ("lfmsynth 0.1.0 (.lfm format 1.0)").
std::string versionText(const std::string& tool, const std::string& role);

// Sets `app` up the house way: -h/--help, --version printing `version`, a repeated option keeps
// its last value, help in a 26-column layout whose first lines are `description` (the usage lines
// and what the tool does) and whose last are `footer` (exit codes). Leftover arguments are left for
// parse() to report.
void configureApp(CLI::App* app, const std::string& version, const std::string& description, const std::string& footer);

enum class Request { Run, Help, Version };
struct Parsed {
  Request request = Request::Run;
  std::string text;  // Help, Version: what to print on stdout
};

// Parses `args` (program name excluded) into what `app` binds. Errors: InvalidArgument with one
// line that names the option ("--terms: '99' is not a whole number in 0 ... 64", "--json needs a
// value", "unknown option '--fps'").
Result<Parsed> parse(CLI::App& app, const std::vector<std::string>& args);
std::vector<std::string> arguments(int argc, char** argv);  // argv[1 … argc)

// What a tool's main does with a parse result: help or version on stdout (kExitOk), an error as
// "tool: message" and "see tool --help" on stderr (kExitUsage); nullopt when the tool should run.
std::optional<int> answer(const std::string& tool, const Result<Parsed>& parsed);
// The same for an error found after parsing (missing or contradicting options).
int usageError(const std::string& tool, const Status& status);

// The option list of `app` as its help prints it, without the usage line or description.
std::string optionsHelp(const CLI::App& app);

// Value checks. The functions report errors naming `option`; the validators are the same checks for
// CLI11 options (its error reads "--option: <what the function says after the option>").
Result<uint64_t> parseWholeNumber(const std::string& option, const std::string& text, uint64_t min, uint64_t max);
// A finite number in the interval from `min` to `max`, each end included unless said open.
Result<double> parseRealNumber(const std::string& option, const std::string& text, double min, double max,
                               bool min_open = false, bool max_open = false);
// One of `allowed`.
Result<std::string> parseChoice(const std::string& option, const std::string& text,
                                const std::vector<std::string>& allowed);
// Comma-separated names, each one of `allowed`, no repeats, at least one.
Result<std::vector<std::string>> parseNameList(const std::string& option, const std::string& text,
                                               const std::vector<std::string>& allowed);

// `words` are accepted besides the numbers ("auto").
CLI::Validator wholeNumber(uint64_t min, uint64_t max, std::vector<std::string> words = {});
CLI::Validator realNumber(double min, double max, bool min_open = false, bool max_open = false);
// A number from min to max (both included), or one of `words` ("off").
CLI::Validator realNumberOr(double min, double max, std::vector<std::string> words);
CLI::Validator oneOf(std::vector<std::string> allowed);
CLI::Validator nameList(std::vector<std::string> allowed);

// A size in bytes: a whole number with an optional binary suffix K, M, G or T (1024-based; "512M",
// "24G"), at least min_bytes (1 MiB unless said) and at most 2^60 bytes. nullopt when the text
// is not such a size.
inline constexpr uint64_t kMebibyte = uint64_t(1) << 20;
std::optional<uint64_t> byteSize(const std::string& text, uint64_t min_bytes = kMebibyte);
CLI::Validator byteSizeCheck(uint64_t min_bytes = kMebibyte);

}  // namespace lfm::cli
