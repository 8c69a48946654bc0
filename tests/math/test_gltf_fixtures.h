#pragma once
// Builds small glTF files for the loader tests: the JSON by hand (so tests can also write what no
// exporter would: wrong types, bad indices, cycles) and one binary buffer, written as .gltf with an
// embedded data URI or an external .bin, or as .glb.

#include "support/test_support.h"

#include <OpenImageIO/imageio.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace gltftest {

using json = nlohmann::json;

inline std::string base64(const std::vector<std::uint8_t>& data)
{
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < data.size(); i += 3) {
        const std::uint32_t v = (std::uint32_t(data[i]) << 16) | (std::uint32_t(data[i + 1]) << 8) | data[i + 2];
        out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
    }
    if (i + 1 == data.size()) {
        const std::uint32_t v = std::uint32_t(data[i]) << 16;
        out += {table[v >> 18], table[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == data.size()) {
        const std::uint32_t v = (std::uint32_t(data[i]) << 16) | (std::uint32_t(data[i + 1]) << 8);
        out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
    }
    return out;
}

// Binary files through test_support's whole-file helpers.
inline void writeFile(const std::string& path, const void* data, size_t size)
{
    lookbench::test::writeTextFile(path, std::string(static_cast<const char*>(data), size));
}

inline std::vector<std::uint8_t> readFile(const std::string& path)
{
    const std::string bytes = lookbench::test::readFileBytes(path);
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

// An RGBA8 PNG file, written with OpenImageIO.
inline void writePng(const std::string& path, int w, int h, const std::vector<std::uint8_t>& rgba)
{
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1); // write the bytes as given (OIIO would un-premultiply)
    out->open(path, spec);
    out->write_image(OIIO::TypeDesc::UINT8, rgba.data());
    out->close();
}

// A 16 x 16 RGBA PNG at `path`: `left` on u < 0.5, `right` on u >= 0.5 (alpha 255).
inline void writeHalves(const std::string& path, glm::u8vec3 left, glm::u8vec3 right)
{
    std::vector<std::uint8_t> rgba;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const glm::u8vec3 c = x < 8 ? left : right;
            rgba.insert(rgba.end(), {c.r, c.g, c.b, 255});
        }
    writePng(path, 16, 16, rgba);
}

enum class Container { Embedded, ExternalBin, Glb };

struct Builder {
    json doc = {{"asset", {{"version", "2.0"}}}};
    std::vector<std::uint8_t> bin;

    int add(const char* array, json value)
    {
        doc[array].push_back(std::move(value));
        return int(doc[array].size()) - 1;
    }
    int addView(const void* data, size_t bytes, size_t stride = 0)
    {
        while (bin.size() % 4)
            bin.push_back(0);
        const size_t offset = bin.size();
        bin.resize(offset + bytes);
        std::memcpy(bin.data() + offset, data, bytes);
        json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
        if (stride)
            view["byteStride"] = stride;
        return add("bufferViews", view);
    }
    int addFloats(const std::vector<float>& values, const char* type, int components)
    {
        const int view = addView(values.data(), values.size() * 4);
        json acc = {{"bufferView", view}, {"componentType", 5126}, {"count", values.size() / size_t(components)},
                    {"type", type}};
        if (std::string(type) == "VEC3") { // POSITION must carry min and max
            std::vector<float> lo(3, 1e30f), hi(3, -1e30f);
            for (size_t i = 0; i < values.size(); ++i) {
                lo[i % 3] = std::min(lo[i % 3], values[i]);
                hi[i % 3] = std::max(hi[i % 3], values[i]);
            }
            acc["min"] = lo;
            acc["max"] = hi;
        }
        return add("accessors", acc);
    }
    int addIndices(const std::vector<std::uint32_t>& indices)
    {
        std::vector<std::uint16_t> shorts(indices.begin(), indices.end());
        const int view = addView(shorts.data(), shorts.size() * 2);
        return add("accessors", {{"bufferView", view}, {"componentType", 5123}, {"count", indices.size()},
                                 {"type", "SCALAR"}});
    }
    // A primitive from plain arrays; normals / uvs may be empty (left out of the file).
    json primitive(const std::vector<float>& pos, const std::vector<float>& normals, const std::vector<float>& uvs,
                   const std::vector<std::uint32_t>& indices, int mode = 4)
    {
        json p = {{"attributes", {{"POSITION", addFloats(pos, "VEC3", 3)}}}};
        if (!normals.empty())
            p["attributes"]["NORMAL"] = addFloats(normals, "VEC3", 3);
        if (!uvs.empty())
            p["attributes"]["TEXCOORD_0"] = addFloats(uvs, "VEC2", 2);
        if (!indices.empty())
            p["indices"] = addIndices(indices);
        if (mode != 4)
            p["mode"] = mode;
        return p;
    }
    int addMesh(const std::vector<json>& primitives, const std::string& name = "")
    {
        json m = {{"primitives", primitives}};
        if (!name.empty())
            m["name"] = name;
        return add("meshes", m);
    }
    int addNode(json node) { return add("nodes", std::move(node)); }
    int addScene(const std::vector<int>& nodes) { return add("scenes", {{"nodes", nodes}}); }

