#pragma once
// Reading the fields of a user's JSON document (material, look) with every problem named by its
// key path: "camera.target[2]: must be in [-1e+06, 1e+06], got 1e+07". A reader takes each known key
// out of a copy of its object, so what is left is exactly the unknown fields, kept for the save.

#include "core/json_text.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace lookbench {

// A field that cannot be read: which one ("textures.normal.colorSpace") and why.
struct FieldError {
    std::string field;
    std::string reason;
};

// An integer as the file wrote it: 18446744073709551615 is not -1.
std::string integerText(const nlohmann::json& value);
// Integers beyond 64 bits reach us as doubles (nlohmann cannot hold them): still integers to the user.
bool isHugeInteger(const nlohmann::json& value);
// An unsigned value above the signed range reads as LLONG_MAX, so range checks see it as huge.
long long integerValue(const nlohmann::json& value);

// Reads the known keys of one JSON object, erasing each from `rest` so that what is left over is
// exactly the unknown fields. Every method throws FieldError.
class ObjectReader {
public:
    ObjectReader(const nlohmann::json& object, nlohmann::json& rest, std::string prefix)
        : m_object(object), m_rest(rest), m_prefix(std::move(prefix))
    {
    }

    // The key path of `key` in this object ("camera." + "distance").
    std::string field(const std::string& key) const { return m_prefix + key; }

    // The value of `key`, now known (erased from the rest), or nullptr when absent.
    const nlohmann::json* take(const std::string& key);
    // Puts back what a nested reader left of `key` (its unknown fields).
    void keep(const std::string& key, nlohmann::json unknown) { m_rest[key] = std::move(unknown); }

    void number(const std::string& key, float& out, double min, double max);
    void integer(const std::string& key, int& out, int min, int max);
    void boolean(const std::string& key, bool& out);
    void string(const std::string& key, std::string& out);

    template <int N>
    void vector(const std::string& key, glm::vec<N, float>& out, double min, double max)
    {
        const nlohmann::json* v = take(key);
        if (!v)
            return;
        if (!v->is_array() || v->size() != size_t(N))
            throw FieldError{field(key), "expected an array of " + std::to_string(N) + " numbers, got " +
                                             (v->is_array() ? "an array of " + std::to_string(v->size())
                                                            : jsonTypeName(*v))};
        for (int i = 0; i < N; ++i)
            out[i] = checkedNumber((*v)[size_t(i)], field(key) + "[" + std::to_string(i) + "]", min, max);
    }

    // A finite number in [min, max] as a float; `name` is the key path for the message.
    static float checkedNumber(const nlohmann::json& v, const std::string& name, double min, double max);

private:
    const nlohmann::json& m_object;
    nlohmann::json& m_rest;
    std::string m_prefix;
};

// Parses `text` as a document (core/json_text.h limits) and hands its root to `read`, which throws
// FieldError on a bad field. Every failure becomes "<source>: <where>: <reason>" in *error; `what`
// names the document in the message of an unexpected exception ("material", "look").
template <class Read>
bool readJsonDocument(const std::string& text, const std::string& source, const char* what, std::string* error,
                      Read&& read)
{
    const auto fail = [&](const std::string& message) {
        if (error)
            *error = source + ": " + message;
        return false;
    };
    nlohmann::json root;
    if (std::string why = parseJsonDocument(text, kMaxDocumentJsonDepth, root); !why.empty())
        return fail(why);
    try {
        read(root);
    } catch (const FieldError& e) {
        return fail(e.field + ": " + e.reason);
    } catch (const std::exception& e) { // json::exception from a value conversion, bad_alloc
        return fail(std::string("cannot read the ") + what + ": " + e.what());
    }
    return true;
}

} // namespace lookbench
