#pragma once
// Parsing a user's JSON file (material, look) without trusting it: every exception the parser can
// throw becomes a message with a line and a column, nesting is limited before the parse (the DOM is
// copied and compared recursively), and a NUL byte is an error, not the end of the text.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace lookbench {

// Deepest nesting of arrays and objects accepted in a material or look file. Real ones nest 3 or 4
// levels; unknown fields are kept and written back, so they may nest deeper, up to this.
constexpr size_t kMaxDocumentJsonDepth = 128;

// Deepest nesting of [ and { outside strings, by a linear scan (no parse, no recursion).
size_t jsonNestingDepth(const char* text, size_t size);

// Parses `text` into `out`. Returns "" or "line L, column C: <reason>" (the reason in words:
// "syntax error: ...", "the JSON nests 200 levels deep, more than the limit of 128", "the number
// 1e400 is outside the range of a double", "a NUL byte (a JSON file is text)").
std::string parseJsonDocument(const std::string& text, size_t maxDepth, nlohmann::json& out);

// "a number", "an integer", "an array", "an object", "a string", "null" ... for messages.
std::string jsonTypeName(const nlohmann::json& value);

} // namespace lookbench