    // Writes the file and returns its path. `name` without extension.
    std::string write(const std::string& dir, const std::string& name, Container c = Container::Embedded)
    {
        json d = doc;
        if (!bin.empty()) {
            json buffer = {{"byteLength", bin.size()}};
            if (c == Container::Embedded)
                buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
            else if (c == Container::ExternalBin) {
                buffer["uri"] = name + ".bin";
                writeFile(dir + "/" + name + ".bin", bin.data(), bin.size());
            }
            d["buffers"] = json::array({buffer});
        }
        const std::string text = d.dump();
        if (c != Container::Glb) {
            const std::string path = dir + "/" + name + ".gltf";
            writeFile(path, text.data(), text.size());
            return path;
        }
        std::string jsonChunk = text;
        while (jsonChunk.size() % 4)
            jsonChunk += ' ';
        std::vector<std::uint8_t> binChunk = bin;
        while (binChunk.size() % 4)
            binChunk.push_back(0);
        std::vector<std::uint8_t> glb;
        auto u32 = [&](std::uint32_t v) {
            for (int i = 0; i < 4; ++i)
                glb.push_back(std::uint8_t(v >> (8 * i)));
        };
        const size_t total = 12 + 8 + jsonChunk.size() + (binChunk.empty() ? 0 : 8 + binChunk.size());
        u32(0x46546C67); // "glTF"
        u32(2);
        u32(std::uint32_t(total));
        u32(std::uint32_t(jsonChunk.size()));
        u32(0x4E4F534A); // "JSON"
        glb.insert(glb.end(), jsonChunk.begin(), jsonChunk.end());
        if (!binChunk.empty()) {
            u32(std::uint32_t(binChunk.size()));
            u32(0x004E4942); // "BIN\0"
            glb.insert(glb.end(), binChunk.begin(), binChunk.end());
        }
        const std::string path = dir + "/" + name + ".glb";
        writeFile(path, glb.data(), glb.size());
        return path;
    }
};

// A unit quad in the XY plane facing +Z, image top at +Y (glTF v = 0 at the top), two triangles.
inline const std::vector<float> kQuadPositions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
inline const std::vector<float> kQuadNormals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
inline const std::vector<float> kQuadUvs = {0, 1, 1, 1, 1, 0, 0, 0};
inline const std::vector<std::uint32_t> kQuadIndices = {0, 1, 2, 0, 2, 3};

// Builder holding one quad mesh on one node in one scene.
inline Builder quadModel(bool withNormals = true)
{
    Builder b;
    b.addMesh({b.primitive(kQuadPositions, withNormals ? kQuadNormals : std::vector<float>{}, kQuadUvs, kQuadIndices)},
              "Quad");
    b.addNode({{"mesh", 0}});
    b.addScene({0});
    return b;
}

} // namespace gltftest
