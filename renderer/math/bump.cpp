#include "math/bump.h"

namespace lookbench {

glm::vec3 bumpNormalTangentSpace(const std::function<float(glm::vec2)>& heightAt, glm::vec2 uv, glm::vec2 texelSize,
                                 float depthScale, float strength)
{
    const float left = heightAt(uv - glm::vec2(texelSize.x, 0.0f));
    const float right = heightAt(uv + glm::vec2(texelSize.x, 0.0f));
    const float up = heightAt(uv - glm::vec2(0.0f, texelSize.y)); // the image's top: smaller v
    const float down = heightAt(uv + glm::vec2(0.0f, texelSize.y));
    const float dHdu = depthScale * (right - left) / (2.0f * texelSize.x);
    const float dHdv = depthScale * (down - up) / (2.0f * texelSize.y);
    return glm::normalize(glm::vec3(-strength * dHdu, strength * dHdv, 1.0f));
}

} // namespace lookbench
