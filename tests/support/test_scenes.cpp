#include "support/test_scenes.h"

#include "geometry/primitives.h"

#include <glm/gtc/matrix_transform.hpp>

namespace lookbench::test {

SceneDescription bareScene()
{
    SceneDescription s;
    s.light.enabled = false;
    s.camera.pitchDegrees = 0.0f;
    s.camera.yawDegrees = 0.0f;
    s.objects.showPlane = false;
    s.objects.showModel = false;
    return s;
}

std::shared_ptr<ModelData> quadModel(AlphaMode mode, float alpha, bool doubleSided, bool facingAway)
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

} // namespace lookbench::test
