#include "support/test_environments.h"

#include "image/hdr_image.h"
#include "support/test_support.h"

#include <QtGlobal>

#include <algorithm>

namespace lookbench::test {

FaceColours sixColours()
{
    return {glm::vec3(1.0f, 0.1f, 0.1f), glm::vec3(0.1f, 1.0f, 0.1f), glm::vec3(1.0f, 1.0f, 1.0f),
            glm::vec3(0.05f, 0.05f, 0.05f), glm::vec3(0.1f, 0.1f, 1.0f), glm::vec3(1.0f, 1.0f, 0.1f)};
}

glm::vec3 averageColour(const FaceColours& c)
{
    glm::vec3 s(0.0f);
    for (const auto& v : c)
        s += v;
    return s / 6.0f;
}

gl::Texture faceCube(int size, int levels, const FaceColours& colours, float greyPerLevel)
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

std::shared_ptr<EnvironmentMaps> makeFaceEnvironment(const FaceColours& colours)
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

std::shared_ptr<EnvironmentMaps> makeConstantEnvironment(const glm::vec3& radiance)
{
    FaceColours c;
    c.fill(radiance);
    return makeFaceEnvironment(c);
}

std::shared_ptr<EnvironmentMaps> bakeShippedHdri(ShaderLibrary& shaders, const std::string& name,
                                                 const BakeSettings& settings)
{
    std::string error;
    const auto image = loadHdri(resourcePath("hdri/" + name), nullptr, &error);
    if (!image)
        qFatal("%s: %s", name.c_str(), error.c_str());
    IblBaker baker(shaders);
    return std::make_shared<EnvironmentMaps>(baker.bake(*image, settings));
}

std::shared_ptr<EnvironmentMaps> bakeShippedHdriSmall(ShaderLibrary& shaders, const std::string& name)
{
    BakeSettings s;
    s.cubeSize = 128;
    s.prefilterSize = 64;
    return bakeShippedHdri(shaders, name, s);
}

} // namespace lookbench::test
