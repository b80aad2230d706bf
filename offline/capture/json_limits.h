#pragma once
// Bounds for reading JSON that users or files hand us (transforms.json, an .lfm's META chunk).
// nlohmann's dump() and comparison recurse once per nesting level, so a file of 100,000 nested
// '[' overflows the stack wherever a value is printed; such text is rejected before it is parsed,
// and error messages quote values only as short excerpts.

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "lfmformat/status.h"

namespace lfm {

// Far beyond what any capture file or metadata needs (transforms.json nests 4 levels), and far
// below what recursion over it could exhaust.
inline constexpr int kMaxJsonDepth = 64;

// Deepest nesting of arrays and objects in `text`, skipping brackets inside strings (escapes
// included); stops counting once past `limit` and returns limit + 1. Malformed text is not an
// error here: the parser reports it.
int jsonNestingDepth(std::string_view text, int limit = kMaxJsonDepth);

// Parses `text` (exceptions caught). Errors: InvalidData "<where>: not valid JSON: …", or
// "<where>: nested deeper than 64 levels" before any parsing.
Result<nlohmann::json> parseBoundedJson(std::string_view text, const std::string& where);

// A value as at most `max_chars` characters of JSON for an error message, "..." when cut.
std::string jsonExcerpt(const nlohmann::json& value, size_t max_chars = 60);

}  // namespace lfm
