#include "gltf/model_data.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace lookbench {

size_t ModelData::gpuBytesEstimate() const
{
    size_t bytes = 0;
    for (const ModelPrimitive& p : primitives)
        bytes += p.mesh.vertices.size() * sizeof(Vertex) + p.mesh.indices.size() * sizeof(std::uint32_t);
    // The renderer uploads only textures a material slot samples, and an image shared by several
    // textures once per image here (the estimate ignores per-sampler duplicates: docs/README.md).
    std::set<int> sampled;
    for (const ModelMaterial& m : materials)
        for (const ModelTextureBinding* b : {&m.baseColor, &m.metallicRoughness, &m.occlusion, &m.normal, &m.emissive, &m.clearcoat,
                                               &m.clearcoatRoughness, &m.clearcoatNormal, &m.sheenColor,
                                               &m.sheenRoughness, &m.specular, &m.specularColor, &m.thickness, &m.anisotropy})
            sampled.insert(b->texture);
    std::set<const ModelImage*> counted;
    for (size_t i = 0; i < textures.size(); ++i) {
        const ModelTexture& t = textures[i];
        if (!sampled.count(int(i)) || !t.image || !counted.insert(t.image.get()).second)
            continue;
        const size_t base = size_t(t.image->width) * size_t(t.image->height) * size_t(t.image->channels) *
                            size_t(t.image->bytesPerChannel);
        bytes += t.mipmaps ? base + base / 3 : base; // the mip chain adds 1/4 + 1/16 + ... = 1/3
    }
    return bytes;
}

size_t ModelData::triangleCount() const
{
    size_t count = 0;
    for (const ModelInstance& inst : instances) {
        const MeshData& mesh = primitives[size_t(inst.primitive)].mesh;
        if (mesh.mode == PrimitiveMode::Triangles)
            count += mesh.indices.size() / 3;
    }
    return count;
}

void transformBounds(const glm::mat4& world, const glm::vec3& localMin, const glm::vec3& localMax,
                     glm::vec3* outMin, glm::vec3* outMax)
{
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? localMax.x : localMin.x, (corner & 2) ? localMax.y : localMin.y,
                          (corner & 4) ? localMax.z : localMin.z);
        const glm::vec3 w = glm::vec3(world * glm::vec4(p, 1.0f));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    *outMin = lo;
    *outMax = hi;
}

std::vector<int> sortBlendInstances(const ModelData& model, const glm::vec3& cameraPosition)
{
    std::vector<int> blend;
    std::vector<float> distance(model.instances.size(), 0.0f);
    for (size_t i = 0; i < model.instances.size(); ++i) {
        const ModelInstance& inst = model.instances[i];
        const ModelPrimitive& prim = model.primitives[size_t(inst.primitive)];
        if (prim.material < 0 || model.materials[size_t(prim.material)].alphaMode != AlphaMode::Blend)
            continue;
        glm::vec3 lo, hi;
        transformBounds(inst.world, prim.mesh.boundsMin, prim.mesh.boundsMax, &lo, &hi);
        distance[i] = glm::length(0.5f * (lo + hi) - cameraPosition);
        blend.push_back(int(i));
    }
    std::stable_sort(blend.begin(), blend.end(), [&](int a, int b) { return distance[size_t(a)] > distance[size_t(b)]; });
    return blend;
}

ModelFraming frameModel(const ModelData& model, float fovYDegrees)
{
    ModelFraming framing;
    framing.target = 0.5f * (model.boundsMin + model.boundsMax);
    framing.radius = 0.5f * glm::length(model.boundsMax - model.boundsMin);
    const float halfFov = 0.5f * glm::radians(std::clamp(fovYDegrees, 1.0f, 179.0f));
    // The sphere touches the frustum's sides at distance r / sin(fov / 2) from the eye.
    framing.distance = framing.radius > 0.0f ? framing.radius / std::sin(halfFov) : 1.0f;
    return framing;
}

} // namespace lookbench
