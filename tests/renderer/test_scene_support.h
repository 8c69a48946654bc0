#pragma once
// Environments and pixel helpers for the scene renderer tests. The environments are built directly
// with glTextureStorage2D + glClearTexSubImage, so these tests do not depend on the IBL baker:
// a constant white environment is the exact white furnace (every map holds radiance 1 everywhere),
// a six-colour cube makes directions recognisable (which face a reflection or the sky shows).

#include "geometry/primitives.h"
#include "gltf/model_data.h"
#include "ibl/environment_maps.h"
#include "render/scene_renderer.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

namespace lookbench::test {

// Face order of GL cube maps: +X, -X, +Y, -Y, +Z, -Z.
using FaceColours = std::array<glm::vec3, 6>;

inline FaceColours sixColours()
{
    return {glm::vec3(1.0f, 0.1f, 0.1f), glm::vec3(0.1f, 1.0f, 0.1f), glm::vec3(1.0f, 1.0f, 1.0f),
            glm::vec3(0.05f, 0.05f, 0.05f), glm::vec3(0.1f, 0.1f, 1.0f), glm::vec3(1.0f, 1.0f, 0.1f)};
}

inline glm::vec3 averageColour(const FaceColours& c)
{
    glm::vec3 s(0.0f);
    for (const auto& v : c)
        s += v;
    return s / 6.0f;
}

inline gl::Texture faceCube(int size, int levels, const FaceColours& colours, float greyPerLevel)
{
    gl::Texture t = gl::createTexture(GL_TEXTURE_CUBE_MAP);
    glTextureStorage2D(t.id(), levels, GL_RGBA16F, size, size);
    const glm::vec3 avg = averageColour(colours);
    for (int level = 0; level < levels; ++level) {
        const int s = std::max(size >> level, 1);
        const float blend = std::min(1.0f, greyPerLevel * float(level));
        for (int face = 0; face < 6; ++face) {
            const glm::vec4 c(glm::mix(colours[size_t(face)], avg, blend), 1.0f);
            glClearTexSubImage(t.id(), level, 0, 0, face, s, s, 1, GL_RGBA, GL_FLOAT, &c[0]);
        }
    }
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

constexpr int kTestPrefilterLevels = 5;

// Prefilter mip m is the face colours mixed toward their average by m / (levels - 1): "blurrier"
// mips are recognisably different, so the blurred background can be told from the sharp one.
inline std::shared_ptr<EnvironmentMaps> makeFaceEnvironment(const FaceColours& colours)
{
    auto env = std::make_shared<EnvironmentMaps>();
    env->environment = faceCube(16, 5, colours, 0.0f);
    env->prefiltered = faceCube(16, kTestPrefilterLevels, colours, 1.0f / float(kTestPrefilterLevels - 1));
    env->irradiance = faceCube(4, 1, colours, 0.0f);
    env->environmentSize = 16;
    env->prefilterSize = 16;
    env->prefilterLevels = kTestPrefilterLevels;
    env->irradianceSize = 4;
    env->sourceName = "test faces";
    return env;
}

inline std::shared_ptr<EnvironmentMaps> makeConstantEnvironment(const glm::vec3& radiance)
{
    FaceColours c;
    c.fill(radiance);
    return makeFaceEnvironment(c);
}

struct HdrFrame {
    int width = 0, height = 0;
    std::vector<float> rgb;
    glm::vec3 at(int x, int y) const
    {
        const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
        return {rgb[i], rgb[i + 1], rgb[i + 2]};
    }
    glm::vec3 centre() const { return at(width / 2, height / 2); }
    bool allFinite() const
    {
        for (float v : rgb)
            if (!std::isfinite(v))
                return false;
        return true;
    }
};

// An RGBA8 texture in a framebuffer object: the kind of target the editor and the bench draw into.
struct Rgba8Target {
    gl::Framebuffer fbo = gl::createFramebuffer();
    gl::Texture colour = gl::createTexture(GL_TEXTURE_2D);
    int width = 0, height = 0;

    Rgba8Target(int w, int h) : width(w), height(h)
    {
        glTextureStorage2D(colour.id(), 1, GL_RGBA8, width, height);
        glNamedFramebufferTexture(fbo.id(), GL_COLOR_ATTACHMENT0, colour.id(), 0);
    }
    RenderTarget target() const { return RenderTarget{fbo.id(), width, height}; }
    // Rows from the bottom, as GL stores them.
    std::vector<unsigned char> bytes() const
    {
        std::vector<unsigned char> out(size_t(width) * size_t(height) * 4);
        glGetTextureImage(colour.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(out.size()), out.data());
        return out;
    }
};

// Renders into an offscreen target of its own (the HDR result is what the tests read).
inline HdrFrame renderHdr(SceneRenderer& renderer, const SceneDescription& scene, int width, int height)
{
    const Rgba8Target target(width, height);
    renderer.render(scene, target.target());
    HdrFrame f;
    f.rgb = renderer.readHdrPixels(&f.width, &f.height);
    return f;
}

// A 2 x 2 quad facing +Z (or -Z when `facingAway`), emitting white, with one material.
inline std::shared_ptr<ModelData> quadModel(AlphaMode mode, float alpha, bool doubleSided, bool facingAway = false)
{
    auto m = std::make_shared<ModelData>();
    ModelPrimitive p;
    p.mesh = makeGroundPlane(1, 1.0f);
    p.material = 0;
    m->primitives.push_back(p);
    ModelMaterial mat;
    mat.material.baseColor = glm::vec3(0.0f);
    mat.material.emissiveColor = glm::vec3(1.0f);
    mat.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, alpha);
    mat.alphaMode = mode;
    mat.alphaCutoff = 0.5f;
    mat.doubleSided = doubleSided;
    m->materials.push_back(mat);
    ModelInstance inst;
    inst.primitive = 0;
    inst.world = glm::rotate(glm::mat4(1.0f), glm::radians(facingAway ? -90.0f : 90.0f), glm::vec3(1, 0, 0)) *
                 glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    m->instances.push_back(inst);
    m->boundsMin = glm::vec3(-1.0f, -1.0f, 0.0f);
    m->boundsMax = glm::vec3(1.0f, 1.0f, 0.0f);
    return m;
}

// A scene that shows only what a test sets up: no light, sphere facing the camera head on.
inline SceneDescription bareScene()
{
    SceneDescription s;
    s.light.enabled = false;
    s.camera.pitchDegrees = 0.0f;
    s.camera.yawDegrees = 0.0f;
    s.objects.showPlane = false;
    s.objects.showModel = false;
    return s;
}

inline float luminance(const glm::vec3& c)
{
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

} // namespace lookbench::test
