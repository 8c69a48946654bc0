#include "gltf/gltf_primitives.h"

#include "geometry/normals.h"
#include "geometry/tangents.h"
#include "gltf/gltf_accessors.h"

#include <cmath>
#include <limits>

namespace lookbench {

namespace {

bool finite(float f)
{
    return std::isfinite(f);
}

void pushTriangle(std::vector<std::uint32_t>& out, std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
    if (a == b || b == c || a == c)
        return;
    out.push_back(a);
    out.push_back(b);
    out.push_back(c);
}

// Reads an optional attribute; false (with a note) when it is absent, unreadable or of the wrong size.
bool readAttribute(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const char* name,
                   int components, size_t vertexCount, const char* fallback, std::vector<float>* out,
                   std::vector<std::string>* notes)
{
    const auto it = primitive.attributes.find(name);
    if (it == primitive.attributes.end())
        return false;
    const std::string err = readFloatAccessor(model, it->second, components, vertexCount, out);
    if (!err.empty()) {
        notes->push_back(std::string(name) + " ignored (" + fallback + "): " + err);
        return false;
    }
    if (out->size() != vertexCount * size_t(components)) {
        notes->push_back(std::string(name) + " has " + std::to_string(out->size() / size_t(components)) +
                         " elements for " + std::to_string(vertexCount) + " vertices; ignored (" + fallback + ")");
        return false;
    }
    return true;
}

} // namespace

std::vector<std::uint32_t> stripToTriangles(const std::vector<std::uint32_t>& s)
{
    std::vector<std::uint32_t> out;
    if (s.size() < 3)
        return out;
    out.reserve((s.size() - 2) * 3);
    // glTF 2.0, 3.7.2.1: triangle i is (v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]), keeping the winding.
    for (size_t i = 0; i + 2 < s.size(); ++i)
        pushTriangle(out, s[i], s[i + 1 + i % 2], s[i + 2 - i % 2]);
    return out;
}

std::vector<std::uint32_t> fanToTriangles(const std::vector<std::uint32_t>& f)
{
    std::vector<std::uint32_t> out;
    if (f.size() < 3)
        return out;
    out.reserve((f.size() - 2) * 3);
    // glTF 2.0, 3.7.2.1: triangle i is (v[i + 1], v[i + 2], v[0]).
    for (size_t i = 0; i + 2 < f.size(); ++i)
        pushTriangle(out, f[i + 1], f[i + 2], f[0]);
    return out;
}

std::vector<std::uint32_t> lineStripToLines(const std::vector<std::uint32_t>& s, bool closeLoop)
{
    std::vector<std::uint32_t> out;
    if (s.size() < 2)
        return out;
    for (size_t i = 0; i + 1 < s.size(); ++i) {
        out.push_back(s[i]);
        out.push_back(s[i + 1]);
    }
    if (closeLoop && s.size() > 2) {
        out.push_back(s.back());
        out.push_back(s.front());
    }
    return out;
}

std::string buildPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                           const PrimitiveBuildOptions& options, MeshData* out, std::vector<std::string>* notes)
{
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode; // tinygltf: -1 = absent
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
        return "mode " + std::to_string(mode) + " is not a glTF primitive mode";
    const auto posIt = primitive.attributes.find("POSITION");
    if (posIt == primitive.attributes.end())
        return "it has no POSITION attribute";
    std::vector<float> positions;
    if (std::string err = readFloatAccessor(model, posIt->second, 3, options.maxVertices, &positions); !err.empty())
        return "POSITION: " + err;
    const size_t vertexCount = positions.size() / 3;
    for (size_t i = 0; i < positions.size(); ++i)
        if (!finite(positions[i]))
            return "POSITION has a NaN or infinite value at vertex " + std::to_string(i / 3);

    MeshData& mesh = *out;
    mesh = MeshData{};
    mesh.vertices.resize(vertexCount);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (size_t v = 0; v < vertexCount; ++v) {
        const glm::vec3 p(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        mesh.vertices[v].position = p;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    mesh.boundsMin = lo;
    mesh.boundsMax = hi;

    // Indices, then the mode's conversion to lists.
    std::vector<std::uint32_t> indices;
    if (primitive.indices >= 0) {
        if (std::string err = readIndexAccessor(model, primitive.indices, options.maxIndices, &indices); !err.empty())
            return "indices: " + err;
        for (size_t i = 0; i < indices.size(); ++i)
            if (indices[i] >= vertexCount)
                return "index " + std::to_string(indices[i]) + " (at position " + std::to_string(i) +
                       ") is out of range: POSITION has " + std::to_string(vertexCount) + " vertices";
    } else {
        indices.resize(vertexCount);
        for (size_t i = 0; i < vertexCount; ++i)
            indices[i] = std::uint32_t(i);
    }
    switch (mode) {
    case TINYGLTF_MODE_POINTS:
        mesh.mode = PrimitiveMode::Points;
        break;
    case TINYGLTF_MODE_LINE:
        mesh.mode = PrimitiveMode::Lines;
        if (indices.size() % 2 != 0) {
            notes->push_back("LINES has an odd index count " + std::to_string(indices.size()) + "; the last one was dropped");
            indices.pop_back();
        }
        break;
    case TINYGLTF_MODE_LINE_LOOP:
    case TINYGLTF_MODE_LINE_STRIP:
        mesh.mode = PrimitiveMode::Lines;
        indices = lineStripToLines(indices, mode == TINYGLTF_MODE_LINE_LOOP);
        break;
    case TINYGLTF_MODE_TRIANGLE_STRIP:
        indices = stripToTriangles(indices);
        break;
    case TINYGLTF_MODE_TRIANGLE_FAN:
        indices = fanToTriangles(indices);
        break;
    default:
        if (indices.size() % 3 != 0) {
            notes->push_back("TRIANGLES has " + std::to_string(indices.size()) +
                             " indices, not a multiple of 3; the incomplete triangle was dropped");
            indices.resize(indices.size() - indices.size() % 3);
        }
        break;
    }
    if (indices.empty())
        return "it has no complete " + std::string(mesh.mode == PrimitiveMode::Points  ? "point"
                                                   : mesh.mode == PrimitiveMode::Lines ? "line"
                                                                                       : "triangle");
    mesh.indices = std::move(indices);

    // Optional attributes. Non-finite values in them are repaired rather than fatal.
    std::vector<float> data;
    bool hasNormals = false;
    if (readAttribute(model, primitive, "NORMAL", 3, vertexCount, "recomputed", &data, notes)) {
        hasNormals = true;
        size_t bad = 0;
        for (size_t v = 0; v < vertexCount; ++v) {
            glm::vec3 n(data[3 * v], data[3 * v + 1], data[3 * v + 2]);
            const float len = glm::length(n);
            if (!finite(len) || len == 0.0f) {
                ++bad;
                hasNormals = false;
                break;
            }
            mesh.vertices[v].normal = n / len; // files often store them slightly unnormalised
        }
        if (bad)
            notes->push_back("NORMAL has a zero, NaN or infinite vector; all normals were recomputed");
    }
    if (!hasNormals && mesh.mode == PrimitiveMode::Triangles)
        computeVertexNormals(mesh);

    for (int set = 0; set < 2; ++set) {
        const std::string name = "TEXCOORD_" + std::to_string(set);
        if (!readAttribute(model, primitive, name.c_str(), 2, vertexCount, "zero", &data, notes))
            continue;
        size_t bad = 0;
        for (size_t v = 0; v < vertexCount; ++v) {
            glm::vec2 uv(data[2 * v], data[2 * v + 1]);
            if (!finite(uv.x) || !finite(uv.y)) {
                uv = glm::vec2(0.0f);
                ++bad;
            }
            (set == 0 ? mesh.vertices[v].uv0 : mesh.vertices[v].uv1) = uv;
        }
        if (bad)
            notes->push_back(name + " has " + std::to_string(bad) + " NaN or infinite values; set to 0");
        if (set == 1)
            mesh.hasUv1 = true;
    }

    if (options.needsTangents && mesh.mode == PrimitiveMode::Triangles) {
        bool haveTangents = false;
        // Tangents are only meaningful with the normals they were made for.
        if (hasNormals && readAttribute(model, primitive, "TANGENT", 4, vertexCount, "generated", &data, notes)) {
            haveTangents = true;
            for (size_t v = 0; v < vertexCount && haveTangents; ++v) {
                const glm::vec3 t(data[4 * v], data[4 * v + 1], data[4 * v + 2]);
                const float len = glm::length(t);
                if (!finite(len) || len == 0.0f || !finite(data[4 * v + 3]))
                    haveTangents = false;
                else
                    mesh.vertices[v].tangent = glm::vec4(t / len, data[4 * v + 3] < 0.0f ? -1.0f : 1.0f);
            }
            if (!haveTangents)
                notes->push_back("TANGENT has a zero, NaN or infinite vector; tangents were generated");
        }
        if (!haveTangents)
            generateTangents(mesh, options.tangentUvSet);
        mesh.hasTangents = true;
    }
    return {};
}

} // namespace lookbench
