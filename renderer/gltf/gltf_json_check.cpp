#include "gltf/gltf_json_check.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace lookbench {

namespace {

using json = nlohmann::json;

std::string article(const json& v)
{
    const std::string t = v.type_name();
    const bool vowel = !t.empty() && std::strchr("aeiou", t[0]);
    return std::string(vowel ? "an " : "a ") + t;
}

std::string checkArrayOfObjects(const json& parent, const char* key, const std::string& where)
{
    const auto it = parent.find(key);
    if (it == parent.end())
        return {};
    const std::string name = where.empty() ? "'" + std::string(key) + "'" : where + "." + key;
    if (!it->is_array())
        return name + " must be an array (it is " + article(*it) + ")";
    for (size_t i = 0; i < it->size(); ++i)
        if (!(*it)[i].is_object())
            return (where.empty() ? std::string(key) : name) + "[" + std::to_string(i) + "] must be an object (it is " +
                   article((*it)[i]) + ")";
    return {};
}

// Every member named "...Texture" inside a material (core slots and extensions alike) must be a
// textureInfo object whose index and texCoord are integers.
void checkTextureReferences(const json& value, const std::string& material, const std::string& path,
                            std::vector<std::string>& warnings)
{
    if (!value.is_object())
        return;
    for (const auto& [key, member] : value.items()) {
        const std::string where = path.empty() ? key : path + "." + key;
        const bool isTexture = key.size() > 7 && key.compare(key.size() - 7, 7, "Texture") == 0;
        if (key == "extras")
            continue; // the author's own data, not read
        if (!isTexture) {
            checkTextureReferences(member, material, where, warnings);
            continue;
        }
        if (!member.is_object()) {
            warnings.push_back(material + ": " + where + " must be an object (it is " + article(member) +
                               "); the texture is left out");
            continue;
        }
        for (const char* field : {"index", "texCoord"}) {
            const auto it = member.find(field);
            if (it != member.end() && !it->is_number_integer())
                warnings.push_back(material + ": " + where + "." + field + " must be an integer (it is " +
                                   article(*it) + ")" +
                                   (std::string(field) == "index" ? "; the texture is left out" : "; set 0 used"));
        }
        if (member.find("index") == member.end())
            warnings.push_back(material + ": " + where + " has no index; the texture is left out");
    }
}

} // namespace

std::string checkGltfJsonShape(const char* text, size_t size, std::vector<std::string>* warnings)
{
    // tinygltf converts JSON values (extras, extensions) recursively: a file nested thousands of
    // levels deep would overflow the stack. Real files stay far below this.
    if (const size_t depth = jsonNestingDepth(text, size); depth > kMaxGltfJsonDepth)
        return "the JSON nests " + std::to_string(depth) + " levels deep, more than the limit of " +
               std::to_string(kMaxGltfJsonDepth);
    const json doc = json::parse(text, text + size, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded() || !doc.is_object())
        return {};
    static const char* arrays[] = {"accessors", "animations", "buffers", "bufferViews", "cameras", "images",
                                   "materials", "meshes",     "nodes",   "samplers",    "scenes",  "skins",
                                   "textures"};
    for (const char* key : arrays)
        if (std::string err = checkArrayOfObjects(doc, key, ""); !err.empty())
            return err;
    for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
        const auto it = doc.find(key);
        if (it == doc.end())
            continue;
        if (!it->is_array())
            return "'" + std::string(key) + "' must be an array (it is " + article(*it) + ")";
        for (const json& e : *it)
            if (!e.is_string())
                return "'" + std::string(key) + "' must hold strings (one is " + article(e) + ")";
    }
    if (const auto it = doc.find("scene"); it != doc.end() && !it->is_number_integer() && !it->is_number_unsigned())
        return "'scene' must be an integer (it is " + article(*it) + ")";
    if (const auto it = doc.find("asset"); it == doc.end() || !it->is_object())
        return "'asset' is missing or not an object (every glTF file has one with its version)";
    if (const auto meshes = doc.find("meshes"); meshes != doc.end())
        for (size_t m = 0; m < meshes->size(); ++m) {
            const json& mesh = (*meshes)[m];
            const auto prims = mesh.find("primitives");
            const std::string where = "meshes[" + std::to_string(m) + "]";
            if (prims == mesh.end())
                return where + " has no 'primitives'";
            if (std::string err = checkArrayOfObjects(mesh, "primitives", where); !err.empty())
                return err;
            for (size_t p = 0; p < prims->size(); ++p) {
                const auto attrs = (*prims)[p].find("attributes");
                if (attrs != (*prims)[p].end() && !attrs->is_object())
                    return where + ".primitives[" + std::to_string(p) + "].attributes must be an object (it is " +
                           article(*attrs) + ")";
            }
        }
    if (const auto nodes = doc.find("nodes"); nodes != doc.end())
        for (size_t n = 0; n < nodes->size(); ++n) {
            const auto children = (*nodes)[n].find("children");
            if (children != (*nodes)[n].end() && !children->is_array())
                return "nodes[" + std::to_string(n) + "].children must be an array (it is " + article(*children) + ")";
        }
    if (const auto materials = doc.find("materials"); warnings && materials != doc.end())
        for (size_t m = 0; m < materials->size(); ++m) {
            const json& material = (*materials)[m];
            const auto name = material.find("name");
            const std::string label = "material " + std::to_string(m) +
                                      (name != material.end() && name->is_string() && !name->get<std::string>().empty()
                                           ? " ('" + name->get<std::string>() + "')"
                                           : "");
            checkTextureReferences(material, label, "", *warnings);
        }
    return {};
}

JsonChunk glbJsonChunk(const unsigned char* file, size_t size)
{
    if (size < 20)
        return {};
    std::uint32_t chunkLength = 0, chunkType = 0;
    std::memcpy(&chunkLength, file + 12, 4);
    std::memcpy(&chunkType, file + 16, 4);
    if (chunkType != 0x4E4F534A || chunkLength > size - 20) // "JSON"
        return {};
    return {reinterpret_cast<const char*>(file + 20), chunkLength};
}

} // namespace lookbench
