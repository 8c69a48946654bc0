#include "core/json_text.h"

#include <algorithm>
#include <cstring>

namespace lookbench {
using nlohmann::json;

namespace {

// 1-based line and column of byte `offset`.
std::string location(const std::string& text, size_t offset)
{
    offset = std::min(offset, text.size());
    size_t line = 1, lineStart = 0;
    for (size_t i = 0; i < offset; ++i)
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    return "line " + std::to_string(line) + ", column " + std::to_string(offset - lineStart + 1);
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix dropped.
std::string reasonOf(const json::exception& e)
{
    std::string reason = e.what();
    if (const size_t close = reason.find("] "); reason.rfind("[json.exception.", 0) == 0 && close != std::string::npos)
        reason = reason.substr(close + 2);
    if (const size_t column = reason.find("column"); column != std::string::npos)
        if (const size_t colon = reason.find(": ", column); colon != std::string::npos)
            reason = reason.substr(colon + 2);
    return reason;
}

// Where the number nlohmann names in "number overflow parsing '1e400'" first appears as a token.
size_t numberOffset(const std::string& text, const std::string& token)
{
    for (size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + 1)) {
        const bool startOk = at == 0 || std::strchr(" \t\r\n:,[", text[at - 1]);
        const size_t end = at + token.size();
        const bool endOk = end == text.size() || std::strchr(" \t\r\n,]}", text[end]);
        if (startOk && endOk)
            return at;
    }
    return std::string::npos;
}

} // namespace

size_t jsonNestingDepth(const char* text, size_t size)
{
    size_t depth = 0, deepest = 0;
    bool inString = false;
    for (size_t i = 0; i < size; ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\')
                ++i; // skip the escaped character
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

std::string jsonTypeName(const json& value)
{
    if (value.is_number_integer())
        return "an integer";
    if (value.is_number())
        return "a number";
    if (value.is_null())
        return "null";
    const std::string t = value.type_name();
    return std::string(std::strchr("aeiou", t[0]) ? "an " : "a ") + t;
}

std::string parseJsonDocument(const std::string& text, size_t maxDepth, json& out)
{
    out = json();
    if (const size_t nul = text.find('\0'); nul != std::string::npos)
        return location(text, nul) + ": a NUL byte (a JSON file is text)";
    if (const size_t depth = jsonNestingDepth(text.data(), text.size()); depth > maxDepth)
        return "the JSON nests " + std::to_string(depth) + " levels deep, more than the limit of " +
               std::to_string(maxDepth);
    try {
        out = json::parse(text);
        return {};
    } catch (const json::parse_error& e) {
        std::string reason = reasonOf(e); // nlohmann's own text often starts "syntax error while ..."
        if (reason.rfind("syntax error ", 0) == 0)
            reason = reason.substr(13);
        return location(text, e.byte == 0 ? 0 : e.byte - 1) + ": syntax error " +
               (reason.rfind("while", 0) == 0 ? reason : ": " + reason);
    } catch (const json::out_of_range& e) {
        // Thrown for a number beyond the double range; nlohmann gives no position, the token does.
        const std::string reason = reasonOf(e);
        const size_t open = reason.find('\''), close = reason.rfind('\'');
        if (reason.find("number overflow") != std::string::npos && open != std::string::npos && close > open) {
            const std::string token = reason.substr(open + 1, close - open - 1);
            const size_t at = numberOffset(text, token);
            return (at == std::string::npos ? std::string() : location(text, at) + ": ") + "the number " + token +
                   " is outside the range of a double";
        }
        return reason;
    } catch (const json::exception& e) {
        return reasonOf(e);
    } catch (const std::bad_alloc&) {
        return "not enough memory to parse the JSON";
    }
}

} // namespace lookbench
