#include "math/bump.h"

#include <algorithm>
#include <cmath>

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

float uvIsotropy(glm::vec3 dpdx, glm::vec3 dpdy, glm::vec2 duvdx, glm::vec2 duvdy)
{
    const float det = duvdx.x * duvdy.y - duvdy.x * duvdx.y;
    if (std::abs(det) < 1e-30f)
        return 1.0f;
    const glm::vec3 dpdu = (dpdx * duvdy.y - dpdy * duvdx.y) / det;
    const glm::vec3 dpdv = (dpdy * duvdx.x - dpdx * duvdy.x) / det;
    const float lu = glm::length(dpdu), lv = glm::length(dpdv);
    return std::min(lu, lv) / std::max(std::max(lu, lv), 1e-30f);
}

float heightEffectAtIsotropy(float isotropy)
{
    const float t = std::clamp((isotropy - 0.1f) / (0.35f - 0.1f), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

} // namespace lookbench
