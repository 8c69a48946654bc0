#pragma once
// nlohmann::json <-> tinygltf::Value, so extras and extensions can be built and read as plain JSON.
// Internal to the material glTF export/import.

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace lookbench::gltf_detail {

inline tinygltf::Value toValue(const nlohmann::json& j)
{
    if (j.is_boolean())
        return tinygltf::Value(j.get<bool>());
    if (j.is_number_integer())
        return tinygltf::Value(j.get<int>());
    if (j.is_number())
        return tinygltf::Value(j.get<double>());
    if (j.is_string())
        return tinygltf::Value(j.get<std::string>());
    if (j.is_array()) {
        tinygltf::Value::Array a;
        for (const auto& e : j)
            a.push_back(toValue(e));
        return tinygltf::Value(a);
    }
    if (j.is_object()) {
        tinygltf::Value::Object o;
        for (const auto& [k, v] : j.items())
            o[k] = toValue(v);
        return tinygltf::Value(o);
    }
    return tinygltf::Value();
}

inline nlohmann::json fromValue(const tinygltf::Value& v)
{
    if (v.IsBool())
        return v.Get<bool>();
    if (v.IsInt())
        return v.Get<int>();
    if (v.IsNumber())
        return v.GetNumberAsDouble();
    if (v.IsString())
        return v.Get<std::string>();
    if (v.IsArray()) {
        nlohmann::json a = nlohmann::json::array();
        for (size_t i = 0; i < v.ArrayLen(); ++i)
            a.push_back(fromValue(v.Get(int(i))));
        return a;
    }
    if (v.IsObject()) {
        nlohmann::json o = nlohmann::json::object();
        for (const auto& k : v.Keys())
            o[k] = fromValue(v.Get(k));
        return o;
    }
    return nullptr;
}

} // namespace lookbench::gltf_detail
