#pragma once
// Helpers of test_gltf_render.cpp: PNG images, KHR_texture_transform slots written to glTF and
// applied on the CPU (the spec's formulas, independent of the loader), the textured quad model
// loaded through loadGltf, and the probe pixels whose NEAREST texel is known for every slot.
#include "gltf/gltf_loader.h"
#include "math/test_gltf_fixtures.h"
#include "scene/camera.h"
#include "support/hdr_frame.h"
#include "support/test_scenes.h"
#include "support/test_support.h"

#include <QByteArray>
#include <QtGlobal>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace lookbench::test::gltfrender {

using gltftest::json;

inline constexpr int kSize = 64;
inline constexpr int kNearest = 9728, kRepeat = 10497;

// An RGBA8 image as written to PNG; row 0 is the top (glTF v = 0).
struct Image {
    int w = 0, h = 0;
    std::vector<std::uint8_t> rgba;
    glm::u8vec4 at(glm::ivec2 t) const
    {
        const size_t i = (size_t(t.y) * size_t(w) + size_t(t.x)) * 4;
        return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
    }
};

inline Image makeImage(int w, int h, const std::function<glm::u8vec4(int, int)>& texel)
{
    Image img{w, h, {}};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::u8vec4 c = texel(x, y);
            img.rgba.insert(img.rgba.end(), {c.r, c.g, c.b, c.a});
        }
    return img;
}

// Every texel different in R and G, so a wrong texel is never mistaken for the right one.
inline Image distinctTexels(int w, int h)
{
    return makeImage(w, h, [&](int x, int y) {
        return glm::u8vec4(30 + 200 * x / std::max(w - 1, 1), 30 + 200 * y / std::max(h - 1, 1), 90, 255);
    });
}

inline float decodeSrgb(std::uint8_t b)
{
    const float v = float(b) / 255.0f;
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}
inline glm::vec3 srgbTexel(glm::u8vec4 t)
{
    return {decodeSrgb(t.r), decodeSrgb(t.g), decodeSrgb(t.b)};
}

// Allowed error of a frame value `expected` = scale * (exact sRGB decode of a texel): the GL sampler's
// sRGB8 decode is not the exact IEC curve on every driver (llvmpipe measured 2.5e-4 off at byte 30,
// 8e-4 at 96, 1.5e-3 at 230), so 2e-3 of the linear texel, times the factors it was multiplied by,
// plus half-float storage of the frame (2^-11 relative). A wrong texel is off by > 0.05 here.
inline float srgbTolerance(const glm::vec3& expected, const glm::vec3& scale)
{
    return 2e-3f * std::max({scale.r, scale.g, scale.b}) + std::max({expected.r, expected.g, expected.b}) / 2048.0f;
}

// KHR_texture_transform of one slot, and the UV set it reads.
struct Slot {
    int texCoord = 0;
    glm::vec2 offset{0.0f}, scale{1.0f};
    float rotation = 0.0f; // radians
    json info(int texture) const
    {
        json j = {{"index", texture}, {"texCoord", texCoord}};
        j["extensions"]["KHR_texture_transform"] = {
            {"offset", {offset.x, offset.y}}, {"scale", {scale.x, scale.y}}, {"rotation", rotation}};
        return j;
    }
    // The spec's uv' = T * R * S * uv with R's rows [cos sin; -sin cos], written out by hand.
    glm::vec2 apply(glm::vec2 uv) const
    {
        const float c = std::cos(rotation), s = std::sin(rotation);
        return {offset.x + c * scale.x * uv.x + s * scale.y * uv.y, offset.y - s * scale.x * uv.x + c * scale.y * uv.y};
    }
};

// NEAREST + REPEAT texel of `uv` in a w x h image.
inline glm::ivec2 texelOf(glm::vec2 uv, int w, int h)
{
    const auto wrap = [](float f, int n) { return ((int(std::floor(f * float(n))) % n) + n) % n; };
    return {wrap(uv.x, w), wrap(uv.y, h)};
}

// The quad: [-1, 1]^2 at z = 0 facing +Z. TEXCOORD_0 = ((x + 1) / 2, (1 - y) / 2) (image top at +Y);
// TEXCOORD_1 = (1 - u0, v0), mirrored, so a slot on the wrong set lands on other texels.
inline const std::vector<float> kPositions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
inline const std::vector<float> kNormals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
inline const std::vector<float> kUv0 = {0, 1, 1, 1, 1, 0, 0, 0};
inline const std::vector<float> kUv1 = {1, 1, 0, 1, 0, 0, 1, 0};
inline const std::vector<std::uint32_t> kIndices = {0, 1, 2, 0, 2, 3};
inline glm::vec2 uv1Of(glm::vec2 uv0)
{
    return {1.0f - uv0.x, uv0.y};
}

struct ModelSpec {
    json material = json::object();
    std::vector<Image> images;  // image i is texture i
    bool nearest = true;        // NEAREST / no mipmaps; else the glTF default sampler (trilinear)
    bool withUv1 = true;
};

