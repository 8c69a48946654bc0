#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace lookbench {

glm::mat4 toMatrix(const Transform& t)
{
    glm::mat4 m = glm::translate(glm::mat4(1.0f), t.position);
    m = glm::rotate(m, glm::radians(t.rotationDegrees.x), glm::vec3(1, 0, 0));
    m = glm::rotate(m, glm::radians(t.rotationDegrees.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(t.rotationDegrees.z), glm::vec3(0, 0, 1));
    return glm::scale(m, t.scale);
}

glm::mat3 normalMatrix(const glm::mat4& model)
{
    return glm::transpose(glm::inverse(glm::mat3(model)));
}

} // namespace lookbench
