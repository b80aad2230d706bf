#include "offline/capture/json_limits.h"

namespace lfm {

int jsonNestingDepth(std::string_view text, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return limit + 1;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

Result<nlohmann::json> parseBoundedJson(std::string_view text, const std::string& where) {
  if (jsonNestingDepth(text) > kMaxJsonDepth) {
    return invalidData(where + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  // nlohmann reports errors by exception; they are caught here and never leave this module.
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    return invalidData(where + ": not valid JSON (NaN, Infinity and out-of-range numbers such as 1e999 cannot be " +
                       "stored in JSON): " + error.what());
  }
}

std::string jsonExcerpt(const nlohmann::json& value, size_t max_chars) {
  // Bounded depth (parseBoundedJson) keeps dump's recursion shallow; the length is cut here.
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() > max_chars) text = text.substr(0, max_chars) + "...";
  return text;
}

}  // namespace lfm
