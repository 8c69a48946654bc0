#pragma once
// Environments for the renderer tests. The synthetic ones are built directly with
// glTextureStorage2D + glClearTexSubImage, so the tests using them do not depend on the IBL baker: a
// constant white environment is the exact white furnace (every map holds radiance 1 everywhere), a
// six-colour cube makes directions recognisable (which face a reflection or the sky shows). A
// shipped HDRI is baked by the IBL baker, as the editor does.

#include "gl/gl_objects.h"
#include "gl/shader_library.h"
#include "ibl/environment_maps.h"
#include "ibl/ibl_baker.h"

#include <glm/glm.hpp>

#include <array>
#include <memory>
#include <string>

namespace lookbench::test {

// Face order of GL cube maps: +X, -X, +Y, -Y, +Z, -Z.
using FaceColours = std::array<glm::vec3, 6>;

FaceColours sixColours();
glm::vec3 averageColour(const FaceColours& c);

// A cube of `levels` mips; mip m holds each face's colour mixed toward their average by
// greyPerLevel * m (clamped at 1).
gl::Texture faceCube(int size, int levels, const FaceColours& colours, float greyPerLevel);

constexpr int kTestPrefilterLevels = 5;

// Prefilter mip m is the face colours mixed toward their average by m / (levels - 1): "blurrier"
// mips are recognisably different, so the blurred background can be told from the sharp one.
std::shared_ptr<EnvironmentMaps> makeFaceEnvironment(const FaceColours& colours);
std::shared_ptr<EnvironmentMaps> makeConstantEnvironment(const glm::vec3& radiance);

// resources/hdri/<name> loaded and baked with `settings`; aborts the test binary when it cannot be
// loaded (the shipped HDRIs are part of the source tree).
std::shared_ptr<EnvironmentMaps> bakeShippedHdri(ShaderLibrary& shaders, const std::string& name,
                                                 const BakeSettings& settings);
// The same with a 128 cube prefiltered at 64: the quick bake the reference comparisons use.
std::shared_ptr<EnvironmentMaps> bakeShippedHdriSmall(ShaderLibrary& shaders, const std::string& name);

} // namespace lookbench::test