class Files {
public:
    ModelData load(const ModelSpec& spec, bool tangents = true)
    {
        gltftest::Builder b;
        json prim = b.primitive(kPositions, kNormals, kUv0, kIndices);
        if (spec.withUv1)
            prim["attributes"]["TEXCOORD_1"] = b.addFloats(kUv1, "VEC2", 2);
        prim["material"] = 0;
        b.addMesh({prim}, "quad");
        b.addNode({{"mesh", 0}});
        b.addScene({0});
        b.add("materials", spec.material);
        b.add("samplers", spec.nearest ? json{{"magFilter", kNearest}, {"minFilter", kNearest}, {"wrapS", kRepeat},
                                              {"wrapT", kRepeat}}
                                       : json{{"wrapS", kRepeat}, {"wrapT", kRepeat}});
        const std::string stem = "m" + std::to_string(m_count++);
        for (size_t i = 0; i < spec.images.size(); ++i) {
            const std::string png = stem + "_" + std::to_string(i) + ".png";
            gltftest::writePng(m_dir.file(png), spec.images[i].w, spec.images[i].h, spec.images[i].rgba);
            b.add("images", {{"uri", png}});
            b.add("textures", {{"source", int(i)}, {"sampler", 0}});
        }
        b.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength"};
        GltfLoadOptions options;
        options.generateTangentsForNormalMaps = tangents;
        std::string error;
        auto model = loadGltf(b.write(m_dir.path(), stem), options, &error);
        if (!model)
            qFatal("test model does not load: %s", error.c_str());
        for (const auto& w : model->warnings)
            qWarning("loader warning: %s", w.c_str());
        return std::move(*model);
    }

private:
    TempDir m_dir;
    int m_count = 0;
};

// Ray through (px, py) (pixels from the top-left) onto the quad; false when it misses.
inline bool quadUvAt(const SceneDescription& s, float px, float py, glm::vec2* uv)
{
    const glm::mat4 inv = glm::inverse(projectionMatrix(s.camera, 1.0f) * viewMatrix(s.camera));
    const float nx = px / float(kSize) * 2.0f - 1.0f, ny = 1.0f - py / float(kSize) * 2.0f;
    const glm::vec4 a = inv * glm::vec4(nx, ny, -1.0f, 1.0f), b = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    const glm::vec3 p0 = glm::vec3(a) / a.w, p1 = glm::vec3(b) / b.w;
    const glm::vec3 p = p0 + (p0.z / (p0.z - p1.z)) * (p1 - p0);
    *uv = {(p.x + 1.0f) * 0.5f, (1.0f - p.y) * 0.5f};
    return std::abs(p.x) < 1.0f && std::abs(p.y) < 1.0f;
}

struct SlotUse {
    Slot slot;
    int w = 1, h = 1; // image size
};

struct Probe {
    int x = 0, y = 0;
    glm::vec2 uv0{0.0f};
    std::vector<glm::ivec2> texels; // per SlotUse
};

// Pixels whose whole footprint (corners and centre) lies on the quad and, for every use, inside one
// texel: whatever point of the pixel the rasteriser samples, the NEAREST texel is known.
inline std::vector<Probe> probes(const SceneDescription& s, const std::vector<SlotUse>& uses)
{
    std::vector<Probe> out;
    const float offsets[5][2] = {{0.5f, 0.5f}, {0, 0}, {1, 0}, {0, 1}, {1, 1}};
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            Probe p{x, y, {}, {}};
            bool ok = true;
            for (int k = 0; k < 5 && ok; ++k) {
                glm::vec2 uv0;
                ok = quadUvAt(s, float(x) + offsets[k][0], float(y) + offsets[k][1], &uv0);
                if (k == 0)
                    p.uv0 = uv0;
                for (size_t u = 0; u < uses.size() && ok; ++u) {
                    const SlotUse& use = uses[u];
                    const glm::vec2 uv = use.slot.texCoord == 1 ? uv1Of(uv0) : uv0;
                    const glm::ivec2 t = texelOf(use.slot.apply(uv), use.w, use.h);
                    if (k == 0)
                        p.texels.push_back(t);
                    else
                        ok = t == p.texels[u];
                }
            }
            if (ok)
                out.push_back(p);
        }
    return out;
}

inline SceneDescription quadScene()
{
    SceneDescription s = bareScene();
    s.objects.showSphere = false;
    s.objects.showModel = true;
    s.environment.background = BackgroundMode::SolidColor;
    s.environment.backgroundColor = glm::vec3(0.0f);
    return s;
}

struct Frame {
    HdrFrame hdr;
    std::vector<std::uint8_t> display; // RGBA8, rows from the top
    std::string key;
    std::vector<std::string> errors;
    glm::vec3 at(const Probe& p) const { return hdr.at(p.x, p.y); }
};

inline float maxAbs(const glm::vec3& a, const glm::vec3& b)
{
    const glm::vec3 d = glm::abs(a - b);
    return std::max({d.r, d.g, d.b});
}

} // namespace lookbench::test::gltfrender
